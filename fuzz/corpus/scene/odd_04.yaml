format: gimbal-scene/1
bodies:
  - {name: a, mass: 1, inertia: 3, position: {x: 1}, points: [1], visual: 3}
