// The paper's applications (scenes/parachute.yaml, scenes/aircraft.yaml) against bands from their
// physics: steady descent, spin, precession and string loads of the parachute, and the static and peak loads
// of the aircraft's gear over the bump (the peak against an independent quarter-car integration).
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "solver/integrate/simulate.h"
#include "solver/spec/load_scene.h"
#include "tests/support/model_builder.h"
#include "tests/support/paths.h"

namespace gimbal {
namespace {

using test::parameter;

// One simulated run with its outputs.csv columns looked up by name.
struct SceneRun {
  Model model;
  FrameRecorder rec;
  std::vector<std::string> columns;
  double at(const FrameData& f, const std::string& col) const {
    const auto it = std::find(columns.begin(), columns.end(), col);
    if (it == columns.end()) {
      ADD_FAILURE() << "no output column " << col;
      return NAN;
    }
    return f.outputs[size_t(it - columns.begin())];
  }
  const FrameData& frame_at(double t) const {
    size_t k = 0;
    while (k + 1 < rec.frames.size() && rec.frames[k].t < t - 1e-9) ++k;
    return rec.frames[k];
  }
};

SceneRun run_scene(const std::string& file, const std::vector<std::pair<std::string, double>>& set, double end_time) {
  SceneRun r;
  r.model = load_scene((test::scenes_dir() / file).string(), set);
  r.model.simulation.end_time = end_time;
  const SimulationResult res = simulate(r.model, {}, &r.rec);
  EXPECT_TRUE(res.ok) << res.error;
  r.columns = output_columns(r.model);
  return r;
}

// Mean of an output column over the frames with t >= t0.
double mean_after(const SceneRun& r, const std::string& col, double t0) {
  double sum = 0;
  int n = 0;
  for (const FrameData& f : r.rec.frames)
    if (f.t >= t0 - 1e-9) {
      sum += r.at(f, col);
      ++n;
    }
  return n ? sum / n : NAN;
}

// Parachute, friction off. Each panel's aerodynamic element has drag C_D(alpha) along the relative
// air velocity, radial lift C_L(alpha) and side force C_T perpendicular to it. The tables make the
// canopy statically unstable at alpha = 0 (scenes/parachute.yaml), so it cones: its axis leans and
// precesses about the vertical while the canopy spins.
//
// Descent. A panel descends at v_z and moves tangentially at v_t with the spin; the side force leans
// by beta = atan(v_t / v_z). Tangentially C_D v_t = C_T v_z, so v_t = r v_z, r = C_T / C_D; vertically
// the three panels carry W, which gives v_z = v_ss (1 + r^2)^(-3/4) at alpha = 0 (v_ss = sqrt(2W/(rho
// C_D S)), the v_steady column). Coning, each panel meets the air at alpha_k (+-10 deg) and its
// axial coefficient C_D cos a - C_L sin a becomes C_D + c2 alpha^2 on average over the panels, with
// C_L = C_R - 2(C_D + K_N) alpha and C_D(alpha) = C_D (1 - k_D alpha^2) to second order:
// c2 = 2(C_D + K_N) - k_D C_D - C_D/2. The panels carry the weight at a lower speed,
// v_z = v_ss (1 + r^2)^(-3/4) (1 + c2 <alpha^2> / C_D)^(-1/2), with <alpha^2> of panel 0 from the run.
// Spin: about the canopy's own axis w = r v_z / r_c, r_c the radius of the panels' centroids.
// The descent ratio v_z / v_ss of the coning canopy (above), with <alpha^2> over t >= t0.
double coned_descent_ratio(const SceneRun& r, double t0) {
  const double CD = parameter(r.model, "CD"), ratio = parameter(r.model, "CT") / CD;
  double alpha2 = 0;
  int n = 0;
  for (const FrameData& f : r.rec.frames)
    if (f.t >= t0 - 1e-9) {
      const double a = r.at(f, "alpha0_deg") * M_PI / 180;
      alpha2 += a * a;
      ++n;
    }
  alpha2 /= n;
  const double c2 = 2 * (CD + parameter(r.model, "K_N")) - parameter(r.model, "k_D") * CD - CD / 2;
  return std::pow(1 + ratio * ratio, -0.75) / std::sqrt(1 + c2 * alpha2 / CD);
}

double mean_descent_ratio(const SceneRun& r, double t0) {
  double sum = 0;
  int n = 0;
  for (const FrameData& f : r.rec.frames)
    if (f.t >= t0 - 1e-9) {
      sum += r.at(f, "descent_speed") / r.at(f, "v_steady");
      ++n;
    }
  return sum / n;
}

TEST(PaperScenes, ParachuteConesSpinsAndDescendsAtTheSteadySpeed) {
  const SceneRun r = run_scene("parachute.yaml", {}, 12.0);
  auto p = [&](const char* n) { return parameter(r.model, n); };
  const double CD = p("CD"), CT = p("CT"), r_c = p("cx_p");
  const double ratio = CT / CD;
  const double factor = std::pow(1 + ratio * ratio, -0.75);
  const double t0 = 6.0;   // the coning is steady from about 4 s
  const double coned = coned_descent_ratio(r, t0);
  // measured over 6-12 s: v_z/v_ss = 0.97507 against 0.97490 (alpha_rms 7.5 deg; 0.98687 uncorrected)
  const double ratio_mean = mean_descent_ratio(r, t0);
  EXPECT_NEAR(ratio_mean, coned, 0.002);
  EXPECT_LT(ratio_mean, factor - 0.005);   // the coning's correction is seen (1.2 %)
  // descent speed reached within 2 % by 3 s from 15 m/s: the time constant is about v_ss/g = 1 s
  const FrameData& f3 = r.frame_at(3.0);
  EXPECT_NEAR(r.at(f3, "descent_speed") / r.at(f3, "v_steady"), coned, 0.02);
  // spin about the canopy's axis after 2 s and over 6-12 s, against w = r v_z / r_c (measured
  // 0.7330 against 0.7435 rad/s at 2 s, 0.973 of it on average: the coning's cross-flow adds to the
  // panels' drag against the spin)
  const FrameData& f2 = r.frame_at(2.0);
  EXPECT_NEAR(r.at(f2, "spin_axis"), ratio * r.at(f2, "descent_speed") / r_c, 0.05 * r.at(f2, "spin_axis"));
  const double w_mean = mean_after(r, "spin_axis", t0), w_pred = ratio * mean_after(r, "descent_speed", t0) / r_c;
  EXPECT_NEAR(w_mean, w_pred, 0.05 * w_pred);
  // precession: the axis leans by a steady angle below the trim angle alpha_t (the orbit's own speed
  // tilts the flow, so the canopy meets the air at about 10 deg while its axis leans 6.6 deg; measured
  // 6.43-6.83 deg), and its azimuth turns steadily (measured -2.10 to -2.53 rad/s, mean -2.33: the
  // coning runs against the spin). A canopy with constant coefficients (main before the tables) came
  // back to the vertical within 4 s.
  const double alpha_t = p("alpha_t");
  const double prec = mean_after(r, "precession_rate", t0);
  double az_start = NAN, az_prev = 0, az_unwrapped = 0, t_start = 0, t_end = 0;
  for (const FrameData& f : r.rec.frames) {
    if (f.t < t0 - 1e-9) continue;
    EXPECT_GT(r.at(f, "tilt_deg"), 0.5 * alpha_t) << "t = " << f.t;
    EXPECT_LT(r.at(f, "tilt_deg"), alpha_t) << "t = " << f.t;
    EXPECT_NEAR(r.at(f, "precession_rate"), prec, 0.15 * std::abs(prec)) << "t = " << f.t;
    const double az = r.at(f, "azimuth_deg") * M_PI / 180;
    if (std::isnan(az_start)) {
      az_start = az_unwrapped = az;
      t_start = f.t;
    } else {
      az_unwrapped += std::remainder(az - az_prev, 2 * M_PI);
    }
    az_prev = az;
    t_end = f.t;
  }
  EXPECT_LT(prec, -1.0);   // more than a turn per 6.3 s
  // the rate output agrees with the azimuth it differentiates (over 2.2 turns; measured 0.3 %)
  EXPECT_NEAR((az_unwrapped - az_start) / (t_end - t_start), prec, 0.01 * std::abs(prec));
  // friction off: the swivel passes no torque, so the plate turns with the canopy and the swivel
  // slips at about the canopy's rate (measured -0.94 against 0.68 rad/s); the crate is turned only
  // by the geometry of the leaning, precessing chain, against the spin (measured -0.26 rad/s)
  EXPECT_LT(mean_after(r, "swivel_rate", t0), -0.5 * mean_after(r, "spin_canopy", t0));
  EXPECT_LT(mean_after(r, "spin_crate", t0), 0.0);
  // the six rigging lines carry the plate, links and crate. Vertically, 6 T cos(beta) = W_below,
  // with cos(beta) = z_drop / L_line at the lines' unloaded geometry; the coning adds the orbit's
  // centripetal load (measured 1976.3 N for the six against 1962.6 N)
  const double W_below = (p("m_crate") + p("m_plate") + 2 * p("m_link")) * p("g");
  const double T_line = W_below / (6 * p("z_drop") / p("L_line"));
  double T_sum = 0;
  for (const char* line : {"T_line0L", "T_line0R", "T_line1L", "T_line1R", "T_line2L", "T_line2R"}) {
    const double T = mean_after(r, line, t0);
    EXPECT_NEAR(T, T_line, 0.03 * T_line) << line;
    T_sum += T;
  }
  EXPECT_NEAR(T_sum, 6 * T_line, 0.015 * 6 * T_line);
  // the inflating force holds every tie taut after the snatch (measured at least 25 N after 3 s)
  for (const FrameData& f : r.rec.frames) {
    if (f.t <= 3.0) continue;
    for (const char* tie : {"T_tie01", "T_tie12", "T_tie20", "T_seam01", "T_seam12", "T_seam20"})
      EXPECT_GT(r.at(f, tie), 1.0) << tie << " at t = " << f.t;
  }
}

// With friction on, the swivel passes a torque mu (r_b |F_axial| + R_p |F_radial|), linear below
// the stiction velocity w_slip. The axial load is about the weight below the plate, W = 1491 N,
// so tau_0 = mu r_b W = 4.5 N m. It spins the crate (Jzz = 20.5 kg m^2) up at about
// tau_0 / Jzz = 0.22 rad/s^2 against the run without friction until the slip falls below w_slip;
// after that the swivel sticks and the crate turns with the plate and canopy.
TEST(PaperScenes, ParachuteSwivelFrictionMakesTheCrateFollowTheSpin) {
  const SceneRun on = run_scene("parachute.yaml", {{"friction", 1}}, 12.0);
  const SceneRun off = run_scene("parachute.yaml", {{"friction", 0}}, 2.0);
  auto p = [&](const char* n) { return parameter(on.model, n); };
  const double W = (p("m_crate") + 2 * p("m_link")) * p("g");
  const double tau0 = p("mu") * p("r_b") * W;
  const double J = p("m_crate") * (1.0 * 1.0 + 0.8 * 0.8) / 12;
  // after 2 s of sliding: the spin gained over the run without friction is between half and all of
  // the Coulomb spin-up tau_0 t / J = 0.44 rad/s (the regularized law slides at less than the full
  // torque near the end; measured 0.340: 0.114 with friction, -0.226 without)
  const double gained = on.at(on.frame_at(2.0), "spin_crate") - off.at(off.frame_at(2.0), "spin_crate");
  EXPECT_GT(gained, 0.5 * tau0 * 2.0 / J);
  EXPECT_LT(gained, 1.0 * tau0 * 2.0 / J);
  // over 6-12 s the swivel has stuck (measured mean rate -0.028 rad/s, within w_slip = 0.3) and the
  // crate turns with the canopy (measured 0.626 against 0.676 rad/s about z: the leaning chain's
  // geometry still turns it back a little, as it does at -0.26 rad/s without friction)
  const double t0 = 6.0;
  EXPECT_LT(std::abs(mean_after(on, "swivel_rate", t0)), 0.1);
  EXPECT_GT(mean_after(on, "spin_crate", t0), 0.85 * mean_after(on, "spin_canopy", t0));
  // the descent and the coning do not care: the same steady balance and lean as without friction
  // (measured 0.97505 against 0.97485; lean 6.57 deg on average, 6.60 without)
  EXPECT_NEAR(mean_descent_ratio(on, t0), coned_descent_ratio(on, t0), 0.002);
  EXPECT_GT(mean_after(on, "tilt_deg", t0), 0.5 * p("alpha_t"));
  EXPECT_LT(mean_after(on, "tilt_deg", t0), p("alpha_t"));
}

// Independent check of the gear's peak: a quarter-car with the airframe held fixed (it is 50
// times heavier than the wheel and piston, and the pulse lasts about 0.07 s). The unsprung mass
// m_u = wheel + piston rides on the point-follower tire over z_r = H/2 (1 + cos(2 pi xi / D)) and
// under the oleo (static load plus k_s z + c_s z'). RK4 at 1e-6 s.
double quarter_car_peak_tire_force(const Model& m, double t_end) {
  auto p = [&](const char* n) { return parameter(m, n); };
  const double mu = 8 + 12, g = p("g"), v = p("v_ref"), H = p("H_b"), D = p("D_b");
  const double k_t = p("k_tmain"), c_t = p("c_tmain"), k_s = p("k_main"), c_s = p("c_main");
  const double F_s0 = p("F_main");
  const double d0 = (F_s0 + mu * g) / k_t;        // static tire deflection
  const double x0 = p("x_main") - p("x_b");       // the wheel's position relative to the bump at t = 0
  auto road = [&](double t, double* rate) {
    const double xi = x0 + v * t;
    if (std::abs(xi) >= D / 2) {
      *rate = 0;
      return 0.0;
    }
    *rate = -H * M_PI / D * std::sin(2 * M_PI * xi / D) * v;
    return H / 2 * (1 + std::cos(2 * M_PI * xi / D));
  };
  auto tire = [&](double t, double z, double zd) {
    double zr_dot = 0;
    const double zr = road(t, &zr_dot);
    const double d = d0 + zr - z;                 // z: the wheel's rise from its static height
    return d > 0 ? std::max(0.0, k_t * d + c_t * (zr_dot - zd)) : 0.0;
  };
  auto acc = [&](double t, double z, double zd) { return (tire(t, z, zd) - F_s0 - k_s * z - c_s * zd - mu * g) / mu; };
  double t = 0, z = 0, zd = 0, peak = 0;
  const double h = 1e-6;
  while (t < t_end) {
    const double k1v = acc(t, z, zd), k1x = zd;
    const double k2v = acc(t + h / 2, z + h / 2 * k1x, zd + h / 2 * k1v), k2x = zd + h / 2 * k1v;
    const double k3v = acc(t + h / 2, z + h / 2 * k2x, zd + h / 2 * k2v), k3x = zd + h / 2 * k2v;
    const double k4v = acc(t + h, z + h * k3x, zd + h * k3v), k4x = zd + h * k3v;
    z += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    zd += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    t += h;
    peak = std::max(peak, tire(t, z, zd));
  }
  return peak;
}

// The left main axle's load at the steady roll: the static share of the airframe's weight plus the
// piston's (moments about the axles), less the load the steady forces move to the nose gear. The
// rolling resistance c_rr W acts at the ground and the thrust that balances it and the drag D acts
// 0.15 m above the CG (the propeller hub), so about the main contact line the thrust's moment is
// not cancelled: ΔN_nose = (D 0.15 + c_rr W (z_cg + 0.15)) / wheelbase, half of it from each main.
double steady_main_load(const Model& m) {
  auto p = [&](const char* n) { return parameter(m, n); };
  const double drag = 0.5 * 1.225 * p("CdS") * p("v_ref") * p("v_ref"), rolling = p("c_rr") * 1055 * p("g");
  const double to_nose = (drag * 0.15 + rolling * (p("z_cg") + 0.15)) / (p("x_nose") - p("x_main"));
  return p("F_main") + 8 * p("g") - to_nose / 2;
}

// At 1000 frames/s this run once stopped at 2.095 s, just after the wheel leaves the runway: a frame
// fell inside a step whose partition was ill conditioned and failed the branch check meant for the
// integrator's trial points (docs/method.md §4.4).
TEST(PaperScenes, AircraftGearCarriesItsStaticLoadAndPeaksOverTheBump) {
  const SceneRun r = run_scene("aircraft.yaml", {{"fps", 1000}}, 2.4);
  const Model& m = r.model;
  // before the bump: the steady balance (measured within 9 N of 3581.7 N; 61 N of the static
  // 3642.6 N go to the nose: the rolling resistance's and the thrust line's moments)
  const double static_main = steady_main_load(m);
  const double t_hit = (parameter(m, "x_b") - parameter(m, "D_b") / 2 - parameter(m, "x_main")) / parameter(m, "v_ref");
  double peak_gear = 0, peak_tire = 0, worst_static = 0, worst_speed = 0;
  for (const FrameData& f : r.rec.frames) {
    if (f.t > 1.0 && f.t < t_hit - 0.01) {   // after the pitch transient of the start (24 N at 0.75 s)
      worst_static = std::max(worst_static, std::abs(r.at(f, "gear_load_left") - static_main));
      worst_speed = std::max(worst_speed, std::abs(r.at(f, "speed") - parameter(m, "v_ref")));
    }
    peak_gear = std::max(peak_gear, r.at(f, "gear_load_left"));
    peak_tire = std::max(peak_tire, r.at(f, "Fz_tire_left"));
  }
  EXPECT_LT(worst_static, 0.005 * static_main);
  EXPECT_LT(worst_speed, 0.01);   // m/s: the speed loop holds 15 m/s
  // the peak lies between a wheel that follows the bump (static + a fraction of k_t H) and a wheel
  // that does not move at all (static + k_t H): measured peak gear load 12.22 kN, 3.4 x static
  const double k_tH = parameter(m, "k_tmain") * parameter(m, "H_b");
  EXPECT_GT(peak_gear, static_main + 0.3 * k_tH);
  EXPECT_LT(peak_gear, static_main + 1.0 * k_tH);
  // and the full model's peak tire force agrees with the quarter-car's within 5 % (measured: 13.03
  // kN against 13.26 kN): over 0.07 s the airframe hardly moves. The quarter-car's tire is a point
  // follower; the scene's is the disc on the road, which touches the bump where its flank meets the
  // disc and pushes along the normal. The bump's crest radius D²/(2π² H) = 0.63 m exceeds the
  // tire's 0.22 m, so the disc touches at one point near the point follower's and the peaks agree
  // (1.7 % lower: the normal leans with the slope, and contact starts earlier, ahead of the axle).
  const double qc = quarter_car_peak_tire_force(m, 2.4);
  EXPECT_NEAR(peak_tire, qc, 0.05 * qc);
  // the other main gear only feels the airframe's roll and heave: it changes far less (measured
  // 500 N against the left's 8.6 kN)
  double worst_right = 0;
  for (const FrameData& f : r.rec.frames) worst_right = std::max(worst_right, std::abs(r.at(f, "gear_load_right") - static_main));
  EXPECT_LT(worst_right, 0.25 * (peak_gear - static_main));
  // the disc touches the bump ahead of the axle on the way up (the contact point leads the centre:
  // measured up to 0.040 m), and behind it on the way down (0.030 m, then the wheel leaves the runway)
  double lead = 0, lag = 0;
  for (const FrameData& f : r.rec.frames) {
    lead = std::max(lead, r.at(f, "contact_x_left"));
    lag = std::min(lag, r.at(f, "contact_x_left"));
  }
  EXPECT_GT(lead, 0.02);
  EXPECT_LT(lag, -0.02);
}

}  // namespace
}  // namespace gimbal
