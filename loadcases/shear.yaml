# The default shear test: Gao et al. 2024's fixture (Agriculture 14(4) 531) — a steel insert
# 15 mm thick with a 30 deg edge descending at mid-length onto the 80 mm stalk lying on a
# slotted support — at the paper's step of 1.57e-6 s and preload of 0.2 N, but at an
# accelerated speed: the rate study (stalk shear --rate-study) shows the peak force and the
# stiffness converged at this speed. loadcases/shear_paper_rate.yaml runs the paper's 25 mm/min.
name: shear
description: "The paper's shear test at an accelerated, converged speed"
test: shear
specimen: tomato_shear_80mm
speed: 50 mm/s
preload: 0.2 N
time_step: 1.57e-6 s
fixture:
  type: slotted
  insert_thickness: 15 mm
  edge_angle: 30 deg
stop:
  displacement: 10 mm
  drop_to: 0.3
