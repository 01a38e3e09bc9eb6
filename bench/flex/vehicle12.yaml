# Issue 14's "12-body vehicle-like model with one flexible body" (bench/flex/results.md): a 6 m
# steel box-section chassis (24 elements, 10 free-free modes) on a front and a rear axle (each on
# a vertical translational joint at a chassis node, two vertical spring-dampers), steered front
# knuckles (driven), four wheels on revolute joints standing on vertical tire springs on the ground
# (one shaken) and held horizontally by long springs at the axles, a cab hinged at the front of the chassis on a spring, an engine and a cargo box
# welded to chassis nodes. 11 rigid bodies + 1 flexible. Released from the unloaded spring lengths,
# it settles and rocks for 3 s.
# Run: gimbal simulate bench/flex/vehicle12.yaml -o RUN [--set tol=1e-7]
format: gimbal-scene/1
name: vehicle12
gravity: [0, 0, -9.81]
parameters: {tol: 1.0e-4}
flexible_bodies:
  - name: chassis
    beam:
      nodes: [[0, 0, 1], [6, 0, 1]]
      elements: 24
      section: {box: [0.08, 0.20, 0.006], up: [0, 0, 1]}
      material: {E: 2.1e11, G: 8.1e10, density: 7850}
    modes: 10
    damping_ratio: 0.02
bodies:
  - {name: front_axle, mass: 80, inertia: [25, 0.5, 25], position: [1, 0, 0.5]}
  - {name: rear_axle, mass: 80, inertia: [25, 0.5, 25], position: [4.5, 0, 0.5]}
  - {name: knuckle_l, mass: 10, inertia: [0.1, 0.1, 0.1], position: [1, 0.9, 0.5]}
  - {name: knuckle_r, mass: 10, inertia: [0.1, 0.1, 0.1], position: [1, -0.9, 0.5]}
  - {name: wheel_fl, mass: 40, inertia: [1.2, 2.0, 1.2], position: [1, 0.9, 0.5]}
  - {name: wheel_fr, mass: 40, inertia: [1.2, 2.0, 1.2], position: [1, -0.9, 0.5]}
  - {name: wheel_rl, mass: 40, inertia: [1.2, 2.0, 1.2], position: [4.5, 0.9, 0.5]}
  - {name: wheel_rr, mass: 40, inertia: [1.2, 2.0, 1.2], position: [4.5, -0.9, 0.5]}
  - {name: cab, mass: 300, inertia: [120, 100, 110], position: [0.6, 0, 1.8]}
  - {name: engine, mass: 200, inertia: [15, 20, 20], position: [1.25, 0, 1.3]}
  - {name: cargo, mass: 500, inertia: [200, 400, 400], position: [4, 0, 1.6]}
joints:
  - {name: front_guide, type: translational, body1: chassis, body2: front_axle, at: [1, 0, 1], axis: [0, 0, 1]}
  - {name: rear_guide, type: translational, body1: chassis, body2: rear_axle, at: [4.5, 0, 1], axis: [0, 0, 1]}
  - {name: steer_l, type: revolute, body1: front_axle, body2: knuckle_l, at: [1, 0.9, 0.5], axis: [0, 0, 1], drive: "0.05 * sin(2 * t)"}
  - {name: steer_r, type: revolute, body1: front_axle, body2: knuckle_r, at: [1, -0.9, 0.5], axis: [0, 0, 1], drive: "0.05 * sin(2 * t)"}
  - {name: hub_fl, type: revolute, body1: knuckle_l, body2: wheel_fl, at: [1, 0.9, 0.5], axis: [0, 1, 0]}
  - {name: hub_fr, type: revolute, body1: knuckle_r, body2: wheel_fr, at: [1, -0.9, 0.5], axis: [0, 1, 0]}
  - {name: hub_rl, type: revolute, body1: rear_axle, body2: wheel_rl, at: [4.5, 0.9, 0.5], axis: [0, 1, 0]}
  - {name: hub_rr, type: revolute, body1: rear_axle, body2: wheel_rr, at: [4.5, -0.9, 0.5], axis: [0, 1, 0]}
  - {name: cab_hinge, type: revolute, body1: chassis, body2: cab, at: [0, 0, 1], axis: [0, 1, 0]}
  - {name: engine_mount, type: fixed, body1: chassis, body2: engine, at: [1.25, 0, 1]}
  - {name: cargo_mount, type: fixed, body1: chassis, body2: cargo, at: [4, 0, 1]}
forces:
  - {name: spring_f1, type: spring-damper, body1: chassis, point1: [-2.25, 0, 0], body2: front_axle, point2: [-0.25, 0, 0], stiffness: 150000, damping: 6000}
  - {name: spring_f2, type: spring-damper, body1: chassis, point1: [-1.75, 0, 0], body2: front_axle, point2: [0.25, 0, 0], stiffness: 150000, damping: 6000}
  - {name: spring_r1, type: spring-damper, body1: chassis, point1: [1.25, 0, 0], body2: rear_axle, point2: [-0.25, 0, 0], stiffness: 200000, damping: 8000}
  - {name: spring_r2, type: spring-damper, body1: chassis, point1: [1.75, 0, 0], body2: rear_axle, point2: [0.25, 0, 0], stiffness: 200000, damping: 8000}
  - {name: cab_spring, type: spring-damper, body1: chassis, point1: [-1.5, 0, 0], body2: cab, point2: [0.9, 0, -0.3], stiffness: 20000, damping: 1500}
  - {name: tire_fl, type: spring-damper, body1: ground, point1: [1, 0.9, 0], body2: wheel_fl, point2: [0, 0, 0], stiffness: 300000, damping: 2000, actuator: "3000 * sin(12 * t)"}
  - {name: tire_fr, type: spring-damper, body1: ground, point1: [1, -0.9, 0], body2: wheel_fr, point2: [0, 0, 0], stiffness: 300000, damping: 2000}
  - {name: tire_rl, type: spring-damper, body1: ground, point1: [4.5, 0.9, 0], body2: wheel_rl, point2: [0, 0, 0], stiffness: 300000, damping: 2000}
  - {name: tire_rr, type: spring-damper, body1: ground, point1: [4.5, -0.9, 0], body2: wheel_rr, point2: [0, 0, 0], stiffness: 300000, damping: 2000}
  # the tires' horizontal stiffness (vertical springs alone are laterally unstable under load)
  - {name: grip_fx, type: spring-damper, body1: ground, point1: [-1, 0, 0.5], body2: front_axle, point2: [0, 0, 0], stiffness: 200000, damping: 4000}
  - {name: grip_fy, type: spring-damper, body1: ground, point1: [1, -2, 0.5], body2: front_axle, point2: [0, 0, 0], stiffness: 200000, damping: 4000}
  - {name: grip_rx, type: spring-damper, body1: ground, point1: [6.5, 0, 0.5], body2: rear_axle, point2: [0, 0, 0], stiffness: 200000, damping: 4000}
  - {name: grip_ry, type: spring-damper, body1: ground, point1: [4.5, -2, 0.5], body2: rear_axle, point2: [0, 0, 0], stiffness: 200000, damping: 4000}
simulation: {end_time: 3, frame_rate: 100, integrator: adams, tolerance: tol}
