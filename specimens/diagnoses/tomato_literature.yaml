# The real-data check (docs/validation.md, "The gap to published data"): the model calibrated
# on shear alone — the default specimens carry Gao et al. 2024's optimum — against what is
# published of tomato stems (specimens/datasets/tomato_literature): the paper's mean peak shear
# force, and the middle-stem shear and tensile strength ranges of the Agricultural Research
# study. The paper prints no SD: its peak force gets an assumed coefficient of variation of
# 10 % (`assumed_cv`); the ranges give their SD as range/4.
name: tomato_literature
description: "Gao et al. 2024's shear-calibrated model against published tomato-stem values"
dataset: ../datasets/tomato_literature
assumed_cv: 0.1
load_cases:
  - {data: shear, case: shear, set: ["speed=200 mm/s"]}   # within 0.3 % of quasi-static
  # Pulled until it breaks (the paper's bonds fail at σc/Sn = 2.3 mm of stretch each), and
  # stopped once the force has fallen 10 % from its peak, before the stored energy the breaking
  # bonds release throws the fragments apart.
  - {data: tension, case: tension,
     set: ["stop.displacement=160 mm", "speed=1 m/s", "stop.drop_to=0.9"]}
iterations: 0
confirm_effects: 0            # the linear ranking only: see docs/validation.md
absorb:                       # the paper's significant factors, K, G and H
  - {key: specimen.bonds.normal_stiffness}
  - {key: specimen.bonds.shear_stiffness}
  - {key: specimen.bonds.radius}
