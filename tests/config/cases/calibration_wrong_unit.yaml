# Defect: a force target given in a unit of length.
# command: calibrate
# expect: targets[0].value': expected a value in N for peak_force, found '220 mm'
name: bad
load_cases:
  - case: shear
    targets:
      - {result: peak_force, value: 220 mm}
factors:
  - {key: specimen.bonds.radius, low: 0.9 mm, high: 1.1 mm}
