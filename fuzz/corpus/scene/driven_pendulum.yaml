# Kinematic analysis (0 degrees of freedom): a compound pendulum, a uniform bar of mass m and length
# L pinned at one end, driven about the pin by the joint's driving constraint
#   theta(t) = omega0 t + alpha t^2 / 2   (rad, from the horizontal start, counter-clockwise about +z)
# under gravity g along -y. Closed form (tests/validation/kinematics/driven_pendulum_test.cc):
#   CM at d (cos theta, sin theta), d = L/2; velocity d theta' (-sin, cos); acceleration
#   d theta'' (-sin, cos) - d theta'^2 (cos, sin);
#   driving torque on the bar about the pin  tau = J_O theta'' + m g d cos theta,  J_O = m L^2 / 3;
#   pin force on the bar  F = m a_cm + m g e_y.
format: gimbal-scene/1
name: driven-pendulum
description: A compound pendulum driven at theta = omega0 t + alpha t^2/2 (kinematic analysis, 0 DOF).
parameters: {m: 2.0, L: 1.0, omega0: 3.0, alpha: -0.5}
gravity: [0, -9.81, 0]

bodies:
  - name: bar
    mass: m
    inertia: ["m * L^2 / 12 * 1e-3", "m * L^2 / 12", "m * L^2 / 12"]   # slender bar along body x
    position: ["L / 2", 0, 0]
    velocity: [0, "omega0 * L / 2", 0]
    angular_velocity: [0, 0, omega0]
    visual:
      - box: {size: [L, 0.04, 0.02]}
        color: "#3070c0"

joints:
  - {name: pin, type: revolute, body1: ground, body2: bar, at: [0, 0, 0], axis: [0, 0, 1],
     drive: "omega0 * t + alpha * t^2 / 2"}

simulation: {end_time: 4, frame_rate: 20, integrator: adams, tolerance: 1.0e-10}

outputs:
  - {reaction: pin}
