#include "solver/expr/expression.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <muParser.h>

#include "common/diagnostics.h"
#include "common/errors.h"
#include "solver/expr/expr_text.h"
#include "solver/expr/lexer.h"

namespace gimbal {

namespace {

// System-measure functions: name, what it reads, which scope list its argument names.
enum class Category { kBody, kJoint, kForce, kState, kPoint };

struct MeasureFunction {
  const char* name;
  MeasureKind kind;
  Category category;
};

constexpr MeasureFunction kMeasureFunctions[] = {
    {"x", MeasureKind::kBodyX, Category::kBody},          {"y", MeasureKind::kBodyY, Category::kBody},
    {"z", MeasureKind::kBodyZ, Category::kBody},          {"vx", MeasureKind::kBodyVX, Category::kBody},
    {"vy", MeasureKind::kBodyVY, Category::kBody},        {"vz", MeasureKind::kBodyVZ, Category::kBody},
    {"wx", MeasureKind::kBodyWX, Category::kBody},        {"wy", MeasureKind::kBodyWY, Category::kBody},
    {"wz", MeasureKind::kBodyWZ, Category::kBody},        {"angle", MeasureKind::kJointAngle, Category::kJoint},
    {"rate", MeasureKind::kJointRate, Category::kJoint},  {"disp", MeasureKind::kJointPosition, Category::kJoint},
    {"vel", MeasureKind::kJointVelocity, Category::kJoint}, {"fx", MeasureKind::kJointFX, Category::kJoint},
    {"fy", MeasureKind::kJointFY, Category::kJoint},      {"fz", MeasureKind::kJointFZ, Category::kJoint},
    {"tx", MeasureKind::kJointTX, Category::kJoint},      {"ty", MeasureKind::kJointTY, Category::kJoint},
    {"tz", MeasureKind::kJointTZ, Category::kJoint},      {"length", MeasureKind::kSpringLength, Category::kForce},
    {"lrate", MeasureKind::kSpringRate, Category::kForce}, {"state", MeasureKind::kState, Category::kState},
    {"px", MeasureKind::kPointX, Category::kPoint},       {"py", MeasureKind::kPointY, Category::kPoint},
    {"pz", MeasureKind::kPointZ, Category::kPoint},       {"pvx", MeasureKind::kPointVX, Category::kPoint},
    {"pvy", MeasureKind::kPointVY, Category::kPoint},     {"pvz", MeasureKind::kPointVZ, Category::kPoint},
    {"pax", MeasureKind::kPointAX, Category::kPoint},     {"pay", MeasureKind::kPointAY, Category::kPoint},
    {"paz", MeasureKind::kPointAZ, Category::kPoint},
};

const MeasureFunction* find_measure(const std::string& name) {
  for (const auto& m : kMeasureFunctions)
    if (name == m.name) return &m;
  return nullptr;
}

const char* category_word(Category c) {
  switch (c) {
    case Category::kBody: return "body";
    case Category::kJoint: return "joint";
    case Category::kForce: return "force element";
    case Category::kState: return "state";
    case Category::kPoint: return "body";
  }
  return "";
}

const std::vector<std::string>& category_names(const ExprScope& scope, Category c) {
  switch (c) {
    case Category::kBody: return scope.bodies;
    case Category::kJoint: return scope.joints;
    case Category::kForce: return scope.forces;
    case Category::kState: return scope.states;
    case Category::kPoint: return scope.bodies;
  }
  return scope.bodies;
}


// Adams STEP: a cubic from h0 at x <= x0 to h1 at x >= x1 with zero slope at both ends.
double step_fn(double x, double x0, double h0, double x1, double h1) {
  if (x <= x0) return h0;
  if (x >= x1) return h1;
  const double s = (x - x0) / (x1 - x0);
  return h0 + (h1 - h0) * s * s * (3.0 - 2.0 * s);
}

double atan2_fn(double y, double x) { return std::atan2(y, x); }

std::string available_list(const ExprScope& scope) {
  std::string s = "t, l, ldot, theta, thetadot, pi";
  for (const auto& p : scope.parameters) s += ", " + p.first;
  s += "; measures: x y z vx vy vz wx wy wz (body), angle rate disp vel fx fy fz tx ty tz (joint), "
       "length lrate (spring-damper), state (state), px py pz pvx pvy pvz pax pay paz (body, point[, frame])";
  for (size_t f = 0; f < scope.force_quantities.size() && f < scope.forces.size(); ++f) {
    if (scope.force_quantities[f].empty()) continue;
    s += ", ";
    for (const auto& q : scope.force_quantities[f]) s += q + " ";
    s += "(" + scope.forces[f] + ")";
  }
  if (!scope.tables.empty()) {
    s += "; tables:";
    for (const auto& t : scope.tables) s += " " + t.name;
  }
  return s;
}

// The bound table functions: muparser passes the table as its user data.
double curve_fn(void* table, double x) { return static_cast<const models::Curve*>(table)->value(x); }
double grid_fn(void* table, double x, double y) { return static_cast<const models::Grid*>(table)->value(x, y); }

}  // namespace

namespace {

struct MeasureSlot {
  MeasureRef ref;
  double value;
};

std::string trimmed(const std::string& s) {
  const auto b = s.find_first_not_of(' ');
  const auto e = s.find_last_not_of(' ');
  std::string t = b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
  if (t.size() >= 2 && (t.front() == '"' || t.front() == '\'') && t.back() == t.front()) t = t.substr(1, t.size() - 2);
  return t;
}

// The arguments of the call whose '(' is at text[open] and whose ')' is at text[close - 1]: split
// at the commas of the list's own depth, trimmed and unquoted.
std::vector<std::string> call_arguments(const std::string& text, size_t open, size_t close) {
  std::vector<std::string> args;
  int depth = 0;
  size_t from = open + 1;
  for (size_t i = open + 1; i + 1 < close; ++i) {
    const char c = text[i];
    if (c == '"' || c == '\'') {
      const size_t end = text.find(c, i + 1);
      if (end != std::string::npos && end < close) i = end;
    } else if (c == '(') {
      ++depth;
    } else if (c == ')') {
      --depth;
    } else if (c == ',' && depth == 0) {
      args.push_back(trimmed(text.substr(from, i - from)));
      from = i + 1;
    }
  }
  args.push_back(trimmed(text.substr(from, close - 1 - from)));
  return args;
}

int index_in(const std::vector<std::string>& names, const std::string& name) {
  for (size_t q = 0; q < names.size(); ++q)
    if (names[q] == name) return static_cast<int>(q);
  return -1;
}

// The element quantity `ident` of the force element named `arg`: its MeasureRef, or index -1.
MeasureRef element_quantity(const ExprScope& scope, const std::string& ident, const std::string& arg) {
  MeasureRef r{MeasureKind::kElement, -1, -1, -1};
  const int f = index_in(scope.forces, arg);
  if (f < 0 || static_cast<size_t>(f) >= scope.force_quantities.size()) return r;
  const int q = index_in(scope.force_quantities[static_cast<size_t>(f)], ident);
  if (q >= 0) { r.index = f; r.sub = q; }
  return r;
}

bool any_element_declares(const ExprScope& scope, const std::string& ident) {
  for (const auto& qs : scope.force_quantities)
    if (index_in(qs, ident) >= 0) return true;
  return false;
}

// px(body, point[, frame]): body, one of its named points, and the frame body (ground: global).
std::string point_measure(const ExprScope& scope, const std::string& ident, const std::vector<std::string>& args,
                          MeasureRef* ref) {
  const std::string usage = ident + "(body, point) or " + ident + "(body, point, frame_body)";
  if (args.size() < 2 || args.size() > 3) return ident + "() takes a body, one of its points and optionally a frame body: " + usage;
  ref->index = index_in(scope.bodies, args[0]);
  if (ref->index < 0)
    return ident + "(" + args[0] + ", ...): unknown body '" + args[0] + "'" + did_you_mean(args[0], scope.bodies);
  const auto b = static_cast<size_t>(ref->index);
  const std::vector<std::string> none;
  const auto& points = b < scope.body_points.size() ? scope.body_points[b] : none;
  ref->sub = index_in(points, args[1]);
  if (ref->sub < 0)
    return ident + "(" + args[0] + ", " + args[1] + "): body '" + args[0] + "' has no point '" + args[1] + "'" +
           (points.empty() ? std::string(" (it has no points:)") : did_you_mean(args[1], points));
  ref->frame = -1;
  if (args.size() == 3 && args[2] != "ground") {
    ref->frame = index_in(scope.bodies, args[2]);
    if (ref->frame < 0) {
      std::vector<std::string> known = scope.bodies;
      known.push_back("ground");
      return ident + "(..., " + args[2] + "): unknown frame body '" + args[2] + "'" + did_you_mean(args[2], known);
    }
  }
  return std::string();
}

// What the call ident(args) measures: a fixed measure (x(body), fz(joint), ...), a point measure
// or a quantity of a force element whose kind declares ident. "" or an error message.
std::string resolve_call(const ExprScope& scope, const std::string& ident, const MeasureFunction* m,
                         const std::vector<std::string>& args, MeasureRef* ref) {
  if (m && m->category == Category::kPoint) {
    ref->kind = m->kind;
    return point_measure(scope, ident, args, ref);
  }
  const std::string arg = args.size() == 1 ? args[0] : std::string();
  const MeasureRef element = element_quantity(scope, ident, arg);
  const int fixed = m && args.size() == 1 ? index_in(category_names(scope, m->category), arg) : -1;
  if (fixed >= 0 && element.index >= 0)
    return ident + "(" + arg + ") is ambiguous: '" + arg + "' is both a " + category_word(m->category) +
           " and a force element with the quantity '" + ident + "'; rename one of them";
  if (element.index >= 0) { *ref = element; return std::string(); }
  if (fixed >= 0) { *ref = MeasureRef{m->kind, fixed, 0, -1}; return std::string(); }
  if (args.size() != 1 || arg.empty() || arg.find('(') != std::string::npos)
    return ident + "() takes the name of a " + (m ? category_word(m->category) : "force element");
  if (!m) {
    std::vector<std::string> with;
    for (size_t f = 0; f < scope.forces.size() && f < scope.force_quantities.size(); ++f)
      if (index_in(scope.force_quantities[f], ident) >= 0) with.push_back(scope.forces[f]);
    std::string list;
    for (const auto& w : with) list += (list.empty() ? "" : ", ") + w;
    return ident + "(" + arg + "): '" + arg + "' is not a force element with the quantity '" + ident +
           "' (elements with it: " + list + ")" + did_you_mean(arg, with);
  }
  return ident + "(" + arg + "): unknown " + category_word(m->category) + " '" + arg + "'" +
         did_you_mean(arg, category_names(scope, m->category));
}

// Replaces every measure call `f(name)` (name bare, or quoted "name" / 'name' for names that are not
// identifiers, e.g. "crank-pivot"), point measure `px(body, point[, frame])` and element quantity
// `q(element)` by a variable of the same length, so positions in muparser's messages still point
// into the text as written. Returns "" or an error message.
std::string rewrite_measures(const std::string& text, const ExprScope& scope, std::string* out,
                             std::vector<MeasureSlot>* slots,
                             std::vector<std::pair<std::string, int>>* aliases) {
  *out = text;
  size_t i = 0;
  const size_t n = text.size();
  while (i < n) {
    const char c = text[i];
    if (lexer::digit(c) || c == '.') {
      i = lexer::skip_number(text, i);
      continue;
    }
    if (!lexer::ident_start(c)) { ++i; continue; }
    const size_t start = i;
    while (i < n && lexer::ident_char(text[i])) ++i;
    const std::string ident = text.substr(start, i - start);
    const MeasureFunction* m = find_measure(ident);
    if (!m && !any_element_declares(scope, ident)) continue;
    size_t k = i;
    while (k < n && text[k] == ' ') ++k;
    if (k >= n || text[k] != '(') continue;
    int commas = 0;
    const size_t close = expr_text::match_paren(text, k, &commas);
    if (close == std::string::npos)
      return "missing ')' after '" + ident + "(' at position " + std::to_string(k);
    MeasureRef ref;
    const std::string err = resolve_call(scope, ident, m, call_arguments(text, k, close), &ref);
    if (!err.empty()) return err;
    // one slot per distinct measure; each call gets its own alias variable bound to the slot
    int slot = -1;
    for (size_t q = 0; q < slots->size(); ++q)
      if ((*slots)[q].ref == ref) slot = static_cast<int>(q);
    if (slot < 0) {
      slot = static_cast<int>(slots->size());
      slots->push_back({ref, 0.0});
    }
    const size_t len = close - start;
    std::string var = "_" + std::to_string(aliases->size());
    if (var.size() > len) return "too many measure calls in one expression";
    var.append(len - var.size(), '_');
    out->replace(start, len, var);
    aliases->push_back({var, slot});
    i = close;
  }
  return std::string();
}

}  // namespace

double MeasureProvider::measure_of(const MeasureRef& m) const {
  if (m.kind >= MeasureKind::kPointX) return std::numeric_limits<double>::quiet_NaN();
  return measure(m.kind, m.index);
}

bool is_aero_variable(const std::string& name) { return name == "alpha" || name == "beta" || name == "mach"; }

SourceLoc Expr::loc_at(size_t pos) const {
  SourceLoc l = loc;
  if (text_offset >= 0 && l.column > 0) l.column += text_offset + static_cast<int>(pos);
  return l;
}

struct CompiledExpr::Impl {
  mu::Parser parser;
  std::vector<MeasureSlot> slots;  // fixed before the parser binds to them
  ExprContext own_ctx;             // used when the caller gives no context
  std::vector<models::NamedTable> tables;  // the tables the bound functions point into
};

CompiledExpr::CompiledExpr() = default;
CompiledExpr::~CompiledExpr() = default;
CompiledExpr::CompiledExpr(CompiledExpr&&) noexcept = default;
CompiledExpr& CompiledExpr::operator=(CompiledExpr&&) noexcept = default;

CompiledExpr::CompiledExpr(const Expr& expr, const ExprScope& scope, ExprContext* ctx) {
  constant_ = expr.value;
  if (expr.is_constant()) { ctx_ = ctx; return; }
  auto impl = std::make_unique<Impl>();
  ctx_ = ctx ? ctx : &impl->own_ctx;
  const auto fail_at = [&](const SourceLoc& where, const std::string& msg) {
    const std::string what = "expression '" + expr.text + "': " + msg;
    throw ExprError(where, what, where.str() + ": error: " + what + "; available variables: " +
                                     available_list(scope));
  };
  const auto fail = [&](const std::string& msg) { fail_at(expr.loc, msg); };

  expr_text::TextProblem problem;
  if (!expr_text::check_pure(expr.text, &problem)) fail_at(expr.loc_at(problem.pos), problem.message);
  std::string with_tables, rewritten;
  std::vector<expr_text::TableCall> table_calls;
  if (!expr_text::rewrite_tables(expr.text, scope.tables, &with_tables, &table_calls, &problem))
    fail_at(expr.loc_at(problem.pos), problem.message);
  std::vector<std::pair<std::string, int>> aliases;  // variable name -> slot
  const std::string err = rewrite_measures(with_tables, scope, &rewritten, &impl->slots, &aliases);
  if (!err.empty()) fail(err);
  try {
    mu::Parser& p = impl->parser;
    p.DefineVar("t", &ctx_->t);
    p.DefineVar("l", &ctx_->l);
    p.DefineVar("ldot", &ctx_->ldot);
    p.DefineVar("theta", &ctx_->theta);
    p.DefineVar("thetadot", &ctx_->thetadot);
    const auto is_parameter = [&](const char* name) {
      for (const auto& prm : scope.parameters)
        if (prm.first == name) return true;
      return false;
    };
    if (!is_parameter("alpha")) p.DefineVar("alpha", &ctx_->alpha);
    if (!is_parameter("beta")) p.DefineVar("beta", &ctx_->beta);
    if (!is_parameter("mach")) p.DefineVar("mach", &ctx_->mach);
    p.DefineConst("pi", M_PI);
    for (const auto& prm : scope.parameters) p.DefineConst(prm.first, prm.second);
    p.DefineFun("step", step_fn);
    p.DefineFun("atan2", atan2_fn);
    for (const auto& a : aliases) p.DefineVar(a.first, &impl->slots[static_cast<size_t>(a.second)].value);
    for (const auto& call : table_calls) {
      impl->tables.push_back(*call.table);  // shares the data; the pointers below stay valid
      const models::NamedTable& t = impl->tables.back();
      if (t.grid)
        p.DefineFunUserData(call.function, grid_fn, const_cast<models::Grid*>(t.grid.get()));
      else
        p.DefineFunUserData(call.function, curve_fn, const_cast<models::Curve*>(t.curve.get()));
    }
    p.SetExpr(rewritten);
    for (auto& s : impl->slots) s.value = 0;
    p.Eval();  // parses into bytecode now, so evaluate() never parses (nor allocates)
  } catch (const mu::ParserError& e) {
    fail(e.GetMsg());
  }
  impl_ = std::move(impl);
}

double CompiledExpr::evaluate() const {
  if (!impl_) return constant_;
  const MeasureProvider* m = ctx_->measures;
  for (auto& s : impl_->slots) s.value = m ? m->measure_of(s.ref) : std::numeric_limits<double>::quiet_NaN();
  try {
    return impl_->parser.Eval();
  } catch (const mu::ParserError&) {
    return std::numeric_limits<double>::quiet_NaN();
  }
}

// Five-point central differences with h = max(1e-3, 1e-6 |t|) (h rounded so that t ± h is exact):
// truncation O(h⁴) and round-off ~ ε|f|/h for ḟ (about 1e-11 relative for smooth f),
// ~ 5ε|f|/h² for f̈ (about 1e-9 relative). docs/scene_format.md states these bounds.
void CompiledExpr::time_derivatives(double* f, double* fdot, double* fddot) const {
  if (!impl_) {
    if (f) *f = constant_;
    if (fdot) *fdot = 0;
    if (fddot) *fddot = 0;
    return;
  }
  const double t = ctx_->t;
  const double h0 = std::max(1e-3, 1e-6 * std::abs(t));
  const volatile double tp = t + h0;
  const double h = tp - t;
  const double f0 = evaluate();
  // clang-format off
  ctx_->t = t + h;       const double fp1 = evaluate();
  ctx_->t = t - h;       const double fm1 = evaluate();
  ctx_->t = t + 2 * h;   const double fp2 = evaluate();
  ctx_->t = t - 2 * h;   const double fm2 = evaluate();
  // clang-format on
  ctx_->t = t;
  if (f) *f = f0;
  if (fdot) *fdot = (-fp2 + 8.0 * fp1 - 8.0 * fm1 + fm2) / (12.0 * h);
  if (fddot) *fddot = (-fp2 + 16.0 * fp1 - 30.0 * f0 + 16.0 * fm1 - fm2) / (12.0 * h * h);
}

}  // namespace gimbal
