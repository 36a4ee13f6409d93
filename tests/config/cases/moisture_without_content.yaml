# Defect: a moisture law without the specimen's content.
# expect: 'moisture.content': required key is missing (expected a number in [0, 1))
# where: :19:1
name: t
length: 20 mm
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
moisture:
  reference: 0.83
  stiffness_sensitivity: 0.05
