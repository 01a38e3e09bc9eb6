format: gimbal-scene/1
name: dc_motor_pi
description: >
  A DC motor with a PI speed controller spins a flywheel on a revolute joint. The armature
  current and the controller's integral of the speed error are extra ODE states; the motor
  torque Kt*i acts on the flywheel, the bearing's viscous friction is a torsional damper.
  Armature:   L di/dt = V - R i - Ke w,   V = Kp (w_ref - w) + Ki z,   dz/dt = w_ref - w.
  Flywheel:   J dw/dt = Kt i - b w.
  Closed loop: a fast electrical pole near -200 1/s and a pair with wn = 7.1 rad/s, zeta = 0.38.
parameters:
  J: 0.01          # flywheel inertia about the shaft (kg m^2)
  b: 1.0e-3        # bearing viscous friction (N m s/rad)
  R: 1.0           # armature resistance (ohm)
  L: 5.0e-3        # armature inductance (H)
  Kt: 0.05         # torque constant (N m/A); also the back-emf constant Ke (V s/rad)
  Kp: 1.0          # proportional gain (V per rad/s)
  Ki: 10.0         # integral gain (V per rad)
  w_ref: 20.0      # speed set point (rad/s), from t = 0
bodies:
  - name: flywheel
    mass: 2.0
    inertia: [0.0055, 0.0055, J]
    visual:
      - cylinder: {radius: 0.1, length: 0.03}
      - {box: {size: [0.18, 0.02, 0.032]}, color: "#d04020"}   # shows the rotation
joints:
  - {name: shaft, type: revolute, body1: ground, body2: flywheel, at: [0, 0, 0], axis: [0, 0, 1]}
forces:
  - {name: motor, type: torque, body: flywheel, frame: global, torque: [0, 0, "Kt*state(current)"]}
  - {name: bearing, type: torsional-spring-damper, joint: shaft, stiffness: 0, damping: b}
states:
  - name: current
    initial: 0
    rate: "(Kp*(w_ref - rate(shaft)) + Ki*state(error_integral) - R*state(current) - Kt*rate(shaft))/L"
  - {name: error_integral, initial: 0, rate: "w_ref - rate(shaft)"}
simulation: {end_time: 2.0, frame_rate: 100, integrator: bdf, tolerance: 1.0e-9}
outputs:
  - {name: speed, value: "rate(shaft)"}
  - {name: voltage, value: "Kp*(w_ref - rate(shaft)) + Ki*state(error_integral)"}
  - {name: current, value: "state(current)"}
render:
  size: [1280, 720]
  cameras:
    oblique: {position: [0, -0.35, 0.45], target: [0, 0, 0], up: [0, 0, 1], fov: 40}
  views: [oblique]
  plots:
    - {name: speed, y: [speed], title: "Flywheel speed (rad/s), set point 20 rad/s"}
    - {name: armature, y: [voltage, current], title: "Armature voltage (V) and current (A)"}
