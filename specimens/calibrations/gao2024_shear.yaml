# The calibration of Gao et al. 2024 (Agriculture 14(4) 531) on our specimen: the 80 mm tomato
# stalk in the paper's shear test, against its measured mean peak shear force of 220.57 N.
# Eleven factors A-K as the paper names them: six contact coefficients, the bond normal and
# shear stiffness, the critical normal and shear stress and the bond radius.
# From the paper: the factors, their letters for G-K, and the values A-F, I and J were fixed at
# (0.3, 0.7, 0.1, 0.3, 0.5, 0.1, 2.4e7 Pa, 2e7 Pa). Assumed: which coefficient each of A-F is
# (as materials/interactions.yaml: A-C stalk-stalk restitution, static and rolling friction,
# D-F stalk-steel), and every level, since the paper's table of levels is not available: each
# range is centred on the paper's fixed value (A-F, I, J), and G, H, K span the paper's
# optimum (1.0367e10 N/m^3, 7.5859e9 N/m^3, 1.0611 mm) with its centre a round value below.
# Speed: 200 mm/s, where the shear rate study (docs/load-cases/shear.md) finds 218.16 N
# against 217.77 N at 100 mm/s and 218.38 N at 25 mm/s: within 0.3 % of the quasi-static force.
name: gao2024_shear
description: "Gao et al. 2024's screening, steepest ascent and CCD on peak shear force (220.57 N)"
load_cases:
  - case: shear
    set: ["speed=200 mm/s"]
    targets:
      - {result: peak_force, value: 220.57 N}
factors:
  - {name: A, key: "interactions.tomato_*.tomato_*.restitution", low: 0.2, high: 0.4, fixed: 0.3}
  - {name: B, key: "interactions.tomato_*.tomato_*.static_friction", low: 0.5, high: 0.9,
     fixed: 0.7}
  - {name: C, key: "interactions.tomato_*.tomato_*.rolling_friction", low: 0.05, high: 0.15,
     fixed: 0.1}
  - {name: D, key: "interactions.tomato_*.steel.restitution", low: 0.2, high: 0.4, fixed: 0.3}
  - {name: E, key: "interactions.tomato_*.steel.static_friction", low: 0.3, high: 0.7,
     fixed: 0.5}
  - {name: F, key: "interactions.tomato_*.steel.rolling_friction", low: 0.05, high: 0.15,
     fixed: 0.1}
  - {name: G, key: specimen.bonds.normal_stiffness, low: 6e9 N/m^3, high: 1.4e10 N/m^3}
  - {name: H, key: specimen.bonds.shear_stiffness, low: 4e9 N/m^3, high: 1.2e10 N/m^3}
  - {name: I, key: specimen.bonds.critical_normal_stress, low: 16 MPa, high: 32 MPa,
     fixed: 24 MPa}
  - {name: J, key: specimen.bonds.critical_shear_stress, low: 12 MPa, high: 28 MPa,
     fixed: 20 MPa}
  - {name: K, key: specimen.bonds.radius, low: 0.8 mm, high: 1.2 mm}
screening: {runs: 12, centre_points: 1, significance: 0.05, keep_min: 1, keep_max: 3}
ascent: {step: 0.125, steps: 6}
# The model is deterministic: repeated centre points would give identical forces, so one
# centre point is run (no pure error, hence no lack-of-fit test).
ccd: {kind: circumscribed, alpha: rotatable, centre_points: 1}
