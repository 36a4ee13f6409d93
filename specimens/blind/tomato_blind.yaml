# The full blind test (a benchmark, not a CI test; its figures are in docs/validation.md): five
# effects of the library and one outside it at 1, 2 and 4 replicate SDs, six null datasets;
# truth particles of 1.1 mm against the diagnosis' 1.0 mm, with specimen scatter, a seating toe
# and force noise. About an hour on 2 cores.
name: tomato_blind
description: "Full blind test: five library effects and taper (outside the library) at 1, 2 and 4 SD, six nulls"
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
effects: [fixture_compliance, weak_interface, bast_core_stiffness, bast_core_strength,
          strength_scatter]
outside: [taper]
levels: [1, 2, 4]
nulls: 6
seed: 1
