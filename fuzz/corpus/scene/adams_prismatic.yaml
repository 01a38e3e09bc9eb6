# Adams single-joint model "test_Prismatic_Case01" (tests/validation/data/adams/models/), rebuilt.
#
# Marker conversion (QP in the part frame; REULER body 3-1-3 in degrees; part frames = ground at t = 0):
#   MARKER/0201 (body CM): QP (2, 0, 0), no REULER -> CM (2, 0, 0), body axes = global,
#     Euler parameters (1, 0, 0, 0) (t = 0 row of Prismatic_Case01_ADAMS_Quat.txt); IP (0.04, 0.1, 0.1).
#   JOINT/1 TRANSLATIONAL, I = 0102 (ground), J = 0202 (body): both at the origin with no REULER, so the
#     sliding axis is their z axis = global z, and the joint point is the origin.
#   KGRAV = -9.80665 -> gravity (0, 0, -9.80665), along the sliding axis: the body falls freely,
#     z = -g t^2 / 2, and the reaction is zero.
# Reaction request JOINT(1, 0, ...): on the ground (I part), global axes: minus Gimbal's on body2.
format: gimbal-scene/1
name: adams-prismatic
description: Adams test_Prismatic_Case01, a 1 kg block sliding along z on a translational joint under gravity.
gravity: [0, 0, -9.80665]

bodies:
  - name: block
    mass: 1
    inertia: [0.04, 0.1, 0.1]
    position: [2, 0, 0]
    visual:
      - box: {size: [4, 0.2, 0.2]}
        color: "#3070c0"

joints:
  - {name: prismatic, type: translational, body1: ground, body2: block, at: [0, 0, 0], axis: [0, 0, 1]}

simulation: {end_time: 5, frame_rate: 100, integrator: adams, tolerance: 1.0e-9}

outputs:
  - {reaction: prismatic}
  - {energy: true}
