# Tension of the uniform tube between two 6 mm grips, until it parts.
name: tube-tension
test: tension
specimen: uniform_tube.yaml
speed: 20 mm/s
preload: 0.05 N
local_damping: 0.3
fixture:
  grip_length: 6 mm
stop:
  displacement: 4 mm
  drop_to: 0.2
frames:
  interval: 0.5 mm
  max: 40
