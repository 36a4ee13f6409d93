# Defect: 'outline' is a list where a map is expected.
# expect: 'outline': expected a map with keys bow, diameter, diameter_x, diameter_y, end_scale, shape, found a list
# where: :8:1
name: t
length: 20 mm
particle:
  radius: 0.75 mm
outline: [1, 2]
layers:
  - {material: tomato_bast, rings: 2}
bonds:
  radius: 1 mm
  normal_stiffness: 1e10 N/m^3
  shear_stiffness: 7e9 N/m^3
  critical_normal_stress: 24 MPa
  critical_shear_stress: 20 MPa
