format: gimbal-scene/1
bodies:
  - {name: a, mass: 1, inertia: [1, 1, 1]}
joints:
  - {name: j, type: revolute, body1: ground, body2: a, at: 3, axis: {x: 1}, drive: [1]}
