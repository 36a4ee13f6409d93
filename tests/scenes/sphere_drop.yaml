# A bast sphere dropped onto a steel floor: bounces with the EDEM restitution of the pair.
name: sphere-drop
description: "One 1 mm sphere falling 0.5 mm onto a steel plane under gravity"
duration: 25 ms
gravity: [0, 0, -9.81 m/s^2]
particles:
  - {position: [0, 0, 1.5 mm], radius: 1 mm, material: tomato_bast}
tools:
  - {name: floor, shape: plane, material: steel}
record:
  interval: 0.05 ms
  series: [time, particle.0.position.z, particle.0.velocity.z, tool.floor.force.z,
           energy.kinetic, energy.dissipated, energy.balance]
