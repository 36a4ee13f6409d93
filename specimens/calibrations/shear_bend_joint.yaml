# A joint calibration of the bond stiffnesses and radius against shear and bending together.
# No bending measurement of the paper's stalks is published (DESIGN §10), so the targets are
# those of a known model: the default specimens with Sn = 1.2e10 N/m^3, St = 5e9 N/m^3 and
# R_B = 1.0 mm, run once each (one thread) in the two load cases below:
#   shear at 200 mm/s to 10 mm:  peak force 184.86 N, initial stiffness 22.61 N/mm;
#   bending at 50 mm/s to 2 mm:  bending modulus E = 21.96 MPa (Eq. (2)).
# Three targets for three factors: the calibration must meet all three at once, where one
# target alone (the paper's peak shear force) leaves a family of parameter sets that meet it.
# The factors' ranges are not centred on the known values. docs/validation.md reports the run.
name: shear_bend_joint
description: "Sn, St and R_B against shear force, shear stiffness and bending modulus at once"
load_cases:
  - case: shear
    set: ["speed=200 mm/s"]
    targets:
      - {result: peak_force, value: 184.86 N}
      - {result: initial_stiffness, value: 22.61 N/mm}
  - case: bend
    set: ["stop.displacement=2 mm"]
    targets:
      - {result: bend.youngs_modulus, value: 21.96 MPa}
factors:
  - {name: G, key: specimen.bonds.normal_stiffness, low: 6e9 N/m^3, high: 1.4e10 N/m^3}
  - {name: H, key: specimen.bonds.shear_stiffness, low: 4e9 N/m^3, high: 1.2e10 N/m^3}
  - {name: K, key: specimen.bonds.radius, low: 0.85 mm, high: 1.25 mm}
# Three factors need no screening; without it the design spans the factors' ranges. Over
# ranges this wide the responses are far from quadratic (the bending modulus quadruples), so
# two more designs, each centred on the optimum before it with half its ranges, refine it.
screening: {skip: true}
ccd: {kind: circumscribed, alpha: rotatable, centre_points: 1, rounds: 3, shrink: 0.5}
