#include "solver/user/user_kind.h"

#include <cmath>
#include <cstdio>
#include <exception>

#include "common/diagnostics.h"
#include "common/errors.h"
#include "solver/user/library.h"
#include "solver/user/user_context.h"
#include "solver/user/user_params.h"
#include "solver/user/user_setup.h"

namespace gimbal {

namespace {

using Params = UserElementParams;

std::string join(const std::vector<std::string>& words) {
  std::string s;
  for (const auto& w : words) s += (s.empty() ? "" : ", ") + w;
  return s.empty() ? "none" : s;
}

// The registry an element is looked up in: its library's, or the in-process one. Null (reported)
// when the library cannot be found or loaded.
const UserRegistry* registry_of(ForceParseContext& ctx, const YAML::Node& n, const std::string& what,
                                std::string* library) {
  SceneReader& r = ctx.reader();
  if (!n["library"]) return &in_process_user_elements();
  const auto name = r.string(n["library"], what + " library");
  if (!name) return nullptr;
  if (const std::string why = library_name_problem(*name); !why.empty()) {
    r.error(n["library"], what + ": library '" + printable(*name) + "': " + why);
    return nullptr;
  }
  *library = *name;
  std::vector<std::string> looked_in;
  const std::string path = find_user_library(*name, ctx.model().scene_dir, &looked_in);
  if (path.empty()) {
    r.error(n["library"], what + ": library '" + *name + "' not found (looked for " + join(looked_in) +
                              "; a relative path is taken from the scene's folder, then from GIMBAL_PLUGIN_PATH)");
    return nullptr;
  }
  std::string why;
  const UserRegistry* registry = load_user_library(path, &why);
  if (!registry) r.error(n["library"], what + ": library '" + path + "': " + why);
  return registry;
}

const UserElementType* element_type(SceneReader& r, const YAML::Node& n, const std::string& what,
                                    const UserRegistry& registry, user::Role role) {
  const auto name = r.string(n["element"], what + " element");
  if (!name) return nullptr;
  const UserElementType* t = registry.find(*name);
  if (!t) {
    const std::string where = registry.library().empty()
                                  ? "is not a user element compiled into this program (an element of a library "
                                    "needs library: <file>)"
                                  : "is not registered by library '" + registry.library() + "'";
    r.error(n["element"], what + ": element '" + *name + "' " + where + did_you_mean(*name, registry.names()) +
                              "; registered: " + join(registry.names()));
    return nullptr;
  }
  if (t->role != role) {
    r.error(n["element"], what + ": element '" + *name + "' is a " + role_word(t->role) +
                              (t->role == user::Role::kForce ? ": list it under forces: with type: user"
                                                              : ": list it under states: with element: " + *name));
    return nullptr;
  }
  return t;
}

// configure() once at load: what it declares, and the problems it reports at their parameters.
void configure_at_load(Params* p, SceneReader& r, const YAML::Node& n, const std::vector<YAML::Node>& nodes,
                       const std::string& what) {
  const YAML::Node at = n["element"];
  std::unique_ptr<user::Element> element(p->type->create());
  if (!element) {
    r.error(at, what + ": element '" + p->type->name + "': its create function returned no element");
    return;
  }
  UserSetup setup(*p->type, p->name, p->values);
  try {
    element->configure(setup);
  } catch (const std::exception& e) {
    r.error(at, what + ": element '" + p->type->name + "': configure() failed: " + e.what());
    return;
  } catch (...) {
    r.error(at, what + ": element '" + p->type->name + "': configure() failed (a non-standard exception)");
    return;
  }
  for (const auto& problem : setup.problems()) {
    if (problem.param < 0) {
      r.error(at, what + ": " + problem.message);
      continue;
    }
    const YAML::Node& written = nodes[static_cast<size_t>(problem.param)];
    r.error(written.IsDefined() ? written : n, what + " parameter '" + p->type->params[static_cast<size_t>(problem.param)].key +
                                                   "': " + problem.message);
  }
  p->states = setup.states();
  p->compiled_text = setup.compiled();
  for (const auto& text : p->compiled_text) {
    Expr e;
    e.text = text;
    e.loc = r.loc(at);
    p->compiled.push_back(e);
  }
  if (p->type->role == user::Role::kStateEquation && p->states.empty() && setup.problems().empty())
    r.error(at, what + ": element '" + p->type->name + "' declares no states (configure() must call add_state)");
}

// The run-time element: the user's object behind a ForceInstance.
class UserElement : public ForceInstance {
 public:
  UserElement(const Params& p, const ExprScope& scope, ExprContext* ctx) : p_(p), element_(p.type->create()) {
    UserSetup setup(*p.type, p.name, p.values);
    std::string why = element_ ? "" : "its create function returned no element";
    try {
      if (element_) element_->configure(setup);
    } catch (const std::exception& e) {
      why = std::string("configure() failed: ") + e.what();
    } catch (...) {
      why = "configure() failed (a non-standard exception)";
    }
    if (why.empty() && !setup.problems().empty()) why = setup.problems()[0].message;
    if (why.empty() && !same_declarations(setup))
      why = "configure() declared other states or expressions than when the scene was read";
    if (!why.empty()) throw InputError(p.loc.str() + ": error: user element '" + p.name + "' (" + p.type->name + "): " + why);
    for (size_t k = 0; k < p.values.size(); ++k) {
      const bool is_expr = p.type->params[k].type == user::ParamType::kExpression;
      exprs_.push_back(is_expr ? CompiledExpr(p.values[k].expr, scope, ctx) : CompiledExpr());
    }
    for (const Expr& e : p.compiled) exprs_.emplace_back(e, scope, ctx);
  }

  void initialize(const ForceEnv& env) override {
    const UserContext ctx(env, exprs_, own_states(env), num_states());
    guarded("initialize()", env, [&] { element_->initialize(ctx); });
  }
  void add_loads(const ForceEnv& env, ForceAccumulator* acc) override {
    if (p_.type->role != user::Role::kForce) return;
    const UserContext ctx(env, exprs_, own_states(env), num_states());
    UserLoads loads(env, acc);
    guarded("loads()", env, [&] { element_->loads(ctx, loads); });
    if (!loads.non_finite().empty()) fail("loads()", env, "applied a non-finite " + loads.non_finite());
  }
  int num_states() const override { return static_cast<int>(p_.states.size()); }
  void initial_states(double* c0) const override {
    for (size_t k = 0; k < p_.states.size(); ++k) c0[k] = p_.states[k].initial;
  }
  void state_rates(const ForceEnv& env, const double* c, double* c_dot) const override {
    const UserContext ctx(env, exprs_, c, num_states());
    for (int k = 0; k < num_states(); ++k) c_dot[k] = 0;
    guarded("rates()", env, [&] { element_->rates(ctx, c_dot); });
    for (int k = 0; k < num_states(); ++k)
      if (!std::isfinite(c_dot[k]))
        fail("rates()", env, "returned the non-finite rate " + std::to_string(c_dot[k]) + " of state '" +
                                 p_.states[static_cast<size_t>(k)].name + "'");
  }
  void accept(const ForceEnv& env) override {
    const UserContext ctx(env, exprs_, own_states(env), num_states());
    guarded("accept()", env, [&] { element_->accept(ctx); });
  }

 private:
  const double* own_states(const ForceEnv& env) const { return env.c ? env.c + state_offset : nullptr; }

  // Runs one of the element's run-time methods: an exception it throws stops the run (exit 3).
  template <class Call>
  void guarded(const char* method, const ForceEnv& env, Call&& call) const {
    try {
      call();
    } catch (const std::exception& e) {
      fail(method, env, std::string("threw: ") + e.what());
    } catch (...) {
      fail(method, env, "threw a non-standard exception");
    }
  }
  // Stops the run naming the element, where the scene declares it, and the time.
  [[noreturn]] void fail(const char* method, const ForceEnv& env, const std::string& why) const {
    char t[48];
    std::snprintf(t, sizeof t, "%.9g", env.ctx->t);
    throw SimulationError(env.ctx->t, p_.loc.str() + ": user element '" + p_.name + "' (" + p_.type->name +
                                          (p_.type->library.empty() ? "" : ", " + p_.type->library) + "): " +
                                          method + " " + why + " at t = " + t + " s");
  }
  bool same_declarations(const UserSetup& s) const {
    if (s.states().size() != p_.states.size() || s.compiled() != p_.compiled_text) return false;
    for (size_t k = 0; k < p_.states.size(); ++k)
      if (s.states()[k].name != p_.states[k].name || s.states()[k].initial != p_.states[k].initial) return false;
    return true;
  }

  const Params& p_;
  std::unique_ptr<user::Element> element_;
  std::vector<CompiledExpr> exprs_;  // by handle: the parameters (constant 0 where not expressions), compile()'s
};

class UserKind : public ForceKind {
 public:
  std::vector<std::string> keys() const override { return {"element", "library", "parameters"}; }

  std::shared_ptr<ForceParams> parse(ForceParseContext& ctx, const YAML::Node& n,
                                     const std::string& what) const override {
    return parse_user_element(ctx, n, what, user::Role::kForce);
  }

  std::vector<ExprField> expressions(ForceParams& params) const override {
    auto& p = static_cast<Params&>(params);
    std::vector<ExprField> fields;
    const unsigned vars = kVarT | kVarMeasures;
    for (size_t k = 0; k < p.values.size(); ++k)
      if (p.type->params[k].type == user::ParamType::kExpression)
        fields.push_back({&p.values[k].expr, "parameter '" + p.type->params[k].key + "'", vars});
    for (auto& e : p.compiled) fields.push_back({&e, "(its configure()'s)", vars});
    return fields;
  }

  std::vector<ElementState> states(const ForceParams& params) const override {
    return static_cast<const Params&>(params).states;
  }

  std::unique_ptr<ForceInstance> compile(const ForceElement& f, const ExprScope& scope,
                                         ExprContext* ctx) const override {
    return std::make_unique<UserElement>(f.as<Params>(), scope, ctx);
  }

  void to_json(const ForceElement& f, const Model&, nlohmann::json* out) const override {
    const Params& p = f.as<Params>();
    (*out)["draw"] = "none";
    (*out)["element"] = p.type ? p.type->name : "";
    (*out)["role"] = p.type && p.type->role == user::Role::kStateEquation ? "state-equation" : "force";
    if (!p.library.empty()) (*out)["library"] = p.type ? p.type->library : p.library;
  }
};

}  // namespace

std::shared_ptr<ForceParams> parse_user_element(ForceParseContext& ctx, const YAML::Node& n,
                                                const std::string& what, user::Role role) {
  auto p = std::make_shared<Params>();
  SceneReader& r = ctx.reader();
  p->loc = r.loc(n);
  if (n["name"] && n["name"].IsScalar()) p->name = n["name"].Scalar();
  const UserRegistry* registry = registry_of(ctx, n, what, &p->library);
  if (!r.require(n, "element", what) || !registry) return p;
  p->type = element_type(r, n, what, *registry, role);
  if (!p->type) return p;
  std::vector<YAML::Node> nodes;
  if (read_user_parameters(ctx, n["parameters"], n, *p->type, what, &p->values, &nodes))
    configure_at_load(p.get(), r, n, nodes, what);
  return p;
}

const ForceKind& user_element_kind() {
  static const UserKind kind;
  return kind;
}

}  // namespace gimbal
