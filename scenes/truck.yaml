# The paper's third application ([P84], Fig. 11-12): a truck whose ladder chassis is one flexible
# body, joined to a rigid front and rear axle by eight rigid links, on four suspension springs and
# elastic tires; the ground under its right front wheel rises. Every number is invented for a
# medium cab-over truck (4.9 t as modelled) and stated here and in scenes/README.md.
#
# Chassis: two rails (x = 0.6 ... -5.4 m, y = +-0.43 m, z = 1.05 m), 10 elements each, and four
# cross members (x = 0.6, -1.8, -3.6, -5.4 m), 1 element each: 24 Euler-Bernoulli elements of a
# steel C channel 220 x 80 x 7 mm (properties below; its open section makes the ladder frame soft
# in torsion, as real ones are), reduced to its 10 lowest free-free modes (gimbal check lists
# them: 13.8, 23.8, 34.2 ... 93.8 Hz).
# Axles: front at x = 0 (400 kg), rear at x = -4.2 m (700 kg, dual wheels). Each is held by four
# massless rigid links (distance joints), one at each eye of its two leaf springs: the spring
# hangers (left, right) run from a rail pin 0.6 m away (behind the front axle, ahead of the rear
# one) down to the spring's eye on the axle; the shackles run from the rail pins above the axle
# down to one pin on the axle centre line 0.4 m forward (front) or back (rear), so that in side
# view each hanger and shackle are nearly parallel (the axle swings up and down without winding
# up) and in plan view the two shackles make a V that holds the axle sideways. That leaves each
# axle bounce and roll (6 - 4 = 2 freedoms). A leaf spring taken literally, eyes rigid with the
# axle and a hanger plus a shackle per spring, locks the axle (the eyes' distance is fixed, so the
# shackle cannot swing); the spring's bending is what the four suspension spring-dampers stand for
# (vertical, rail to axle seat, front 250 kN/m, rear 300 kN/m per side, about 20 % of critical).
# Tires: at each wheel's contact point (the axle point R = 0.527 m below the wheel centre: the
# lowest point of the disc as the axle rolls; an 11R22.5), the normal force of the MapleSim form
# F = k d + min(k d, c d') for depth d > 0 (800 kN/m per front tire, 1600 kN/m per rear dual
# pair, 3 kN s/m) and the tread's grip, a spring-damper on the contact point's horizontal
# displacement from where it stood (300 kN/m front, 600 kN/m rear pair), capped at mu k d with
# mu = 0.8. The truck stands (parking brake): the grip holds it in place.
# Cab (1500 kg) and load box (2000 kg) are rigid bodies fixed at the middle of the front and the
# third cross member.
# The ramp: our reading of "a 1-m-high ramp passing beneath the right front wheel in 3 s" is a
# ground motion under the standing wheel (the truck is not driven; a wedge slid under the wheel
# lifts it as the ramp passes): a pad under the right front tire rises by ramp_height in 3 s
# (t = 1 ... 4 s, a smooth cycloidal rise) and stays there. The paper's 1 m is not physical for
# this truck: the soft frame puts the load on the diagonal, the right rear tire leaves the ground
# from 0.31 m, the truck then stands on three wheels, and between 0.6 and 0.7 m the right front tire
# unloads too and the truck rolls over to the left (its centre of mass is 1.84 m high over a
# 1.75 - 1.95 m track; a rigid truck pivoting on its left wheels tips at 27 deg, and raising one
# front wheel by 1 m would need 31 deg). The default ramp_height is 0.3 m, the largest for which
# all four tires keep the ground (scenes/README.md has the figures; --set ramp_height=1 shows
# the rollover).
# Outputs: the chassis twist between the cab and the load mounts (the integral of the difference
# of their roll rates), the modal coordinates (trajectory.csv chassis.q1 ... q10), tire loads.
format: gimbal-scene/1
name: truck
description: Truck with a flexible ladder chassis on eight links; the ground under the right front wheel rises by ramp_height in 3 s.
parameters:
  ramp_height: 0.3   # m (see the reading above: 1 m rolls this truck over)
  kf: 2.5e5       # front suspension, per side (N/m)
  kr: 3.0e5       # rear suspension, per side (N/m)
  cf: 1.2e4
  cr: 1.6e4
  ktf: 8.0e5      # front tire (N/m)
  ktr: 1.6e6      # rear dual tires (N/m)
  ct: 3.0e3       # tire radial damping (N s/m)
  khf: 3.0e5      # front tire tread grip, each direction (N/m)
  khr: 6.0e5      # rear dual pair
  chf: 3.0e3
  chr: 6.0e3
  mu: 0.8         # tire-road friction
  R: 0.527        # tire radius (m)
  Lf0: 0.5464     # suspension spring free lengths (m): static length 0.5 m front, 0.49 m rear
  Lr0: 0.5153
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
      # front axle: hangers behind it, shackles at the axle (both slope down forward)
      f_hanger_l: {at: [-0.6, 0.43, 1.05]}
      f_hanger_r: {at: [-0.6, -0.43, 1.05]}
      f_shackle_l: {at: [0, 0.43, 1.05]}
      f_shackle_r: {at: [0, -0.43, 1.05]}
      top_fl: {at: [0, 0.43, 1.05]}           # suspension spring seats
      top_fr: {at: [0, -0.43, 1.05]}
      # rear axle: hangers ahead of it, shackles at the axle (both slope down backward)
      r_hanger_l: {at: [-3.6, 0.43, 1.05]}
      r_hanger_r: {at: [-3.6, -0.43, 1.05]}
      r_shackle_l: {at: [-4.2, 0.43, 1.05]}
      r_shackle_r: {at: [-4.2, -0.43, 1.05]}
      top_rl: {at: [-4.2, 0.43, 1.05]}
      top_rr: {at: [-4.2, -0.43, 1.05]}
    visual: {color: "#3a3f48", radius: 0.07}

bodies:
  - name: axle_front
    mass: 400
    inertia: [140, 20, 140]
    position: [0, 0, 0.51]
    points: {pad_l: [0, 0.43, 0.04], pad_r: [0, -0.43, 0.04], eye_l: [-0.05, 0.43, 0.21], eye_r: [-0.05, -0.43, 0.21],
             apex: [0.40, 0, 0.30], wheel_l: [0, 0.975, 0], wheel_r: [0, -0.975, 0],
             cp_l: [0, 0.975, -0.527], cp_r: [0, -0.975, -0.527]}
    visual:
      - {mesh: {file: ../assets/meshes/truck_axle_front.obj}, color: "#2b2b2b"}
      - {mesh: {file: ../assets/meshes/truck_wheel_tire.obj}, position: [0, 0.975, 0], color: "#1e1e1e"}
      - {mesh: {file: ../assets/meshes/truck_wheel_rim.obj}, position: [0, 0.975, 0], color: "#b8bcc2"}
      - {mesh: {file: ../assets/meshes/truck_wheel_tire.obj}, position: [0, -0.975, 0], orientation: {axis: [0, 0, 1], angle: {deg: 180}}, color: "#1e1e1e"}
      - {mesh: {file: ../assets/meshes/truck_wheel_rim.obj}, position: [0, -0.975, 0], orientation: {axis: [0, 0, 1], angle: {deg: 180}}, color: "#b8bcc2"}
  - name: axle_rear
    mass: 700
    inertia: [240, 40, 240]
    position: [-4.2, 0, 0.520]
    points: {pad_l: [0, 0.43, 0.04], pad_r: [0, -0.43, 0.04], eye_l: [0.05, 0.43, 0.21], eye_r: [0.05, -0.43, 0.21],
             apex: [-0.40, 0, 0.30], wheel_l: [0, 0.875, 0], wheel_r: [0, -0.875, 0],
             cp_l: [0, 0.875, -0.527], cp_r: [0, -0.875, -0.527]}
    visual:
      - {mesh: {file: ../assets/meshes/truck_axle_rear.obj}, color: "#2b2b2b"}
      - {mesh: {file: ../assets/meshes/truck_wheel_tire.obj}, position: [0, 0.875, 0], color: "#1e1e1e"}
      - {mesh: {file: ../assets/meshes/truck_wheel_rim.obj}, position: [0, 0.875, 0], color: "#b8bcc2"}
      - {mesh: {file: ../assets/meshes/truck_wheel_tire.obj}, position: [0, -0.875, 0], orientation: {axis: [0, 0, 1], angle: {deg: 180}}, color: "#1e1e1e"}
      - {mesh: {file: ../assets/meshes/truck_wheel_rim.obj}, position: [0, -0.875, 0], orientation: {axis: [0, 0, 1], angle: {deg: 180}}, color: "#b8bcc2"}
  - name: cab
    mass: 1500
    inertia: [1245, 886, 1081]
    position: [0.3, 0, 2.15]
    visual:
      - {mesh: {file: ../assets/meshes/truck_cab.obj}, color: "#c8382c"}
      - {mesh: {file: ../assets/meshes/truck_cab_glass.obj}, color: "#26323f"}
      - {mesh: {file: ../assets/meshes/truck_cab_trim.obj}, color: "#9a9ca3"}
      - {mesh: {file: ../assets/meshes/truck_cab_lamps.obj}, color: "#f2e6b0"}
  - name: load
    mass: 2000
    inertia: [1882, 5388, 5507]
    position: [-2.9, 0, 2.47]
    visual:
      - {mesh: {file: ../assets/meshes/truck_box.obj}, color: "#e8e6df"}
      - {mesh: {file: ../assets/meshes/truck_box_frame.obj}, color: "#6b6f76"}
  - name: ramp
    mass: 10
    inertia: [1, 1, 1]
    position: [0, -0.975, 0]
    visual:
      - box: {size: [1.2, 0.8, 0.06]}
        position: [0, 0, -0.03]
        color: "#b08a52"

joints:
  # The eight rigid links (massless distance links; docs/scene_format.md "Joints"): per axle two
  # spring hangers and two shackles, one each at the leaf springs' eyes (see the header).
  - {name: f_hanger_l, type: distance, body1: chassis, point1: f_hanger_l, body2: axle_front, point2: eye_l}
  - {name: f_hanger_r, type: distance, body1: chassis, point1: f_hanger_r, body2: axle_front, point2: eye_r}
  - {name: f_shackle_l, type: distance, body1: chassis, point1: f_shackle_l, body2: axle_front, point2: apex}
  - {name: f_shackle_r, type: distance, body1: chassis, point1: f_shackle_r, body2: axle_front, point2: apex}
  - {name: r_hanger_l, type: distance, body1: chassis, point1: r_hanger_l, body2: axle_rear, point2: eye_l}
  - {name: r_hanger_r, type: distance, body1: chassis, point1: r_hanger_r, body2: axle_rear, point2: eye_r}
  - {name: r_shackle_l, type: distance, body1: chassis, point1: r_shackle_l, body2: axle_rear, point2: apex}
  - {name: r_shackle_r, type: distance, body1: chassis, point1: r_shackle_r, body2: axle_rear, point2: apex}
  - {name: cab_mount, type: fixed, body1: chassis, body2: cab, at: [0.6, 0, 1.05]}
  - {name: box_mount, type: fixed, body1: chassis, body2: load, at: [-3.6, 0, 1.05]}
  - {name: ramp_lift, type: translational, body1: ground, body2: ramp, at: [0, -0.975, 0], axis: [0, 0, 1],
     drive: "ramp_height * (t < 1 ? 0 : (t > 4 ? 1 : (t - 1) / 3 - sin(2 * pi * (t - 1) / 3) / (2 * pi)))"}

forces:
  - {name: spring_fl, type: spring-damper, body1: axle_front, point1: pad_l, body2: chassis, point2: top_fl, stiffness: kf, damping: cf, free_length: Lf0}
  - {name: spring_fr, type: spring-damper, body1: axle_front, point1: pad_r, body2: chassis, point2: top_fr, stiffness: kf, damping: cf, free_length: Lf0}
  - {name: spring_rl, type: spring-damper, body1: axle_rear, point1: pad_l, body2: chassis, point2: top_rl, stiffness: kr, damping: cr, free_length: Lr0}
  - {name: spring_rr, type: spring-damper, body1: axle_rear, point1: pad_r, body2: chassis, point2: top_rr, stiffness: kr, damping: cr, free_length: Lr0}
  # Tires (see the header): at the contact point cp of each wheel, the normal force
  # F_z = k d + min(k d, c d') for d > 0 (d: depth of cp below the surface), and the tread's grip,
  # a spring-damper on cp's horizontal displacement from where it stood, capped at mu k d.
  - name: tire_fl
    type: force
    body: axle_front
    point: cp_l
    force:
      - "-max(-mu*ktf*max(0, (0 - pz(axle_front, cp_l))), min(mu*ktf*max(0, (0 - pz(axle_front, cp_l))), khf*(px(axle_front, cp_l) - (0)) + chf*pvx(axle_front, cp_l)))"
      - "-max(-mu*ktf*max(0, (0 - pz(axle_front, cp_l))), min(mu*ktf*max(0, (0 - pz(axle_front, cp_l))), khf*(py(axle_front, cp_l) - (0.975)) + chf*pvy(axle_front, cp_l)))"
      - "max(0, ktf*max(0, (0 - pz(axle_front, cp_l))) + min(ktf*max(0, (0 - pz(axle_front, cp_l))), ct*(0 - pvz(axle_front, cp_l))))"
  - name: tire_fr
    type: force
    body: axle_front
    point: cp_r
    force:
      - "-max(-mu*ktf*max(0, (z(ramp) - pz(axle_front, cp_r))), min(mu*ktf*max(0, (z(ramp) - pz(axle_front, cp_r))), khf*(px(axle_front, cp_r) - (0)) + chf*pvx(axle_front, cp_r)))"
      - "-max(-mu*ktf*max(0, (z(ramp) - pz(axle_front, cp_r))), min(mu*ktf*max(0, (z(ramp) - pz(axle_front, cp_r))), khf*(py(axle_front, cp_r) - (-0.975)) + chf*pvy(axle_front, cp_r)))"
      - "max(0, ktf*max(0, (z(ramp) - pz(axle_front, cp_r))) + min(ktf*max(0, (z(ramp) - pz(axle_front, cp_r))), ct*(vz(ramp) - pvz(axle_front, cp_r))))"
  - name: tire_rl
    type: force
    body: axle_rear
    point: cp_l
    force:
      - "-max(-mu*ktr*max(0, (0 - pz(axle_rear, cp_l))), min(mu*ktr*max(0, (0 - pz(axle_rear, cp_l))), khr*(px(axle_rear, cp_l) - (-4.2)) + chr*pvx(axle_rear, cp_l)))"
      - "-max(-mu*ktr*max(0, (0 - pz(axle_rear, cp_l))), min(mu*ktr*max(0, (0 - pz(axle_rear, cp_l))), khr*(py(axle_rear, cp_l) - (0.875)) + chr*pvy(axle_rear, cp_l)))"
      - "max(0, ktr*max(0, (0 - pz(axle_rear, cp_l))) + min(ktr*max(0, (0 - pz(axle_rear, cp_l))), ct*(0 - pvz(axle_rear, cp_l))))"
  - name: tire_rr
    type: force
    body: axle_rear
    point: cp_r
    force:
      - "-max(-mu*ktr*max(0, (0 - pz(axle_rear, cp_r))), min(mu*ktr*max(0, (0 - pz(axle_rear, cp_r))), khr*(px(axle_rear, cp_r) - (-4.2)) + chr*pvx(axle_rear, cp_r)))"
      - "-max(-mu*ktr*max(0, (0 - pz(axle_rear, cp_r))), min(mu*ktr*max(0, (0 - pz(axle_rear, cp_r))), khr*(py(axle_rear, cp_r) - (-0.875)) + chr*pvy(axle_rear, cp_r)))"
      - "max(0, ktr*max(0, (0 - pz(axle_rear, cp_r))) + min(ktr*max(0, (0 - pz(axle_rear, cp_r))), ct*(0 - pvz(axle_rear, cp_r))))"
  # drawing only: a line along each rigid link (a string of zero stiffness pulls nothing)
  - {name: f_hanger_l_bar, type: spring-damper, tension_only: true, stiffness: 0, damping: 0, body1: chassis, point1: f_hanger_l, body2: axle_front, point2: eye_l, visual: {radius: 0.022, color: "#50555e"}}
  - {name: f_shackle_l_bar, type: spring-damper, tension_only: true, stiffness: 0, damping: 0, body1: chassis, point1: f_shackle_l, body2: axle_front, point2: apex, visual: {radius: 0.022, color: "#50555e"}}
  - {name: f_hanger_r_bar, type: spring-damper, tension_only: true, stiffness: 0, damping: 0, body1: chassis, point1: f_hanger_r, body2: axle_front, point2: eye_r, visual: {radius: 0.022, color: "#50555e"}}
  - {name: f_shackle_r_bar, type: spring-damper, tension_only: true, stiffness: 0, damping: 0, body1: chassis, point1: f_shackle_r, body2: axle_front, point2: apex, visual: {radius: 0.022, color: "#50555e"}}
  - {name: r_hanger_l_bar, type: spring-damper, tension_only: true, stiffness: 0, damping: 0, body1: chassis, point1: r_hanger_l, body2: axle_rear, point2: eye_l, visual: {radius: 0.022, color: "#50555e"}}
  - {name: r_shackle_l_bar, type: spring-damper, tension_only: true, stiffness: 0, damping: 0, body1: chassis, point1: r_shackle_l, body2: axle_rear, point2: apex, visual: {radius: 0.022, color: "#50555e"}}
  - {name: r_hanger_r_bar, type: spring-damper, tension_only: true, stiffness: 0, damping: 0, body1: chassis, point1: r_hanger_r, body2: axle_rear, point2: eye_r, visual: {radius: 0.022, color: "#50555e"}}
  - {name: r_shackle_r_bar, type: spring-damper, tension_only: true, stiffness: 0, damping: 0, body1: chassis, point1: r_shackle_r, body2: axle_rear, point2: apex, visual: {radius: 0.022, color: "#50555e"}}

states:
  - {name: twist, initial: 0, rate: "wx(cab) - wx(load)"}

simulation: {end_time: 8, frame_rate: 30, integrator: bdf, tolerance: 1.0e-6}

outputs:
  - {name: chassis_twist_deg, value: "state(twist) * 57.29577951308232"}
  - {name: cab_roll_rate, value: "wx(cab)"}
  - {name: tire_fl_load, value: "max(0, ktf*max(0, (0 - pz(axle_front, cp_l))) + min(ktf*max(0, (0 - pz(axle_front, cp_l))), ct*(0 - pvz(axle_front, cp_l))))"}
  - {name: tire_fr_load, value: "max(0, ktf*max(0, (z(ramp) - pz(axle_front, cp_r))) + min(ktf*max(0, (z(ramp) - pz(axle_front, cp_r))), ct*(vz(ramp) - pvz(axle_front, cp_r))))"}
  - {name: tire_rl_load, value: "max(0, ktr*max(0, (0 - pz(axle_rear, cp_l))) + min(ktr*max(0, (0 - pz(axle_rear, cp_l))), ct*(0 - pvz(axle_rear, cp_l))))"}
  - {name: tire_rr_load, value: "max(0, ktr*max(0, (0 - pz(axle_rear, cp_r))) + min(ktr*max(0, (0 - pz(axle_rear, cp_r))), ct*(0 - pvz(axle_rear, cp_r))))"}

render:
  size: [1280, 720]
  magnify: 1
  cameras:
    # Fig. 12a, the chassis response: from ahead and to the right, the side of the ramp
    response: {position: [6.5, -8.5, 4.5], target: [-2.0, 0, 1.3], up: [0, 0, 1], fov: 35}
    # Fig. 12b, the chassis deformation magnified 50 times (this camera's own magnify): from low
    # behind and to the right, under the box, where the rails' opposite bending (the twist) shows
    # as an X between the axles (the cab, axles and load are drawn at their true places)
    deformation: {position: [-9.0, -7.5, 0.45], target: [-2.4, 0, 0.95], up: [0, 0, 1], fov: 35, magnify: 50}
  views: [response, deformation]
  strip: {times: [0, 2, 3, 4, 6], view: response}
  plots:
    - {name: twist, y: [chassis_twist_deg], title: "Chassis twist, cab mount to load mount (deg)"}
    - {name: modes, y: [chassis.q1, chassis.q2, chassis.q3, chassis.q4, chassis.q5], title: "Chassis modal coordinates 1-5 (13.8, 23.8, 34.2, 40.3, 47.8 Hz free-free; mass-normalized, kg^0.5 m)"}
    - {name: modes_high, y: [chassis.q6, chassis.q7, chassis.q8, chassis.q9, chassis.q10], title: "Chassis modal coordinates 6-10 (57.4, 60.1, 89.5, 90.1, 93.8 Hz free-free; kg^0.5 m)"}
    - {name: tire_loads, y: [tire_fl_load, tire_fr_load, tire_rl_load, tire_rr_load], title: "Tire normal forces (N)"}
