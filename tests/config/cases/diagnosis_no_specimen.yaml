# Defect: a load case with neither specimens nor summaries
# command: diagnose
# expect: the load case has no specimen
# where: metadata.yaml:4:1
name: bad
dataset: datasets/no_specimen
load_cases:
  - {data: tension, case: tension}

