#set lenght=2
# IFToMM benchmark A01, the simple pendulum: a 1 kg point mass on a massless 1 m rod, pinned to the
# ground, released at rest from the horizontal under gravity 9.81 m/s² along -y. The bob is a body
# with a tiny inertia (1e-6 kg m², a millionth of m L², so the period differs from the point-mass
# pendulum's by about 5e-7 relative). Reference: IFToMM multibody benchmark library, problem A01.
format: gimbal-scene/1
name: pendulum
description: IFToMM A01 simple pendulum, 1 kg at 1 m, released horizontally at rest.
parameters: {length: 1.0, mass: 1.0}
gravity: [0, -9.81, 0]

bodies:
  - name: bob
    mass: mass
    inertia: [1.0e-6, 1.0e-6, 1.0e-6]   # nearly a point mass
    position: [length, 0, 0]            # horizontal at t = 0
    visual:
      - sphere: {radius: 0.05}
        color: "#c04030"
      - cylinder: {radius: 0.008, from: ["-length", 0, 0], to: [0, 0, 0]}   # the rod, drawn only
        color: "#909090"

joints:
  - name: pivot
    type: revolute
    body1: ground
    body2: bob
    at: [0, 0, 0]          # the pivot, global, t = 0
    axis: [0, 0, 1]        # swings in the x-y plane

simulation: {end_time: 10, frame_rate: 30, integrator: adams, tolerance: 1.0e-8}

outputs:
  - {reaction: pivot}
  - {energy: true}
  - {name: bob_y, value: "y(bob)"}

render:
  size: [800, 800]
  cameras:
    side: {position: [0, -0.4, 4.0], target: [0, -0.4, 0], up: [0, 1, 0], fov: 45}
  views: [side]
  trails: [{body: bob}]
  plots:
    - {name: pivot_reaction, y: [pivot.fx, pivot.fy], title: "Pivot reaction on the bob (N)"}
