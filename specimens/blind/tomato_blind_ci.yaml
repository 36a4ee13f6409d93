# The small blind test CI runs (tests/regression/blind_test_test.cpp): two effects of the
# library at 2 replicate SDs, one the diagnosis lacks, one null dataset; truth particles of
# 1.1 mm against the diagnosis' 1.0 mm.
name: tomato_blind_ci
description: "Small blind test: fixture compliance and a weak bast–core interface at 2 SD, taper outside the library, one null"
diagnosis: ../diagnoses/tomato_blind.yaml
truth:
  set: ["specimen.particle.radius=1.1 mm", "specimen.particle.contact_radius=1.32 mm"]
  specimens: 4
  diameter_cv: 0.03
  stiffness_scatter: 0.1
  stiffness_cv: 0.08
  strength_cv: 0.08
  noise: 0.003
  toe: 0.05 mm
effects: [fixture_compliance, weak_interface]
outside: [taper]
levels: [2]
nulls: 1
seed: 1
