# Defect: a level that is not a positive number of SDs
# command: blind-test
# expect: expected positive numbers of SDs, found '-2'
# where: blind_bad_level.yaml:8:1
name: bad
diagnosis: ../../../specimens/diagnoses/tomato_blind.yaml
effects: [weak_interface]
levels: [1, -2]
