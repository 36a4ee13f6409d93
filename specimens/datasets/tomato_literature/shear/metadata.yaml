test: shear
description: "Gao et al. 2024: ten shear tests of 80 mm middle-stalk specimens at 25 mm/min, 15 mm insert with a 30 deg edge; the middle-stem shear strength range of the Agricultural Research study"
summaries:
  # Gao et al. 2024 print the mean of their ten tests and no SD.
  - {feature: peak_force, mean: 220.57 N, n: 10, source: "Gao et al. 2024, Agriculture 14(4) 531"}
  # The range the source prints for the middle part; its n is not given (SD = range/4).
  - {feature: shear.strength, range: [2.24 MPa, 4.38 MPa],
     source: "Mechanical Testing of Tomato Plant Stem in Relation to Structural Composition, Agricultural Research"}
