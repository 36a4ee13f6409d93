# Defect: with a contact radius only 2 % above the radius, an 8 mm bow on a 100 mm specimen
# offsets consecutive stations so far that their axial neighbours no longer bond.
# expect: 'outline.bow': expected a bow of at most 6.39778 mm for particles of radius 0.75 mm and contact radius 0.765 mm (beyond it the axial neighbours of consecutive stations no longer bond), found 8 mm
# where: :13:3
name: t
length: 100 mm
particle:
  radius: 0.75 mm
  contact_radius: 0.765 mm
outline:
  shape: circle
  diameter: 10 mm
  bow: 8 mm
layers:
  - {material: tomato_bast, rings: 2}
bonds:
  radius: 1 mm
  normal_stiffness: 1e10 N/m^3
  shear_stiffness: 7e9 N/m^3
  critical_normal_stress: 24 MPa
  critical_shear_stress: 20 MPa
