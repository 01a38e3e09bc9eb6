# Adams single-joint model "test_Universal_Case01" (tests/validation/data/adams/models/), rebuilt.
#
# Marker conversion (QP in the part frame; REULER body 3-1-3 in degrees; part frames = ground at t = 0):
#   MARKER/0201 (pendulum CM): QP (0, 2, 0), REULER (0, 90, 0) -> A = Rx(90):
#     x' = (1, 0, 0), y' = (0, 0, 1), z' = (0, -1, 0) (z' along the pendulum, towards the joint).
#     -> CM (0, 2, 0), orientation +90 deg about x, Euler parameters (cos 45, sin 45, 0, 0) = the t = 0
#        row of Universal_Case01_ADAMS_Quat.txt; IP = (0.1, 0.1, 0.04) about x', y', z'.
#   JOINT/1 HOOKE, I = 0102 (ground), J = 0202 (pendulum), both at the origin with REULER (0, 90, 0) = Rx(90).
#     An Adams Hooke joint's cross-arms are the x axis of I and the y axis of J:
#     axis1 (ground) = Rx(90) x = (1, 0, 0), axis2 (pendulum) = Rx(90) y = (0, 0, 1) (global, t = 0).
#     (The Chrono program that generated the reference builds the same joint: ChLinkUniversal with the
#     frame Rx(90) at the origin, cross along its x on the ground and its y on the pendulum.)
#   KGRAV = -9.80665 -> gravity (0, 0, -9.80665). The pendulum swings about x in the y-z plane.
# Reaction request JOINT(1, 0, ...): on the ground (I part), global axes: minus Gimbal's on body2.
format: gimbal-scene/1
name: adams-universal
description: Adams test_Universal_Case01, a 1 kg pendulum on a universal (Hooke) joint, released horizontally.
gravity: [0, 0, -9.80665]

bodies:
  - name: pendulum
    mass: 1
    inertia: [0.1, 0.1, 0.04]
    position: [0, 2, 0]
    orientation: {axis: [1, 0, 0], angle: {deg: 90}}
    visual:
      - box: {size: [0.2, 0.2, 4]}
        color: "#3070c0"

joints:
  - {name: universal, type: universal, body1: ground, body2: pendulum, at: [0, 0, 0],
     axis1: [1, 0, 0], axis2: [0, 0, 1]}

simulation: {end_time: 5, frame_rate: 100, integrator: adams, tolerance: 1.0e-9}

outputs:
  - {reaction: universal}
  - {energy: true}
