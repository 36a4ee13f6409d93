# Defect: the slot under the insert is narrower than the insert, which could not pass.
# command: shear
# expect: 'fixture.slot_width': expected a slot wider than the insert (15 mm)
# where: :10:3
name: t
test: shear
specimen: tomato_shear_80mm
speed: 10 mm/s
fixture:
  slot_width: 12 mm
