# Defect: a top-level key the format does not have ('colour'), nothing close to suggest.
# expect: 'colour': unknown key (valid keys here: bonds, description, layers, length, moisture, name, nodes, outline, particle)
# where: :6:1
name: t
length: 20 mm
colour: green
particle:
  radius: 0.75 mm
outline:
  shape: circle
  diameter: 10 mm
layers:
  - {material: tomato_bast, rings: 2}
bonds:
  radius: 1 mm
  normal_stiffness: 1e10 N/m^3
  shear_stiffness: 7e9 N/m^3
  critical_normal_stress: 24 MPa
  critical_shear_stress: 20 MPa
