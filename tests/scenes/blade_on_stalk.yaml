# The default specimen lying on a steel plate with the paper's shear insert (15 mm thick, 30 deg
# edge, its edge across the stalk) descending at mid-length; a short run of the first contact.
name: blade-on-stalk
description: "Default tomato specimen under a descending wedge blade, on a flat plate"
specimen: tomato_shear_80mm
duration: 1 ms
gravity: [0, -9.81 m/s^2, 0]
tools:
  - name: blade
    shape: wedge
    material: steel
    thickness: 15 mm
    edge_angle: 30 deg
    height: 40 mm
    length: 24 mm
    position: [0, 5.02 mm, 40 mm]
    rotation_axis: [0, 1, 0]
    rotation_angle: 90 deg
    velocity: [0, -1 m/s, 0]
  - name: plate
    shape: plane
    material: steel
    position: [0, -5 mm, 0]
    rotation_axis: [1, 0, 0]
    rotation_angle: -90 deg
record:
  interval: 0.01 ms
  series: [time, tool.blade.position.y, tool.blade.force.y, tool.blade.contacts,
           tool.plate.force.y, bonds.broken, energy.kinetic, energy.tool_work, energy.balance]
