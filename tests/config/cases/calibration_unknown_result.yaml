# Defect: a target names a result the shear test does not derive.
# command: calibrate
# expect: targets[0].result': expected a result of the shear test
# where: :8:16
name: bad
load_cases:
  - case: shear
    targets: [{result: peak_forse, value: 220 N}]
factors:
  - {key: specimen.bonds.radius, low: 0.9 mm, high: 1.1 mm}
