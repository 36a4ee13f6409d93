# Axial tension (DESIGN §8): both 10 mm end zones of the 100 mm starting-point specimen gripped,
# the upper one pulled along the stem. No laboratory speed is published for tomato stalks; the
# speed is one the rate study (stalk tension --rate-study) shows converged.
name: tension
description: "Axial tension of the 100 mm specimen between two 10 mm grips"
test: tension
specimen: tomato_tension_100mm
speed: 100 mm/s
preload: 0.2 N
fixture:
  type: grips
  grip_length: 10 mm
stop:
  displacement: 5 mm
  drop_to: 0.3
