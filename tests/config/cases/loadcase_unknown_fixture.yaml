# Defect: a fixture type no test has.
# command: compress
# expect: 'fixture.type': expected one of
# where: :10:9
name: t
test: compress
specimen: tomato_compress_axial_20mm
speed: 10 mm/s
fixture:
  type: vice
