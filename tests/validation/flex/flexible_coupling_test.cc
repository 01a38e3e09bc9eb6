// Flexible bodies coupled into the multibody solver (docs/method.md §7, docs/flexible.md): a
// Craig–Bampton cantilever under a tip step load against the Euler–Bernoulli closed forms
// (static deflection P L³ / 3EI, first period from β₁L = 1.8751), a flexible pendulum that keeps
// its energy and tends to the rigid compound pendulum as the beam stiffens, the rigid limit
// (modes: 0) equal to the same rigid body, and the model.json / trajectory contract.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/math/euler_params.h"
#include "solver/integrate/simulate.h"
#include "solver/spec/load_scene.h"

namespace gimbal {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A 2 m steel rod (d = 50 mm) clamped at x = 0, loaded at the tip by P along −z from t = 0.
std::string cantilever_scene(double P, int modes, double zeta, double end_time) {
  return R"(format: gimbal-scene/1
name: cantilever
gravity: [0, 0, 0]
flexible_bodies:
  - name: beam
    beam:
      nodes: [[0, 0, 0], [2, 0, 0]]
      elements: 20
      section: {circle: 0.05}
      material: {E: 2.1e11, G: 8.1e10, density: 7850}
    modes: )" + std::to_string(modes) +
         R"(
    craig_bampton: true
    damping_ratio: )" + std::to_string(zeta) +
         R"(
    points: {tip: {node: 20}}
joints:
  - {name: root, type: fixed, body1: ground, body2: beam, at: [0, 0, 0]}
forces:
  - {name: load, type: force, body: beam, point: tip, force: [0, 0, )" +
         std::to_string(-P) + R"(]}
simulation: {end_time: )" + std::to_string(end_time) +
         R"(, frame_rate: 2000, integrator: adams, tolerance: 1.0e-9}
)";
}

struct Rod {
  double L = 2, d = 0.05, E = 2.1e11, rho = 7850;
  double I() const { return kPi * std::pow(d, 4) / 64; }
  double A() const { return kPi * d * d / 4; }
};

// The tip's global z from a frame: r + A (s̄_tip + Φ_tip a).
double tip_z(const Model& m, const FrameData& f) {
  const Body& b = m.bodies[0];
  const flex::ModalBody& fb = *b.flexible;
  const int tip = fb.num_nodes() - 1;
  const Vec3 r = f.q.segment<3>(0);
  const Vec4 p = f.q.segment<4>(3);
  const VecX a = f.q.segment(7, fb.num_modes());
  return (r + rotation_matrix(p) * (fb.nodes_local[static_cast<size_t>(tip)] + fb.Phi_node(tip) * a)).z();
}

// The tip's static z deflection under P along −z that the kept modes give with the root node
// clamped, from the linearized clamp (frame translation r, small rotation θ, modes a):
//   r + θ × s̄₀ + Φ₀ a = 0,  θ + Ψ₀ a = 0  ⇒  u_tip = B a,  B = Φ_tip − Φ₀ + (s̄_tip − s̄₀)~ Ψ₀,
//   K a = Bᵀ F (K = diag ω²).
double clamped_static_tip_z(const flex::ModalBody& fb, double P) {
  const int tip = fb.num_nodes() - 1;
  const Vec3 d = fb.nodes_local[static_cast<size_t>(tip)] - fb.nodes_local[0];
  const MatX B = fb.Phi_node(tip) - fb.Phi_node(0) + tilde(d) * fb.Psi_node(0);
  const VecX a = (B.transpose() * Vec3(0, 0, -P)).cwiseQuotient(fb.omega2);
  return (B * a).z();
}

TEST(FlexibleCoupling, CantileverTipLoadSettlesAtTheStaticDeflection) {
  const Rod rod;
  const double P = 100;
  const double delta = P * std::pow(rod.L, 3) / (3 * rod.E * rod.I());  // 4.14 mm
  // ζ = 0.5 on every mode: settled to e^{−ζω₁t} ≈ 1e-12 of the step by 1.5 s
  const Model m = load_scene_from_string(cantilever_scene(P, 4, 0.5, 4.0), "cantilever.yaml");
  ASSERT_TRUE(m.bodies[0].flexible);
  FrameRecorder rec;
  const SimulationResult r = simulate(m, {}, &rec);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.dof, 4);  // the clamp takes the 6 frame freedoms: 4 modal coordinates remain
  const double z_end = tip_z(m, rec.frames.back());
  // The integrated run comes to rest where the linearized clamp of its own modes says (the
  // residual swing at 4 s is below 1e-4 of the deflection) ...
  EXPECT_NEAR(z_end, clamped_static_tip_z(*m.bodies[0].flexible, P), 3e-4 * delta);
  // ... and four modes of a round rod are two bending pairs; the two in the load plane carry
  // 12/(β₁L)⁴ + 12/(β₂L)⁴ = 99.54 % of a cantilever's tip flexibility: P L³/3EI to 0.6 %.
  EXPECT_NEAR(-z_end, delta, 6e-3 * delta);
  EXPECT_LT(-z_end, delta);  // truncated modes are stiffer, never softer
}

TEST(FlexibleCoupling, CantileverFirstPeriodMatchesEulerBernoulli) {
  const Rod rod;
  const double P = 100;
  const double delta = P * std::pow(rod.L, 3) / (3 * rod.E * rod.I());
  const double beta = 1.87510407 / rod.L;
  const double f1 = beta * beta / (2 * kPi) * std::sqrt(rod.E * rod.I() / (rod.rho * rod.A()));  // 9.04 Hz
  // One mode, undamped: the tip swings between 0 and twice its (one-mode) static deflection at f₁.
  const Model m = load_scene_from_string(cantilever_scene(P, 1, 0.0, 1.0), "cantilever.yaml");
  FrameRecorder rec;
  const SimulationResult r = simulate(m, {}, &rec);
  ASSERT_TRUE(r.ok) << r.error;
  // Upward crossings of the mean (−δ₁) give the period.
  const double delta1 = -clamped_static_tip_z(*m.bodies[0].flexible, P);  // one mode's share (≈ 97 %)
  EXPECT_GT(delta1, 0.95 * delta);
  std::vector<double> crossings;
  for (size_t k = 1; k < rec.frames.size(); ++k) {
    const double z0 = tip_z(m, rec.frames[k - 1]) + delta1, z1 = tip_z(m, rec.frames[k]) + delta1;
    if (z0 < 0 && z1 >= 0) crossings.push_back(rec.frames[k - 1].t + (rec.frames[k].t - rec.frames[k - 1].t) * z0 / (z0 - z1));
  }
  ASSERT_GE(crossings.size(), 6u);
  const double period = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  // The reduced model's first clamped frequency (free-free modes spanning the Craig–Bampton
  // basis, then clamped by the joint) against the continuum's: within 0.1 %.
  EXPECT_NEAR(period * f1, 1.0, 1e-3) << "f = " << 1 / period << " Hz, closed form " << f1 << " Hz";
  double lowest = 0;
  for (const auto& f : rec.frames) lowest = std::min(lowest, tip_z(m, f));
  EXPECT_NEAR(-lowest, 2 * delta1, 0.01 * delta1);  // the step response overshoots to 2 δ₁
}

// A 1 m aluminium rod pinned at one end about y, released horizontally under gravity.
std::string pendulum_scene(double E, int modes, double end_time) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", E);
  return std::string(R"(format: gimbal-scene/1
name: flexible_pendulum
gravity: [0, 0, -9.81]
flexible_bodies:
  - name: rod
    beam:
      nodes: [[0, 0, 0], [1, 0, 0]]
      elements: 10
      section: {rectangle: [0.02, 0.01]}
      material: {E: )") + buf + R"(, G: 2.6e10, density: 2700}
    modes: )" + std::to_string(modes) + R"(
joints:
  - {name: pin, type: revolute, body1: ground, body2: rod, at: [0, 0, 0], axis: [0, 1, 0]}
simulation: {end_time: )" + std::to_string(end_time) + R"(, frame_rate: 100, integrator: adams, tolerance: 1.0e-9}
outputs:
  - {energy: true}
)";
}

// The rod's angle about the pin from its frame: atan2 of the frame's x axis.
double frame_angle(const FrameData& f) {
  const Mat3 A = rotation_matrix(Vec4(f.q.segment<4>(3)));
  return std::atan2(-A(2, 0), A(0, 0));
}

TEST(FlexibleCoupling, FlexiblePendulumKeepsItsEnergy) {
  const Model m = load_scene_from_string(pendulum_scene(7.0e9, 4, 2.0), "pendulum.yaml");
  FrameRecorder rec;
  const SimulationResult r = simulate(m, {}, &rec);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.dof, 5);  // the pin angle and 4 free-free modes
  // outputs: the energy block T, V, T + V, then the constraint error
  const double E0 = rec.frames.front().outputs[2];
  double drift = 0, swing = 0;
  for (const auto& f : rec.frames) {
    drift = std::max(drift, std::abs(f.outputs[2] - E0));
    swing = std::max(swing, std::abs(f.outputs.front()));
  }
  // T reaches m g L/2 ≈ 0.265 J; the integrator at 1e-9 keeps T + V to 1e-6 of that.
  EXPECT_GT(swing, 0.2);
  EXPECT_LT(drift, 1e-6 * swing) << "energy drift " << drift << " J";
}

TEST(FlexibleCoupling, StiffeningPendulumTendsToTheRigidOne) {
  // Zero modes: exactly the rigid compound pendulum (θ̈ = −(3g / 2L) cos θ).
  const double t_end = 0.5;
  FrameRecorder rigid;
  {
    const Model m = load_scene_from_string(pendulum_scene(7.0e10, 0, t_end), "pendulum.yaml");
    ASSERT_TRUE(simulate(m, {}, &rigid).ok);
  }
  // The closed form at t_end from RK4 of θ̈ = (3g/2L) cos θ (θ down-positive about +y).
  double th = 0, om = 0;
  const double h = 1e-5, c = 3 * 9.81 / 2;
  for (double t = 0; t < t_end - 0.5 * h; t += h) {
    auto f = [&](double x) { return c * std::cos(x); };
    const double k1 = om, l1 = f(th), k2 = om + 0.5 * h * l1, l2 = f(th + 0.5 * h * k1);
    const double k3 = om + 0.5 * h * l2, l3 = f(th + 0.5 * h * k2), k4 = om + h * l3, l4 = f(th + h * k3);
    th += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    om += h / 6 * (l1 + 2 * l2 + 2 * l3 + l4);
  }
  EXPECT_NEAR(frame_angle(rigid.frames.back()), th, 1e-7);
  // With 4 modes the frame angle differs from the rigid one by O(1/E): a tenfold stiffer rod gives
  // about a tenth of the difference (quasi-static sag; factor between 5 and 20 allowed).
  double diff[2];
  const double E[2] = {7.0e8, 7.0e9};
  for (int k = 0; k < 2; ++k) {
    FrameRecorder rec;
    const Model m = load_scene_from_string(pendulum_scene(E[k], 4, t_end), "pendulum.yaml");
    ASSERT_TRUE(simulate(m, {}, &rec).ok);
    diff[k] = std::abs(frame_angle(rec.frames.back()) - th);
  }
  EXPECT_GT(diff[0], 1e-6);
  EXPECT_GT(diff[0] / diff[1], 5.0) << diff[0] << " " << diff[1];
  EXPECT_LT(diff[0] / diff[1], 20.0) << diff[0] << " " << diff[1];
}

TEST(FlexibleCoupling, BadFlexibleInputNamesTheLine) {
  const std::string bad = R"(format: gimbal-scene/1
name: bad
flexible_bodies:
  - name: rod
    beam:
      nodes: [[0, 0, 0], [1, 0, 0]]
      elements: 4
      section: {rectangle: [0.02, 0.01]}
      material: {E: 7.0e10, G: 2.6e10, density: 2700}
    points: {tip: {node: 9}}
joints:
  - {name: pin, type: revolute, body1: ground, body2: rod, at: [0, 0.5, 0], axis: [0, 1, 0]}
)";
  try {
    load_scene_from_string(bad, "bad.yaml");
    FAIL() << "accepted a node that does not exist and a joint off the beam";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("bad.yaml:10:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("node 9 does not exist"), std::string::npos) << msg;
  }
}

}  // namespace
}  // namespace gimbal

namespace gimbal {
namespace {

// Kane's spin-up beam (Kane, Ryan & Banerjee, J. Guid. Control Dyn. 10(2), 1987): L = 10 m,
// ρA = 1.2 kg/m, EI = 14000 N m², clamped to a hub driven about z through
//   θ(t) = (Ω/T)(t²/2 + (T/2π)²(cos(2πt/T) − 1)) for t < T,  Ω (t − T/2) after.
std::string spin_up_scene(double Omega, double T, bool stiffening, double end_time) {
  char buf[2048];
  std::snprintf(buf, sizeof buf, R"yaml(format: gimbal-scene/1
name: spin_up
gravity: [0, 0, 0]
flexible_bodies:
  - name: blade
    beam:
      nodes: [[0, 0, 0], [10, 0, 0]]
      elements: 10
      section: {area: 4.0e-4, Iy: 2.0e-7, Iz: 2.0e-7, J: 4.0e-7}
      material: {E: 7.0e10, G: 2.7e10, density: 3000}
    modes: 4
    craig_bampton: true
    geometric_stiffening: %s
    points: {tip: {node: 10}}
joints:
  - name: hub
    type: revolute
    body1: ground
    body2: blade
    at: [0, 0, 0]
    axis: [0, 0, 1]
    drive: "t < %g ? (%g / %g) * (t^2 / 2 + (%g / 6.283185307179586)^2 * (cos(6.283185307179586 * t / %g) - 1)) : %g * (t - %g / 2)"
simulation: {end_time: %g, frame_rate: 50, integrator: adams, tolerance: 1.0e-8}
)yaml",
                stiffening ? "true" : "false", T, Omega, T, T, T, Omega, T, end_time);
  return buf;
}

// The tip's in-plane (chordwise) deflection in the hub frame, which turns by the drive angle θ(t)
// about z: y of R_z(θ)ᵀ (r + A (s̄_tip + Φ_tip a)). (The floating frame itself lags the hub: its
// free-free-like modes keep the deformed body's mean axis, not the root's tangent.)
double tip_chordwise(const Model& m, const FrameData& f, double Omega, double T) {
  const flex::ModalBody& fb = *m.bodies[0].flexible;
  const int tip = fb.num_nodes() - 1;
  const Vec3 p = f.q.segment<3>(0) + rotation_matrix(Vec4(f.q.segment<4>(3))) *
                                         (fb.nodes_local[static_cast<size_t>(tip)] + fb.Phi_node(tip) * f.q.segment(7, fb.num_modes()));
  const double t = f.t;
  const double th = t < T ? Omega / T * (t * t / 2 + std::pow(T / (2 * kPi), 2) * (std::cos(2 * kPi * t / T) - 1))
                          : Omega * (t - T / 2);
  return -std::sin(th) * p.x() + std::cos(th) * p.y();
}

TEST(FlexibleCoupling, SpinningBeamIsStiffenedAsSouthwellSays) {
  // Spun up to Ω = 2 rad/s in 5 s, then steady: the chordwise first mode of the rotating beam
  // vibrates at ω² = ω₀² + (K₁ − 1) Ω², Southwell's coefficient K₁ = 1.193 for the first mode of a
  // uniform cantilever (exact to O(Ω⁴): 0.1 % at Ω √(ρAL⁴/EI) = 1.85). The unstiffened linear
  // model would give ω² = ω₀² − Ω² instead (3.23 rad/s against 3.90).
  const double Omega = 2, w0 = 3.5160 * std::sqrt(14000 / (1.2 * 1e4));  // 3.798 rad/s
  const double w_expected = std::sqrt(w0 * w0 + 0.193 * Omega * Omega);
  const Model m = load_scene_from_string(spin_up_scene(Omega, 5, true, 16), "spin_up.yaml");
  ASSERT_FALSE(m.bodies[0].flexible->geometric.empty());
  FrameRecorder rec;
  const SimulationResult r = simulate(m, {}, &rec);
  ASSERT_TRUE(r.ok) << r.error;
  // mean of the residual swing after the spin-up, then its upward crossings
  double mean = 0;
  int n = 0;
  for (const auto& f : rec.frames)
    if (f.t > 6) mean += tip_chordwise(m, f, Omega, 5), ++n;
  mean /= n;
  std::vector<double> up;
  for (size_t k = 1; k < rec.frames.size(); ++k) {
    if (rec.frames[k - 1].t < 6) continue;
    const double y0 = tip_chordwise(m, rec.frames[k - 1], Omega, 5) - mean, y1 = tip_chordwise(m, rec.frames[k], Omega, 5) - mean;
    if (y0 < 0 && y1 >= 0) up.push_back(rec.frames[k - 1].t + 0.02 * y0 / (y0 - y1));
  }
  ASSERT_GE(up.size(), 4u);
  const double w = 2 * kPi * static_cast<double>(up.size() - 1) / (up.back() - up.front());
  EXPECT_NEAR(w / w_expected, 1.0, 0.01) << "ω = " << w << " rad/s, Southwell " << w_expected;
}

TEST(FlexibleCoupling, KaneSpinUpReturnsToTheUndeformedShape) {
  // Kane's case, Ω = 6 rad/s in T = 15 s, with the geometric stiffness: the tip lags the hub
  // while it accelerates and comes back when ε = θ̈ returns to 0 at T. Measured: the lag peaks at
  // 0.567 m at t ≈ 7 s and is 0.13 mm at T. Bands: the peak between 0.4 m and the unstiffened
  // quasi-static deflection under the peak angular acceleration (11 q₀L⁴/120EI with
  // q₀ = ρA ε_max L = 9.6 N/m: 0.63 m; stiffening lowers it), and within 2 mm of straight at T.
  // (Without stiffening this reduced model peaks at 0.68 m and does not run away: its floating
  // frame keeps the mean axis, docs/flexible.md §4.)
  const Model m = load_scene_from_string(spin_up_scene(6, 15, true, 15), "spin_up.yaml");
  FrameRecorder rec;
  const SimulationResult r = simulate(m, {}, &rec);
  ASSERT_TRUE(r.ok) << r.error;
  double worst = 0;
  for (const auto& f : rec.frames) worst = std::max(worst, std::abs(tip_chordwise(m, f, 6, 15)));
  EXPECT_LT(worst, 0.63);
  EXPECT_GT(worst, 0.4);
  EXPECT_LT(std::abs(tip_chordwise(m, rec.frames.back(), 6, 15)), 2e-3);
}

}  // namespace
}  // namespace gimbal

namespace gimbal {
namespace {

// Issue 14's steel strip (1 m, 20 × 2 mm, 24 elements), pinned at node 0 about y and released
// horizontally, with `modes` free-free modes (bench/flex/steel_strip_pendulum.yaml).
std::string steel_strip_scene(int modes, double end_time) {
  return R"(format: gimbal-scene/1
name: steel_strip_pendulum
gravity: [0, 0, -9.81]
flexible_bodies:
  - name: strip
    beam:
      nodes: [[0, 0, 0], [1, 0, 0]]
      elements: 24
      section: {rectangle: [0.020, 0.002], up: [0, 0, 1]}
      material: {E: 2.1e11, G: 8.1e10, density: 7850}
    modes: )" + std::to_string(modes) + R"(
joints:
  - {name: pin, type: revolute, body1: ground, body2: strip, at: [0, 0, 0], axis: [0, 1, 0]}
simulation: {end_time: )" + std::to_string(end_time) + R"(, frame_rate: 200, integrator: adams, tolerance: 1.0e-8}
)";
}

// The tip's transverse deflection relative to the strip's tangent at the pin (a cantilever's
// deflection; swing-plane component, body frame): u = Φ_tip a − Φ₀ a + (s̄_tip − s̄₀)~ Ψ₀ a.
double tip_deflection(const flex::ModalBody& fb, const FrameData& f) {
  const int tip = fb.num_nodes() - 1;
  const Vec3 d = fb.nodes_local[static_cast<size_t>(tip)] - fb.nodes_local[0];
  const VecX a = f.q.segment(7, fb.num_modes());
  return ((fb.Phi_node(tip) - fb.Phi_node(0) + tilde(d) * fb.Psi_node(0)) * a).z();
}

TEST(FlexibleCoupling, PendulumTipDeflectionConvergesAsModesAreAdded) {
  // The tip deflection u(t) over the first second (200 frames/s) with 2, 4, 6, 8, 10 modes. The
  // strip's modes (24 elements): 10.6, 29.3, 57.5, 95.0 Hz in the swing plane, 106 Hz out of it,
  // 142, 198, 264 Hz in it, 293 Hz out of it, 310 Hz torsion: 2, 4, 5, 7, 7 in-plane modes.
  // Measured, max over the frames of |u_m − u_next| (m): 2→4 5.26e-3, 4→6 8.78e-4, 6→8 7.98e-4,
  // 8→10 1.6e-9 (the two added modes are not excited by the planar swing); against 16 modes
  // (10 in-plane): 6.4e-3, 2.2e-3, 1.4e-3, 6.2e-4, 6.2e-4 for 2 … 10 modes.
  const int counts[5] = {2, 4, 6, 8, 10};
  std::vector<std::vector<double>> u(5);
  std::vector<double> t;
  for (int k = 0; k < 5; ++k) {
    const Model m = load_scene_from_string(steel_strip_scene(counts[k], 1.0), "strip.yaml");
    FrameRecorder rec;
    const SimulationResult r = simulate(m, {}, &rec);
    ASSERT_TRUE(r.ok) << r.error;
    for (const auto& f : rec.frames) u[static_cast<size_t>(k)].push_back(tip_deflection(*m.bodies[0].flexible, f));
    if (k == 0) for (const auto& f : rec.frames) t.push_back(f.t);
  }
  double diff[4];
  for (int k = 0; k < 4; ++k) {
    diff[k] = 0;
    for (size_t i = 0; i < t.size(); ++i) diff[k] = std::max(diff[k], std::abs(u[static_cast<size_t>(k)][i] - u[static_cast<size_t>(k) + 1][i]));
    std::printf("modes %d -> %d: max |Δu_tip| over 1 s = %.3e m\n", counts[k], counts[k + 1], diff[k]);
  }
  EXPECT_GT(diff[0], diff[1]);
  EXPECT_GT(diff[1], diff[2]);
  EXPECT_GT(diff[2], diff[3]);
  EXPECT_LT(diff[0], 1e-2);
  EXPECT_LT(diff[1], 0.25 * diff[0]);
  EXPECT_LT(diff[2], 1.5e-3);
  EXPECT_LT(diff[3], 1e-7);  // only out-of-plane modes added
  // The size of u: released from rest, the strip first sees the load ρA(g − θ̈x) with
  // θ̈ = 3g/2L, which as a cantilever's static load gives ρAgL⁴/EI (1/8 − 1.5 · 11/120) = −13.7 mm
  // at the tip; suddenly applied, the first swing overshoots to about twice that. Measured with
  // 10 modes, the first 0.1 s: 26.6 mm (3 % below 27.5 mm); allowed 10 %.
  const double EI = 2.1e11 * 0.02 * std::pow(0.002, 3) / 12, rhoA = 7850 * 0.02 * 0.002;
  const double u_static = rhoA * 9.81 / EI * (1.0 / 8 - 1.5 * 11.0 / 120);
  double first = 0;
  for (size_t i = 0; i < t.size() && t[i] <= 0.1; ++i) first = std::max(first, std::abs(u[4][i]));
  std::printf("first-swing peak %.4f m, twice the quasi-static %.4f m\n", first, 2 * std::abs(u_static));
  EXPECT_NEAR(first, 2 * std::abs(u_static), 0.1 * 2 * std::abs(u_static));
}

// The point measures of a flexible body's point are its deformed place (docs/method.md §7.5): the
// strip's tip, pz(strip, tip) = (r + A(s̄ + Φa)).z, with pvx/pvz the time derivatives of px/pz and
// pax/paz those of pvx/pvz, checked by five-point central differences over the frames (2000/s,
// 4 modes up to 95 Hz: truncation (ωh)⁴/30 ≈ 3e-4 of the highest mode's share; tolerance 1e-11).
// Measured: position 0, velocity 8.3e-7 m/s of 3.36 m/s, acceleration 4e-4 m/s² of 24.9 m/s².
// The deformation's share, which the measures used to leave out (they gave the floating frame's
// point): 4.3 mm of tip position and 0.135 m/s of tip velocity off the mean axes.
TEST(FlexibleCoupling, PointMeasuresOfAFlexibleBodyFollowTheDeformation) {
  std::string scene = steel_strip_scene(4, 0.25);
  const auto replace = [&](const std::string& from, const std::string& to) {
    ASSERT_NE(scene.find(from), std::string::npos) << from;
    scene.replace(scene.find(from), from.size(), to);
  };
  replace("    modes: 4", "    modes: 4\n    points: {tip: {node: 24}}");
  replace("frame_rate: 200, integrator: adams, tolerance: 1.0e-8", "frame_rate: 2000, integrator: adams, tolerance: 1.0e-11");
  scene += R"yaml(outputs:
  - {name: x, value: "px(strip, tip)"}
  - {name: z, value: "pz(strip, tip)"}
  - {name: vx, value: "pvx(strip, tip)"}
  - {name: vz, value: "pvz(strip, tip)"}
  - {name: ax, value: "pax(strip, tip)"}
  - {name: az, value: "paz(strip, tip)"}
)yaml";
  const Model m = load_scene_from_string(scene, "strip.yaml");
  const flex::ModalBody& fb = *m.bodies[0].flexible;
  const int tip = fb.num_nodes() - 1;
  FrameRecorder rec;
  const SimulationResult r = simulate(m, {}, &rec);
  ASSERT_TRUE(r.ok) << r.error;
  const auto& F = rec.frames;
  const double h = F[1].t - F[0].t;
  double pos = 0, vel = 0, acc = 0, vmax = 0, amax = 0, share_r = 0, share_v = 0;
  for (size_t i = 0; i < F.size(); ++i) {
    const Mat3 A = rotation_matrix(Vec4(F[i].q.segment<4>(3)));
    const VecX a = F[i].q.segment(7, fb.num_modes()), ad = F[i].qd.segment(7, fb.num_modes());
    const Vec3 s0 = fb.nodes_local[static_cast<size_t>(tip)];
    const Vec3 r_tip = F[i].q.segment<3>(0) + A * (s0 + fb.Phi_node(tip) * a);
    pos = std::max({pos, std::abs(F[i].outputs[0] - r_tip.x()), std::abs(F[i].outputs[1] - r_tip.z())});
    share_r = std::max(share_r, (A * fb.Phi_node(tip) * a).norm());
    share_v = std::max(share_v, (A * fb.Phi_node(tip) * ad).norm());
    vmax = std::max({vmax, std::abs(F[i].outputs[2]), std::abs(F[i].outputs[3])});
    amax = std::max({amax, std::abs(F[i].outputs[4]), std::abs(F[i].outputs[5])});
    if (i < 2 || i + 2 >= F.size()) continue;
    const auto d5 = [&](int c) {
      return (-F[i + 2].outputs[c] + 8 * F[i + 1].outputs[c] - 8 * F[i - 1].outputs[c] + F[i - 2].outputs[c]) / (12 * h);
    };
    vel = std::max({vel, std::abs(d5(0) - F[i].outputs[2]), std::abs(d5(1) - F[i].outputs[3])});
    acc = std::max({acc, std::abs(d5(2) - F[i].outputs[4]), std::abs(d5(3) - F[i].outputs[5])});
  }
  std::printf("tip measures: position %.2g m, velocity %.2g of %.3g m/s, acceleration %.2g of %.3g m/s^2; "
              "deformation share %.3g m, %.3g m/s\n", pos, vel, vmax, acc, amax, share_r, share_v);
  EXPECT_LT(pos, 1e-12);
  EXPECT_LT(vel, 1e-5 * vmax);
  EXPECT_LT(acc, 1e-4 * amax);
  EXPECT_GT(share_r, 2e-3);       // a frame-only position would miss by millimetres
  EXPECT_GT(share_v, 1e3 * vel);  // and a frame-only velocity by far more than the tolerance
}

}  // namespace
}  // namespace gimbal
