# Defect: a measured curve whose units are not given.
# command: calibrate
# expect: targets[0].displacement_unit': expected the unit of the curve's column (a curve has no units)
# where: :9:9
name: bad
load_cases:
  - case: tension
    targets:
      - curve: [data/good.csv]
        force_unit: N
factors:
  - {key: specimen.bonds.radius, low: 0.9 mm, high: 1.1 mm}
