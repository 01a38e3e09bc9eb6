// scenes/truck.yaml (the paper's flexible-chassis truck on eight links, [P84] Fig. 11-12): the
// tires carry the whole weight before and after the ground under the right front wheel rises, the
// rise loads the diagonal it lifts (right front + left rear), the model has the degrees of freedom
// its topology counts, and the chassis vibration seen in the response after the ramp is its
// loaded first vertical bending at the frequency a Rayleigh quotient of the free-free mode with the
// cab and the load on it predicts (docs/flexible.md; scenes/README.md states what is invented).
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "common/math/euler_params.h"
#include "solver/flex/attachment.h"
#include "solver/integrate/simulate.h"
#include "solver/model/coordinates.h"
#include "solver/spec/load_scene.h"
#include "tests/support/paths.h"

namespace gimbal {
namespace {

constexpr double kPi = 3.14159265358979323846;

int output(const Model& m, const std::string& name) {
  for (size_t k = 0; k < m.outputs.size(); ++k)
    if (m.outputs[k].name == name) return static_cast<int>(k);
  ADD_FAILURE() << "no output " << name;
  return 0;
}

int body(const Model& m, const std::string& name) {
  for (size_t k = 0; k < m.bodies.size(); ++k)
    if (m.bodies[k].name == name) return static_cast<int>(k);
  ADD_FAILURE() << "no body " << name;
  return 0;
}

class TruckScene : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    model_ = new Model(load_scene((test::scenes_dir() / "truck.yaml").string()));
    // 200 frames/s: the chassis' loaded bending (about 4.5 Hz) is sampled 40 times a period.
    model_->simulation.frame_rate = 200;
    recorder_ = new FrameRecorder;
    result_ = new SimulationResult(simulate(*model_, {}, recorder_));
  }
  static void TearDownTestSuite() {
    delete result_;
    delete recorder_;
    delete model_;
  }
  static const FrameData& at(double t) {
    return recorder_->frames[static_cast<size_t>(std::lround(t * model_->simulation.frame_rate))];
  }
  static Model* model_;
  static FrameRecorder* recorder_;
  static SimulationResult* result_;
};
Model* TruckScene::model_ = nullptr;
FrameRecorder* TruckScene::recorder_ = nullptr;
SimulationResult* TruckScene::result_ = nullptr;

// Grübler: 5 rigid bodies and the chassis (6 each) + 10 modes − (8 links + 2 x 6 fixed mounts +
// 5 + 1 driven translational) = 20; the solver finds no redundant row.
TEST_F(TruckScene, DegreesOfFreedomAreTheTopologysCount) {
  ASSERT_TRUE(result_->ok) << result_->error;
  EXPECT_EQ(result_->dof, 20);
}

TEST_F(TruckScene, TiresCarryTheWeightAndTheRampLoadsItsDiagonal) {
  ASSERT_TRUE(result_->ok) << result_->error;
  const Model& m = *model_;
  double weight = 0;  // the driven road pad ("ramp") is not carried by the tires
  for (const Body& b : m.bodies)
    if (b.name != "ramp") weight += b.mass * 9.81;
  const int fl = output(m, "tire_fl_load"), fr = output(m, "tire_fr_load");
  const int rl = output(m, "tire_rl_load"), rr = output(m, "tire_rr_load");
  auto total = [&](const FrameData& f) { return f.outputs[fl] + f.outputs[fr] + f.outputs[rl] + f.outputs[rr]; };
  const FrameData& before = at(0.95);
  const FrameData& after = recorder_->frames.back();  // t = 8 s, 4 s after the rise
  // The initial state is the static one of a rigid chassis (spring free lengths); the chassis'
  // sag leaves 0.5 % of the weight in motion at 0.95 s, and the truck rocking slowly 0.2 % at 8 s.
  EXPECT_NEAR(total(before), weight, 0.01 * weight);
  EXPECT_NEAR(total(after), weight, 0.005 * weight);
  // Raising the right front wheel by 0.3 m warps the truck: the lifted diagonal (FR, RL) gains
  // what the other loses; measured +11.0 kN on RL and −10.2 kN on RR (the rear tire keeps 0.6 kN),
  // +4.0 kN on FR and −5.4 kN on FL. Bands: a fifth of the weight on the rear, a twentieth at the front.
  EXPECT_GT(after.outputs[rl] - before.outputs[rl], 0.15 * weight);
  EXPECT_LT(after.outputs[rr] - before.outputs[rr], -0.15 * weight);
  EXPECT_GT(after.outputs[fr] - before.outputs[fr], 0.05 * weight);
  EXPECT_LT(after.outputs[fl] - before.outputs[fl], -0.05 * weight);
  // All four tires keep the ground at this height (the scene's default is the largest that does).
  double rr_min = 1e300;
  for (const FrameData& f : recorder_->frames) rr_min = std::min(rr_min, f.outputs[rr]);
  EXPECT_GT(rr_min, 0.0);
}

// The DFT amplitude of x(t) (mean and trend removed) at f.
double dft_power(const std::vector<double>& t, const std::vector<double>& x, double f) {
  double c = 0, s = 0;
  for (size_t k = 0; k < t.size(); ++k) {
    c += x[k] * std::cos(2 * kPi * f * t[k]);
    s += x[k] * std::sin(2 * kPi * f * t[k]);
  }
  return c * c + s * s;
}

TEST_F(TruckScene, ChassisBendingFrequencyInTheResponseIsTheLoadedModes) {
  ASSERT_TRUE(result_->ok) << result_->error;
  const Model& m = *model_;
  const Body& chassis = m.bodies[static_cast<size_t>(body(m, "chassis"))];
  ASSERT_TRUE(chassis.flexible);
  const flex::ModalBody& fb = *chassis.flexible;
  const int mode = 2;  // q3: the first vertical bending of the free-free frame (34.2 Hz)
  const double f_free = std::sqrt(fb.omega2(mode)) / (2 * kPi);

  // Rayleigh quotient of that free-free shape with the cab and the load on it: generalized mass
  // 1 + Σ m_b |Φ + Ψ × d_b|² + Ψᵀ J_b Ψ at each mount (d_b: mount to the body's CM), stiffness ω².
  double m_star = 1;
  const Mat3 A0 = rotation_matrix(chassis.p0);
  for (const auto& [name, mount] : {std::pair<std::string, Vec3>{"cab", Vec3(0.6, 0, 1.05)},
                                    std::pair<std::string, Vec3>{"load", Vec3(-3.6, 0, 1.05)}}) {
    const Body& b = m.bodies[static_cast<size_t>(body(m, name))];
    const flex::AttachmentRows P = flex::point_rows(fb, A0.transpose() * (mount - chassis.r0), 1e-6, {});
    const Vec3 phi = P.Phi.col(mode), psi = P.Psi.col(mode), d = b.r0 - mount;
    m_star += b.mass * (phi + psi.cross(d)).squaredNorm() + psi.dot(b.J_local * psi);
  }
  const double f_rayleigh = f_free / std::sqrt(m_star);  // 4.39 Hz

  // q3 after the ramp (t = 4.2 ... 8 s), trend removed; its spectral peak between 2 and 20 Hz.
  const int col = CoordinateLayout(m).body(body(m, "chassis")).modal() + mode;
  std::vector<double> t, x;
  for (const FrameData& f : recorder_->frames)
    if (f.t >= 4.2) {
      t.push_back(f.t);
      x.push_back(f.q(col));
    }
  ASSERT_GT(t.size(), 500u);
  const double n = double(t.size());
  double mt = 0, mx = 0;
  for (size_t k = 0; k < t.size(); ++k) mt += t[k] / n, mx += x[k] / n;
  double sxy = 0, sxx = 0;
  for (size_t k = 0; k < t.size(); ++k) sxy += (t[k] - mt) * (x[k] - mx), sxx += (t[k] - mt) * (t[k] - mt);
  for (size_t k = 0; k < t.size(); ++k) x[k] -= mx + sxy / sxx * (t[k] - mt);
  double f_peak = 0, p_peak = 0;
  for (double f = 2.0; f <= 20.0; f += 0.02)
    if (const double p = dft_power(t, x, f); p > p_peak) p_peak = p, f_peak = f;
  // Measured 4.5 Hz: 3 % above the Rayleigh estimate (the suspension springs and the links add
  // stiffness, the axles' share of mass is left out), a seventh of the bare frame's 34.2 Hz.
  // Band: ±12 % of the estimate, and far below the free-free frequency.
  EXPECT_NEAR(f_peak, f_rayleigh, 0.12 * f_rayleigh) << "Rayleigh " << f_rayleigh << " Hz, free-free " << f_free;
  EXPECT_LT(f_peak, 0.25 * f_free);
}

}  // namespace
}  // namespace gimbal
