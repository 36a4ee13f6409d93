# Defect: a fixture of the bending test in a shear load case.
# command: shear
# expect: 'fixture.type': expected a fixture of the shear test (slotted, anvil), found 'three_point'
# where: :10:3
name: t
test: shear
specimen: tomato_shear_80mm
speed: 10 mm/s
fixture:
  type: three_point
