# Defect: a box tool without its half extents.
# command: run
# expect: 'tools[0]': a box needs 'half_extents'
name: t
duration: 1 ms
particles:
  - {position: [0, 0, 0], radius: 1 mm, material: tomato_bast}
tools:
  - {name: platen, shape: box, material: steel}
