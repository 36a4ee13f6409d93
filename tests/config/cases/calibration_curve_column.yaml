# Defect: a measured curve without a displacement column.
# command: calibrate
# expect: 'displacement': expected a 'displacement' column in the header row, found: disp,force
# where: no_displacement.csv:1
name: bad
load_cases:
  - case: tension
    targets:
      - {curve: [data/no_displacement.csv], displacement_unit: mm, force_unit: N}
factors:
  - {key: specimen.bonds.radius, low: 0.9 mm, high: 1.1 mm}
