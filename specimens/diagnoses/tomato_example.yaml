# The diagnosis of the tutorial (docs/tutorial-diagnosis.md): a coarse tomato model (particle
# radius 1 mm) against the synthetic example dataset (specimens/datasets/tomato_example, made
# by scripts/make_example_dataset.sh from this model with one effect switched on).
name: tomato_example
description: "Coarse base model against the synthetic example dataset"
dataset: ../datasets/tomato_example
set:
  - "specimen.particle.radius=1.0 mm"
  - "specimen.particle.contact_radius=1.2 mm"
load_cases:
  - {data: shear, case: shear, set: ["specimen.nodes[0].layers[1].rings=1", "stop.displacement=5 mm"]}
  - {data: compress, case: compress, set: ["stop.displacement=4 mm"]}
  - {data: tension, case: tension, set: ["stop.displacement=3 mm"], held_out: true}
features: [initial_stiffness, peak_force, work_to_peak]
