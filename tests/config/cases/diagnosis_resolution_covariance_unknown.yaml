# Defect: a resolution covariance that is neither of the two forms
# command: diagnose
# expect: rank_one
# where: diagnosis_resolution_covariance_unknown.yaml:10:24
name: bad
dataset: datasets/good
load_cases:
  - {data: tension, case: tension}
resolution: 1.1
resolution_covariance: full
