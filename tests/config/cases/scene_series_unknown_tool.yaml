# Defect: a series names a tool the scene does not have.
# command: run
# expect: 'record.series[1]': 'tool.blade.force.z': no tool named 'blade' (the scene has: floor)
name: t
duration: 1 ms
particles:
  - {position: [0, 0, 1 mm], radius: 1 mm, material: tomato_bast}
tools:
  - {name: floor, shape: plane, material: steel}
record:
  series: [time, tool.blade.force.z]
