# Defect: signature strengths that do not rise, so the runs would repeat or cross
# command: diagnose
# expect: expected multiples of the reference strength, 1 first and rising ([1], [1, 2, 4]), found '2'
# where: diagnosis_signature_strengths_falling.yaml:9:1
name: bad
dataset: datasets/good
load_cases:
  - {data: tension, case: tension}
signature_strengths: [1, 4, 2]
