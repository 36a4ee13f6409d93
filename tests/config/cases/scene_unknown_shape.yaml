# Defect: a tool shape that does not exist (a near miss of cylinder).
# command: run
# expect: 'tools[0].shape': expected one of plane, box, cylinder, wedge, mesh, found 'cylindre'; did you mean 'cylinder'?
# where: :10:27
name: t
duration: 1 ms
particles:
  - {position: [0, 0, 0], radius: 1 mm, material: tomato_bast}
tools:
  - {name: roller, shape: cylindre, material: steel, radius: 5 mm, length: 20 mm}
