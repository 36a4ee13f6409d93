# Two bonded spheres, one held and one pulled until the bond breaks in tension.
name: bonded-pair-pull
description: "A parallel bond pulled apart at 1 mm/s until it breaks at its tensile strength"
duration: 2 ms
time_step: 1e-7 s
particles:
  - {position: [0, 0, 0], radius: 1 mm, material: tomato_bast}
  - {position: [2 mm, 0, 0], radius: 1 mm, material: tomato_bast}
bonds:
  - {i: 0, j: 1, radius: 0.5 mm, normal_stiffness: 1e12 N/m^3, shear_stiffness: 5e11 N/m^3,
     critical_normal_stress: 1 MPa}
grips:
  - {name: held, axis: x, below: 1 mm}
  - {name: pulled, axis: x, above: 1 mm, velocity: [1 mm/s, 0, 0]}
record:
  interval: 0.02 ms
  series: [time, grip.pulled.reaction.x, particle.1.position.x, bonds.broken, energy.balance]
