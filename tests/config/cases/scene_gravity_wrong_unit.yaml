# Defect: gravity given as a velocity.
# command: run
# expect: 'gravity[2]': expected a list of 3 components of acceleration (numbers in m/s^2 or text with a unit), found '-9.81 m/s', which is a velocity
# where: :7:17
name: t
duration: 1 ms
gravity: [0, 0, -9.81 m/s]
particles:
  - {position: [0, 0, 0], radius: 1 mm, material: tomato_bast}
