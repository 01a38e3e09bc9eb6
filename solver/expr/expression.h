#pragma once
// Scalar fields of a scene: a constant, or an expression string over parameters, time, the
// element's own variables (l, ldot for springs; theta, thetadot for torsional elements; alpha,
// beta, mach for aerodynamic coefficients), system measures (x(body), vx(body), angle(joint),
// px(body, point, frame), quantities of force elements such as fz(tire), ...) and tables
// (table(name, x), table(name, x, y)).
// Expressions are pure: assignment is rejected at compile time. docs/scene_format.md lists what
// is available.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "common/errors.h"
#include "common/source_loc.h"
#include "solver/models/table.h"

namespace gimbal {

struct Expr {
  std::string text;  // as written; empty for a plain number
  double value = 0;  // the number, or the expression's value at t = 0 with the initial state
  SourceLoc loc;
  int text_offset = -1;  // text[0] is at column loc.column + text_offset (1 when quoted); -1: unknown
  bool is_constant() const { return text.empty(); }
  static Expr constant(double v) { Expr e; e.value = v; return e; }
  // Where text[pos] was written (the expression's start when the column is unknown).
  SourceLoc loc_at(size_t pos) const;
};

// A compile error of an expression: where (file:line:col of the offending character when known)
// and what, without the location; what() is the full "file:line:col: error: expression '...': ..."
struct ExprError : InputError {
  ExprError(SourceLoc where, std::string msg, const std::string& full)
      : InputError(full), loc(std::move(where)), message(std::move(msg)) {}
  SourceLoc loc;
  std::string message;
};

// What a system measure names: x(body) is {kBodyX, body index}. The evaluator asks a
// MeasureProvider for its value; the solver implements the provider from the current state.
enum class MeasureKind {
  kBodyX, kBodyY, kBodyZ,         // CM position, global
  kBodyVX, kBodyVY, kBodyVZ,      // CM velocity, global
  kBodyWX, kBodyWY, kBodyWZ,      // angular velocity, global
  kJointAngle, kJointRate,        // revolute/cylindrical relative angle (rad) and rate
  kJointPosition, kJointVelocity, // translational/cylindrical relative displacement along the axis
  kJointFX, kJointFY, kJointFZ,   // reaction force on body2 (global), see docs/run_directory.md
  kJointTX, kJointTY, kJointTZ,
  kSpringLength, kSpringRate,     // translational spring-damper length and its rate
  kState,                         // extra ODE state value
  kPointX, kPointY, kPointZ,      // a body point: position, velocity and acceleration, global or in
  kPointVX, kPointVY, kPointVZ,   // another body's frame (MeasureRef::sub the point, ::frame the body)
  kPointAX, kPointAY, kPointAZ,
  kElement,                       // a quantity of a force element (its kind's quantity_names())
};

// One measure call as compiled: x(crank) is {kBodyX, crank}; px(wheel, rim, chassis) is
// {kPointX, wheel, rim's index in the body's points, chassis}; fz(nose_tire) is {kElement,
// nose_tire, the index of "fz" in the tire kind's quantity names}.
struct MeasureRef {
  MeasureKind kind = MeasureKind::kBodyX;
  int index = 0;   // body, joint, force element or state
  int sub = 0;     // kPoint*: the point; kElement: the quantity
  int frame = -1;  // kPoint*: the body whose frame (-1: global)
  bool operator==(const MeasureRef& o) const {
    return kind == o.kind && index == o.index && sub == o.sub && frame == o.frame;
  }
};

class MeasureProvider {
 public:
  virtual ~MeasureProvider() = default;
  // A measure of one argument (body, joint, force element or state).
  virtual double measure(MeasureKind kind, int index) const = 0;
  // Every measure; those of one argument by default through measure(kind, index). Point measures
  // and element quantities are answered by providers that know them (NaN otherwise).
  virtual double measure_of(const MeasureRef& m) const;
};

// Variables an expression reads, filled by the caller before evaluate().
struct ExprContext {
  double t = 0;
  double l = 0, ldot = 0;           // spring-damper length and rate
  double theta = 0, thetadot = 0;   // torsional element angle and rate
  double alpha = 0, beta = 0, mach = 0;  // aerodynamic element: angle of attack, sideslip (rad), Mach
  const MeasureProvider* measures = nullptr;
};

// The aerodynamic variables are bound only where no parameter has the name (a scene may call a
// parameter alpha); a field that reads them rejects such a parameter at load.
bool is_aero_variable(const std::string& name);

// Names the expressions may refer to (bodies, joints, forces, states, parameters, tables).
struct ExprScope {
  std::vector<std::pair<std::string, double>> parameters;
  std::vector<std::string> bodies, joints, forces, states;
  std::vector<std::vector<std::string>> body_points;       // per body: its named points (px(body, point))
  std::vector<std::vector<std::string>> force_quantities;  // per force element: its kind's quantity names
  std::vector<models::NamedTable> tables;  // shared data: a compiled expression keeps its tables alive
};

// One expression compiled against a context. Compilation errors throw ExprError naming
// expr.loc (or the offending character), the text and what was expected. Evaluation never
// allocates.
class CompiledExpr {
 public:
  CompiledExpr();  // the constant 0
  CompiledExpr(const Expr& expr, const ExprScope& scope, ExprContext* ctx);
  ~CompiledExpr();
  CompiledExpr(CompiledExpr&&) noexcept;
  CompiledExpr& operator=(CompiledExpr&&) noexcept;

  double evaluate() const;  // throws SimulationError-free: returns NaN on a math domain error
  bool is_constant() const { return !impl_; }
  // df/dt and d²f/dt² by central differences in ctx->t (for drivers of time only).
  void time_derivatives(double* f, double* fdot, double* fddot) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  double constant_ = 0;
  ExprContext* ctx_ = nullptr;
};

}  // namespace gimbal
