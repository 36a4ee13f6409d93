# The full blind test in four load cases (a benchmark; its figures are in docs/validation.md):
# tomato_blind.yaml's truths, levels, lab and seed, diagnosed in tension, axial compression,
# short-span bending and radial compression (specimens/diagnoses/tomato_blind_four.yaml) in
# place of the first two alone. The two added tests separate the layer effects in the model's
# own signatures, but they are also where the truth's 1.1 mm particles differ most from the
# diagnosis' 1.0 mm: the base model calibrated to the null set keeps a gap of χ² 68.9 over 16
# rows (radial stiffness at z −5.9), against 2.37 over 8 in two. About 70 minutes on 2 cores.
name: tomato_blind_four
description: "Full blind test in four load cases: five library effects and taper (outside the library) at 1, 2 and 4 SD, six nulls"
diagnosis: ../diagnoses/tomato_blind_four.yaml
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
