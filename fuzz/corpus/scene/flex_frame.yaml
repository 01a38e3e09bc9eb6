format: gimbal-scene/1
name: frame
gravity: [0, 0, -9.81]
flexible_bodies:
  - name: chassis
    beam:
      nodes: [[[0, -0.5, 0], [4, -0.5, 0]], [[0, 0.5, 0], [4, 0.5, 0]], [[1, -0.5, 0], [1, 0.5, 0]]]
      elements: [4, 4, 1]
      section: {box: [0.1, 0.2, 0.008], up: [0, 0, 1]}
      material: {E: 2.1e11, G: 8.1e10, density: 7850}
      timoshenko: true
    modes: 4
    static_correction: true
    geometric_stiffening: false
    points: {front: [4, 0, 0]}
    position: [0, 0, 1]
joints:
  - {name: pin, type: spherical, body1: ground, body2: chassis, at: [0, -0.5, 1]}
simulation: {end_time: 0.02, frame_rate: 100}
