# A planar slider-crank running freely: the crank starts at 60 deg turning at 4 pi rad/s (2 rev/s)
# and nothing drives it afterwards, so it slows and speeds up as the slider's kinetic energy is
# exchanged, passing both dead centres (crank angle 0 and 180 deg) every revolution.
#
# Joints are chosen so that no constraint is redundant in 3-D: revolute (5 rows) + spherical (3) +
# universal (4) + translational (5) = 17 rows on 3 bodies (18 coordinates): 1 DOF. The universal's
# axes are z on the slider (the planar rotation) and the in-plane normal of the rod on the rod, so the
# rod cannot spin about its own axis.
#
# The geometry is written with parameters: crank radius r, rod length L, initial crank angle
# theta0, initial crank speed omega0. Try `--set omega0=3` (too slow to pass dead centre? it
# still does: nothing dissipates energy) or `--set theta0=1.2`. Initial velocities are consistent
# with omega0 (loop-closure derivatives written out below).
format: gimbal-scene/1
name: slider-crank
description: Free-running planar slider-crank passing dead centre, gravity -y.
parameters:
  r: 0.1                    # crank radius (m)
  L: 0.3                    # connecting-rod length (m)
  theta0: 1.0471975511965976   # initial crank angle (rad, 60 deg)
  omega0: 12.566370614359172   # initial crank speed (rad/s, 2 rev/s)
  # derived (parameters may use the ones above them)
  px: "r*cos(theta0)"                       # crank pin at t = 0
  py: "r*sin(theta0)"
  xs: "px + sqrt(L^2 - py^2)"               # slider position
  phi: "-asin(py/L)"                        # rod angle
  phidot: "-r*omega0*cos(theta0)/(L*cos(phi))"
  xsdot: "-r*omega0*sin(theta0) - L*phidot*sin(phi)"
gravity: [0, -9.81, 0]

bodies:
  - name: crank
    mass: 0.2
    inertia: [1.0e-6, 1.7e-4, 1.7e-4]       # slender bar: m r^2 / 12, body x along the crank
    position: ["px/2", "py/2", 0]
    orientation: {axis: [0, 0, 1], angle: theta0}
    velocity: ["-omega0*py/2", "omega0*px/2", 0]
    angular_velocity: [0, 0, omega0]
    points: {pivot: ["-r/2", 0, 0], pin: ["r/2", 0, 0]}
    visual:
      - box: {size: [0.11, 0.02, 0.01]}
        color: "#3070c0"
      - cylinder: {radius: 0.012, from: ["-r/2", 0, -0.01], to: ["-r/2", 0, 0.01]}
        color: "#203050"
  - name: rod
    mass: 0.3
    inertia: [1.0e-6, 2.25e-3, 2.25e-3]     # m L^2 / 12
    position: ["(px + xs)/2", "py/2", 0]
    orientation: {axis: [0, 0, 1], angle: phi}
    velocity: ["-omega0*py - phidot*L/2*sin(phi)", "omega0*px + phidot*L/2*cos(phi)", 0]
    angular_velocity: [0, 0, phidot]
    points: {big_end: ["-L/2", 0, 0], small_end: ["L/2", 0, 0]}
    visual:
      - box: {size: [0.31, 0.015, 0.008]}
        color: "#e0a030"
  - name: slider
    mass: 0.5
    inertia: [2.0e-4, 3.0e-4, 3.0e-4]       # a 60 x 40 x 40 mm block
    position: [xs, 0, 0]
    velocity: [xsdot, 0, 0]
    visual:
      - box: {size: [0.06, 0.04, 0.04]}
        color: "#c04030"

ground:
  visual:
    - box: {size: [0.5, 0.005, 0.05]}       # the guide under the slider
      position: [0.3, -0.0225, 0]
      color: "#808080"

joints:
  - name: crank-pivot
    type: revolute
    body1: ground
    body2: crank
    at: [0, 0, 0]
    axis: [0, 0, 1]
  - name: crank-pin
    type: spherical
    body1: crank
    body2: rod
    point1: pin             # a named point of body1; the rod's point is where it is at t = 0
  - name: wrist-pin
    type: universal
    body1: rod
    body2: slider
    at: [xs, 0, 0]
    axis1: ["py/L", "(xs - px)/L", 0]   # in-plane normal of the rod, fixed in the rod
    axis2: [0, 0, 1]                    # fixed in the slider
  - name: guide
    type: translational
    body1: ground
    body2: slider
    at: [xs, 0, 0]
    axis: [1, 0, 0]

simulation: {end_time: 2.5, frame_rate: 30, integrator: adams, tolerance: 1.0e-7}

outputs:
  - {reaction: crank-pivot}
  - {velocity: crank}
  - {energy: true}
  - {name: slider_x, value: "x(slider)"}
  - {name: crank_angle, value: "angle(\"crank-pivot\")"}

render:
  size: [1280, 720]
  cameras:
    side: {position: [0.15, 0.0, 1.0], target: [0.15, 0.0, 0], up: [0, 1, 0], fov: 40}
  views: [side]
  trails: [{body: rod, point: [0, 0, 0]}]
  plots:
    - name: crank_pivot_reaction
      y: [crank-pivot.fx, crank-pivot.fy]
      title: "Reaction of the crank pivot on the crank (N)"
