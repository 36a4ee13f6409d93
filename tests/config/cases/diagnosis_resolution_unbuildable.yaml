# Defect: particles so large that the model's wall no longer holds them
# command: diagnose
# expect: expected a model that builds with its particles × 2 in load case tension
# where: diagnosis_resolution_unbuildable.yaml:9:1
name: bad
dataset: datasets/good
load_cases:
  - {data: tension, case: tension}
resolution: 2
