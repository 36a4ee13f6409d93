# Defect: a curve whose displacement falls back (row 4 of the file)
# command: diagnose
# expect: 'displacement': expected a displacement above the row before (0.2), found 0.1
# where: S1.csv:4
name: bad
dataset: datasets/unsorted
load_cases:
  - {data: tension, case: tension}

