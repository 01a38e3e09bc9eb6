# A planar crank-rocker four-bar (Grashof: 0.1 + 0.4 <= 0.35 + 0.3) built from four revolute joints
# with parallel axes. In 3-D each revolute removes 5 freedoms: 3 moving bodies x 6 - 4 x 5 = -2, yet
# the mechanism moves with 1 DOF, so 3 of the 20 constraint rows are redundant (the out-of-plane
# ones). The solver must detect and drop them (summary.json lists them).
#
# Links (lengths in m): crank a = 0.1 (A-B), coupler b = 0.35 (B-C), rocker c = 0.3 (D-C),
# ground d = 0.4 (A-D). At t = 0 the crank points up (90 deg), the coupler is at 31.4 deg and the
# rocker at 109.7 deg; the crank turns at 2 pi rad/s and the velocities below are consistent with
# that (computed by hand from the loop closure). Gravity -y acts on it as it runs freely.
format: gimbal-scene/1
name: four-bar
description: Planar crank-rocker four-bar from four revolutes (3 redundant constraints), running freely.
gravity: [0, -9.81, 0]

bodies:
  - name: crank
    mass: 0.2
    inertia: [1.0e-6, 1.7e-4, 1.7e-4]        # slender bar m a^2 / 12 about y and z (body x along the bar)
    position: [0, 0.05, 0]
    orientation: {axis: [0, 0, 1], angle: {deg: 90}}
    velocity: [-0.3141592653589793, 0, 0]
    angular_velocity: [0, 0, 6.283185307179586]
    points: {A: [-0.05, 0, 0], B: [0.05, 0, 0]}
    visual:
      - box: {size: [0.1, 0.015, 0.01]}
        color: "#3070c0"
  - name: coupler
    mass: 0.5
    inertia: [2.0e-6, 5.1e-3, 5.1e-3]        # m b^2 / 12
    position: [0.14936094752658646, 0.1911937901063459, 0]
    orientation: {axis: [0, 0, 1], angle: {deg: 31.40656117534102}}
    velocity: [-0.5718830018297725, -0.09243243491770345, 0]
    angular_velocity: [0, 0, -0.6188527620397584]
    points: {B: [-0.175, 0, 0], C: [0.175, 0, 0]}
    visual:
      - box: {size: [0.35, 0.015, 0.01]}
        color: "#e0a030"
  - name: rocker
    mass: 0.4
    inertia: [2.0e-6, 3.0e-3, 3.0e-3]        # m c^2 / 12
    position: [0.3493609475265865, 0.14119379010634592, 0]
    orientation: {axis: [0, 0, 1], angle: {deg: 109.7303358849137}}
    velocity: [-0.2577237364707932, -0.09243243491770346, 0]
    angular_velocity: [0, 0, 1.8253192033210381]
    points: {C: [0.15, 0, 0], D: [-0.15, 0, 0]}
    visual:
      - box: {size: [0.3, 0.015, 0.01]}
        color: "#40a060"

ground:
  visual:
    - cylinder: {radius: 0.012, length: 0.03}
      position: [0, 0, 0]
      color: "#505050"
    - cylinder: {radius: 0.012, length: 0.03}
      position: [0.4, 0, 0]
      color: "#505050"

joints:
  - {name: A, type: revolute, body1: ground, body2: crank, at: [0, 0, 0], axis: [0, 0, 1]}
  - {name: B, type: revolute, body1: crank, body2: coupler, point1: B, point2: B, axis: [0, 0, 1]}
  - {name: C, type: revolute, body1: coupler, body2: rocker, point1: C, point2: C, axis: [0, 0, 1]}
  - {name: D, type: revolute, body1: ground, body2: rocker, at: [0.4, 0, 0], axis: [0, 0, 1]}

simulation: {end_time: 3, frame_rate: 30}

outputs:
  - {reaction: A}
  - {reaction: D}
  - {energy: true}
  - {name: rocker_angle, value: "angle(D)"}

render:
  cameras:
    front: {position: [0.2, 0.1, 1.5], target: [0.2, 0.1, 0], up: [0, 1, 0], fov: 40}
  views: [front]
  trails: [{body: coupler, point: [0, 0, 0]}]
