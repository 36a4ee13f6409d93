name: tomato_example
description: "Synthetic: the tutorial's base model through a fixture compliance of 2 um/N, four specimens per test, diameter SD 0.37 mm, bond stiffness scatter 10 %, noise 0.3 % of peak; made by scripts/make_example_dataset.sh"
