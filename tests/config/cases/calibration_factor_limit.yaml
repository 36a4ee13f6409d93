# Defect: a factor's level outside the key's physical limits (a restitution above 1).
# command: calibrate
# expect: expected a number in (0, 1], found '1.2'
# where: :10:6
name: bad
load_cases:
  - case: shear
    targets: [{result: peak_force, value: 220.57 N}]
factors:
  - {key: "interactions.tomato_*.steel.restitution", low: 0.6, high: 1.2}
