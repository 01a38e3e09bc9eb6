format: gimbal-scene/1
bodies:
  - {name: a, mass: 1, inertia: [1, 1, 1], orientation: 3}
joints: [3, {type: [1]}, {name: j, type: revolute, body1: [1], body2: a}]
