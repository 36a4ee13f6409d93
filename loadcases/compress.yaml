# Axial compression (DESIGN §8): the 20 mm starting-point specimen standing between two steel
# platens, the upper one descending. loadcases/compress_radial.yaml is the radial test.
name: compress
description: "Axial compression of the 20 mm specimen between platens"
test: compress
specimen: tomato_compress_axial_20mm
speed: 50 mm/s
preload: 0.2 N
fixture:
  type: platens
stop:
  displacement: 6 mm
  drop_to: 0.3
