# Defect: a shear load case given to `stalk bend`.
# command: bend
# expect: 'test': expected a bend load case for `stalk bend`, found test: shear
# where: :6:1
name: t
test: shear
specimen: tomato_shear_80mm
speed: 10 mm/s
