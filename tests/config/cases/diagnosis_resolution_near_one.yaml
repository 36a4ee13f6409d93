# Defect: a resolution factor within 5 % of 1, whose change would be no measure of the particle size's
# command: diagnose
# expect: expected 0 (no resolution run) or a particle-size factor in [0.5, 0.95] or [1.05, 2], found 1.02
# where: diagnosis_resolution_near_one.yaml:9:1
name: bad
dataset: datasets/good
load_cases:
  - {data: tension, case: tension}
resolution: 1.02
