# Defect: a curve in the folder that no specimen names (it would be dropped)
# command: diagnose
# expect: the folder holds curves no specimen names (S2.csv)
# where: metadata.yaml:4:1
name: bad
dataset: datasets/unlisted
load_cases:
  - {data: tension, case: tension}

