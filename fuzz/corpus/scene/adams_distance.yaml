# Adams single-joint model "test_Distance_Case01" (tests/validation/data/adams/models/), rebuilt.
#
# Marker conversion (QP in the part frame; REULER body 3-1-3 in degrees; part frames = ground at t = 0):
#   MARKER/0201 (body CM): QP (0, 2, 0), no REULER -> CM (0, 2, 0), body axes = global,
#     Euler parameters (1, 0, 0, 0) (t = 0 row of Distance_Case01_ADAMS_Quat.txt); IP (0.04, 0.1, 0.1).
#   GCON/1, FUNCTION = DM(0202, 0102) - 2: the distance between MARKER/0102 (ground, origin) and
#     MARKER/0202 (body, QP (0, 2, 0) = the CM) is 2 m -> a distance joint, ground point (0, 0, 0),
#     body point (0, 0, 0) in body coordinates (the CM), length 2.
#   KGRAV = -9.80665 -> gravity (0, 0, -9.80665). The constraint acts through the CM, so the body
#     never turns: a 2 m point-mass pendulum in the y-z plane.
# Reaction request F, I = 0102, J = 0202, RM = 0101: the constraint force on the ground marker 0102,
# global axes: minus Gimbal's reaction on body2.
format: gimbal-scene/1
name: adams-distance
description: Adams test_Distance_Case01, a 1 kg body held 2 m from the origin by a distance constraint.
gravity: [0, 0, -9.80665]

bodies:
  - name: pendulum
    mass: 1
    inertia: [0.04, 0.1, 0.1]
    position: [0, 2, 0]
    visual:
      - box: {size: [0.2, 4, 0.2]}
        color: "#3070c0"

joints:
  - {name: distance, type: distance, body1: ground, body2: pendulum, point1: [0, 0, 0], point2: [0, 0, 0],
     distance: 2}

simulation: {end_time: 5, frame_rate: 100, integrator: adams, tolerance: 1.0e-9}

outputs:
  - {reaction: distance}
  - {energy: true}
