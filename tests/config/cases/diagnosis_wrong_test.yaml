# Defect: a tension dataset paired with the shear load case
# command: diagnose
# expect: the dataset's tension holds tension tests but load case 'shear' is a shear test
# where: diagnosis_wrong_test.yaml:8:21
name: bad
dataset: datasets/good
load_cases:
  - {data: tension, case: shear}

