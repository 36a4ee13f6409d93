# Defect: a library truth the diagnosis does not consider
# command: blind-test
# expect: taper is not among the diagnosis' effects: name it under `outside`
# where: blind_effect_not_in_diagnosis.yaml:7:1
name: bad
diagnosis: ../../../specimens/diagnoses/tomato_blind.yaml
effects: [taper]
