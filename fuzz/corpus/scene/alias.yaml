format: gimbal-scene/1
bodies:
  - {name: a, mass: 1, inertia: &J [1, 1, 1]}
  - {name: b, mass: 1, inertia: *J}
