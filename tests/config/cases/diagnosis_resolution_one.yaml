# Defect: a resolution factor of 1, which would run the base model again unchanged
# command: diagnose
# expect: expected 0 (no resolution runs) or a particle-size factor in [0.5, 2] other than 1, found 1
# where: diagnosis_resolution_one.yaml:9:1
name: bad
dataset: datasets/good
load_cases:
  - {data: tension, case: tension}
resolution: 1
