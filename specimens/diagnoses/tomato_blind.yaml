# The diagnosis of the blind tests (specimens/blind/): a coarse tomato model (particle radius
# 1 mm) with weak bonds (σc = τc = 1 MPa) and its axis bowed by 0.5 mm, so that tension and
# axial compression fail within a few millimetres and the curve up to its peak is compared (a
# straight lattice does not fail in axial compression: docs/load-cases/compress.md). The onset
# of non-linearity is left out: in brittle tension it is the peak itself. The machine's stops lie well past the peaks,
# which the force's fall ends (stop.drop_to), so that a fixture compliance in series never
# hides a peak behind the stop. `stalk blind-test` replaces its dataset with each generated
# one; on its own it runs against the tutorial's example dataset.
name: tomato_blind
description: "Coarse weak-bond model: tension and axial compression to failure"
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
features: [initial_stiffness, peak_force, peak_displacement, work_to_peak]
# Every effect of the library but taper, the blind tests' outside truth.
effects: [bast_core_stiffness, bast_core_strength, weak_interface, node_at_load, bond_damping,
          strength_scatter, ellipticity, anisotropy, moisture, fixture_compliance]
confirm_effects: 1
iterations: 1
