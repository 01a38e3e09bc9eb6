bodies:
  - {name: wheel, mass: 5, inertia: [0.1, 0.2, 0.1], position: [0, 0, 0.3]}
tables:
  - {name: lift, points: [[0, 0], [10, 0.5], [20, 0.2]], interpolation: akima}
  - name: bumpy
    grid: {x: [0, 10, 20], y: [-1, 1], z: [[0, 0], [0.1, 0.05], [0, 0]]}
roads:
  - name: runway
    profile: flat
    obstacles:
      - {type: bump, at: 40, height: 0.10, diameter: 0.6, lateral: [-0.5, 0.5]}
      - {type: pothole, at: 60, depth: 0.08, diameter: 0.4}
      - {type: ramp, at: 20, height: 1.0, length: 5.0, lateral: [0.2, 2.0]}
  - {name: hill, profile: lift, origin: [0, 5, 0], direction: [1, 0, 0]}
joints:
  - {name: rail, type: translational, body1: ground, body2: wheel, at: [0, 0, 0.3], axis: [1, 0, 0]}
forces:
  - {name: tire, type: tire, wheel: wheel, axis: [0, 1, 0], radius: 0.3, width: 0.2, road: runway,
     radial: {stiffness: 1.0e5, damping: 2000}}
simulation: {end_time: 1.0, frame_rate: 20}
