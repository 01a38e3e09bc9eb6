format: gimbal-scene/1
name: aircraft
description: >
  A small single-engine aircraft of the PA-28-161 / Cessna 172 class rolls along a runway at a
  constant 15 m/s and its left main wheel crosses an obstacle: a bump (H_b > 0) or a pothole
  (H_b < 0) of diameter D_b (Nikravesh, Chung and Benedict 1984, Figs. 9 and 10). The fuselage
  and wings are one rigid body. Each of the three oleo struts is a piston on a translational joint
  with a spring-damper, and each wheel turns on a revolute joint on its piston. Each tire is a
  `tire` element on the runway road: the wheel's disc meets the runway and the bump where it
  really touches, with the capped radial damping, Fiala slip forces and rolling resistance.
  A PI speed controller sets the thrust. Output: the reaction of the left main axle, that
  is, the load of the gear whose wheel crosses the obstacle. Degrees of freedom:
  7 bodies x 6 - 3 translational x 5 - 3 revolute x 5 = 12.
# Sources of the numbers: see scenes/README.md ("Aircraft"). "invented" marks a plausible value
# with no source.
parameters:
  # obstacle (method.md 8.2: z = H/2 (1 - cos(2 pi xi / D)) over its diameter), under the left main wheel
  H_b: 0.08            # height (m); negative for a pothole of that depth
  D_b: 1.00            # diameter along the runway (m)
  W_b: 0.60            # width across the runway (m): a strip under the left main wheel's track only
  x_b: 30.0            # centre on the runway (m): the left main wheel reaches it at (x_b + 0.551)/v_ref = 2.04 s
  y_b: 1.525           # the left main wheel's track
  v_ref: 15.0          # taxi / early take-off roll speed (m/s), invented
  fps: 60              # frames per second written (and rendered): the video plays at 30 fps, half speed
  g: 9.81
  # mass: PA-28-161 maximum gross weight 2325 lb = 1055 kg, less the gear below (52 kg)
  m_gear: "2*8 + 6 + 2*12 + 6"
  m_air: "1055 - m_gear"
  # inertia: the Cessna 172's (Roskam, Airplane Flight Dynamics, App. B: 1285, 1825, 2667 kg m^2
  # at 1202 kg), scaled by mass to 1003 kg. The same class and size.
  J_scale: "m_air/1202"
  # geometry: assets/meshes/manifest.json (aircraft_airframe points). Body axes x forward, y left, z up, origin at the CG.
  x_main: -0.551       # main axles behind the CG (wheelbase 2.0 m, CG 0.244 m aft of the wing LE)
  x_nose: 1.448
  y_main: 1.525        # half of the 3.05 m track
  R_main: 0.2225       # 6.00-6 tire, unloaded radius
  R_nose: 0.178        # 5.00-5 tire
  # static strut loads from the airframe's weight, by moments about the axles
  F_main: "m_air*g*x_nose/(x_nose - x_main)/2"     # 3.56 kN per main strut
  F_nose: "m_air*g*(-x_main)/(x_nose - x_main)"    # 2.71 kN
  # oleo struts: linear spring and damper plus a stiff top-out stop, invented
  # (a main-gear bounce near 1.8 Hz with about 0.4 of critical damping)
  k_main: 5.0e4        # N/m
  c_main: 3500.0       # N s/m
  k_nose: 4.0e4
  c_nose: 2700.0
  ext: 0.06            # travel left to full extension at the static position (m)
  k_stop: 1.0e6        # top-out stop (N/m)
  # tires: radial stiffness about 2e5 N/m for a 6.00-6 at its rated load (about 20 mm
  # deflection at 3.8 kN), invented within that range; damping small
  k_tmain: 2.0e5
  c_tmain: 300.0
  k_tnose: 1.5e5
  c_tnose: 200.0
  # slip forces (Fiala): longitudinal and cornering stiffness, friction coefficient, rolling resistance
  C_xmain: 2.0e4       # N per unit slip ratio, invented (about 5 x the static load)
  C_ymain: 1.5e4       # cornering stiffness N/rad, invented (about 4 x the static load)
  C_xnose: 1.5e4
  C_ynose: 1.0e4
  mu_t: 0.8            # tire-runway friction, dry concrete, invented within the usual 0.7-0.8
  c_rr: 0.02           # rolling resistance on concrete (the usual take-off estimate; Raymer, Aircraft Design, 0.02-0.03)
  w_main: 0.152        # 6.00-6 section width (m)
  w_nose: 0.127        # 5.00-5
  # initial sink: the tires at their static deflection, about 19 mm each
  sink: "(F_main + (8 + 12)*g)/k_tmain"
  z_cg: "1.0 - sink"   # 1.00 m above the ground with the gear at static extension (manifest ground_static)
  # speed controller: thrust along body x at the propeller hub, T = T0 + Kp e + Ki int(e), e = v_ref - vx
  CdS: 0.5             # drag area (m^2): C172 CD0 0.031 x 16.2 m^2
  T0: "0.5*1.225*CdS*v_ref^2 + c_rr*1055*g"     # the drag and the rolling resistance at v_ref
  Kp: 2000.0           # N/(m/s): a speed time constant of m/Kp = 0.5 s
  Ki: 1000.0           # N/m
  T_max: 2500.0        # static thrust of a 160 hp engine with a 74 in propeller (N), approximate

roads:
  # The runway, flat at z = 0, with the obstacle under the left main wheel's track: the 1 - cos
  # bump (docs/scene_format.md, "Roads"), H_b < 0 a dip of that depth. Drawn 23 m wide (a
  # typical general-aviation runway) over the part the run covers.
  - name: runway
    profile: flat
    along: [-15, 70]
    across: [-11.5, 11.5]
    obstacles:
      - {type: bump, at: "x_b - D_b/2", height: H_b, diameter: D_b, lateral: ["y_b - W_b/2", "y_b + W_b/2"]}

bodies:
  - name: aircraft                       # fuselage, wings, tail, engine: one rigid body; body axes = global at t = 0
    mass: m_air
    inertia: ["1285*J_scale", "1825*J_scale", "2667*J_scale"]
    position: [0, 0, z_cg]
    velocity: [v_ref, 0, 0]
    points:
      prop_hub: [1.724, 0, 0.15]
      oleo_top_left: [-0.5554, 1.415, -0.13]     # above each piston's CM, on the strut axis
      oleo_top_right: [-0.5466, -1.415, -0.13]
      oleo_top_nose: [1.448, 0, -0.22]
    visual:
      - {mesh: {file: ../assets/meshes/aircraft_airframe.obj}, color: "#ecebe6"}
      - {mesh: {file: ../assets/meshes/aircraft_glass.obj}, color: "#27384d"}
      - {mesh: {file: ../assets/meshes/aircraft_trim.obj}, color: "#b0221b"}
      - {mesh: {file: ../assets/meshes/aircraft_propeller.obj}, color: "#2a2a2a"}
      - {mesh: {file: ../assets/meshes/gear_cylinder_main.obj}, position: [-0.551, 1.395, -0.13], color: "#9a9ca3"}
      - {mesh: {file: ../assets/meshes/gear_cylinder_main.obj}, position: [-0.551, -1.395, -0.13], color: "#9a9ca3"}
      - {mesh: {file: ../assets/meshes/gear_cylinder_nose.obj}, position: [1.448, 0, -0.22], color: "#9a9ca3"}
  - name: piston_left                    # the sliding lower leg; its axle point (0.0044, 0.11, -0.0884) is the wheel centre
    mass: 8
    inertia: [0.1, 0.1, 0.02]
    position: [-0.5554, 1.415, "z_cg - 0.6891"]
    velocity: [v_ref, 0, 0]
    visual: [{mesh: {file: ../assets/meshes/gear_piston_main.obj}, color: "#d0d3d8"}]
  - name: piston_right                   # the same leg turned 180 deg about z: stub axle outboard
    mass: 8
    inertia: [0.1, 0.1, 0.02]
    position: [-0.5466, -1.415, "z_cg - 0.6891"]
    orientation: {axis: [0, 0, 1], angle: {deg: 180}}
    velocity: [v_ref, 0, 0]
    visual: [{mesh: {file: ../assets/meshes/gear_piston_main.obj}, color: "#d0d3d8"}]
  - name: piston_nose                    # fork; axle point (0, 0, -0.2312)
    mass: 6
    inertia: [0.1, 0.1, 0.02]
    position: [1.448, 0, "z_cg - 0.5908"]
    velocity: [v_ref, 0, 0]
    visual: [{mesh: {file: ../assets/meshes/gear_piston_nose.obj}, color: "#d0d3d8"}]
  - name: wheel_left                     # 6.00-6 wheel and tire, 12 kg (invented; rim inertia estimate)
    mass: 12
    inertia: [0.15, 0.25, 0.15]
    position: ["x_main", "y_main", "z_cg - 0.7775"]
    velocity: [v_ref, 0, 0]
    angular_velocity: [0, "v_ref/R_main", 0]
    visual:
      - {mesh: {file: ../assets/meshes/aircraft_wheel_tire.obj}, color: "#1e1e1e"}
      - {mesh: {file: ../assets/meshes/aircraft_wheel_hub.obj}, color: "#c8c8c8"}
  - name: wheel_right                    # outer face to -y
    mass: 12
    inertia: [0.15, 0.25, 0.15]
    position: ["x_main", "-y_main", "z_cg - 0.7775"]
    orientation: {axis: [0, 0, 1], angle: {deg: 180}}
    velocity: [v_ref, 0, 0]
    angular_velocity: [0, "v_ref/R_main", 0]
    visual:
      - {mesh: {file: ../assets/meshes/aircraft_wheel_tire.obj}, color: "#1e1e1e"}
      - {mesh: {file: ../assets/meshes/aircraft_wheel_hub.obj}, color: "#c8c8c8"}
  - name: wheel_nose                     # 5.00-5: the main wheel's mesh scaled by 0.8, 6 kg
    mass: 6
    inertia: [0.05, 0.08, 0.05]
    position: ["x_nose", 0, "z_cg - 0.822"]
    velocity: [v_ref, 0, 0]
    angular_velocity: [0, "v_ref/R_nose", 0]
    visual:
      - {mesh: {file: ../assets/meshes/aircraft_wheel_tire.obj, scale: 0.8}, color: "#1e1e1e"}
      - {mesh: {file: ../assets/meshes/aircraft_wheel_hub.obj, scale: 0.8}, color: "#c8c8c8"}

ground:
  # The runway is the road above (drawn by the renderer with its bump); centreline dashes every 10 m.
  visual:
    - {plane: {size: [3, 0.3]}, position: [-10, 0, 0.002], color: "#f4f4f0"}
    - {plane: {size: [3, 0.3]}, position: [0, 0, 0.002], color: "#f4f4f0"}
    - {plane: {size: [3, 0.3]}, position: [10, 0, 0.002], color: "#f4f4f0"}
    - {plane: {size: [3, 0.3]}, position: [20, 0, 0.002], color: "#f4f4f0"}
    - {plane: {size: [3, 0.3]}, position: [30, 0, 0.002], color: "#f4f4f0"}
    - {plane: {size: [3, 0.3]}, position: [40, 0, 0.002], color: "#f4f4f0"}
    - {plane: {size: [3, 0.3]}, position: [50, 0, 0.002], color: "#f4f4f0"}
    - {plane: {size: [3, 0.3]}, position: [60, 0, 0.002], color: "#f4f4f0"}
    - {plane: {size: [3, 0.3]}, position: [70, 0, 0.002], color: "#f4f4f0"}
    - {plane: {size: [3, 0.3]}, position: [80, 0, 0.002], color: "#f4f4f0"}
    - {plane: {size: [3, 0.3]}, position: [90, 0, 0.002], color: "#f4f4f0"}

joints:
  - {name: strut_left, type: translational, body1: aircraft, body2: piston_left, at: [-0.5554, 1.415, "z_cg - 0.6891"], axis: [0, 0, 1]}
  - {name: strut_right, type: translational, body1: aircraft, body2: piston_right, at: [-0.5466, -1.415, "z_cg - 0.6891"], axis: [0, 0, 1]}
  - {name: strut_nose, type: translational, body1: aircraft, body2: piston_nose, at: [1.448, 0, "z_cg - 0.5908"], axis: [0, 0, 1]}
  - {name: axle_left, type: revolute, body1: piston_left, body2: wheel_left, at: ["x_main", "y_main", "z_cg - 0.7775"], axis: [0, 1, 0]}
  - {name: axle_right, type: revolute, body1: piston_right, body2: wheel_right, at: ["x_main", "-y_main", "z_cg - 0.7775"], axis: [0, 1, 0]}
  - {name: axle_nose, type: revolute, body1: piston_nose, body2: wheel_nose, at: ["x_nose", 0, "z_cg - 0.822"], axis: [0, 1, 0]}

states:
  - {name: speed_int, initial: 0, rate: "v_ref - vx(aircraft)"}

forces:
  # Oleo struts: compression pushes (tension is positive): at the static position the spring
  # carries the static load, F = k (l0 - l) with l0 = l_static + F_static / k. A stiff stop at
  # full extension.
  - {name: oleo_left, type: spring-damper, body1: aircraft, point1: oleo_top_left, body2: piston_left, point2: [0, 0, 0],
     stiffness: k_main, damping: c_main, free_length: "0.5591 + F_main/k_main",
     actuator: "l > 0.5591 + ext ? k_stop*(l - 0.5591 - ext) : 0", visual: {radius: 0.03, turns: 6, color: "#c0a030"}}
  - {name: oleo_right, type: spring-damper, body1: aircraft, point1: oleo_top_right, body2: piston_right, point2: [0, 0, 0],
     stiffness: k_main, damping: c_main, free_length: "0.5591 + F_main/k_main",
     actuator: "l > 0.5591 + ext ? k_stop*(l - 0.5591 - ext) : 0", visual: {radius: 0.03, turns: 6, color: "#c0a030"}}
  - {name: oleo_nose, type: spring-damper, body1: aircraft, point1: oleo_top_nose, body2: piston_nose, point2: [0, 0, 0],
     stiffness: k_nose, damping: c_nose, free_length: "0.3708 + F_nose/k_nose",
     actuator: "l > 0.3708 + ext ? k_stop*(l - 0.3708 - ext) : 0", visual: {radius: 0.025, turns: 5, color: "#c0a030"}}
  # Thrust from the PI speed controller, along body x at the propeller hub, within 0..T_max.
  - name: thrust
    type: force
    body: aircraft
    point: prop_hub
    frame: body
    force: ["max(0, min(T_max, T0 + Kp*(v_ref - vx(aircraft)) + Ki*state(speed_int)))", 0, 0]
  - name: drag
    type: force
    body: aircraft
    frame: global
    force: ["-0.5*1.225*CdS*vx(aircraft)*abs(vx(aircraft))", 0, 0]
  # Tires: the wheel's disc on the runway (docs/scene_format.md, "Tires"): radial force along the
  # contact normal with the capped damping form, Fiala slip forces and aligning moment, rolling
  # resistance about the axle. The axis is the wheel's y (the right wheel is turned 180 deg about z).
  - {name: tire_left, type: tire, wheel: wheel_left, axis: [0, 1, 0], radius: R_main, width: w_main, road: runway,
     radial: {stiffness: k_tmain, damping: c_tmain}, slip: {mu: mu_t, cs: C_xmain, calpha: C_ymain},
     rolling_resistance: c_rr}
  - {name: tire_right, type: tire, wheel: wheel_right, axis: [0, 1, 0], radius: R_main, width: w_main, road: runway,
     radial: {stiffness: k_tmain, damping: c_tmain}, slip: {mu: mu_t, cs: C_xmain, calpha: C_ymain},
     rolling_resistance: c_rr}
  - {name: tire_nose, type: tire, wheel: wheel_nose, axis: [0, 1, 0], radius: R_nose, width: w_nose, road: runway,
     radial: {stiffness: k_tnose, damping: c_tnose}, slip: {mu: mu_t, cs: C_xnose, calpha: C_ynose},
     rolling_resistance: c_rr}

simulation: {end_time: 3.5, frame_rate: fps, integrator: bdf, tolerance: 1.0e-6, max_step: 0.002}

outputs:
  - {reaction: axle_left}
  - {name: gear_load_left, value: "sqrt(fx(axle_left)^2 + fy(axle_left)^2 + fz(axle_left)^2)"}
  - {name: gear_load_right, value: "sqrt(fx(axle_right)^2 + fy(axle_right)^2 + fz(axle_right)^2)"}
  - {name: gear_load_nose, value: "sqrt(fx(axle_nose)^2 + fy(axle_nose)^2 + fz(axle_nose)^2)"}
  - {name: static_main, value: "F_main + 8*g"}
  - {name: Fz_tire_left, value: "normal_force(tire_left)"}
  - {name: Fz_tire_right, value: "normal_force(tire_right)"}
  - {name: Fz_tire_nose, value: "normal_force(tire_nose)"}
  - {name: contact_x_left, value: "in_contact(tire_left)*(contact_x(tire_left) - x(wheel_left))"}   # the contact point ahead of the axle (m; 0 off the runway)
  - {name: stroke_left, value: "disp(strut_left)"}
  - {name: stroke_nose, value: "disp(strut_nose)"}
  - {name: speed, value: "vx(aircraft)"}
  - {name: thrust, value: "max(0, min(T_max, T0 + Kp*(v_ref - vx(aircraft)) + Ki*state(speed_int)))"}
  - {name: roll_rate, value: "wx(aircraft)"}
  - {name: pitch_rate, value: "wy(aircraft)"}

render:
  size: [1280, 720]
  cameras:
    # Side and front follow the aircraft and look at its CG. The side view is from the left, the
    # side of the wheel that crosses the obstacle; the CG is 1.8 m ahead of mid-fuselage, so the
    # camera stands far enough back (24 m) for the tail to stay in the panel.
    side_chase: {follow: aircraft, offset: [0, 24, 0.1], fov: 30}
    front_chase: {follow: aircraft, offset: [25, 0, 0.4], fov: 30}
    # the strip's camera: the left main gear close up, following its piston, from ahead and to the left
    gear: {follow: piston_left, offset: [2.2, 6.5, 0.1], fov: 30}
  views: [side_chase, front_chase]
  strip: {times: [1.95, 2.02, 2.05, 2.08, 2.2], view: gear}
  plots:
    - {name: gear_load, y: [gear_load_left, static_main], title: "Left main gear load (axle reaction magnitude, N) and its static value"}
    - {name: tire_loads, y: [Fz_tire_left, Fz_tire_right, Fz_tire_nose], title: "Tire normal forces (N)"}
    - {name: strokes, y: [stroke_left, stroke_nose], title: "Strut displacement from static (m, + compresses)"}
    - {name: speed, y: [speed], title: "Ground speed (m/s)"}
