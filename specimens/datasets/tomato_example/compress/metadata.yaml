test: compress
description: "synthetic replicates (scripts/make_example_dataset.sh)"
displacement_unit: mm
force_unit: N
specimens:
  - {id: S1, curve: S1.csv, diameter: 10.4 mm, wall: 4 mm, section: internode}
  - {id: S2, curve: S2.csv, diameter: 9.6 mm, wall: 4 mm, section: internode}
  - {id: S3, curve: S3.csv, diameter: 10.2 mm, wall: 4 mm, section: internode}
  - {id: S4, curve: S4.csv, diameter: 9.8 mm, wall: 4 mm, section: internode}
