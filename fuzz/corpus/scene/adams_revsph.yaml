# Adams model "RevSpherical_Case01" (revolute-spherical composite), rebuilt for Gimbal.
#
# No .adm dataset of this model is in the source; the geometry is that of the Chrono validation program
# which produced the reference (test_RevSpherical, Case 1), confirmed by the t = 0 rows of the result files:
#   revolute point on the ground at the origin, revolute axis global z; spherical point on the pendulum
#   at (2, 0, 0); pendulum CM at (2, 2, 0) with body axes = global (Quat row 0 = (1, 0, 0, 0)),
#   mass 1 kg, principal moments (0.1, 0.04, 0.1); gravity (0, 0, -9.80665).
# The composite joint keeps the spherical point at a fixed distance (2 m) from the revolute point and
# the line between them perpendicular to the revolute axis: exactly a massless link turning about z on
# a revolute joint and carrying the pendulum on a spherical joint at its far end. Gimbal has no massless
# bodies, so the link is a body of 1e-9 kg (inertia ~3e-10 kg m^2): its weight (1e-8 N) and inertia are
# a billionth of the pendulum's, far below the resolution of the 7-digit reference (1e-6 kg gave
# errors of 2e-4 relative at the 730 m/s^2 peak; 1e-9 and 1e-12 kg agree with each other and Adams).
# Reaction requests: Rforce/Rtorque_Body1 = on the ground at the revolute point (origin), global axes
# = minus Gimbal's reaction of `revolute` on the link; Rforce/Rtorque_Body2 = on the pendulum at the
# spherical point, global axes = Gimbal's reaction of `spherical` on the pendulum (its body2).
format: gimbal-scene/1
name: adams-revsph
description: Adams RevSpherical_Case01, a pendulum on a revolute-spherical composite joint (massless link).
parameters: {link_mass: 1.0e-9}
gravity: [0, 0, -9.80665]

bodies:
  - name: link
    mass: link_mass
    inertia: ["link_mass * 1e-3", "link_mass * 4 / 12", "link_mass * 4 / 12"]   # a thin 2 m bar along x
    position: [1, 0, 0]
    visual:
      - box: {size: [2, 0.05, 0.05]}
        color: "#909090"
  - name: pendulum
    mass: 1
    inertia: [0.1, 0.04, 0.1]
    position: [2, 2, 0]
    visual:
      - box: {size: [0.2, 4, 0.2]}
        color: "#3070c0"

joints:
  - {name: revolute, type: revolute, body1: ground, body2: link, at: [0, 0, 0], axis: [0, 0, 1]}
  - {name: spherical, type: spherical, body1: link, body2: pendulum, at: [2, 0, 0]}

simulation: {end_time: 5, frame_rate: 100, integrator: adams, tolerance: 1.0e-9}

outputs:
  - {reaction: revolute}
  - {reaction: spherical}
  - {energy: true}
