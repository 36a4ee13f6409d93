# Defect: a measured curve whose displacement falls back (row 4 of the file).
# command: calibrate
# expect: 'displacement': expected a displacement above the row before (0.2), found 0.1
# where: unsorted.csv:4
name: bad
load_cases:
  - case: tension
    set: ["stop.displacement=0.3 mm"]
    targets:
      - {curve: [data/unsorted.csv], displacement_unit: mm, force_unit: N}
factors:
  - {key: specimen.bonds.radius, low: 0.9 mm, high: 1.1 mm}
