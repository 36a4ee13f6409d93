# Defect: --set adds a key the outline does not have; the file itself is valid.
# expect: 'outline.colour': unknown key (valid keys here: bow, diameter, diameter_x, diameter_y, end_scale, shape)
# where: command line (--set outline.colour=red)
# args: --set outline.colour=red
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
