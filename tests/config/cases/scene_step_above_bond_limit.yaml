# Defect: the time step is above the stability limit of the bond.
# command: run
# expect: 'time_step': expected at most the bonds' stability limit
# where: :6:1
name: t
time_step: 1e-5 s
duration: 1 ms
particles:
  - {position: [0, 0, 0], radius: 1 mm, material: tomato_bast}
  - {position: [2 mm, 0, 0], radius: 1 mm, material: tomato_bast}
bonds:
  - {i: 0, j: 1, radius: 0.5 mm, normal_stiffness: 1e12 N/m^3, shear_stiffness: 5e11 N/m^3}
