# A parallelogram four-bar (three 1 m, 1 kg bars; ground link 1 m) started with the crank vertical
# and turning at -1 rad/s under gravity -y. Twice per revolution all four links line up along the
# ground: the constraint Jacobian loses rank there (the mechanism could switch to the
# anti-parallelogram branch). The solver must carry it through on the physical branch, where the
# coupler stays parallel to the ground. Also the solver benchmark's closed-loop case.
format: gimbal-scene/1
name: parallelogram
description: Parallelogram four-bar passing through its singular (folded-flat) positions.
parameters: {w0: -1.0}
gravity: [0, -9.81, 0]

bodies:
  - name: crank          # from A (0,0) to B (0,1), body x along the bar
    mass: 1
    inertia: [1.0e-4, 0.08333333333333333, 0.08333333333333333]
    position: [0, 0.5, 0]
    orientation: {axis: [0, 0, 1], angle: {deg: 90}}
    velocity: ["-0.5*w0", 0, 0]
    angular_velocity: [0, 0, w0]
    points: {A: [-0.5, 0, 0], B: [0.5, 0, 0]}
    visual:
      - box: {size: [1.0, 0.04, 0.02]}
        color: "#3070c0"
  - name: coupler        # from B (0,1) to C (1,1): translates
    mass: 1
    inertia: [1.0e-4, 0.08333333333333333, 0.08333333333333333]
    position: [0.5, 1, 0]
    velocity: ["-w0", 0, 0]
    points: {B: [-0.5, 0, 0], C: [0.5, 0, 0]}
    visual:
      - box: {size: [1.0, 0.04, 0.02]}
        color: "#e0a030"
  - name: rocker         # from D (1,0) to C (1,1)
    mass: 1
    inertia: [1.0e-4, 0.08333333333333333, 0.08333333333333333]
    position: [1, 0.5, 0]
    orientation: {axis: [0, 0, 1], angle: {deg: 90}}
    velocity: ["-0.5*w0", 0, 0]
    angular_velocity: [0, 0, w0]
    points: {D: [-0.5, 0, 0], C: [0.5, 0, 0]}
    visual:
      - box: {size: [1.0, 0.04, 0.02]}
        color: "#40a060"

joints:
  - {name: A, type: revolute, body1: ground, body2: crank, at: [0, 0, 0], axis: [0, 0, 1]}
  - {name: B, type: revolute, body1: crank, body2: coupler, at: [0, 1, 0], axis: [0, 0, 1]}
  - {name: C, type: revolute, body1: coupler, body2: rocker, at: [1, 1, 0], axis: [0, 0, 1]}
  - {name: D, type: revolute, body1: ground, body2: rocker, at: [1, 0, 0], axis: [0, 0, 1]}

simulation: {end_time: 10, frame_rate: 30, tolerance: 1.0e-9}

outputs:
  - {energy: true}
  - {name: crank_angle, value: "angle(A)"}
  - {name: coupler_angle, value: "angle(B)"}
  - {reaction: A}

render:
  views: [front]
  cameras:
    front: {position: [0.5, 0.3, 4.5], target: [0.5, 0.3, 0], up: [0, 1, 0], fov: 45}
