format: gimbal-scene/1
parameters: {m: 1, m: -5}
bodies:
  - {name: b, mass: m, inertia: [1, 1, 1]}
