# The blind test of the two effects that act through a law of the specimen (theory §7): fibres
# along the stalk (anisotropy) and moisture, each at 1, 2 and 4 replicate SDs, and two null
# datasets. The tension specimens were tested wetter than the compression specimens, as when
# the stalks dry on the bench between tests, and the metadata says so; the moisture truth's
# bonds follow each specimen's own content. A benchmark (its figures are in
# docs/validation.md), about 40 minutes on 2 cores.
name: tomato_blind_fibres
description: "Blind test of anisotropy and moisture at 1, 2 and 4 SD, two nulls"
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
  moisture:
    - {data: tension, content: 0.86, sd: 0.01}
    - {data: compress, content: 0.80, sd: 0.01}
effects: [anisotropy, moisture]
levels: [1, 2, 4]
nulls: 2
seed: 1
