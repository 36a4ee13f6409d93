test: tension
summaries:
  - {feature: peak_force, mean: 3 MPa, n: 5}
