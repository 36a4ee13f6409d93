# Three-point bending (DESIGN §8; Gao et al. 2024 bend at 1 mm/min in the laboratory): the
# 120 mm starting-point specimen on two steel cylinders 100 mm apart with a central cylindrical
# indenter, at an accelerated speed that the rate study (stalk bend --rate-study) shows
# converged. E and G follow from the paper's Eq. (1)-(3) with the specimen's outer diameter and
# wall thickness.
name: bend
description: "Three-point bending of the 120 mm specimen over a 100 mm span"
test: bend
specimen: tomato_bend_120mm
speed: 50 mm/s
preload: 0.2 N
fixture:
  type: three_point
  span: 100 mm
  support_radius: 5 mm
  indenter_radius: 5 mm
stop:
  displacement: 5 mm
  drop_to: 0.3
