# Three-point bending of a slender bonded beam. The test replaces the specimen's particles with
# a simple-cubic lattice (3 × 3 chains, spacing 2r) and places the fixture again; this file
# gives the loading, the fixture and the settings.
name: beam-bend
test: bend
specimen: tomato_bend_120mm
speed: 10 mm/s
preload: 0.005 N
gap: 0.01 mm
gravity: [0, 0, 0]
local_damping: 0.5
bonded_pairs_contact: false
fixture:
  span: 60 mm
  support_radius: 5 mm
  indenter_radius: 5 mm
stop:
  displacement: 0.6 mm
  drop_to: 0
fit:
  low: 0.1
  high: 0.9
