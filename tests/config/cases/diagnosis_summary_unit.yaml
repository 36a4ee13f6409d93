# Defect: a summary value in the wrong unit
# command: diagnose
# expect: expected a value in N for peak_force, found '3 MPa'
# where: metadata.yaml:3:27
name: bad
dataset: datasets/summary_unit
load_cases:
  - {data: tension, case: tension}

