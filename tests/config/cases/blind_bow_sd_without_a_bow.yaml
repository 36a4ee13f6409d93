# Defect: a bow scatter about a model that gives no bow
# command: blind-test
# expect: 'truth.bow_sd': expected the truth model to give specimen.outline.bow
# where: blind_bow_sd_without_a_bow.yaml:10:3
name: bad
diagnosis: ../../../specimens/diagnoses/tomato_example.yaml
effects: [fixture_compliance]
levels: [2]
truth:
  bow_sd: 0.1 mm
