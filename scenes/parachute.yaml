format: gimbal-scene/1
name: parachute
description: >
  The parachute of Nikravesh, Chung and Benedict (1984), Fig. 7. A 150 kg crate hangs from a circular
  plate by two small links. Three revolute joints connect plate, links and crate: a swivel about
  the plate's axis, then two perpendicular hinges. The canopy is three rigid 120-degree panels of a
  spherical cap, joined at a common apex by two spherical joints. Twelve tension-only strings connect
  them: six rigging lines from the skirt corners to the plate, and across each seam a tie at the
  skirt and one halfway up. Each panel carries an aerodynamic drag along its velocity relative to
  the air, a radial (inflating) force and a tangential force in panel coordinates that spins the
  canopy; drag and radial force are tables of the panel's angle of attack (a flat canopy's static
  instability at alpha = 0), so the spinning canopy also cones: its axis tilts about 6.5 degrees and
  precesses about the vertical. All use the density of the 1976 standard atmosphere at the panel's
  altitude. Friction in the swivel, switched on by `--set friction=1`, makes the crate follow the
  canopy's spin; without it the crate does not follow.
  Degrees of freedom: 7 bodies x 6 - 3 revolutes x 5 - 2 spherical x 3 = 21 (see scenes/README.md).
# Every number below is a modelling choice: the paper gives the topology only. The sources are
# given per line. "invented" marks a plausible value with no source. Units: SI.
parameters:
  friction: 0         # 1 = swivel friction on, 0 = off (a switch, used as a factor)
  H0: 1000.0          # altitude of the crate's CM at t = 0 (m), invented
  v0: 15.0            # initial descent speed, all bodies (m/s): after inflation, invented
  tilt: 0.35          # initial tilt of canopy, plate and upper link about x, at the hinge (rad), invented: starts a swing
  g: 9.81
  # bodies (masses invented; sizes from assets/meshes/manifest.json)
  m_crate: 150.0      # crate 1.0 x 0.8 x 0.6 m (solid box inertia below)
  m_plate: 25.0       # plate 0.5 m across, 30 mm thick: solid steel would be 46 kg, this stands for one with
                      # lightening holes (not drawn). At 8 kg the light plate rang in torsion on the lines
                      # and the swivel friction chattered
  m_link: 1.0         # each link: 0.25 m between its pins
  m_panel: 4.0        # one panel with its share of the lines: nylon cloth about 0.1 kg/m^2 on 14 m^2, plus seams and lines
  m_total: "m_crate + m_plate + 2*m_link + 3*m_panel"
  # canopy geometry (assets/gen/parachute.py): sphere radius, cap half-angle, skirt radius and height
  R_c: 3.2
  cap: "70*pi/180"
  R_s: "R_c*sin(cap)"                 # 3.007 m: skirt radius; the canopy is 6.01 m across
  z_s: "R_c*cos(cap)"                 # 1.094 m: skirt above the sphere centre
  # the panel's area centroid from the sphere centre, in panel axes (x radial, z up the axis).
  # A uniform shell over the 120-degree sector, integrated numerically (400 x 400 cells). Its
  # inertia about that centroid is given with the body below. Panel area 14.05 m^2.
  cx_p: 1.8184
  cz_p: 2.1423
  S_p: 14.046                         # m^2, one panel's surface (nominal) area; 3 S_p = 42.1 m^2
  L_line: 6.0                         # rigging line length, about one canopy diameter (Knacke's usual 1.0 D0), taut at t = 0
  r_eye: 0.21                         # plate string eyes, radius (manifest: parachute_plate)
  z_drop: "sqrt(L_line^2 - (R_s - r_eye)^2)"  # 5.31 m: skirt above the plate's eyes
  # ties between neighbouring panels, across each seam: at the skirt and halfway up (polar angle
  # 40 deg), from points 57 deg either side of a panel's middle (6 deg apart across the seam)
  phi_t: "57*pi/180"
  R_m: "R_c*sin(40*pi/180)"
  z_m: "R_c*cos(40*pi/180)"
  L_tie: "2*R_s*sin(pi/3 - phi_t)"    # 0.31 m
  L_seam: "2*R_m*sin(pi/3 - phi_t)"   # 0.21 m
  # strings: tension-only spring-dampers, T = f_s + min(f_s, f_d) while l > L0, never < 0 (forces below)
  k_line: 1.0e4       # N/m. Invented: a static line tension of about 320 N stretches a line 3 cm (0.5 %)
  c_line: 100.0       # N s/m. About 0.25 of critical for a 4 kg panel on one line, invented
  # aerodynamics: drag D = 1/2 rho CD S V^2 along v_rel (Knacke, Parachute Recovery Systems
  # Design Manual, 1991, table 5-1: solid flat circular canopy CD0 = 0.75-0.80 on nominal area)
  CD: 0.75
  CT: 0.10            # tangential force coefficient in panel axes (+y_panel), invented: spins the canopy to about 7 rpm
  # radial (inflating) force coefficient, +x_panel. A uniform overpressure dp on the sector
  # theta0..70 deg, phi -60..60 deg pushes along x with dp R^2 (int sin^2) 2 sin 60 and along the
  # axis with dp R^2 (int sin cos) 2 pi/3. Their ratio is 0.85, so the radial force is 0.85 of the
  # panel's drag share. The three radial forces cancel; they hold the canopy open against its ties.
  CR: "0.85*CD"
  # Attitude dependence (the tables cl_panel and cd_panel below, of the panel's angle of attack in
  # degrees). Solid flat circular canopies are statically unstable at alpha = 0 and oscillate or
  # cone about a stable angle of attack: Knacke (1991) table 5-1 gives +-10 to +-40 deg of
  # oscillation; its ch. 5 and Heinrich & Haak (AFFDL-TR-71-58, 1971) show the moment slope
  # dCM/dalpha > 0 at 0 with the stable point at 10-20 deg. The tables are a model with that shape,
  # not measured data: the canopy's normal-force coefficient on 3 S_p (positive away from the flow)
  #   cN(a) = K_N sin a (1 - sin^2 a / sin^2 a_t),   K_N = 0.2, a_t = 8 deg (both invented),
  # so the canopy is pushed away from alpha = 0 and back beyond a_t. A panel at azimuth psi from the
  # cross-flow sees alpha_k = -a cos(psi); summing the three panels' radial forces
  # q S_p (CD sin alpha + CL cos alpha) and the sideslip part of their drag gives, for small angles,
  # cN = -(CD sin a + (CL(a) - CR)/2), hence each panel's radial coefficient
  #   CL(alpha) = CR - 2 CD sin(alpha) - 2 cN(alpha)      (tabulated at 5 deg, held beyond +-25 deg).
  # Drag falls off with the angle of attack, CD(alpha) = CD (1 - k_D sin^2 alpha), k_D = 0.6 (invented; Knacke's
  # tangential coefficient of flat canopies falls a few per cent by 15 deg). a_t = 8 deg is at the low
  # end of the flat canopy's range, chosen for the swivel friction: at a_t = 12 deg the canopy cones at
  # 10 deg and the stuck swivel slips now and then (the crate turns at 0.8-0.87 of the canopy's rate);
  # at 15 deg (13 deg of coning) the light plate chatters on the swivel (+-4 rad/s).
  K_N: 0.2
  alpha_t: 8                          # deg
  s_t: "sin(alpha_t*pi/180)"
  k_D: 0.6
  # swivel friction (joint-friction, docs/method.md §6.6): torque mu r_b |F_axial| (+ the pin's share)
  mu: 0.15            # steel on bronze thrust face, lubricated (handbook range 0.1-0.2)
  r_b: 0.02           # effective friction radius of the swivel's thrust face (m), invented
  c_pin: 50.0        # N m s/rad, viscous damping of the hinge and hook pins (invented): about 0.2 of critical for the
                      # crate's swing under the links (4.1 rad/s, 31 kg m^2 about the lug). Without it that swing is
                      # undamped, the coning keeps it going (crate tilt 3-20 deg) and, through the misaligned pins, it
                      # shakes the swivel: with friction on, the plate whipped at +-25 rad/s and the crate did not follow
  w_slip: 0.3         # stiction velocity of the regularized sign (rad/s): below it the friction is viscous. At
                      # 0.05 the light plate chattered (stick-slip on the lines' torsional stiffness, up to 20 rad/s)
  # heights along the hanging chain at t = 0 (the manifest's points)
  z_lug: "H0 + 0.3548"                # crate lug pin
  z_hinge: "z_lug + 0.25"             # pin between the links
  # the upper assembly (link1, plate, canopy) is tilted by `tilt` about x through the hinge:
  # a point (x, y, h) above the hinge goes to (x, y ct - h st, y st + h ct) + hinge
  ct: "cos(tilt)"
  st: "sin(tilt)"
  h_link1: 0.125                      # link1 CM above the hinge
  h_clevis: 0.25                      # the plate's clevis pin (= link1's upper eye)
  h_plate: "0.25 + 0.0639"            # plate CM
  h_sphere: "h_plate + 0.0561 + z_drop - z_s"   # the canopy's sphere centre
  # Euler parameters of Rx(tilt) Rz(phi): (c1 c2, s1 c2, -s1 s2, c1 s2), c1 = cos(tilt/2) ...
  c1: "cos(tilt/2)"
  s1: "sin(tilt/2)"
  # steady descent at the initial altitude (the estimate is also written per frame). The 1976
  # atmosphere's troposphere in closed form: T = 288.15 - 0.0065 h, rho = 1.225 (T/288.15)^4.2559
  rho0: "1.225*(1 - 2.25577e-5*H0)^4.2559"
  v_ss0: "sqrt(2*m_total*g/(rho0*CD*3*S_p))"

bodies:
  - name: crate
    mass: m_crate
    inertia: ["m_crate*(0.8^2 + 0.6^2)/12", "m_crate*(1.0^2 + 0.6^2)/12", "m_crate*(1.0^2 + 0.8^2)/12"]
    position: [0, 0, H0]
    velocity: [0, 0, "-v0"]
    points: {lug: [0, 0, 0.3548], corner: [0.5, 0.4, 0.3]}
    visual: [{mesh: {file: ../assets/meshes/parachute_crate.obj}, color: "#9a7442"}]
  - name: link2                       # lower link, pins along y (to the crate) and x (to link1)
    mass: m_link
    inertia: ["m_link*0.25^2/12", "m_link*0.25^2/12", 3.0e-4]
    position: [0, 0, "z_lug + 0.125"]
    velocity: [0, 0, "-v0"]
    visual: [{mesh: {file: ../assets/meshes/parachute_link.obj}, color: "#8d9096"}]
  - name: link1                       # upper link, turned 90 deg about its axis: its lower pin along x
    mass: m_link
    inertia: ["m_link*0.25^2/12", "m_link*0.25^2/12", 3.0e-4]
    position: [0, "-h_link1*st", "z_hinge + h_link1*ct"]
    euler_parameters: ["c1*cos(pi/4)", "s1*cos(pi/4)", "-s1*sin(pi/4)", "c1*sin(pi/4)"]
    velocity: [0, 0, "-v0"]
    visual: [{mesh: {file: ../assets/meshes/parachute_link.obj}, color: "#8d9096"}]
  - name: plate
    mass: m_plate
    inertia: ["m_plate*(0.25^2/4 + 0.03^2/12)", "m_plate*(0.25^2/4 + 0.03^2/12)", "m_plate*0.25^2/2"]
    position: [0, "-h_plate*st", "z_hinge + h_plate*ct"]
    euler_parameters: [c1, s1, 0, 0]
    velocity: [0, 0, "-v0"]
    points:
      clevis: [0, 0, -0.0639]
      eye_0: ["r_eye", 0, 0.0561]
      eye_120: ["r_eye*cos(2*pi/3)", "r_eye*sin(2*pi/3)", 0.0561]
      eye_240: ["r_eye*cos(4*pi/3)", "r_eye*sin(4*pi/3)", 0.0561]
    visual: [{mesh: {file: ../assets/meshes/parachute_plate.obj}, color: "#6f747c"}]
  # The panels: panel k's middle at azimuth phi_k = 60 + 120 k deg (plate axes), so its skirt
  # corners lie over the plate's eyes at 0, 120, 240 deg. Body axes: x radial, z up the canopy
  # axis, origin at the area centroid. The mesh's origin is its centre of volume, which includes
  # the hem and seams. It sits 42 mm in and 54 mm above the area centroid; the mesh is shifted to match.
  # Inertia of the uniform shell about the centroid: Jxx 7.663, Jyy 3.177, Jzz 7.912, xz 1.285 kg m^2.
  - name: panel0
    mass: m_panel
    inertia: {xx: 7.6626, yy: 3.1770, zz: 7.9115, xz: 1.2849}
    position: ["cx_p*cos(pi/3)", "cx_p*sin(pi/3)*ct - (h_sphere + cz_p)*st", "z_hinge + cx_p*sin(pi/3)*st + (h_sphere + cz_p)*ct"]
    euler_parameters: ["c1*cos(pi/6)", "s1*cos(pi/6)", "-s1*sin(pi/6)", "c1*sin(pi/6)"]
    velocity: [0, 0, "-v0"]
    points:
      apex: ["-cx_p", 0, "R_c - cz_p"]
      corner_left: ["R_s*cos(pi/3) - cx_p", "R_s*sin(pi/3)", "z_s - cz_p"]
      corner_right: ["R_s*cos(pi/3) - cx_p", "-R_s*sin(pi/3)", "z_s - cz_p"]
      hem_left: ["R_s*cos(phi_t) - cx_p", "R_s*sin(phi_t)", "z_s - cz_p"]
      hem_right: ["R_s*cos(phi_t) - cx_p", "-R_s*sin(phi_t)", "z_s - cz_p"]
      seam_left: ["R_m*cos(phi_t) - cx_p", "R_m*sin(phi_t)", "z_m - cz_p"]
      seam_right: ["R_m*cos(phi_t) - cx_p", "-R_m*sin(phi_t)", "z_m - cz_p"]
      axis_low: ["-cx_p", 0, "R_c - cz_p - 1"]
    visual: [{mesh: {file: ../assets/meshes/canopy_panel.obj}, position: [0.0415, 0, -0.0539], color: "#e8672a"}]
  - name: panel1
    mass: m_panel
    inertia: {xx: 7.6626, yy: 3.1770, zz: 7.9115, xz: 1.2849}
    position: ["cx_p*cos(pi)", "cx_p*sin(pi)*ct - (h_sphere + cz_p)*st", "z_hinge + cx_p*sin(pi)*st + (h_sphere + cz_p)*ct"]
    euler_parameters: ["c1*cos(pi/2)", "s1*cos(pi/2)", "-s1*sin(pi/2)", "c1*sin(pi/2)"]
    velocity: [0, 0, "-v0"]
    points:
      apex: ["-cx_p", 0, "R_c - cz_p"]
      corner_left: ["R_s*cos(pi/3) - cx_p", "R_s*sin(pi/3)", "z_s - cz_p"]
      corner_right: ["R_s*cos(pi/3) - cx_p", "-R_s*sin(pi/3)", "z_s - cz_p"]
      hem_left: ["R_s*cos(phi_t) - cx_p", "R_s*sin(phi_t)", "z_s - cz_p"]
      hem_right: ["R_s*cos(phi_t) - cx_p", "-R_s*sin(phi_t)", "z_s - cz_p"]
      seam_left: ["R_m*cos(phi_t) - cx_p", "R_m*sin(phi_t)", "z_m - cz_p"]
      seam_right: ["R_m*cos(phi_t) - cx_p", "-R_m*sin(phi_t)", "z_m - cz_p"]
      axis_low: ["-cx_p", 0, "R_c - cz_p - 1"]
    visual: [{mesh: {file: ../assets/meshes/canopy_panel.obj}, position: [0.0415, 0, -0.0539], color: "#f2f0e8"}]
  - name: panel2
    mass: m_panel
    inertia: {xx: 7.6626, yy: 3.1770, zz: 7.9115, xz: 1.2849}
    position: ["cx_p*cos(5*pi/3)", "cx_p*sin(5*pi/3)*ct - (h_sphere + cz_p)*st", "z_hinge + cx_p*sin(5*pi/3)*st + (h_sphere + cz_p)*ct"]
    euler_parameters: ["c1*cos(5*pi/6)", "s1*cos(5*pi/6)", "-s1*sin(5*pi/6)", "c1*sin(5*pi/6)"]
    velocity: [0, 0, "-v0"]
    points:
      apex: ["-cx_p", 0, "R_c - cz_p"]
      corner_left: ["R_s*cos(pi/3) - cx_p", "R_s*sin(pi/3)", "z_s - cz_p"]
      corner_right: ["R_s*cos(pi/3) - cx_p", "-R_s*sin(pi/3)", "z_s - cz_p"]
      hem_left: ["R_s*cos(phi_t) - cx_p", "R_s*sin(phi_t)", "z_s - cz_p"]
      hem_right: ["R_s*cos(phi_t) - cx_p", "-R_s*sin(phi_t)", "z_s - cz_p"]
      seam_left: ["R_m*cos(phi_t) - cx_p", "R_m*sin(phi_t)", "z_m - cz_p"]
      seam_right: ["R_m*cos(phi_t) - cx_p", "-R_m*sin(phi_t)", "z_m - cz_p"]
      axis_low: ["-cx_p", 0, "R_c - cz_p - 1"]
    visual: [{mesh: {file: ../assets/meshes/canopy_panel.obj}, position: [0.0415, 0, -0.0539], color: "#e8672a"}]

joints:
  - {name: apex01, type: spherical, body1: panel0, body2: panel1, point1: apex}
  - {name: apex02, type: spherical, body1: panel0, body2: panel2, point1: apex}
  - {name: swivel, type: revolute, body1: plate, body2: link1, point1: clevis, axis: [0, "-st", ct]}
  - {name: hinge, type: revolute, body1: link1, body2: link2, at: [0, 0, z_hinge], axis: [1, 0, 0]}
  - {name: hook, type: revolute, body1: link2, body2: crate, at: [0, 0, z_lug], axis: [0, 1, 0]}

forces:
  # Strings (tension_only spring-dampers): slack (l <= L0) pulls nothing; taut, T = f_s + min(f_s, f_d),
  # clipped at 0, with f_s = k (l - L0) and f_d = c ldot. The damping is capped, so T is continuous at
  # l = L0 and never pushes. Rigging lines: each skirt corner to the plate eye under it.
  - {name: line0L, type: spring-damper, body1: panel0, point1: corner_left, body2: plate, point2: eye_120,
     stiffness: k_line, damping: c_line, free_length: L_line, tension_only: true, visual: {radius: 0.006, color: "#303030"}}
  - {name: line0R, type: spring-damper, body1: panel0, point1: corner_right, body2: plate, point2: eye_0,
     stiffness: k_line, damping: c_line, free_length: L_line, tension_only: true, visual: {radius: 0.006, color: "#303030"}}
  - {name: line1L, type: spring-damper, body1: panel1, point1: corner_left, body2: plate, point2: eye_240,
     stiffness: k_line, damping: c_line, free_length: L_line, tension_only: true, visual: {radius: 0.006, color: "#303030"}}
  - {name: line1R, type: spring-damper, body1: panel1, point1: corner_right, body2: plate, point2: eye_120,
     stiffness: k_line, damping: c_line, free_length: L_line, tension_only: true, visual: {radius: 0.006, color: "#303030"}}
  - {name: line2L, type: spring-damper, body1: panel2, point1: corner_left, body2: plate, point2: eye_0,
     stiffness: k_line, damping: c_line, free_length: L_line, tension_only: true, visual: {radius: 0.006, color: "#303030"}}
  - {name: line2R, type: spring-damper, body1: panel2, point1: corner_right, body2: plate, point2: eye_240,
     stiffness: k_line, damping: c_line, free_length: L_line, tension_only: true, visual: {radius: 0.006, color: "#303030"}}
  # Ties between neighbouring panels across each seam, at the skirt and halfway up.
  - {name: tie01, type: spring-damper, body1: panel0, point1: hem_left, body2: panel1, point2: hem_right,
     stiffness: k_line, damping: c_line, free_length: L_tie, tension_only: true, visual: {radius: 0.006, color: "#303030"}}
  - {name: tie12, type: spring-damper, body1: panel1, point1: hem_left, body2: panel2, point2: hem_right,
     stiffness: k_line, damping: c_line, free_length: L_tie, tension_only: true, visual: {radius: 0.006, color: "#303030"}}
  - {name: tie20, type: spring-damper, body1: panel2, point1: hem_left, body2: panel0, point2: hem_right,
     stiffness: k_line, damping: c_line, free_length: L_tie, tension_only: true, visual: {radius: 0.006, color: "#303030"}}
  - {name: seam01, type: spring-damper, body1: panel0, point1: seam_left, body2: panel1, point2: seam_right,
     stiffness: k_line, damping: c_line, free_length: L_seam, tension_only: true, visual: {radius: 0.006, color: "#303030"}}
  - {name: seam12, type: spring-damper, body1: panel1, point1: seam_left, body2: panel2, point2: seam_right,
     stiffness: k_line, damping: c_line, free_length: L_seam, tension_only: true, visual: {radius: 0.006, color: "#303030"}}
  - {name: seam20, type: spring-damper, body1: panel2, point1: seam_left, body2: panel0, point2: seam_right,
     stiffness: k_line, damping: c_line, free_length: L_seam, tension_only: true, visual: {radius: 0.006, color: "#303030"}}
  # Aerodynamics of each panel at its area centroid (coefficients from the tables of its angle of attack), in element axes x_a = -z_panel (the canopy's
  # direction of travel), z_a = x_panel (radial), y_a = z_a x x_a = y_panel (tangential). The air
  # meets the panel along +z_panel, so at alpha = beta = 0 drag is along +z_panel, lift along
  # +x_panel (the inflating force) and side force along +y_panel (the spinning force). Loads
  # q S_p (CD(alpha) e_D + CL(alpha) e_L + CT e_Y), q = 1/2 rho |v_rel|^2, rho from the 1976 standard atmosphere
  # at the centroid's altitude (z is the altitude: the origin is at sea level).
  - {name: aero0, type: aerodynamic, body: panel0, area: S_p, chord_axis: [0, 0, -1], lift_axis: [1, 0, 0],
     atmosphere: usa1976, coefficients: {drag: "table(cd_panel, alpha*180/pi)", lift: "table(cl_panel, alpha*180/pi)", side: CT}}
  - {name: aero1, type: aerodynamic, body: panel1, area: S_p, chord_axis: [0, 0, -1], lift_axis: [1, 0, 0],
     atmosphere: usa1976, coefficients: {drag: "table(cd_panel, alpha*180/pi)", lift: "table(cl_panel, alpha*180/pi)", side: CT}}
  - {name: aero2, type: aerodynamic, body: panel2, area: S_p, chord_axis: [0, 0, -1], lift_axis: [1, 0, 0],
     atmosphere: usa1976, coefficients: {drag: "table(cd_panel, alpha*180/pi)", lift: "table(cl_panel, alpha*180/pi)", side: CT}}
  # Damping in the two hinge pins (lubricated bushings, viscous): it damps the crate's swing under the links
  - {name: hinge_damping, type: torsional-spring-damper, joint: hinge, stiffness: 0, damping: c_pin}
  - {name: hook_damping, type: torsional-spring-damper, joint: hook, stiffness: 0, damping: c_pin}
  # Swivel friction (joint-friction): the torque mu (R_p |F_radial| + R_n |F_axial|) against the
  # swivel's rate, with a linear stiction regularization below w_slip. The axial load is the weight
  # below the plate, on the thrust face of radius r_b.
  - {name: swivel_friction, type: joint-friction, joint: swivel, mu: "friction*mu", pin_radius: 0.012,
     friction_arm: r_b, stiction_velocity: w_slip}

# Panel coefficients against the panel's angle of attack in degrees (akima; held constant beyond
# the ends): the formulas of the parameters K_N, alpha_t, k_D above at 5-degree steps, so `--set K_N=...` changes them.
tables:
  - name: cl_panel
    interpolation: akima
    points: [[-25, "CR - 2*CD*sin((-25*pi/180)) - 2*K_N*sin((-25*pi/180))*(1 - (sin((-25*pi/180))/s_t)^2)"],
             [-20, "CR - 2*CD*sin((-20*pi/180)) - 2*K_N*sin((-20*pi/180))*(1 - (sin((-20*pi/180))/s_t)^2)"],
             [-15, "CR - 2*CD*sin((-15*pi/180)) - 2*K_N*sin((-15*pi/180))*(1 - (sin((-15*pi/180))/s_t)^2)"],
             [-10, "CR - 2*CD*sin((-10*pi/180)) - 2*K_N*sin((-10*pi/180))*(1 - (sin((-10*pi/180))/s_t)^2)"],
             [-5, "CR - 2*CD*sin((-5*pi/180)) - 2*K_N*sin((-5*pi/180))*(1 - (sin((-5*pi/180))/s_t)^2)"],
             [0, "CR - 2*CD*sin(0*pi/180) - 2*K_N*sin(0*pi/180)*(1 - (sin(0*pi/180)/s_t)^2)"],
             [5, "CR - 2*CD*sin(5*pi/180) - 2*K_N*sin(5*pi/180)*(1 - (sin(5*pi/180)/s_t)^2)"],
             [10, "CR - 2*CD*sin(10*pi/180) - 2*K_N*sin(10*pi/180)*(1 - (sin(10*pi/180)/s_t)^2)"],
             [15, "CR - 2*CD*sin(15*pi/180) - 2*K_N*sin(15*pi/180)*(1 - (sin(15*pi/180)/s_t)^2)"],
             [20, "CR - 2*CD*sin(20*pi/180) - 2*K_N*sin(20*pi/180)*(1 - (sin(20*pi/180)/s_t)^2)"],
             [25, "CR - 2*CD*sin(25*pi/180) - 2*K_N*sin(25*pi/180)*(1 - (sin(25*pi/180)/s_t)^2)"]]
  - name: cd_panel
    interpolation: akima
    points: [[-25, "CD*(1 - k_D*sin((-25*pi/180))^2)"],
             [-20, "CD*(1 - k_D*sin((-20*pi/180))^2)"],
             [-15, "CD*(1 - k_D*sin((-15*pi/180))^2)"],
             [-10, "CD*(1 - k_D*sin((-10*pi/180))^2)"],
             [-5, "CD*(1 - k_D*sin((-5*pi/180))^2)"],
             [0, "CD*(1 - k_D*sin(0*pi/180)^2)"],
             [5, "CD*(1 - k_D*sin(5*pi/180)^2)"],
             [10, "CD*(1 - k_D*sin(10*pi/180)^2)"],
             [15, "CD*(1 - k_D*sin(15*pi/180)^2)"],
             [20, "CD*(1 - k_D*sin(20*pi/180)^2)"],
             [25, "CD*(1 - k_D*sin(25*pi/180)^2)"]]
simulation: {end_time: 12.0, frame_rate: 30, integrator: bdf, tolerance: 1.0e-6}

outputs:
  - {name: altitude, value: "z(crate)"}
  - {name: descent_speed, value: "-vz(crate)"}
  - {name: v_steady, value: "sqrt(2*m_total*g/(density(aero0)*CD*3*S_p))"}
  - {name: rho, value: "density(aero0)"}
  - {name: spin_canopy, value: "wz(panel0)"}
  - {name: spin_axis, value: "(wx(panel0)*(px(panel0, apex) - (px(panel0, axis_low) + px(panel1, axis_low) + px(panel2, axis_low))/3) + wy(panel0)*(py(panel0, apex) - (py(panel0, axis_low) + py(panel1, axis_low) + py(panel2, axis_low))/3) + wz(panel0)*(pz(panel0, apex) - (pz(panel0, axis_low) + pz(panel1, axis_low) + pz(panel2, axis_low))/3))/sqrt((px(panel0, apex) - (px(panel0, axis_low) + px(panel1, axis_low) + px(panel2, axis_low))/3)^2 + (py(panel0, apex) - (py(panel0, axis_low) + py(panel1, axis_low) + py(panel2, axis_low))/3)^2 + (pz(panel0, apex) - (pz(panel0, axis_low) + pz(panel1, axis_low) + pz(panel2, axis_low))/3)^2)"}   # about the canopy's own axis a (below)
  - {name: spin_plate, value: "wz(plate)"}
  - {name: spin_crate, value: "wz(crate)"}
  - {name: swivel_rate, value: "rate(swivel)"}
  - {name: friction_torque, value: "friction_torque(swivel_friction)"}
  - {name: T_line0L, value: "length(line0L) > L_line ? max(0, k_line*(length(line0L) - L_line) + min(k_line*(length(line0L) - L_line), c_line*lrate(line0L))) : 0"}
  - {name: T_line0R, value: "length(line0R) > L_line ? max(0, k_line*(length(line0R) - L_line) + min(k_line*(length(line0R) - L_line), c_line*lrate(line0R))) : 0"}
  - {name: T_line1L, value: "length(line1L) > L_line ? max(0, k_line*(length(line1L) - L_line) + min(k_line*(length(line1L) - L_line), c_line*lrate(line1L))) : 0"}
  - {name: T_line1R, value: "length(line1R) > L_line ? max(0, k_line*(length(line1R) - L_line) + min(k_line*(length(line1R) - L_line), c_line*lrate(line1R))) : 0"}
  - {name: T_line2L, value: "length(line2L) > L_line ? max(0, k_line*(length(line2L) - L_line) + min(k_line*(length(line2L) - L_line), c_line*lrate(line2L))) : 0"}
  - {name: T_line2R, value: "length(line2R) > L_line ? max(0, k_line*(length(line2R) - L_line) + min(k_line*(length(line2R) - L_line), c_line*lrate(line2R))) : 0"}
  - {name: T_tie01, value: "length(tie01) > L_tie ? max(0, k_line*(length(tie01) - L_tie) + min(k_line*(length(tie01) - L_tie), c_line*lrate(tie01))) : 0"}
  - {name: T_tie12, value: "length(tie12) > L_tie ? max(0, k_line*(length(tie12) - L_tie) + min(k_line*(length(tie12) - L_tie), c_line*lrate(tie12))) : 0"}
  - {name: T_tie20, value: "length(tie20) > L_tie ? max(0, k_line*(length(tie20) - L_tie) + min(k_line*(length(tie20) - L_tie), c_line*lrate(tie20))) : 0"}

  - {name: T_seam01, value: "length(seam01) > L_seam ? max(0, k_line*(length(seam01) - L_seam) + min(k_line*(length(seam01) - L_seam), c_line*lrate(seam01))) : 0"}
  - {name: T_seam12, value: "length(seam12) > L_seam ? max(0, k_line*(length(seam12) - L_seam) + min(k_line*(length(seam12) - L_seam), c_line*lrate(seam12))) : 0"}
  - {name: T_seam20, value: "length(seam20) > L_seam ? max(0, k_line*(length(seam20) - L_seam) + min(k_line*(length(seam20) - L_seam), c_line*lrate(seam20))) : 0"}
  # Precession. The canopy's axis a: from the mean of the three points 1 m below the apex on each
  # panel's z axis (the panels flap a little about the apex) to the apex. axis_x, axis_y: its
  # horizontal components over |a| (sin tilt cos azimuth, sin tilt sin azimuth); tilt_deg: its angle
  # from the vertical; azimuth_deg: the direction it leans to; precession_rate: d(azimuth)/dt =
  # (a_x a_y' - a_y a_x')/(a_x^2 + a_y^2), from the points' velocities (rad/s, + counter-clockwise seen from above).
  - {name: axis_x, value: "(px(panel0, apex) - (px(panel0, axis_low) + px(panel1, axis_low) + px(panel2, axis_low))/3)/sqrt((px(panel0, apex) - (px(panel0, axis_low) + px(panel1, axis_low) + px(panel2, axis_low))/3)^2 + (py(panel0, apex) - (py(panel0, axis_low) + py(panel1, axis_low) + py(panel2, axis_low))/3)^2 + (pz(panel0, apex) - (pz(panel0, axis_low) + pz(panel1, axis_low) + pz(panel2, axis_low))/3)^2)"}
  - {name: axis_y, value: "(py(panel0, apex) - (py(panel0, axis_low) + py(panel1, axis_low) + py(panel2, axis_low))/3)/sqrt((px(panel0, apex) - (px(panel0, axis_low) + px(panel1, axis_low) + px(panel2, axis_low))/3)^2 + (py(panel0, apex) - (py(panel0, axis_low) + py(panel1, axis_low) + py(panel2, axis_low))/3)^2 + (pz(panel0, apex) - (pz(panel0, axis_low) + pz(panel1, axis_low) + pz(panel2, axis_low))/3)^2)"}
  - {name: tilt_deg, value: "atan2(sqrt((px(panel0, apex) - (px(panel0, axis_low) + px(panel1, axis_low) + px(panel2, axis_low))/3)^2 + (py(panel0, apex) - (py(panel0, axis_low) + py(panel1, axis_low) + py(panel2, axis_low))/3)^2), (pz(panel0, apex) - (pz(panel0, axis_low) + pz(panel1, axis_low) + pz(panel2, axis_low))/3))*180/pi"}
  - {name: azimuth_deg, value: "atan2((py(panel0, apex) - (py(panel0, axis_low) + py(panel1, axis_low) + py(panel2, axis_low))/3), (px(panel0, apex) - (px(panel0, axis_low) + px(panel1, axis_low) + px(panel2, axis_low))/3))*180/pi"}
  - {name: precession_rate, value: "((px(panel0, apex) - (px(panel0, axis_low) + px(panel1, axis_low) + px(panel2, axis_low))/3)*(pvy(panel0, apex) - (pvy(panel0, axis_low) + pvy(panel1, axis_low) + pvy(panel2, axis_low))/3) - (py(panel0, apex) - (py(panel0, axis_low) + py(panel1, axis_low) + py(panel2, axis_low))/3)*(pvx(panel0, apex) - (pvx(panel0, axis_low) + pvx(panel1, axis_low) + pvx(panel2, axis_low))/3))/((px(panel0, apex) - (px(panel0, axis_low) + px(panel1, axis_low) + px(panel2, axis_low))/3)^2 + (py(panel0, apex) - (py(panel0, axis_low) + py(panel1, axis_low) + py(panel2, axis_low))/3)^2)"}
  # panel 0's angle of attack (deg): the argument of its tables
  - {name: alpha0_deg, value: "alpha(aero0)*180/pi"}
render:
  size: [1280, 720]
  shadows: false      # no ground to fall on: the canopy's shadow on its own lines and crate is not seen, and the
                      # shadow pass cost 25 % of the render (bench/scenes/results.md)
  ground: false       # the ground is 800 m below: a grid at the motion's lowest point would be a false floor
  # Both cameras follow the plate and look at it, from the side (level with it) and from above
  # the canopy (the side view aims 3 m above the plate).
  cameras:
    side_chase: {follow: plate, offset: [15, -16, 0.5], target_offset: [0, 0, 3.0], fov: 40}
    above: {follow: plate, offset: [1.5, -6.0, 24.0], fov: 40}
  views: [side_chase, above]
  trails:
    - {body: panel0, point: corner_left, color: "#c0401a"}
    - {body: crate, point: corner, color: "#5060a0"}
  strip: {count: 5, view: side_chase}
  plots:
    - {name: spin, y: [spin_canopy, spin_axis, spin_plate, spin_crate], title: "Spin rate (rad/s): canopy about z and about its own axis, plate, crate"}
    - {name: precession, y: [tilt_deg, precession_rate], title: "Canopy axis: tilt from the vertical (deg) and precession rate of its azimuth (rad/s)"}
    - {name: coning, y: [axis_x, axis_y], title: "Canopy axis: horizontal components of the unit axis (sin tilt), a quarter turn apart while it cones"}
    - {name: descent, y: [descent_speed, v_steady], title: "Descent speed and the steady estimate sqrt(2W/(rho CD S)) (m/s)"}
    - {name: tensions, y: [T_line0L, T_line0R, T_line1L, T_line1R, T_line2L, T_line2R, T_tie01, T_tie12, T_tie20, T_seam01, T_seam12, T_seam20], title: "String tensions (N)"}
