# A calibration that must recover a known parameter: the targets are a run of the same model
# with the normal stiffness at 1.2e10 N/m^3 (tension to 0.3 mm at 20 mm/s, one thread): its
# initial stiffness 21.78 N/mm, and its curve as two replicates scaled by 1.02 and 0.98
# (tension_rep1.csv, tension_rep2.csv, in mm and N; every 10th row). The steel restitution
# cannot act in a gripped tension test, so the screening must find it not significant.
name: tension_recovery
description: "Recover Sn = 1.2e10 N/m^3 from a tension run of the model"
load_cases:
  - case: tension
    set: ["stop.displacement=0.3 mm", "speed=20 mm/s"]
    targets:
      - {result: initial_stiffness, value: 21.78 N/mm}
      - {curve: [tension_rep1.csv, tension_rep2.csv], displacement_unit: mm, force_unit: N,
         stations: 3}
factors:
  - {name: Sn, key: specimen.bonds.normal_stiffness, low: 8e9 N/m^3, high: 1.4e10 N/m^3}
  - {name: St, key: specimen.bonds.shear_stiffness, low: 4e9 N/m^3, high: 1.2e10 N/m^3,
     fixed: 7.5859e9 N/m^3}
  - {name: e_steel, key: "interactions.tomato_*.steel.restitution", low: 0.2, high: 0.4,
     fixed: 0.3}
screening: {centre_points: 1, keep_max: 2}
ascent: {step: 0.4, steps: 4}
ccd: {centre_points: 1}
