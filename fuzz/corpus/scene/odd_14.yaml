format: gimbal-scene/1
bodies:
  - {name: a, mass: 1, inertia: {xx: [1], yy: 1}}
