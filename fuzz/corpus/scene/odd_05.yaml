format: gimbal-scene/1
bodies:
  - {name: a, mass: 1, inertia: [1, 1, 1], visual: [3, {box: 3}, {box: {size: 3}, color: 3}]}
