# The default shear test: Gao et al. 2024's fixture (Agriculture 14(4) 531) — a steel insert
# 15 mm thick with a 30 deg edge descending at mid-length onto the 80 mm stalk lying on a
# slotted support — with its preload of 0.2 N, at an accelerated speed: the rate study
# (stalk shear --rate-study) gives the same curve at 100 and 50 mm/s (0.8 % at the stop); at
# 25 mm/s it follows to 6 mm, then gains energy and rises 9 % higher (docs/load-cases/shear.md:
# at a fixed step a slower run needs a smaller one). The step is
# the automatic one (8.3e-7 s here): at the paper's 1.57e-6 s, 95 % of the
# bonds' stability limit, the Hertz contacts of bonded neighbours make the run gain energy and
# break bonds that a smaller step does not (docs/load-cases/shear.md).
# loadcases/shear_paper_rate.yaml runs the paper's 25 mm/min at the paper's step.
name: shear
description: "The paper's shear test at an accelerated, converged speed"
test: shear
specimen: tomato_shear_80mm
speed: 100 mm/s
preload: 0.2 N
fixture:
  type: slotted
  insert_thickness: 15 mm
  edge_angle: 30 deg
stop:
  displacement: 10 mm
  drop_to: 0.3
