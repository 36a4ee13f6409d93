# Radial compression (DESIGN §8): the 20 mm specimen across a node with a diaphragm, lying
# between two flat steel plates, the upper one descending (stalk compress compress_radial).
name: compress-radial
description: "Radial compression of the 20 mm node specimen between flat plates"
test: compress
specimen: tomato_compress_radial_20mm
speed: 50 mm/s
preload: 0.2 N
fixture:
  type: plates
stop:
  displacement: 5 mm
  drop_to: 0.3
