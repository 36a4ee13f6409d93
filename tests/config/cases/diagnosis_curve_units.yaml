# Defect: curves without the unit of their displacement
# command: diagnose
# expect: expected the unit of the curves' displacement column (a curve has no units)
# where: metadata.yaml:1:1
name: bad
dataset: datasets/no_units
load_cases:
  - {data: tension, case: tension}

