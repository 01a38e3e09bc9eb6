#pragma once
// Gimbal user elements: the C++ interface of "user supplied subroutines" ([P84]): force elements
// and state-equation elements written by a user, compiled into a program that links Gimbal or
// loaded from a shared library named in the scene (`library: libmy_elements.so`).
// docs/user_elements.md says how to write, build and load one.
//
// This header is the whole contract and is self-contained: it includes only the C++ standard
// library and exposes no Eigen, yaml-cpp or Gimbal internals. Everything crossing the boundary
// is plain data (numbers, `const char*`, the small structs below) or an abstract class whose
// methods Gimbal implements. The layout of these structs and the order of those methods are the
// ABI: kApiVersion names it, and Gimbal refuses a library built against another version (exit 2).
//
// Life of an element (one object per element in the scene and per simulated system):
//   create()            the factory registered with the element type
//   configure(setup)    once: read the validated parameters, resolve handles, declare states,
//                       report inconsistencies with setup.error() (they become file:line:col
//                       errors of the scene, exit 2). Called when the scene is read and again for
//                       every system simulated from it: it must give the same answers each time.
//   initialize(ctx)     once, at the assembled initial state
//   loads(ctx, out)     force elements: the loads at the current state (many times per step,
//                       at trial states too)
//   rates(ctx, c_dot)   elements with states: ċ at the current state
//   accept(ctx)         at accepted states only (never at a trial state a step may reject)
// The run-time methods must not throw, and should not allocate (they run inside the integrator's
// right-hand side). Gimbal calls an element from one thread at a time.
#include <cmath>
#include <initializer_list>
#include <limits>

namespace gimbal::user {

// The version of this interface. Bumped whenever a struct below changes its layout or an
// abstract class changes its methods.
inline constexpr int kApiVersion = 1;

// ---------------------------------------------------------------------------------------------
// Small vector algebra (global or body components, SI units).

struct Vec3 {
  double x = 0, y = 0, z = 0;
};
inline Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator-(Vec3 a) { return {-a.x, -a.y, -a.z}; }
inline Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
inline Vec3 operator*(Vec3 a, double s) { return s * a; }
inline Vec3 operator/(Vec3 a, double s) { return {a.x / s, a.y / s, a.z / s}; }
inline double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 cross(Vec3 a, Vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
inline double norm(Vec3 a) { return std::sqrt(dot(a, a)); }

// A 3×3 matrix, row-major: m[i][j] is row i, column j.
struct Mat3 {
  double m[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
};
inline Vec3 operator*(const Mat3& A, Vec3 v) {
  return {A.m[0][0] * v.x + A.m[0][1] * v.y + A.m[0][2] * v.z, A.m[1][0] * v.x + A.m[1][1] * v.y + A.m[1][2] * v.z,
          A.m[2][0] * v.x + A.m[2][1] * v.y + A.m[2][2] * v.z};
}
inline Vec3 transpose_times(const Mat3& A, Vec3 v) {  // Aᵀ v
  return {A.m[0][0] * v.x + A.m[1][0] * v.y + A.m[2][0] * v.z, A.m[0][1] * v.x + A.m[1][1] * v.y + A.m[2][1] * v.z,
          A.m[0][2] * v.x + A.m[1][2] * v.y + A.m[2][2] * v.z};
}

// ---------------------------------------------------------------------------------------------
// Handles: what configure() gets from its parameters and the run-time methods pass back.

struct Body {  // a body of the scene; index -1 is the ground
  int index = -1;
};
struct Point {  // a point fixed on a body, in body coordinates (from the body's centre of mass)
  Body body;
  Vec3 local;
};
struct Joint {
  int index = -1;
};
struct Table {  // a table of the scene's `tables:`
  int index = -1;
};
struct Expression {  // an expression of t, parameters, system measures and tables, as in scenes
  int index = -1;
};

// The kinematics of a body at the current state.
struct BodyState {
  Vec3 r;            // centre of mass, global
  Mat3 A;            // orientation: global components = A · body components
  double p[4] = {1, 0, 0, 0};  // Euler parameters e0, e1, e2, e3 (A = A(p))
  Vec3 v;            // velocity of the centre of mass, global
  Vec3 omega;        // angular velocity, global components
  Vec3 omega_local;  // angular velocity, body components
  Vec3 to_global(Vec3 local) const { return A * local; }
  Vec3 to_local(Vec3 global) const { return transpose_times(A, global); }
};

// A body point at the current state: r = r_body + A s', v = v_body + ω × A s'.
struct PointState {
  Vec3 r;  // position, global
  Vec3 v;  // velocity, global
};

// A joint's relative coordinates (those its type has; 0 otherwise), as angle(joint), rate(joint),
// disp(joint) and vel(joint) read them.
struct JointState {
  double angle = 0;         // rotation about the joint axis (rad), unwrapped through full turns
  double angle_rate = 0;    // its rate (rad/s)
  double displacement = 0;  // translation along the joint axis (m)
  double velocity = 0;      // its rate (m/s)
};

// ---------------------------------------------------------------------------------------------
// Parameters: each element type declares the keys of its `parameters:` map, with a type, a
// default (or none: required) and, for numbers, a range. Gimbal reads and checks them like the
// built-in keys: an unknown, missing, mistyped or out-of-range parameter is a file:line:col error.

enum class ParamType : int {
  kNumber,      // a number or an expression of the scene's parameters (evaluated once)
  kInteger,     // a whole number
  kBoolean,     // true | false
  kString,      // text, optionally one of a list of choices
  kVec3,        // [x, y, z], optionally normalized (a direction)
  kBody,        // the name of a body (or "ground")
  kPoint,       // a point of the body named by another parameter: [x, y, z] or a point's name
  kJoint,       // the name of a joint
  kTable,       // the name of a table (curve or grid)
  kExpression,  // an expression of t, parameters, system measures and tables (evaluated at run time)
};

struct ParamSpec {
  const char* key = "";
  ParamType type = ParamType::kNumber;
  bool required = true;
  double default_number = 0;      // number, integer, boolean (0 or 1), constant expression
  const char* default_text = "";  // string, body name
  Vec3 default_vec;               // vec3, point (body coordinates)
  double min = -std::numeric_limits<double>::infinity();  // number, integer: allowed range
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false, max_open = false;  // strict bounds
  bool unit = false;         // vec3: normalized, zero length rejected
  const char* on_body = "";  // point: the key of the body parameter it lies on (declared before it)
  const char* choices = "";  // string: allowed values separated by '|' ("" = any)
  int table_args = 1;        // table: 1 (a curve, table(name, x)) or 2 (a grid, table(name, x, y))
  const char* doc = "";      // one line for messages and documentation

  // Makers: without a default the parameter is required.
  static ParamSpec number(const char* k) { return make(k, ParamType::kNumber); }
  static ParamSpec number(const char* k, double d) { return with_number(make(k, ParamType::kNumber), d); }
  static ParamSpec integer(const char* k) { return make(k, ParamType::kInteger); }
  static ParamSpec integer(const char* k, int d) { return with_number(make(k, ParamType::kInteger), d); }
  static ParamSpec boolean(const char* k, bool d) { return with_number(make(k, ParamType::kBoolean), d ? 1 : 0); }
  static ParamSpec string(const char* k) { return make(k, ParamType::kString); }
  static ParamSpec string(const char* k, const char* d) { return with_text(make(k, ParamType::kString), d); }
  static ParamSpec vec3(const char* k) { return make(k, ParamType::kVec3); }
  static ParamSpec vec3(const char* k, Vec3 d) { return with_vec(make(k, ParamType::kVec3), d); }
  static ParamSpec body(const char* k) { return make(k, ParamType::kBody); }
  static ParamSpec body(const char* k, const char* d) { return with_text(make(k, ParamType::kBody), d); }
  static ParamSpec point(const char* k, const char* body_key) { return on(make(k, ParamType::kPoint), body_key); }
  static ParamSpec point(const char* k, const char* body_key, Vec3 d) {
    return on(with_vec(make(k, ParamType::kPoint), d), body_key);
  }
  static ParamSpec joint(const char* k) { return make(k, ParamType::kJoint); }
  static ParamSpec table(const char* k, int args = 1) {
    ParamSpec s = make(k, ParamType::kTable);
    s.table_args = args;
    return s;
  }
  static ParamSpec expression(const char* k) { return make(k, ParamType::kExpression); }
  static ParamSpec expression(const char* k, double d) { return with_number(make(k, ParamType::kExpression), d); }

  // Modifiers, chained: ParamSpec::number("area").positive().describe("reference area (m²)").
  ParamSpec range(double lo, double hi) const { ParamSpec s = *this; s.min = lo; s.max = hi; return s; }
  ParamSpec positive() const { ParamSpec s = *this; s.min = 0; s.min_open = true; return s; }      // > 0
  ParamSpec non_negative() const { ParamSpec s = *this; s.min = 0; s.min_open = false; return s; }  // >= 0
  ParamSpec normalized() const { ParamSpec s = *this; s.unit = true; return s; }  // vec3: a direction
  ParamSpec one_of(const char* alternatives) const { ParamSpec s = *this; s.choices = alternatives; return s; }
  ParamSpec describe(const char* line) const { ParamSpec s = *this; s.doc = line; return s; }

 private:
  static ParamSpec make(const char* k, ParamType t) { ParamSpec s; s.key = k; s.type = t; return s; }
  static ParamSpec with_number(ParamSpec s, double d) { s.default_number = d; s.required = false; return s; }
  static ParamSpec with_text(ParamSpec s, const char* d) { s.default_text = d; s.required = false; return s; }
  static ParamSpec with_vec(ParamSpec s, Vec3 d) { s.default_vec = d; s.required = false; return s; }
  static ParamSpec on(ParamSpec s, const char* body_key) { s.on_body = body_key; return s; }
};

// ---------------------------------------------------------------------------------------------
// What Gimbal gives an element. Implemented by Gimbal; an element only calls them.

// At configure(): the parameters (checked against the declaration; a key not given reads its
// default), the scene's names, and what the element declares.
class Setup {
 public:
  virtual const char* name() const = 0;           // the element's name in the scene
  virtual bool given(const char* key) const = 0;  // written in the scene (else: the default)
  virtual double number(const char* key) const = 0;
  virtual int integer(const char* key) const = 0;
  virtual bool boolean(const char* key) const = 0;
  virtual const char* string(const char* key) const = 0;
  virtual Vec3 vec3(const char* key) const = 0;
  virtual Body body(const char* key) const = 0;
  virtual Point point(const char* key) const = 0;
  virtual Joint joint(const char* key) const = 0;
  virtual Table table(const char* key) const = 0;
  virtual Expression expression(const char* key) const = 0;
  // An expression written by the element itself, e.g. compile("wz(flywheel)"): the system
  // measures by the names scene expressions use (docs/scene_format.md, "System measures").
  // A bad one is reported at the element.
  virtual Expression compile(const char* text) = 0;
  // Declares one of the element's own ODE states (in order: rates() fills c_dot[k] for the k-th).
  // Scene expressions and outputs read it as state(element.name). name: letters, digits, _.
  virtual void add_state(const char* name, double initial) = 0;
  // Reports a problem of the parameters at the parameter `key` (nullptr or "": at the element):
  // the scene is rejected with file:line:col and this message (exit 2).
  virtual void error(const char* key, const char* message) = 0;

 protected:
  ~Setup() = default;
};

// At run time: what an element may read.
class Context {
 public:
  virtual double time() const = 0;
  virtual Vec3 gravity() const = 0;
  virtual BodyState body(Body b) const = 0;
  virtual PointState point(Point p) const = 0;
  virtual JointState joint(Joint j) const = 0;
  virtual double value(Expression e) const = 0;       // NaN on a math domain error
  virtual double table(Table t, double x) const = 0;  // a curve's value
  virtual double table(Table t, double x, double y) const = 0;  // a grid's value
  virtual int num_states() const = 0;
  virtual double state(int k) const = 0;  // the element's k-th own state

 protected:
  ~Context() = default;
};

// At run time, for force elements: the loads they apply (global components). Loads on the ground
// (it does not move) or on a handle that names no body are dropped.
class Loads {
 public:
  virtual void force(Point at, Vec3 F) = 0;  // a force F at a body point
  virtual void couple(Body on, Vec3 n) = 0;  // a couple (pure moment) n on a body

 protected:
  ~Loads() = default;
};

// ---------------------------------------------------------------------------------------------
// What a user writes: a class derived from Element.

class Element {
 public:
  virtual ~Element() = default;
  virtual void configure(Setup& setup) = 0;
  virtual void initialize(const Context& ctx) {}
  virtual void loads(const Context& ctx, Loads& out) {}          // force elements
  virtual void rates(const Context& ctx, double* c_dot) const {}  // elements with states
  virtual void accept(const Context& ctx) {}
};

// A force element is listed under `forces:` (type: user) and applies loads; it may have states
// too (an actuator with its pressure). A state-equation element is listed under `states:` and
// has states only (a controller, a filter, a valve): its loads() is never called.
enum class Role : int { kForce, kStateEquation };

struct ElementType {
  const char* name = "";  // as scenes spell it (element: name): letters, digits, _ and -
  Role role = Role::kForce;
  const char* doc = "";   // one line
  const ParamSpec* params = nullptr;
  int num_params = 0;
  Element* (*create)() = nullptr;  // a new element (Gimbal deletes it through Element's destructor)
};

// Where element types are registered: Gimbal's in-process registry, or one per loaded library.
// Gimbal copies what add() is given; a bad declaration (a name used twice, a default out of its
// range, ...) is reported where the scene names the library.
class Registry {
 public:
  virtual void add(const ElementType& type) = 0;

 protected:
  ~Registry() = default;
};

// add_element<MyElement>(registry, "name", Role::kForce, "what it does", {ParamSpec::..., ...})
template <class E>
void add_element(Registry& registry, const char* name, Role role, const char* doc,
                 std::initializer_list<ParamSpec> params) {
  ElementType t;
  t.name = name;
  t.role = role;
  t.doc = doc;
  t.params = params.begin();
  t.num_params = static_cast<int>(params.size());
  t.create = []() -> Element* { return new E(); };
  registry.add(t);
}

}  // namespace gimbal::user

// The entry point of a library of user elements: Gimbal calls it once when a scene first names
// the library, with its own kApiVersion. It returns the version the library was built against and
// registers its elements only when the two agree. Write it with the macro:
//
//   GIMBAL_USER_ELEMENTS(registry) {
//     gimbal::user::add_element<PanelDrag>(registry, "panel_drag", gimbal::user::Role::kForce, ...);
//   }
extern "C" typedef int (*gimbal_register_elements_fn)(gimbal::user::Registry* registry, int host_api_version);
#define GIMBAL_USER_ENTRY_POINT "gimbal_register_elements"

#define GIMBAL_USER_ELEMENTS(registry)                                                                   \
  static void gimbal_user_register_elements_(::gimbal::user::Registry& registry);                        \
  extern "C" __attribute__((visibility("default"))) int gimbal_register_elements(                        \
      ::gimbal::user::Registry* gimbal_registry_, int gimbal_host_api_version_) {                        \
    if (gimbal_registry_ != nullptr && gimbal_host_api_version_ == ::gimbal::user::kApiVersion)          \
      gimbal_user_register_elements_(*gimbal_registry_);                                                 \
    return ::gimbal::user::kApiVersion;                                                                   \
  }                                                                                                      \
  static void gimbal_user_register_elements_(::gimbal::user::Registry& registry)
