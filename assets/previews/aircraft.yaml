format: gimbal-scene/1
name: preview_aircraft
description: >
  The aircraft assets assembled at their static positions (gear at static extension, tires
  unloaded), every body welded to the ground: a picture of the meshes, not a simulation.
  Positions come from assets/meshes/manifest.json (points of aircraft_airframe, axle points of
  the pistons); assets/README.md explains them.
gravity: [0, 0, -9.81]
bodies:
  - name: aircraft                       # CM 1.00 m above the ground, body axes = global axes
    mass: 975
    inertia: [1285, 1825, 2667]
    position: [0, 0, 1.0]
    visual:
      - {mesh: {file: ../meshes/aircraft_airframe.obj}, color: "#ecebe6"}
      - {mesh: {file: ../meshes/aircraft_glass.obj}, color: "#27384d"}
      - {mesh: {file: ../meshes/aircraft_trim.obj}, color: "#b0221b"}
      - {mesh: {file: ../meshes/aircraft_propeller.obj}, color: "#2a2a2a"}
      - {mesh: {file: ../meshes/gear_cylinder_main.obj}, position: [-0.551, 1.395, -0.13], color: "#9a9ca3"}
      - {mesh: {file: ../meshes/gear_cylinder_main.obj}, position: [-0.551, -1.395, -0.13], color: "#9a9ca3"}
      - {mesh: {file: ../meshes/gear_cylinder_nose.obj}, position: [1.448, 0, -0.22], color: "#9a9ca3"}
  - name: piston_left                    # axle point (0.0044, 0.11, -0.0884) at the left main axle
    mass: 8
    inertia: [0.1, 0.1, 0.02]
    position: [-0.5554, 1.415, 0.3109]
    visual: [{mesh: {file: ../meshes/gear_piston_main.obj}, color: "#d0d3d8"}]
  - name: piston_right                   # the same piston turned 180 deg about z: stub axle outboard
    mass: 8
    inertia: [0.1, 0.1, 0.02]
    position: [-0.5466, -1.415, 0.3109]
    orientation: {axis: [0, 0, 1], angle: {deg: 180}}
    visual: [{mesh: {file: ../meshes/gear_piston_main.obj}, color: "#d0d3d8"}]
  - name: piston_nose                    # axle point (0, 0, -0.2312)
    mass: 6
    inertia: [0.1, 0.1, 0.02]
    position: [1.448, 0, 0.4092]
    visual: [{mesh: {file: ../meshes/gear_piston_nose.obj}, color: "#d0d3d8"}]
  - name: wheel_left
    mass: 12
    inertia: [0.15, 0.25, 0.15]
    position: [-0.551, 1.525, 0.2225]
    visual:
      - {mesh: {file: ../meshes/aircraft_wheel_tire.obj}, color: "#1e1e1e"}
      - {mesh: {file: ../meshes/aircraft_wheel_hub.obj}, color: "#c8c8c8"}
  - name: wheel_right                    # outer face to -y
    mass: 12
    inertia: [0.15, 0.25, 0.15]
    position: [-0.551, -1.525, 0.2225]
    orientation: {axis: [0, 0, 1], angle: {deg: 180}}
    visual:
      - {mesh: {file: ../meshes/aircraft_wheel_tire.obj}, color: "#1e1e1e"}
      - {mesh: {file: ../meshes/aircraft_wheel_hub.obj}, color: "#c8c8c8"}
  - name: wheel_nose                     # the 5.00-5 nose tire: the main wheel scaled by 0.8
    mass: 6
    inertia: [0.05, 0.08, 0.05]
    position: [1.448, 0, 0.178]
    visual:
      - {mesh: {file: ../meshes/aircraft_wheel_tire.obj, scale: 0.8}, color: "#1e1e1e"}
      - {mesh: {file: ../meshes/aircraft_wheel_hub.obj, scale: 0.8}, color: "#c8c8c8"}
joints:
  - {name: w_aircraft, type: fixed, body1: ground, body2: aircraft, at: [0, 0, 1.0]}
  - {name: w_piston_left, type: fixed, body1: ground, body2: piston_left, at: [-0.5554, 1.415, 0.3109]}
  - {name: w_piston_right, type: fixed, body1: ground, body2: piston_right, at: [-0.5466, -1.415, 0.3109]}
  - {name: w_piston_nose, type: fixed, body1: ground, body2: piston_nose, at: [1.448, 0, 0.4092]}
  - {name: w_wheel_left, type: fixed, body1: ground, body2: wheel_left, at: [-0.551, 1.525, 0.2225]}
  - {name: w_wheel_right, type: fixed, body1: ground, body2: wheel_right, at: [-0.551, -1.525, 0.2225]}
  - {name: w_wheel_nose, type: fixed, body1: ground, body2: wheel_nose, at: [1.448, 0, 0.178]}
simulation: {end_time: 0.1, frame_rate: 10}
render:
  size: [1280, 720]
