test: tension
description: "Tensile strength of the middle stem (Agricultural Research study); the range it prints"
summaries:
  - {feature: tension.strength, range: [13.73 MPa, 22.68 MPa],
     source: "Mechanical Testing of Tomato Plant Stem in Relation to Structural Composition, Agricultural Research"}
