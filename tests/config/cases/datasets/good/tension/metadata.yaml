test: tension
displacement_unit: mm
force_unit: N
specimens:
  - {id: S1, curve: S1.csv}
