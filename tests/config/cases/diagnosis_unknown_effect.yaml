# Defect: an effect the library does not have
# command: diagnose
# expect: expected effects of the library (bast_core_stiffness
# where: diagnosis_unknown_effect.yaml:9:1
name: bad
dataset: datasets/good
load_cases:
  - {data: tension, case: tension}
effects: [moisture_content]
