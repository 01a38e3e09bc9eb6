# Adams single-joint model "test_Revolute_Case01" (Project Chrono data/testing/joints; the dataset is
# tests/validation/data/adams/models/test_Revolute_Case01.adm), rebuilt for Gimbal.
#
# Conversion of the Adams markers (QP = position in the part frame, REULER = body 3-1-3 in degrees,
# A = Rz(psi) Rx(theta) Rz(phi)). Both part frames coincide with the ground frame at t = 0.
#   MARKER/0201 (pendulum CM, inertia axes): QP (2, 0, 0), REULER (180, 90, 180)
#     A = Rz(180) Rx(90) Rz(180) = Rx(-90): x' = (1, 0, 0), y' = (0, 0, -1), z' = (0, 1, 0)
#     -> body CM at (2, 0, 0), body axes = these marker axes: orientation -90 deg about x,
#        Euler parameters (cos 45, -sin 45, 0, 0) = the t = 0 row of Revolute_Case01_ADAMS_Quat.txt.
#     IP = (0.04, 0.1, 0.1) are the principal moments about those axes.
#   MARKER/0102 (ground, joint I) and MARKER/0202 (pendulum, joint J): QP (0, 0, 0), REULER (180, 90, 180)
#     -> joint point at the origin, joint axis = their z axis = Rx(-90) (0, 0, 1) = (0, 1, 0).
#   ACCGRAV KGRAV = -9.80665 -> gravity (0, 0, -9.80665).
# Requests: CM position/velocity/acceleration and Euler parameters of marker 0201 relative to the
# ground marker 0101 (global); JOINT(1, 0, ...) = reaction on the I part (the ground), global axes,
# about the joint point: the negative of Gimbal's reaction on body2.
format: gimbal-scene/1
name: adams-revolute
description: Adams test_Revolute_Case01, a 1 kg pendulum on a revolute joint about y, released horizontally.
gravity: [0, 0, -9.80665]

bodies:
  - name: pendulum
    mass: 1
    inertia: [0.04, 0.1, 0.1]
    position: [2, 0, 0]
    orientation: {axis: [1, 0, 0], angle: {deg: -90}}
    visual:
      - box: {size: [4, 0.2, 0.2]}
        color: "#3070c0"

joints:
  - {name: revolute, type: revolute, body1: ground, body2: pendulum, at: [0, 0, 0], axis: [0, 1, 0]}

simulation: {end_time: 5, frame_rate: 100, integrator: adams, tolerance: 1.0e-9}

outputs:
  - {reaction: revolute}
  - {velocity: pendulum}
  - {energy: true}
