format: gimbal-scene/1
name: cantilever
gravity: [0, 0, 0]
flexible_bodies:
  - name: beam
    beam:
      nodes: [[0, 0, 0], [2, 0, 0]]
      elements: 6
      section: {circle: 0.05}
      material: {E: 2.1e11, G: 8.1e10, density: 7850}
    modes: 3
    craig_bampton: true
    damping_ratio: 0.02
    points: {tip: {node: 6}}
joints:
  - {name: root, type: fixed, body1: ground, body2: beam, at: [0, 0, 0]}
forces:
  - {name: load, type: force, body: beam, point: tip, force: [0, 0, -100]}
simulation: {end_time: 0.01, frame_rate: 2000, integrator: adams, tolerance: 1.0e-9}
