# Defect: an outside truth the diagnosis has among its effects
# command: blind-test
# expect: fixture_compliance is among the diagnosis' effects
# where: blind_outside_in_library.yaml:8:1
name: bad
diagnosis: ../../../specimens/diagnoses/tomato_blind.yaml
effects: [weak_interface]
outside: [fixture_compliance]
