# Defect: more signature strengths than the quadratic needs
# command: diagnose
# expect: expected 1 to 4 strengths, found 5
# where: diagnosis_signature_strengths_too_many.yaml:9:1
name: bad
dataset: datasets/good
load_cases:
  - {data: tension, case: tension}
signature_strengths: [1, 2, 3, 4, 5]
