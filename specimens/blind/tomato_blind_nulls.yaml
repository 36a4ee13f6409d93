# The false-positive benchmark of the diagnosis: twelve null datasets (no effect in the truth,
# only the lab's scatter, seating toe and noise and the truth's other particle size). Every
# verdict that names an effect is a false positive. About 40 minutes on 2 cores; its figures
# are in docs/validation.md.
name: tomato_blind_nulls
description: "Twelve null datasets: the diagnosis' false-positive rate"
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
nulls: 12
seed: 2
