#pragma once
// The scene loader's parts (internal to solver/spec/): one Loader reads a scene's YAML tree into
// a Model, with the bodies, joints and forces in files of their own (scene_bodies.cc,
// scene_joints.cc, scene_forces.cc). It is the context force kinds read their keys through.
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "common/errors.h"
#include "common/math/types.h"
#include "solver/flex/beam_model.h"
#include "solver/flex/modal_body.h"
#include "solver/forces/force_kinds.h"
#include "solver/model/model.h"
#include "solver/spec/scene_reader.h"

namespace gimbal {
struct JointKindInfo;  // solver/constraints/joint_kinds.h
}  // namespace gimbal

namespace gimbal::spec {

std::string quoted(const std::string& kind, const std::string& name);
std::string num(double v);  // a number as a person would write it (%g)
// A unit axis; zero length is an error, any other length is normalized silently.
std::optional<Vec3> read_axis(SceneReader& r, const YAML::Node& n, const std::string& what);

// Pose of a body at t = 0 (ground: identity).
struct Pose {
  Vec3 r = Vec3::Zero();
  Mat3 A = Mat3::Identity();
};
Pose pose_of(const Model& m, int body);

class Loader : public ForceParseContext {
 public:
  // duplicates: the keys given twice (check_scene_text), reported by the reader in context.
  Loader(const std::string& file, Diagnostics* diag, std::vector<DuplicateKey> duplicates = {})
      : r_(file, diag, std::move(duplicates)) {}

  Model load(const YAML::Node& root, const std::string& file_name,
             const std::vector<std::pair<std::string, double>>& overrides);
  void flush() { r_.flush(); }

  // ForceParseContext
  SceneReader& reader() override { return r_; }
  const Model& model() const override { return m_; }
  int body(const YAML::Node& n, const std::string& what) override { return body_ref(n, what); }
  std::optional<Vec3> point(const YAML::Node& n, int body, const std::string& what) override {
    return point_ref(n, body, what);
  }
  int joint(const YAML::Node& n, const std::string& what) override;
  int road(const YAML::Node& n, const std::string& what) override;
  void warning(const YAML::Node& n, const std::string& message) override { r_.warning(n, message); }

 private:
  void read_parameters(const YAML::Node& n, const std::vector<std::pair<std::string, double>>& overrides);
  void read_body(const YAML::Node& n);    // scene_bodies.cc
  void read_flexible_body(const YAML::Node& n);  // scene_flexible.cc
  bool read_beam(const YAML::Node& n, const std::string& what, flex::BeamSpec* spec);
  struct PendingFlexible;
  void read_modal_options(const YAML::Node& n, const std::string& what, Body* b, PendingFlexible* pending);
  void read_flexible_shape(const YAML::Node& n, const std::string& what, Body* b, PendingFlexible* pending);
  void read_flexible_points(const YAML::Node& n, const std::string& what, Body* b, PendingFlexible* pending);
  void read_flexible_visual(const YAML::Node& n, const std::string& what, FlexibleVisual* v);
  void finish_flexible_bodies();
  void report(const InputError& e, const SourceLoc& fallback);  // a solver/flex error, at its places
  void read_joint(const YAML::Node& n);   // scene_joints.cc
  void read_joint_points(const YAML::Node& n, const std::string& what, const JointKindInfo& kind, const Pose& pi,
                         const Pose& pj, Joint* j);
  void read_joint_axes(const YAML::Node& n, const std::string& what, const JointKindInfo& kind, const Pose& pi,
                       const Pose& pj, Joint* j);
  void read_joint_parameters(const YAML::Node& n, const std::string& what, const JointKindInfo& kind, const Pose& pi,
                             const Pose& pj, Joint* j);
  void read_force(const YAML::Node& n);   // scene_forces.cc
  // A joint's `friction:` map: a joint-friction element named after the joint (scene_forces.cc).
  void read_joint_friction_element(const YAML::Node& n, const std::string& joint_what);
  void read_state(const YAML::Node& n);
  void read_state_element(const YAML::Node& n);  // scene_forces.cc
  void check_state_names();                      // scene_forces.cc
  void read_simulation(const YAML::Node& n);
  void read_output(const YAML::Node& n);
  void check_expressions();

  int body_ref(const YAML::Node& n, const std::string& what);
  // A point on `body`: local coordinates [x,y,z] or the name of one of its points.
  std::optional<Vec3> point_ref(const YAML::Node& n, int body, const std::string& what);
  std::optional<Vec3> named_or_local_point(const YAML::Node& n, int body, const std::string& what);
  std::string element_name(const YAML::Node& n, const char* kind, size_t k,
                           const std::vector<std::string>& taken);

  // A flexible body whose reduced model is built after the joints are read (scene_flexible.cc).
  struct PendingFlexible {
    int body = 0;
    bool ok = true;
    flex::BeamSpec beam;
    std::string modal_file;
    SourceLoc file_loc;
    flex::ModalOptions options;
    bool boundary_given = false;
    std::vector<Vec3> nodes_local;  // the FE nodes in the body frame
    YAML::Node visual;
    struct PointCheck {
      Vec3 s_local;
      SourceLoc loc;
      std::string what;
    };
    std::vector<PointCheck> point_checks;
  };
  struct FlexiblePoint {
    int body;
    Vec3 s_local;
    SourceLoc loc;
  };

  SceneReader r_;
  Model m_;
  std::vector<PendingFlexible> pending_flexible_;
  std::vector<FlexiblePoint> flexible_points_;  // points given on flexible bodies (checked at the end)
  std::vector<std::string> body_names_, joint_names_, force_names_, state_names_;
  std::vector<std::shared_ptr<ForceParams>> force_params_;  // per force (null when unread): mutable while loading
  int outputs_read_ = 0;
};

}  // namespace gimbal::spec
