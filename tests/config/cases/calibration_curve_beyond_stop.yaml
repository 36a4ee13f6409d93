# Defect: the measured curve runs past where the load case stops.
# command: calibrate
# expect: the curves reach 0.2 mm but the load case stops at 0.1 mm
name: bad
load_cases:
  - case: tension
    set: ["stop.displacement=0.1 mm"]
    targets:
      - {curve: [data/good.csv], displacement_unit: mm, force_unit: N}
factors:
  - {key: specimen.bonds.radius, low: 0.9 mm, high: 1.1 mm}
