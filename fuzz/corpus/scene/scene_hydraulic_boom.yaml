format: gimbal-scene/1
name: hydraulic_boom
description: >
  A hydraulic cylinder lifts a 3 m boom against gravity. The chamber pressure p (an extra ODE
  state, in MPa) follows the oil's compressibility, dp/dt = beta/V (Q - A dl/dt) with
  V = V_dead + A (l - l_min); Q is the flow through a valve from the supply, opening between
  t = 0.2 s and 0.5 s: Q = Cd a(t) sqrt(2/rho) dp/(dp^2 + p_tr^2)^(1/4), dp = p_s - p (the
  turbulent orifice law, made linear below p_tr so it has a finite slope at dp = 0). The
  cylinder pushes with p A. It holds the boom level at t = 0 (p0 is the static pressure there);
  once the valve opens the boom rises until p = p_s, where the cylinder's moment p_s A b h / l
  balances the boom's weight m g Lb / 2 (both scale with cos(angle)): l = 2 p_s A b h / (m g Lb).
parameters:
  m: 200.0          # boom mass (kg), uniform, pivoted at one end
  Lb: 3.0           # boom length (m)
  b: 1.0            # the cylinder's rod eye on the boom, from the pivot (m)
  h: 0.6            # the cylinder's base, below the pivot (m)
  bore: 0.08        # piston diameter (m)
  A: "pi*bore^2/4"  # piston area (m^2)
  l_min: 1.0        # cylinder length fully retracted (m)
  V_dead: 1.0e-4    # dead volume of the chamber and hose (m^3)
  beta: 1.5e9       # effective bulk modulus of the oil (Pa)
  rho: 850.0        # oil density (kg/m^3)
  Cd: 0.7           # valve discharge coefficient
  a_valve: 1.0e-4   # valve opening area, fully open (m^2)
  p_tr: 1.0e4       # laminar transition of the orifice law (Pa)
  p_s: 1.4e6        # supply pressure (Pa)
  c_cyl: 8.0e3      # cylinder friction, viscous (N s/m)
  l0: "sqrt(b^2 + h^2)"                    # cylinder length with the boom level
  p0: "l0*m*9.81*Lb/(2*A*b*h)"             # pressure that holds it level (Pa)
bodies:
  - name: boom
    mass: m
    inertia: ["m*0.1^2/2", "m*Lb^2/12", "m*Lb^2/12"]
    position: ["Lb/2", 0, 0]
    points: {rod_eye: ["b - Lb/2", 0, 0]}
    visual:
      - {box: {size: [3.0, 0.12, 0.12]}, color: "#e0a020"}
ground:
  visual:
    - {box: {size: [0.2, 0.2, 0.9]}, position: [-0.05, 0, -0.45], color: "#707070"}   # the post
    - {sphere: {radius: 0.05}, position: [0, 0, "-h"], color: "#404040"}                # cylinder base
joints:
  - {name: pivot, type: revolute, body1: ground, body2: boom, at: [0, 0, 0], axis: [0, -1, 0]}  # up is positive
forces:
  - name: cylinder
    type: spring-damper
    body1: ground
    point1: [0, 0, "-h"]
    body2: boom
    point2: rod_eye
    stiffness: 0
    damping: c_cyl
    free_length: l0
    actuator: "-1e6*state(p)*A"          # tension positive: the cylinder pushes
states:
  - name: p
    initial: "p0/1e6"
    rate: >-
      beta/(V_dead + A*(length(cylinder) - l_min))
      * (Cd*a_valve*step(t, 0.2, 0, 0.5, 1)*sqrt(2/rho)*(p_s - 1e6*state(p))/((p_s - 1e6*state(p))^2 + p_tr^2)^0.25
         - A*lrate(cylinder)) / 1e6
simulation: {end_time: 15.0, frame_rate: 20, integrator: bdf, tolerance: 1.0e-8}
outputs:
  - {name: boom_angle_deg, value: "angle(pivot)*180/pi"}
  - {name: pressure_MPa, value: "state(p)"}
  - {name: cylinder_length, value: "length(cylinder)"}
render:
  size: [1280, 720]
  views: [side]   # the preset: frames the whole motion
  plots:
    - {name: boom, y: [boom_angle_deg], title: "Boom angle (deg)"}
    - {name: pressure, y: [pressure_MPa], title: "Chamber pressure (MPa); supply 1.4 MPa"}
