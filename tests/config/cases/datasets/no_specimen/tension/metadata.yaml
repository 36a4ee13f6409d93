test: tension
displacement_unit: mm
force_unit: N
specimens: []
