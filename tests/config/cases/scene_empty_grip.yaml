# Defect: the grip's zone holds no particle.
# command: run
# expect: 'grips[0].below': the zone holds no particle
name: t
duration: 1 ms
particles:
  - {position: [0, 0, 0], radius: 1 mm, material: tomato_bast}
grips:
  - {name: held, axis: z, below: -5 mm}
