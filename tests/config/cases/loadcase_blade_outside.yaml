# Defect: the insert is placed beyond the end of the 80 mm specimen.
# command: shear
# expect: 'position': expected the insert on the specimen
# where: :8:1
name: t
test: shear
specimen: tomato_shear_80mm
position: 95 mm
speed: 10 mm/s
