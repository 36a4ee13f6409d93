name: tomato_literature
description: "Published summary values of tomato stalks (shared/data/tomato-literature.yaml): Gao et al. 2024's peak shear force, and the middle-stem tensile and shear strengths of 'Mechanical Testing of Tomato Plant Stem in Relation to Structural Composition' (Agricultural Research). No curves are public."
