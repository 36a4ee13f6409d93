# Defect: the bending span is longer than the specimen (120 mm).
# command: bend
# expect: 'fixture.span': expected both supports on the specimen
# where: :10:3
name: t
test: bend
specimen: tomato_bend_120mm
speed: 10 mm/s
fixture:
  span: 130 mm
