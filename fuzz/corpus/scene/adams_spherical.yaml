# Adams single-joint model "test_Spherical_Case01" (tests/validation/data/adams/models/), rebuilt.
#
# Marker conversion (QP in the part frame; REULER body 3-1-3 in degrees; part frames = ground at t = 0):
#   MARKER/0201 (pendulum CM): QP (2, 0, 0), no REULER -> CM (2, 0, 0), body axes = global axes,
#     Euler parameters (1, 0, 0, 0) = the t = 0 row of Spherical_Case01_ADAMS_Quat.txt;
#     IP = (0.04, 0.1, 0.1) about those axes.
#   MARKER/0102 (ground, I) and MARKER/0202 (pendulum, J): QP (0, 0, 0) -> spherical joint at the origin.
#   KGRAV = -9.80665 -> gravity (0, 0, -9.80665). The pendulum swings in the x-z plane.
# Reaction request JOINT(1, 0, ...): on the ground (I part), global axes: minus Gimbal's on body2.
format: gimbal-scene/1
name: adams-spherical
description: Adams test_Spherical_Case01, a 1 kg pendulum on a spherical joint, released horizontally.
gravity: [0, 0, -9.80665]

bodies:
  - name: pendulum
    mass: 1
    inertia: [0.04, 0.1, 0.1]
    position: [2, 0, 0]
    visual:
      - box: {size: [4, 0.2, 0.2]}
        color: "#3070c0"

joints:
  - {name: spherical, type: spherical, body1: ground, body2: pendulum, at: [0, 0, 0]}

simulation: {end_time: 5, frame_rate: 100, integrator: adams, tolerance: 1.0e-9}

outputs:
  - {reaction: spherical}
  - {energy: true}
