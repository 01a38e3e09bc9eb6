# Issue 14's benchmark pendulum: a 1 m steel strip 20 x 2 mm pinned at one end, released horizontally, 24
# elements, 10 free-free modes, 2 s (bench/flex/results.md). Run: gimbal simulate bench/flex/steel_strip_pendulum.yaml
format: gimbal-scene/1
name: steel_strip_pendulum
gravity: [0, 0, -9.81]
flexible_bodies:
  - name: strip
    beam:
      nodes: [[0, 0, 0], [1, 0, 0]]
      elements: 24
      section: {rectangle: [0.020, 0.002], up: [0, 0, 1]}
      material: {E: 2.1e11, G: 8.1e10, density: 7850}
    modes: 10
    points: {tip: {node: 24}}
joints:
  - {name: pin, type: revolute, body1: ground, body2: strip, at: [0, 0, 0], axis: [0, 1, 0]}
simulation: {end_time: 2, frame_rate: 100, integrator: adams, tolerance: 1.0e-4}
