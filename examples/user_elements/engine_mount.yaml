format: gimbal-scene/1
# A 40 kg engine block on a vertical guide, carried by a hardening rubber mount and lifted by an
# actuator with first-order lag, both elements of the example library of C++ user elements
# (examples/user_elements/example_elements.cc, docs/user_elements.md). Run it with the library
# on the plug-in path:
#   GIMBAL_PLUGIN_PATH=build/examples/user_elements gimbal simulate examples/user_elements/engine_mount.yaml -o runs/mount
# The block drops onto the mount and settles where k x + k3 x³ = −m g (x = ℓ − ℓ₀ < 0), then the
# actuator's command of 200 N at t = 1 s lifts it to where k x + k3 x³ = −(m g − 200 N).
name: engine-mount
parameters:
  mass: 40
gravity: [0, 0, -9.81]
bodies:
  - {name: engine, mass: mass, inertia: [1.2, 1.5, 0.9], position: [0, 0, 0.3],
     visual: [{box: {size: [0.5, 0.4, 0.3]}, color: "#8a8f99"}]}
joints:
  - {name: guide, type: translational, body1: ground, body2: engine, at: [0, 0, 0.3], axis: [0, 0, 1]}
forces:
  - {name: mount, type: user, element: hardening_spring, library: libgimbal_example_elements.so,
     parameters: {body1: ground, point1: [0, 0, 0], body2: engine, point2: [0, 0, -0.15],
                  stiffness: 2.0e4, cubic: 2.0e7, damping: 800}}
  - {name: lift, type: user, element: lag_actuator, library: libgimbal_example_elements.so,
     parameters: {body: engine, direction: [0, 0, 1], command: "200 * (t >= 1)", tau: 0.2}}
outputs:
  - {name: deflection, value: "z(engine) - 0.3"}
  - {name: lift_force, value: "state(lift.force)"}
simulation: {end_time: 3, frame_rate: 50, tolerance: 1.0e-8}
