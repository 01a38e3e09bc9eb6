// The Adams single-joint models (Project Chrono data/testing/joints, tests/validation/data/README.md),
// rebuilt as scenes/validation/adams_*.yaml, simulated, and compared at every reference sample
// (0.01 s, frame_rate 100 puts a frame on each) with the Adams results: CM position, velocity and
// acceleration, Euler parameters (either sign), angular velocity and acceleration, and the joint
// reaction force and torque.
//
// Reactions: Adams (and the Chrono programs that wrote these files) report a JOINT force on the I
// marker's part, here always the ground, in global axes, about the joint point. Gimbal reports the
// force the joint applies to body2 about body2's joint point, global axes (docs/run_directory.md), so
// Adams = −Gimbal for a ground-to-body joint (Newton's third law; the points coincide, or the force is
// zero where they separate, as in the sliding joints). Exceptions are named in each case.
//
// Tolerances (absolute, per quantity, over the whole 5 s): the references are printed as %+.6E, but
// most files (all but RotSpring and Distance) carry only 6 significant digits (the 7th is always 0),
// a rounding of up to 5e-6 on values of 1-10; they come from Adams' own variable-step integrator, so
// they carry an integration error of their own, which grows with time on a pendulum as a phase error
// and is largest in accelerations and reactions; our runs use tolerance 1e-9, far below both. Each
// case's tolerances are stated with the measured agreement (about 5-10x margin); the reasoning is in
// tests/validation/README.md.
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "solver/integrate/simulate.h"
#include "solver/spec/load_scene.h"
#include "tests/validation/support/reference_data.h"

namespace gimbal {
namespace {

using validation::Table;

struct Quantity {
  std::string file;                                  // <dir>/<prefix>_<file>.txt
  std::function<VecX(const Model&, const FrameData&)> ours;  // mapped to the reference's convention
  double tol;                                        // max abs error allowed over all samples
  bool either_sign = false;                          // Euler parameters: p and −p are one rotation
};

struct AdamsCase {
  std::string name;    // gtest parameter name
  std::string scene;   // scenes/validation/<scene>
  std::string dir;     // tests/validation/data/adams/<dir>
  std::string prefix;  // <prefix>_ADAMS_<quantity>.txt
  std::vector<Quantity> quantities;
};

VecX v3(const Vec3& v) { return VecX(v); }
VecX v4(const Vec4& v) { return VecX(v); }

// The six kinematic quantities of body b, with their tolerances.
std::vector<Quantity> kinematics(int b, double pos, double vel, double acc, double quat, double avel,
                                 double aacc) {
  using namespace validation;
  return {
      {"Pos", [b](const Model&, const FrameData& f) { return v3(validation::pos(f, b)); }, pos},
      {"Vel", [b](const Model&, const FrameData& f) { return v3(validation::vel(f, b)); }, vel},
      {"Acc", [b](const Model&, const FrameData& f) { return v3(validation::acc(f, b)); }, acc},
      {"Quat", [b](const Model&, const FrameData& f) { return v4(validation::quat(f, b)); }, quat, true},
      {"Avel", [b](const Model&, const FrameData& f) { return v3(omega(f, b)); }, avel},
      {"Aacc", [b](const Model&, const FrameData& f) { return v3(omega_dot(f, b)); }, aacc},
  };
}

// Adams' reaction on the ground (I part) = minus Gimbal's on body2.
std::vector<Quantity> ground_reaction(int joint, double force_tol, double torque_tol,
                                      const std::string& suffix = "") {
  return {
      {"Rforce" + suffix, [joint](const Model&, const FrameData& f) { return v3(-f.reactions[joint].force); },
       force_tol},
      {"Rtorque" + suffix,
       [joint](const Model&, const FrameData& f) { return v3(-f.reactions[joint].torque); }, torque_tol},
  };
}

std::vector<Quantity> join(std::vector<Quantity> a, const std::vector<Quantity>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// Maps a case's vector quantities through R (reference = R · ours) and drops the Euler parameters:
// for comparing a model with the reference of a physically identical one in other axes.
std::vector<Quantity> mapped(const std::vector<Quantity>& qs, const Mat3& R, double scale_tol = 1.0) {
  std::vector<Quantity> out;
  for (const Quantity& q : qs) {
    if (q.file == "Quat") continue;
    Quantity m = q;
    const auto inner = q.ours;
    m.ours = [inner, R](const Model& model, const FrameData& f) { return VecX(R * Vec3(inner(model, f))); };
    m.tol *= scale_tol;
    out.push_back(m);
  }
  return out;
}

// Tolerances: measured max |error| in the comment after each (tests/validation/README.md has the
// reasoning); the rule is about 5-10x the measured figure and never below the reference's own
// resolution.
std::vector<AdamsCase> cases() {
  std::vector<AdamsCase> c;
  // Revolute: measured pos 5.0e-6, vel 5.1e-6, acc 6.0e-4, quat 5.0e-7, avel 5.0e-6, aacc 5.8e-4,
  // force 6.2e-4, torque 2.4e-10 (the reference torque is 0 to 1e-14).
  const std::vector<Quantity> revolute =
      join(kinematics(0, 5e-5, 5e-5, 5e-3, 5e-6, 5e-5, 5e-3), ground_reaction(0, 5e-3, 1e-8));
  c.push_back({"Revolute", "adams_revolute.yaml", "revolute_joint", "Revolute_Case01", revolute});
  // Spherical and universal: the same pendulum physically as the revolute one (same mass, CM, inertia
  // about the swing axis, release), but Adams' own results for these two differ from its revolute
  // result by up to 8.4e-4 m, 2.6e-3 m/s, 1.3e-2 m/s², 1.0e-3 rad/s, 2.3e-3 rad/s², 1.3e-2 N (its
  // integration error on these runs). Against their own references the tolerances must cover that
  // (measured: exactly those figures); against the Adams revolute reference (next two cases) our
  // spherical and universal runs meet the revolute tolerances.
  const std::vector<Quantity> loose =
      join(kinematics(0, 2e-3, 5e-3, 3e-2, 5e-4, 2e-3, 5e-3), ground_reaction(0, 3e-2, 1e-8));
  c.push_back({"Spherical", "adams_spherical.yaml", "spherical_joint", "Spherical_Case01", loose});
  c.push_back({"Universal", "adams_universal.yaml", "universal_joint", "Universal_Case01", loose});
  // The spherical model against the revolute reference (same global axes).
  c.push_back({"SphericalVsRevoluteReference", "adams_spherical.yaml", "revolute_joint", "Revolute_Case01",
               mapped(revolute, Mat3::Identity())});
  // The universal model swings about x where the revolute one swings about y: the revolute's
  // vectors are the universal's turned by -90 deg about z, v_rev = (v_y, -v_x, v_z).
  {
    Mat3 R;
    R << 0, 1, 0, -1, 0, 0, 0, 0, 1;
    c.push_back({"UniversalVsRevoluteReference", "adams_universal.yaml", "revolute_joint", "Revolute_Case01",
                 mapped(revolute, R)});
  }
  // Prismatic and cylindrical: free fall along the joint axis; Adams' own error is 4.7e-4 m at
  // z = -105 m (4.5e-6 relative) and 5e-5 m/s. Everything else is exactly zero: measured 0 (quat 5e-17).
  const std::vector<Quantity> falling =
      join(kinematics(0, 2e-3, 2e-4, 1e-9, 1e-12, 1e-12, 1e-12), ground_reaction(0, 1e-9, 1e-9));
  c.push_back({"Prismatic", "adams_prismatic.yaml", "prismatic_joint", "Prismatic_Case01", falling});
  c.push_back({"Cylindrical", "adams_cylindrical.yaml", "cylindrical_joint", "Cylindrical_Case01", falling});
  // Distance: measured pos 8.2e-7, vel 1.8e-6, acc 1.3e-3, force 1.3e-3; no rotation (exactly 0).
  c.push_back({"Distance", "adams_distance.yaml", "distance_constraint", "Distance_Case01",
               join(kinematics(0, 1e-5, 2e-5, 5e-3, 1e-12, 1e-12, 1e-12), ground_reaction(0, 5e-3, 1e-12))});
  {
    // Body1 = the ground at the revolute point (minus the revolute's reaction on the link, about the
    // origin); Body2 = the pendulum at the spherical point (the spherical's reaction on its body2).
    // A violent motion (accelerations to 730 m/s², reactions to 740 N when the pendulum whips round
    // at 3.6 s): measured pos 6.9e-6, vel 3.0e-5, acc 7.0e-3, quat 8.8e-7, avel 6.3e-5, aacc 8.3e-3,
    // force 7.6e-3, torque 1.1e-2, i.e. 1e-5 relative to the peaks, the reference's resolution.
    std::vector<Quantity> q = kinematics(1, 5e-5, 3e-4, 5e-2, 1e-5, 5e-4, 5e-2);
    q = join(q, ground_reaction(0, 5e-2, 1e-1, "_Body1"));
    q.push_back({"Rforce_Body2", [](const Model&, const FrameData& f) { return v3(f.reactions[1].force); }, 5e-2});
    q.push_back({"Rtorque_Body2", [](const Model&, const FrameData& f) { return v3(f.reactions[1].torque); }, 1e-9});
    c.push_back({"RevSpherical", "adams_revsph.yaml", "revsph_constraint", "RevSpherical_Case01", q});
  }
  {
    // Rtorque = the revolute's and the spring's torque on the ground. The spring's torque on the
    // pendulum is −(k θ + c θ̇) about the axis y; θ is the pendulum's turn about +y, read from its body
    // x axis, which is global x at t = 0 and (cos θ, 0, −sin θ) after a turn θ about y.
    // Measured pos 1.3e-6, vel 1.0e-5, acc 7.7e-4, quat 2.3e-7, avel 5.2e-6, aacc 6.5e-4,
    // force 7.7e-4, torque 1.4e-4.
    std::vector<Quantity> q = kinematics(0, 1e-5, 1e-4, 5e-3, 2e-6, 5e-5, 5e-3);
    q.push_back({"Rforce", [](const Model&, const FrameData& f) { return v3(-f.reactions[0].force); }, 5e-3});
    q.push_back({"Rtorque",
                 [](const Model&, const FrameData& f) {
                   const Vec3 u = rotation_matrix(validation::quat(f, 0)) * Vec3::UnitX();
                   const double theta = std::atan2(-u.z(), u.x());
                   const double theta_dot = validation::omega(f, 0).y();
                   const Vec3 spring_on_pendulum = -(200.0 * theta + 10.0 * theta_dot) * Vec3::UnitY();
                   return v3(-(f.reactions[0].torque + spring_on_pendulum));
                 },
                 1e-3});
    c.push_back({"RotSpring", "adams_rotspring.yaml", "rotspring_force", "RotSpring_Case01", q});
  }
  {
    // No joint: Rforce is the spring's force on the ground, minus its force on the body, which on the
    // vertical line of motion is −(k z + c vz) e_z (k = 10, c = 0.5, zero free length at the origin).
    // Measured pos 5.0e-6, vel 5.0e-6, acc 5.1e-6, force 5.0e-5 (the 7th digit of 12.6 N), rotation 0.
    std::vector<Quantity> q = kinematics(0, 3e-5, 3e-5, 3e-5, 1e-12, 1e-12, 1e-12);
    q.push_back({"Rforce",
                 [](const Model&, const FrameData& f) {
                   const double fz = -(10.0 * validation::pos(f, 0).z() + 0.5 * validation::vel(f, 0).z());
                   return v3(-fz * Vec3::UnitZ());
                 },
                 3e-4});
    q.push_back({"Rtorque", [](const Model&, const FrameData&) { return v3(Vec3::Zero()); }, 1e-12});
    c.push_back({"TranSpring", "adams_transpring.yaml", "transpring_force", "TranSpring_Case01", q});
  }
  return c;
}

// The driven (0-DOF) model, instantiated separately so that it can be disabled on its own.
// Measured: pos 9e-14, vel 3e-13, acc 1.3e-9, force 1.3e-9.
std::vector<AdamsCase> driven_cases() {
  // RforceA/RtorqueA: the actuator's force on the plate (Chrono converts it to the plate side), so
  // Adams = +Gimbal's reaction of the driven joint on body2. RforceP/RtorqueP (the sliding joint's own
  // share) are zero in the reference, as they must be with gravity along the axis. The motion is
  // prescribed: positions to the Newton tolerance, the rest to round-off.
  std::vector<Quantity> q = kinematics(0, 1e-8, 1e-8, 1e-8, 1e-10, 1e-10, 1e-10);
  q.push_back({"RforceA", [](const Model&, const FrameData& f) { return v3(f.reactions[0].force); }, 1e-5});
  q.push_back({"RtorqueA", [](const Model&, const FrameData& f) { return v3(f.reactions[0].torque); }, 1e-8});
  q.push_back({"RforceP", [](const Model&, const FrameData&) { return v3(Vec3::Zero()); }, 1e-12});
  q.push_back({"RtorqueP", [](const Model&, const FrameData&) { return v3(Vec3::Zero()); }, 1e-12});
  return {{"LinActuator", "adams_linactuator.yaml", "lin_actuator", "LinActuator_Case01", q}};
}

class AdamsJoint : public ::testing::TestWithParam<AdamsCase> {};

TEST_P(AdamsJoint, MatchesAdamsResults) {
  const AdamsCase& c = GetParam();
  const Model model = load_scene(validation::scene_path(c.scene));
  FrameRecorder rec;
  const SimulationResult r = simulate(model, {}, &rec);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(rec.frames.size(), 501u);
  const double fps = model.simulation.frame_rate;
  std::printf("%-12s wall %.2f s, %ld steps\n", c.name.c_str(), r.wall_time_s, r.steps);
  for (const Quantity& q : c.quantities) {
    const Table ref = validation::read_table(
        validation::data_path("adams/" + c.dir + "/" + c.prefix + "_ADAMS_" + q.file + ".txt"));
    ASSERT_EQ(ref.size(), 501u) << q.file;
    ASSERT_EQ(ref.rows.front()[0], 0.0) << q.file;
    double max_err = 0, at = 0, scale = 0;
    for (const auto& row : ref.rows) {
      const FrameData* f = validation::frame_at(rec.frames, row[0], fps);
      ASSERT_NE(f, nullptr) << q.file << " t = " << row[0];
      const VecX ours = q.ours(model, *f);
      ASSERT_EQ(static_cast<size_t>(ours.size()) + 1, row.size()) << q.file;
      VecX refv(ours.size());
      for (int k = 0; k < ours.size(); ++k) refv[k] = row[static_cast<size_t>(k) + 1];
      double err = (ours - refv).cwiseAbs().maxCoeff();
      if (q.either_sign) err = std::min(err, (ours + refv).cwiseAbs().maxCoeff());
      scale = std::max(scale, refv.cwiseAbs().maxCoeff());
      if (err > max_err) { max_err = err; at = row[0]; }
    }
    std::printf("  %-14s max |err| %.3e at t = %.2f (max |ref| %.3e, tol %.1e)\n", q.file.c_str(), max_err, at,
                scale, q.tol);
    EXPECT_LE(max_err, q.tol) << c.name << " " << q.file << " at t = " << at;
  }
}

INSTANTIATE_TEST_SUITE_P(Adams, AdamsJoint, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<AdamsCase>& i) { return i.param.name; });

// The driven (0-DOF) case: found the crash fixed in 7d01820, and ran disabled until then.
INSTANTIATE_TEST_SUITE_P(AdamsDriven, AdamsJoint, ::testing::ValuesIn(driven_cases()),
                         [](const ::testing::TestParamInfo<AdamsCase>& i) { return i.param.name; });

}  // namespace
}  // namespace gimbal
