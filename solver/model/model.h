#pragma once
// The compiled model: everything the scene describes, constant after load_scene(). No code path
// modifies a Model while simulating, so one Model serves many states (constant model, separate state).
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/math/types.h"
#include "common/render_settings.h"
#include "common/source_loc.h"
#include "solver/expr/expression.h"
#include "solver/flex/modal_body.h"
#include "solver/model/visual.h"
#include "solver/models/road.h"
#include "solver/models/table.h"

namespace gimbal {

constexpr int kGround = -1;  // body index of the inertial frame

// How the renderer draws a flexible body: a tube of `radius` (0: from the section) along the
// deformed centreline.
struct FlexibleVisual {
  double radius = 0;
  Eigen::Vector4d color = Eigen::Vector4d(0.85, 0.55, 0.2, 1.0);
};

struct Body {
  std::string name;
  double mass = 0;                 // m
  Mat3 J_local = Mat3::Identity(); // J': inertia about the CM, body axes ([P84] eq. 10)
  Vec3 r0 = Vec3::Zero();          // CM position at t = 0 (approximate until assembled)
  Vec4 p0 = Vec4(1, 0, 0, 0);      // Euler parameters at t = 0
  Vec3 v0 = Vec3::Zero();          // CM velocity at t = 0, global
  Vec3 w0 = Vec3::Zero();          // angular velocity at t = 0, global
  std::vector<std::pair<std::string, Vec3>> points_local;  // named body-fixed points s'
  std::vector<Visual> visuals;
  SourceLoc loc;
  // A flexible body's reduced model (docs/flexible.md; null for a rigid body). Its r is then the
  // floating frame's origin (for a beam: the undeformed centre of mass), J_local the inertia about
  // it at zero deformation, and its modal coordinates follow r and p (CoordinateLayout).
  std::shared_ptr<const flex::ModalBody> flexible;
  bool flexible_geometric_stiffening = false;  // K_geo of the axial loads on the kept modes
  FlexibleVisual flexible_visual;
  int num_modes() const { return flexible ? flexible->num_modes() : 0; }
};

// A joint's body-fixed frame on one body: point s'ᴾ and unit axes C' = [f' g' h'] (h = joint axis).
struct JointFrame {
  Vec3 s_local = Vec3::Zero();
  Mat3 C_local = Mat3::Identity();
};

struct Joint {
  std::string name;
  std::string type;         // a name in joint_kinds() (solver/constraints/joint_kinds.h)
  int kind = 0;             // index of that row
  int body_i = kGround;     // body1 of the scene
  int body_j = kGround;     // body2 of the scene
  JointFrame frame_i, frame_j;
  bool has_drive = false;
  Expr drive;               // relative coordinate of time (rad or m); driving constraint
  double pitch = 0;         // screw: axial travel per turn (m)
  double distance = 0;      // distance: length between the points (m)
  SourceLoc loc;
};

// The parameters of one force element as its kind read them from the scene: each kind in
// solver/forces/ derives its own (SpringDamperParams, ...). Constant once loaded.
struct ForceParams {
  virtual ~ForceParams() = default;
};

// How the renderer draws a force element (docs/scene_format.md, force `visual:`): 0 = its default.
struct ForceVisual {
  double radius = 0;  // coil or line radius (m)
  int turns = 0;      // coil turns
  Eigen::Vector4d color = Eigen::Vector4d(0.6, 0.6, 0.62, 1.0);
  bool has_color = false;
};

// One of a force element's own ODE states (ForceInstance::num_states()), as expressions and
// outputs read it: state(element.name).
struct ElementState {
  std::string name;  // without the element's name
  double initial = 0;
};

struct ForceElement {
  std::string name;
  std::string type;   // as written: a name in force_kinds() (solver/forces/force_kinds.h)
  int kind = -1;      // its row there: the solver dispatches on this, never on the name
  std::shared_ptr<const ForceParams> params;
  std::vector<std::string> quantities;  // what q(name) may read: its kind's quantity_names()
  ForceVisual visual;
  SourceLoc loc;
  // Its own ODE states, declared when read (ForceKind::states), laid out after the scene's
  // states in element order.
  std::vector<ElementState> states;
  bool state_equation = false;  // a user state-equation element of the `states:` list (no loads)
  // The parameters as the kind's own type (the kind knows it).
  template <class P>
  const P& as() const { return static_cast<const P&>(*params); }
};

struct ExtraState {
  std::string name;
  double initial = 0;
  Expr rate;   // ċ = f(q, q̇, c, t), [P84] eq. (24)
  SourceLoc loc;
};

struct OutputRequest {
  std::string kind;   // reaction | velocity | energy | measure
  int index = -1;     // joint (reaction) or body (velocity)
  std::string name;   // measure: column name
  Expr value;         // measure: the expression
  SourceLoc loc;
};

struct SimulationSettings {
  double end_time = 1.0;
  double frame_rate = 30.0;
  std::string integrator = "adams";  // adams (predictor-corrector) | bdf (stiff)
  double tolerance = 1e-6;           // relative local error tolerance
  double abs_tolerance = -1;         // absolute; < 0: tolerance * 1e-3
  double max_step = 0;               // 0: no limit beyond 1/frame_rate
};

struct Model {
  std::string name, description;
  std::string scene_file;  // as given
  std::string scene_dir;   // absolute folder of the scene file (mesh paths are relative to it)
  std::vector<std::pair<std::string, double>> parameters;  // after --set overrides
  Vec3 gravity = Vec3(0, 0, -9.81);
  std::vector<Body> bodies;
  std::vector<Joint> joints;
  std::vector<ForceElement> forces;
  std::vector<ExtraState> states;
  std::vector<models::NamedTable> tables;  // `tables:`, read by table(name, x) in expressions
  std::vector<models::NamedRoad> roads;    // `roads:`, the surfaces tires roll on
  std::vector<OutputRequest> outputs;
  SimulationSettings simulation;
  std::vector<Visual> ground_visuals;
  RenderSettings render;  // the scene's render: block, validated (common/render_settings.h)
  std::vector<std::string> warnings;  // "file:line:col: warning: ..." of the load (the CLI prints them)

  int body_index(const std::string& name) const;   // kGround for "ground", -2 when unknown
  std::string body_name(int body) const;           // "ground" for kGround
  int joint_index(const std::string& name) const;  // -1 when unknown
  // The names expressions read; its states are the scene's, then each force element's own
  // (element.name), the order of the extra-state vector.
  ExprScope expr_scope() const;
};

}  // namespace gimbal
