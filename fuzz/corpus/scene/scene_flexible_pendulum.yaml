# A flexible pendulum: a 1.2 m aluminium strip (40 x 8 mm, E = 70 GPa, rho = 2700 kg/m^3) pinned
# at one end to the ground and released horizontally at rest under gravity. The strip is a
# flexible body (docs/flexible.md): 12 Euler-Bernoulli beam elements reduced to its 4 lowest
# free-free modes; its thin side bends in the plane of the swing (first free-free bending mode
# 29.1 Hz, so the strip whips visibly as it swings through the bottom). A 0.5 kg mass at the
# tip (a rigid body fixed to the tip node) loads it. Data are invented, for illustration.
format: gimbal-scene/1
name: flexible_pendulum
description: Aluminium strip with a tip mass, pinned at one end, released horizontally.
parameters: {tip_mass: 0.5}
gravity: [0, 0, -9.81]

flexible_bodies:
  - name: strip
    beam:
      nodes: [[0, 0, 0], [1.2, 0, 0]]
      elements: 12
      section: {rectangle: [0.040, 0.008], up: [0, 0, 1]}   # 8 mm thick in the swing plane
      material: {E: 7.0e10, G: 2.6e10, density: 2700}
    modes: 4
    damping_ratio: 0.01
    points: {pin: {node: 0}, tip: {node: 12}}
    visual: {color: "#c8a040"}

bodies:
  - name: weight
    mass: tip_mass
    inertia: [2.0e-4, 2.0e-4, 2.0e-4]
    position: [1.2, 0, 0]
    visual:
      - sphere: {radius: 0.04}
        color: "#40608c"

joints:
  - {name: pivot, type: revolute, body1: ground, body2: strip, at: [0, 0, 0], axis: [0, 1, 0]}
  - {name: tip_mount, type: fixed, body1: strip, body2: weight, at: [1.2, 0, 0]}

simulation: {end_time: 2.0, frame_rate: 30, integrator: adams, tolerance: 1.0e-7}

outputs:
  - {energy: true}
  - {reaction: pivot}

render:
  size: [960, 720]
  cameras:
    swing: {position: [0.2, -3.6, -0.5], target: [0.2, 0, -0.55], up: [0, 0, 1], fov: 40}
  views: [swing]
