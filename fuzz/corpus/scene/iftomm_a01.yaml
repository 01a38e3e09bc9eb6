# IFToMM multibody benchmark A01, the simple pendulum (MBS benchmark library, Univ. of A Coruña;
# reference tests/validation/data/iftomm/A01_simple_pendulum_reference_P1_xy.txt): a 1 kg point mass on
# a massless rigid link of 1 m pinned at the origin, gravity 9.81 along -y, released at rest at
# x = -1, y = 0. The mass is a body with a negligible inertia about its CM (1e-9 kg m^2 = 1e-9 m L^2:
# the period changes by 5e-10 relative, a phase drift of 3e-6 rad over 2000 s), joined to the ground by
# a revolute joint about z at the origin. frame_rate 2 puts the frames on the reference's 0.5 s samples.
format: gimbal-scene/1
name: iftomm-a01
description: IFToMM benchmark A01, simple pendulum (1 kg, 1 m), 2000 s.
parameters: {length: 1.0, mass: 1.0, j_cm: 1.0e-9}
gravity: [0, -9.81, 0]

bodies:
  - name: mass
    mass: mass
    inertia: [j_cm, j_cm, j_cm]
    position: ["-length", 0, 0]
    visual:
      - sphere: {radius: 0.05}
        color: "#c04030"

joints:
  - {name: pivot, type: revolute, body1: ground, body2: mass, at: [0, 0, 0], axis: [0, 0, 1]}

# Tolerance: rtol 1e-12, atol 1e-14 gives a max position error of 5e-6 m over the 2000 s (energy drift
# 2e-9 J, 4.2e5 steps, ~6 s). Measured at other settings (max error / energy drift): rtol 1e-10 with the
# default atol 1e-13: 9.5e-4 m / 9e-6 J; 1e-10, atol 1e-12: 2.5e-3 m; 1e-10, atol 1e-10: 1.9e-5 m;
# 1e-11, atol 1e-13: 2.7e-4 m; 1e-9, atol 1e-9: 6.6e-3 m: the phase error of a slow energy drift.
simulation: {end_time: 2000, frame_rate: 2, integrator: adams, tolerance: 1.0e-12, abs_tolerance: 1.0e-14}

outputs:
  - {energy: true}
