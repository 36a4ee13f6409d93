# Defect: the tool does not move.
# command: shear
# expect: 'speed': expected a velocity (a number in m/s or text with a unit) > 0 m/s, found '0 mm/s'
# where: :7:8
name: t
test: shear
speed: 0 mm/s
specimen: tomato_shear_80mm
