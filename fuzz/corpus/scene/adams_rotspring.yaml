# Adams model "RotSpring_Case01": the revolute pendulum of test_Revolute_Case01 with a rotational
# spring-damper in its joint, rebuilt for Gimbal.
#
# Geometry (tests/validation/data/adams/models/test_RotSpring_Case01.adm; see adams_revolute.yaml for
# the marker conversion, identical here): CM (2, 0, 0), body axes Rx(-90) (Quat row 0 = (0.7071068,
# -0.7071068, 0, 0)), IP (0.04, 0.1, 0.1), revolute at the origin about global y, gravity -9.80665 z.
# Spring: the .adm in the source has T = -RTOD (az) - 0.05 RTOD wz (1 N m/deg), but its result files
# were produced by the Chrono program test_RotSpring (Case 1) with k = 200 N m/rad and c = 10 N m s/rad,
# which the data confirm: at t = 5 s the pendulum rests at 0.09782 rad with a spring torque of
# 19.5638 N m (= 200 x 0.09782), and at t = 0.01 s Rtorque_y = 0.51963 = 200 theta + 10 omega
# (theta = 2.3716e-4 rad, omega = 0.0472202 rad/s). So: stiffness 200, damping 10, free angle 0.
# Requests: Rforce = the revolute's force on the ground; Rtorque = the revolute's and the spring's
# torque on the ground (the Chrono program adds them), global axes.
format: gimbal-scene/1
name: adams-rotspring
description: Adams RotSpring_Case01, a revolute pendulum with a torsional spring-damper (200 N m/rad, 10 N m s/rad).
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

forces:
  - {name: rsda, type: torsional-spring-damper, joint: revolute, stiffness: 200, damping: 10, free_angle: 0}

simulation: {end_time: 5, frame_rate: 100, integrator: adams, tolerance: 1.0e-9}

outputs:
  - {reaction: revolute}
  - {energy: true}
