# A uniform tube: one material, one bond family, no node, no scatter; bonds strong in shear so
# that tension breaks them in tension.
name: uniform-tube
length: 30 mm
particle:
  radius: 0.75 mm
  contact_radius: 0.9 mm
outline:
  shape: circle
  diameter: 10 mm
layers:
  - {name: wall, material: tomato_bast, rings: 2}
bonds:
  radius: 0.75 mm
  normal_stiffness: 1e10 N/m^3
  shear_stiffness: 1e10 N/m^3
  critical_normal_stress: 2 MPa
  critical_shear_stress: 200 MPa
  families:
    - {name: wall, materials: [tomato_bast, tomato_bast]}
