# Defect: a 2.5 mm bow on a 20 mm specimen; the bow is a crookedness of at most length / 10.
# expect: 'outline.bow': expected a bow of at most length / 10 = 2 mm (a crooked stalk, not a bent one), found 2.5 mm
# where: :11:3
name: t
length: 20 mm
particle:
  radius: 0.75 mm
outline:
  shape: circle
  diameter: 10 mm
  bow: 2.5 mm
layers:
  - {material: tomato_bast, rings: 2}
bonds:
  radius: 1 mm
  normal_stiffness: 1e10 N/m^3
  shear_stiffness: 7e9 N/m^3
  critical_normal_stress: 24 MPa
  critical_shear_stress: 20 MPa
