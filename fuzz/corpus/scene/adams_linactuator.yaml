# Adams model "LinActuator_Case01": a plate on a translational joint driven at constant speed, rebuilt.
#
# No .adm dataset of this model is in the source; the model is that of the Chrono validation program
# test_LinActuator, Case 1, confirmed by the result files: a 1 kg plate (inertia 1, 1, 1; body axes
# global, Quat = (1, 0, 0, 0)) at the origin, on a translational joint along global z, moved by a linear
# actuator at 1 m/s (Pos z = t, Vel z = 1), gravity -9.80665 z; the actuator holds the weight
# (RforceA = (0, 0, 9.80665), the force on the plate) and the translational joint carries nothing
# (RforceP = 0).
# Gimbal expresses joint + actuator as one translational joint with `drive: "t"` (the driving constraint
# on the translation along the axis); its reaction on the plate is RforceA + the joint's share (zero).
format: gimbal-scene/1
name: adams-linactuator
description: Adams LinActuator_Case01, a 1 kg plate driven up a translational joint at 1 m/s.
parameters: {speed: 1}
gravity: [0, 0, -9.80665]

bodies:
  - name: plate
    mass: 1
    inertia: [1, 1, 1]
    position: [0, 0, 0]
    velocity: [0, 0, speed]
    visual:
      - box: {size: [0.5, 0.5, 0.05]}
        color: "#3070c0"

joints:
  - {name: actuator, type: translational, body1: ground, body2: plate, at: [0, 0, 0], axis: [0, 0, 1],
     drive: "speed*t"}

simulation: {end_time: 5, frame_rate: 100, integrator: adams, tolerance: 1.0e-9}

outputs:
  - {reaction: actuator}
