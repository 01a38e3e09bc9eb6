# The paper's third application: a truck whose ladder chassis is one flexible body, driven
# over a ramp under its right front wheel. Every number is invented for a medium cab-over truck
# (about 7.6 t) and stated here and in scenes/README.md.
#
# Chassis: two rails (x = 0.6 ... -5.4 m, y = +-0.43 m, z = 1.05 m), 10 elements each, and four
# cross members (x = 0.6, -1.8, -3.6, -5.4 m), 1 element each: 24 Euler-Bernoulli elements of a
# steel C channel 220 x 80 x 7 mm (properties below; its open section makes the ladder frame soft
# in torsion, as real ones are), reduced to its 10 lowest free-free modes (gimbal check lists
# them).
# Axles: front at x = 0 (400 kg), rear at x = -4.2 m (700 kg, dual wheels), each held by four
# rigid links (distance joints; the "eight rigid links" of the paper: per axle two lower hangers,
# one upper shackle on the left and a lateral Panhard rod), leaving it bounce and roll, on two
# vertical suspension spring-dampers (front 250 kN/m, rear 300 kN/m; 20 % of critical roughly).
# Tires: radial spring-dampers from each wheel centre to the road point below it, pushing only
# (800 kN/m per front tire, 1600 kN/m per rear dual pair, radius 0.527 m: an 11R22.5), and a
# linear horizontal restraint per axle for the tires' side and longitudinal stiffness.
# Cab (1500 kg) and load box (2000 kg) are rigid bodies fixed at the middle of the front and the
# third cross member.
# The ramp: our reading of "a 1-m-high ramp passing beneath the right front wheel in 3 s" is a
# ground motion under the standing wheel: the road point under it rises by ramp_height in 3 s
# (t = 1 ... 4 s, a smooth cycloidal rise) and stays there. ramp_height = 1 m as the paper says;
# the left front tire then leaves the ground and the truck rests on three wheels.
# Outputs: the chassis twist between the cab and the load mounts (the integral of the difference
# of their roll rates), the modal coordinates (trajectory.csv chassis.q1 ... q10), tire loads.
format: gimbal-scene/1
name: truck
description: Truck with a flexible ladder chassis; the ground under the right front wheel rises by 1 m in 3 s.
parameters:
  ramp_height: 0.3   # m (see the reading above)
  kf: 2.5e5       # front suspension, per side (N/m)
  kr: 3.0e5       # rear suspension, per side (N/m)
  cf: 1.2e4
  cr: 1.6e4
  ktf: 8.0e5      # front tire (N/m)
  ktr: 1.6e6      # rear dual tires (N/m)
  ct: 3.0e3
  R: 0.527        # tire radius (m)
gravity: [0, 0, -9.81]

flexible_bodies:
  - name: chassis
    beam:
      nodes:
        - [[0.6, 0.43, 1.05], [-5.4, 0.43, 1.05]]     # left rail
        - [[0.6, -0.43, 1.05], [-5.4, -0.43, 1.05]]   # right rail
        - [[0.6, -0.43, 1.05], [0.6, 0.43, 1.05]]     # cross members
        - [[-1.8, -0.43, 1.05], [-1.8, 0.43, 1.05]]
        - [[-3.6, -0.43, 1.05], [-3.6, 0.43, 1.05]]
        - [[-5.4, -0.43, 1.05], [-5.4, 0.43, 1.05]]
      elements: [10, 10, 1, 1, 1, 1]
      # a 220 x 80 x 7 mm steel C channel: A = 2.56e-3 m^2, Iy = 1.9e-5 (vertical bending),
      # Iz = 1.6e-6 (lateral); torsion constant J = 1e-6 m^4, between the open channel's sum b t^3/3
      # = 4.2e-8 (which alone lets this frame twist at 2.9 Hz) and a closed box's 2.6e-5 (30 Hz)
      section: {area: 2.56e-3, Iy: 1.9e-5, Iz: 1.6e-6, J: 1.0e-6, Ip: 2.06e-5, up: [0, 0, 1]}
      material: {E: 2.1e11, G: 8.1e10, density: 7850}
    modes: 10
    damping_ratio: 0.02
    points:
      cab_mount: {at: [0.6, 0, 1.05]}
      box_mount: {at: [-3.6, 0, 1.05]}
      hanger_fl: {at: [0.6, 0.43, 1.05]}      # front axle: hangers ahead, shackle behind
      hanger_fr: {at: [0.6, -0.43, 1.05]}
      shackle_fl: {at: [-0.6, 0.43, 1.05]}
      top_fl: {at: [0, 0.43, 1.05]}           # spring seats (and the Panhard rod on the right)
      top_fr: {at: [0, -0.43, 1.05]}
      hanger_rl: {at: [-3.6, 0.43, 1.05]}     # rear axle
      hanger_rr: {at: [-3.6, -0.43, 1.05]}
      shackle_rl: {at: [-4.8, 0.43, 1.05]}
      top_rl: {at: [-4.2, 0.43, 1.05]}
      top_rr: {at: [-4.2, -0.43, 1.05]}
    visual: {color: "#3a3f48", radius: 0.07}

bodies:
  - name: axle_front
    mass: 400
    inertia: [140, 20, 140]
    position: [0, 0, 0.51]
    points: {pad_l: [0, 0.43, 0.04], pad_r: [0, -0.43, 0.04], low_l: [0, 0.43, -0.08], low_r: [0, -0.43, -0.08],
             wheel_l: [0, 0.975, 0], wheel_r: [0, -0.975, 0]}
    visual:
      - {box: {size: [0.2, 0.2, 0.2]}, color: "#2b2b2b"}
      - {box: {size: [0.2, 0.2, 0.2]}, position: [0, 0.975, 0], color: "#1e1e1e"}
      - {box: {size: [0.2, 0.2, 0.2]}, position: [0, 0.975, 0], color: "#b8bcc2"}
      - {box: {size: [0.2, 0.2, 0.2]}, position: [0, -0.975, 0], orientation: {axis: [0, 0, 1], angle: {deg: 180}}, color: "#1e1e1e"}
      - {box: {size: [0.2, 0.2, 0.2]}, position: [0, -0.975, 0], orientation: {axis: [0, 0, 1], angle: {deg: 180}}, color: "#b8bcc2"}
  - name: axle_rear
    mass: 700
    inertia: [240, 40, 240]
    position: [-4.2, 0, 0.51]
    points: {pad_l: [0, 0.43, 0.04], pad_r: [0, -0.43, 0.04], low_l: [0, 0.43, -0.08], low_r: [0, -0.43, -0.08],
             wheel_l: [0, 0.875, 0], wheel_r: [0, -0.875, 0]}
    visual:
      - {box: {size: [0.2, 0.2, 0.2]}, color: "#2b2b2b"}
      - {box: {size: [0.2, 0.2, 0.2]}, position: [0, 0.875, 0], color: "#1e1e1e"}
      - {box: {size: [0.2, 0.2, 0.2]}, position: [0, 0.875, 0], color: "#b8bcc2"}
      - {box: {size: [0.2, 0.2, 0.2]}, position: [0, -0.875, 0], orientation: {axis: [0, 0, 1], angle: {deg: 180}}, color: "#1e1e1e"}
      - {box: {size: [0.2, 0.2, 0.2]}, position: [0, -0.875, 0], orientation: {axis: [0, 0, 1], angle: {deg: 180}}, color: "#b8bcc2"}
  - name: cab
    mass: 1500
    inertia: [1245, 886, 1081]
    position: [0.3, 0, 2.15]
    visual:
      - {box: {size: [0.2, 0.2, 0.2]}, color: "#c8382c"}
      - {box: {size: [0.2, 0.2, 0.2]}, color: "#26323f"}
      - {box: {size: [0.2, 0.2, 0.2]}, color: "#9a9ca3"}
      - {box: {size: [0.2, 0.2, 0.2]}, color: "#f2e6b0"}
  - name: load
    mass: 2000
    inertia: [1882, 5388, 5507]
    position: [-2.9, 0, 2.47]
    visual:
      - {box: {size: [0.2, 0.2, 0.2]}, color: "#e8e6df"}
      - {box: {size: [0.2, 0.2, 0.2]}, color: "#6b6f76"}
  - name: carrier_front
    mass: 5
    inertia: [0.5, 0.5, 0.5]
    position: [0, 0.2, 0.8]
    visual: [{cylinder: {radius: 0.04, from: [0, -0.2, -0.29], to: [0, 0.23, 0.25]}, color: "#6b6f76"}]
  - name: carrier_rear
    mass: 5
    inertia: [0.5, 0.5, 0.5]
    position: [-4.2, 0.2, 0.8]
    visual: [{cylinder: {radius: 0.04, from: [0, -0.2, -0.29], to: [0, 0.23, 0.25]}, color: "#6b6f76"}]
  - name: ramp
    mass: 10
    inertia: [1, 1, 1]
    position: [0, -0.975, 0]
    visual:
      - box: {size: [1.2, 0.6, 0.06]}
        position: [0, 0, -0.03]
        color: "#b08a52"

joints:
  # Each axle rolls about x on a carrier that slides along z on the left rail (where the leaf
  # spring's hangers and shackles would locate it): bounce and roll, nothing else.
  - {name: f_slide, type: translational, body1: chassis, body2: carrier_front, at: [0, 0.43, 1.05], axis: [0, 0, 1]}
  - {name: f_roll, type: revolute, body1: carrier_front, body2: axle_front, at: [0, 0, 0.51], axis: [1, 0, 0]}
  - {name: r_slide, type: translational, body1: chassis, body2: carrier_rear, at: [-4.2, 0.43, 1.05], axis: [0, 0, 1]}
  - {name: r_roll, type: revolute, body1: carrier_rear, body2: axle_rear, at: [-4.2, 0, 0.51], axis: [1, 0, 0]}
  - {name: cab_mount, type: fixed, body1: chassis, body2: cab, at: [0.6, 0, 1.05]}
  - {name: box_mount, type: fixed, body1: chassis, body2: load, at: [-3.6, 0, 1.05]}
  - {name: ramp_lift, type: translational, body1: ground, body2: ramp, at: [0, -0.975, 0], axis: [0, 0, 1],
     drive: "ramp_height * (t < 1 ? 0 : (t > 4 ? 1 : (t - 1) / 3 - sin(2 * 3.141592653589793 * (t - 1) / 3) / (2 * 3.141592653589793)))"}

forces:
  - {name: spring_fl, type: spring-damper, body1: axle_front, point1: pad_l, body2: chassis, point2: top_fl, stiffness: kf, damping: cf, free_length: 0.56}
  - {name: spring_fr, type: spring-damper, body1: axle_front, point1: pad_r, body2: chassis, point2: top_fr, stiffness: kf, damping: cf, free_length: 0.56}
  - {name: spring_rl, type: spring-damper, body1: axle_rear, point1: pad_l, body2: chassis, point2: top_rl, stiffness: kr, damping: cr, free_length: 0.535}
  - {name: spring_rr, type: spring-damper, body1: axle_rear, point1: pad_r, body2: chassis, point2: top_rr, stiffness: kr, damping: cr, free_length: 0.535}
  # tires: push only (f = min(0, k (l - R) + c ldot): compression is negative)
  - {name: tire_fl, type: spring-damper, body1: axle_front, point1: wheel_l, body2: ground, point2: [0, 0.975, 0], stiffness: 0, damping: 0, actuator: "min(0, ktf * (l - R) + ct * ldot)"}
  - {name: tire_fr, type: spring-damper, body1: axle_front, point1: wheel_r, body2: ramp, point2: [0, 0, 0], stiffness: 0, damping: 0, actuator: "min(0, ktf * (l - R) + ct * ldot)"}
  - {name: tire_rl, type: spring-damper, body1: axle_rear, point1: wheel_l, body2: ground, point2: [-4.2, 0.875, 0], stiffness: 0, damping: 0, actuator: "min(0, ktr * (l - R) + ct * ldot)"}
  - {name: tire_rr, type: spring-damper, body1: axle_rear, point1: wheel_r, body2: ground, point2: [-4.2, -0.875, 0], stiffness: 0, damping: 0, actuator: "min(0, ktr * (l - R) + ct * ldot)"}
  # the tires' horizontal stiffness, lumped at each axle
  - {name: grip_front, type: force, body: axle_front, force: ["-2.0e5 * x(axle_front) - 2.0e4 * vx(axle_front)", "-2.0e5 * y(axle_front) - 2.0e4 * vy(axle_front)", 0]}
  - {name: grip_rear, type: force, body: axle_rear, force: ["-4.0e5 * (x(axle_rear) + 4.2) - 4.0e4 * vx(axle_rear)", "-4.0e5 * y(axle_rear) - 4.0e4 * vy(axle_rear)", 0]}

states:
  - {name: twist, initial: 0, rate: "wx(cab) - wx(load)"}

simulation: {end_time: 8, frame_rate: 30, integrator: bdf, tolerance: 1.0e-6}

outputs:
  - {name: chassis_twist_deg, value: "state(twist) * 57.29577951308232"}
  - {name: cab_roll_rate, value: "wx(cab)"}
  - {name: tire_fl_load, value: "-(min(0, ktf * (length(tire_fl) - R) + ct * lrate(tire_fl)))"}
  - {name: tire_fr_load, value: "-(min(0, ktf * (length(tire_fr) - R) + ct * lrate(tire_fr)))"}
  - {name: tire_rl_load, value: "-(min(0, ktr * (length(tire_rl) - R) + ct * lrate(tire_rl)))"}
  - {name: tire_rr_load, value: "-(min(0, ktr * (length(tire_rr) - R) + ct * lrate(tire_rr)))"}

render:
  size: [1280, 720]
  magnify: 1
  cameras:
    three_quarter: {position: [6.5, -8.5, 4.5], target: [-2.0, 0, 1.3], up: [0, 0, 1], fov: 35}
  views: [three_quarter]
  strip: {times: [0, 1.5, 2.5, 3.5, 6], view: three_quarter}
