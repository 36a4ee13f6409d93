# Defect: a curve without a force column
# command: diagnose
# expect: 'force': expected a 'force' column in the header row, found: displacement,load
# where: S1.csv:1
name: bad
dataset: datasets/missing_column
load_cases:
  - {data: tension, case: tension}

