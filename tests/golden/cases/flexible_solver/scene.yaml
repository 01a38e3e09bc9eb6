# The render goldens' solver-made case (tests/golden/golden_test.cc, FlexibleBeamFromSolverAtMagnify*):
# a free 1 m steel beam (30 x 15 mm, 12 elements, 4 free-free modes) drifting and turning in zero
# gravity, struck down at its right end by a 1 N s pulse; at t = 5 ms it is bent in its first
# free-free mode (80 Hz): the tip 1.75 mm down, the middle 1.2 mm up. Its floating frame keeps the
# mean axis, so magnify K draws the free-free shape K times larger about the same rigid motion.
# Regenerate with tests/golden/cases/flexible_solver/make.sh.
format: gimbal-scene/1
name: struck_free_beam
gravity: [0, 0, 0]
flexible_bodies:
  - name: beam
    beam:
      nodes: [[0, 0, 0], [1, 0, 0]]
      elements: 12
      section: {rectangle: [0.03, 0.015], up: [0, 0, 1]}
      material: {E: 2.1e11, G: 8.1e10, density: 7850}
    modes: 4
    velocity: [0.5, 0, 0.2]
    angular_velocity: [0, 1.5, 0]
    points: {tip: {node: 12}}
    visual: {color: "#d08a30", radius: 0.015}
forces:
  - {name: strike, type: force, body: beam, point: tip, force: [0, 0, "t < 0.004 ? -250 : 0"]}
simulation: {end_time: 0.02, frame_rate: 1000, integrator: adams, tolerance: 1.0e-9}
render:
  size: [240, 120]
  views: [front]
  magnify: 1
  ground: false
  background: plain
  cameras:
    front: {position: [0.5, -1.5, 0], target: [0.5, 0, 0], up: [0, 0, 1], fov: 32, replaces_preset: true}
