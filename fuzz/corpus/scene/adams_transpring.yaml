# Adams model "TranSpring_Case01": a free body hanging on a translational spring-damper, rebuilt.
#
# The .adm in the source (test_TransSpring_Case01.adm) is an earlier variant (CM at (0, 2, 0), k = 100,
# c = 1); the result files were produced by the Chrono program test_TranSpring, Case 1, which the data
# confirm: a 1 kg body (IP 0.04, 0.1, 0.1, body axes global) with its CM at the origin, dropped from rest,
# a spring-damper of k = 10 N/m, c = 0.5 N s/m and zero free length between the ground origin and the CM
# (t = 0.01 s: z = -4.89476e-4, vz = -0.0978054, Rforce_z = -0.0537975 = -(10 x 4.89476e-4 + 0.5 x 0.0978054)).
# Gravity -9.80665 z. The motion is purely vertical (x = y = 0 throughout).
#
# A spring of zero length at t = 0 has no direction (its force is f d/|d| with d = 0), so here the ground
# end is moved up the line of motion to (0, 0, h) with free length h: while the body stays on the z axis
# the force is -k z - c vz along z, exactly the same (the line of action is the z axis in both).
# Request: Rforce = the spring force on the ground = minus the spring force on the body.
format: gimbal-scene/1
name: adams-transpring
description: Adams TranSpring_Case01, a 1 kg body dropped on a zero-free-length spring-damper (10 N/m, 0.5 N s/m).
parameters: {h: 10}
gravity: [0, 0, -9.80665]

bodies:
  - name: body
    mass: 1
    inertia: [0.04, 0.1, 0.1]
    position: [0, 0, 0]
    visual:
      - box: {size: [0.2, 0.2, 0.2]}
        color: "#3070c0"

forces:
  - {name: spring, type: spring-damper, body1: ground, point1: [0, 0, h], body2: body, point2: [0, 0, 0],
     stiffness: 10, damping: 0.5, free_length: h}

simulation: {end_time: 5, frame_rate: 100, integrator: adams, tolerance: 1.0e-9}

outputs:
  - {energy: true}
