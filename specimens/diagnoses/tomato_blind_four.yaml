# The diagnosis of the blind test in four load cases (`stalk blind-test
# specimens/blind/tomato_blind.yaml --set diagnosis=../diagnoses/tomato_blind_four.yaml`): the
# coarse weak-bond model of tomato_blind.yaml in tension, axial compression, short-span
# bending and radial compression. Tension and axial compression load the wall's layers in
# parallel, so that there a bast/core contrast of strength reads as a Weibull scatter of
# strength (|cos| 1.00 once recalibration is removed). Bending loads the bast ring most and
# radial compression bends the wall through its thickness; with both, that confusion is 0.80
# and a bast/core stiffness contrast's worst one falls from 0.90 to 0.59 (null dataset D03 of
# the run in docs/validation.md). The 60 mm specimen over a 50 mm span fails within 2-3 mm, at
# a quarter of the 100 mm span's run time; radial compression is of the 20 mm internode between
# flat plates (the node specimen's rings close its cavity with 1.1 mm particles).
# `stalk blind-test` replaces the dataset with each generated one; the example dataset named
# here has no bending or radial data, so the file does not run on its own.
name: tomato_blind_four
description: "Coarse weak-bond model: tension, axial and radial compression and short-span bending to failure"
dataset: ../datasets/tomato_example
set:
  - "specimen.particle.radius=1.0 mm"
  - "specimen.particle.contact_radius=1.2 mm"
  - "specimen.bonds.critical_normal_stress=1 MPa"
  - "specimen.bonds.critical_shear_stress=1 MPa"
  - "specimen.outline.bow=0.5 mm"
load_cases:
  - {data: tension, case: tension, set: ["stop.displacement=8 mm", "stop.drop_to=0.8"]}
  - {data: compress, case: compress, set: ["stop.displacement=7 mm", "stop.drop_to=0.8"]}
  - {data: bend, case: bend,
     set: ["specimen.length=60 mm", "fixture.span=50 mm", "stop.displacement=10 mm",
           "stop.drop_to=0.8"]}
  - {data: radial, case: compress,
     set: ["fixture.type=plates", "stop.displacement=8 mm", "stop.drop_to=0.8"]}
features: [initial_stiffness, peak_force, peak_displacement, work_to_peak]
# Every effect of the library but taper, the blind tests' outside truth.
effects: [bast_core_stiffness, bast_core_strength, weak_interface, node_at_load, bond_damping,
          strength_scatter, ellipticity, anisotropy, moisture, fixture_compliance]
# The wall is two particles thick and bends on particle-sized lever arms, so a tenth of particle
# size (and of the wall it sets, 2 r per ring) moves the bending and radial rows by more than the
# bond parameters take up: each row's SE gains that unabsorbed change of the base model run
# with its particles × 1.1 (theory §23.2). The blind truths' particles are 1.1 mm: the best case.
# The change is one direction across the rows (resolution_covariance: rank_one, the default):
# every χ² discounts the gap along it and keeps the evidence across it.
resolution: 1.1
# A bast/core stiffness contrast is mostly absorbed by the bond stiffness, and the little that
# is left of one run at its reference (0.5) is bent and uneven at the 1.1-1.7 the 4 SD truths
# need: each effect is also run at 2 and 4 × its reference, and its strength fitted along the
# quadratic through them (theory §23.3; docs/validation.md, "Curved signatures"). Those above
# an effect's range (the weak interface's 1 and 2, the node's, strength scatter's 1.2) and
# ellipticity's 0.2 and 0.4 (two rings no longer fit the flattened wall) are left out, so those
# effects keep fewer strengths or their linear signature.
signature_strengths: [1, 2, 4]
confirm_effects: 1
iterations: 1
