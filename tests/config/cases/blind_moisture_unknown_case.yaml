# Defect: a truth moisture for a load case the diagnosis does not have
# command: blind-test
# expect: 'truth.moisture[2].data': expected one of the diagnosis' load cases, found 'bend'
# where: blind_moisture_unknown_case.yaml:13:8
name: bad
diagnosis: ../../../specimens/diagnoses/tomato_blind.yaml
effects: [moisture]
levels: [2]
truth:
  moisture:
    - {data: tension, content: 0.86}
    - {data: compress, content: 0.80}
    - {data: bend, content: 0.80}
