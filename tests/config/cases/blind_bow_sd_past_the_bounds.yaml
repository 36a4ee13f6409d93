# Defect: a bow scatter whose most bowed specimen (0.5 mm + 3 × 0.6 mm) passes length / 10
# command: blind-test
# expect: 'truth.bow_sd': expected a scatter whose most bowed specimen (e₀ + 3 sd) builds
# where: blind_bow_sd_past_the_bounds.yaml:10:3
name: bad
diagnosis: ../../../specimens/diagnoses/tomato_blind.yaml
effects: [fixture_compliance]
levels: [2]
truth:
  bow_sd: 0.6 mm
