gravity: [0, 0, -9.81]
roads:
  - {name: ground_road}
bodies:
  - {name: carrier, mass: 20, inertia: [1, 1, 1], position: [0, 0, 0.3]}
  - {name: wheel, mass: 5, inertia: [0.1, 0.2, 0.1], position: [0, 0, 0.3]}
joints:
  - {name: rail, type: translational, body1: ground, body2: carrier, at: [0, 0, 0.3], axis: [0, 0, 1]}
  - {name: axle, type: revolute, body1: carrier, body2: wheel, at: [0, 0, 0.3], axis: [0, 1, 0]}
forces:
  - {name: tire, type: tire, wheel: wheel, axis: [0, 1, 0], radius: 0.3, road: ground_road,
     radial: {stiffness: 2.0e5, damping: 2236}, slip: {mu: [0.9, 0.7], cs: 5.0e4, calpha: 3.0e4}}
outputs:
  - {name: fz, value: "normal_force(tire)"}
  - {name: depth, value: "depth(tire)"}
simulation: {end_time: 1.5, frame_rate: 20, tolerance: 1.0e-10, integrator: bdf}
