#include "solver/spec/scene_reader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "common/errors.h"
#include "common/limits.h"
#include "solver/expr/lexer.h"

namespace gimbal {

namespace {

constexpr const char* kMeasureNames[] = {"x",  "y",  "z",  "vx", "vy",   "vz", "wx", "wy",
                                         "wz", "angle", "rate", "disp", "vel", "fx", "fy", "fz",
                                         "tx", "ty", "tz", "length", "lrate", "state", "px", "py",
                                         "pz", "pvx", "pvy", "pvz", "pax", "pay", "paz"};

bool is_quantity(const ExprScope* scope, const std::string& name) {
  if (!scope) return false;
  for (const auto& qs : scope->force_quantities)
    for (const auto& q : qs)
      if (q == name) return true;
  return false;
}


}  // namespace

bool is_measure_function(const std::string& name) {
  for (const char* m : kMeasureNames)
    if (name == m) return true;
  return false;
}

ExprNames scan_expression(const std::string& text, const ExprScope* scope) {
  ExprNames out;
  size_t i = 0;
  const size_t n = text.size();
  while (i < n) {
    const char c = text[i];
    if (c == '"' || c == '\'') {
      const size_t close = text.find(c, i + 1);
      i = close == std::string::npos ? n : close + 1;
      continue;
    }
    if (lexer::digit(c) || c == '.') {
      i = lexer::skip_number(text, i);
      continue;
    }
    if (!lexer::ident_start(c)) { ++i; continue; }
    const size_t start = i;
    while (i < n && lexer::ident_char(text[i])) ++i;
    const std::string ident = text.substr(start, i - start);
    size_t k = i;
    while (k < n && text[k] == ' ') ++k;
    if (k < n && text[k] == '(') {
      if (ident == "table") {  // table(name, ...): the name is a table's, not a variable
        size_t a = k + 1;
        while (a < n && text[a] == ' ') ++a;
        if (a < n && (text[a] == '"' || text[a] == '\'')) {
          const size_t close = text.find(text[a], a + 1);
          i = close == std::string::npos ? n : close + 1;
        } else {
          while (a < n && lexer::ident_char(text[a])) ++a;
          i = a;
        }
        continue;
      }
      if (is_measure_function(ident) || is_quantity(scope, ident)) {
        out.measures.push_back(ident);
        const size_t close = text.find(')', k);
        i = close == std::string::npos ? n : close + 1;  // the argument is an element name
      }
      continue;  // a function name
    }
    out.free.push_back(ident);
  }
  return out;
}

static long long mark_key(int line, int column) { return (static_cast<long long>(line) << 32) | column; }

SceneReader::SceneReader(std::string file, Diagnostics* diag, std::vector<DuplicateKey> duplicates)
    : file_(std::move(file)), diag_(diag) {
  for (auto& d : duplicates) {
    const long long k = mark_key(d.line, d.column);
    duplicates_[k].key = std::move(d);
  }
}

void SceneReader::flush() {
  for (auto& [k, d] : duplicates_) {
    if (d.reported) continue;
    SourceLoc l;
    l.file = file_;
    l.line = d.key.line;
    l.column = d.key.column;
    error(l, "key '" + d.key.key + "' is given twice in this map (first on line " +
                 std::to_string(d.key.first_line) + ")");
    d.reported = true;
  }
  std::stable_sort(errors_.begin(), errors_.end(), [](const auto& a, const auto& b) {
    return a.first.line != b.first.line ? a.first.line < b.first.line : a.first.column < b.first.column;
  });
  for (size_t k = 0; k < errors_.size() && k < kMaxErrors; ++k) diag_->error(errors_[k].first, errors_[k].second);
  if (errors_.size() > kMaxErrors) {
    SourceLoc l;
    l.file = file_;
    diag_->error(l, std::to_string(errors_.size() - kMaxErrors) + " more errors not shown");
  }
  errors_.clear();
}

SourceLoc SceneReader::loc(const YAML::Node& n) const {
  SourceLoc l;
  l.file = file_;
  if (n.IsDefined()) {
    const YAML::Mark m = n.Mark();
    if (m.line >= 0) {
      l.line = m.line + 1;
      l.column = m.column + 1;
    }
  }
  return l;
}

bool SceneReader::check_map(const YAML::Node& n, const std::string& what,
                            const std::vector<std::string>& allowed) {
  if (!n.IsMap()) {
    error(n, what + ": expected a map of keys (" + [&] {
      std::string s;
      for (const auto& a : allowed) s += (s.empty() ? "" : ", ") + a;
      return s;
    }() + ")");
    return false;
  }
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (!duplicates_.empty()) {
      const SourceLoc l = loc(it->first);
      const auto d = duplicates_.find(mark_key(l.line, l.column));
      if (d != duplicates_.end() && !d->second.reported) {
        error(l, what + ": key '" + key + "' is given twice (first on line " +
                     std::to_string(d->second.key.first_line) + ")");
        d->second.reported = true;
      }
    }
    bool ok = false;
    for (const auto& a : allowed) ok = ok || a == key;
    if (!ok) error(it->first, what + ": unknown key '" + key + "'" + did_you_mean(key, allowed));
  }
  return true;
}

bool SceneReader::require(const YAML::Node& map, const char* key, const std::string& what) {
  if (map.IsMap() && map[key]) return true;
  error(map, what + ": missing required key '" + key + "'");
  return false;
}

std::optional<std::string> SceneReader::string(const YAML::Node& n, const std::string& what) {
  if (!n.IsScalar()) {
    error(n, what + ": expected a string");
    return std::nullopt;
  }
  return n.Scalar();
}

std::optional<bool> SceneReader::boolean(const YAML::Node& n, const std::string& what) {
  if (n.IsScalar()) {
    const std::string& s = n.Scalar();
    if (s == "true" || s == "True" || s == "yes" || s == "on") return true;
    if (s == "false" || s == "False" || s == "no" || s == "off") return false;
  }
  error(n, what + ": expected true or false");
  return std::nullopt;
}

void SceneReader::check_frame_count(const YAML::Node& simulation, double end_time, double frame_rate) {
  const double frames = limits::frame_count(end_time, frame_rate);
  if (frames <= static_cast<double>(limits::kMaxFrames)) return;
  char buf[200];
  std::snprintf(buf, sizeof buf, "simulation: end_time %g s at frame_rate %g gives %.3g frames; at most %ld",
                end_time, frame_rate, frames, limits::kMaxFrames);
  if (simulation) error(simulation, buf);
  else error(SourceLoc{file_, 0, 0}, buf);
}

std::optional<long> SceneReader::integer(const YAML::Node& n, const std::string& what, long min, long max) {
  const auto v = number(n, what);
  if (!v) return std::nullopt;
  if (*v != std::floor(*v) || *v < static_cast<double>(min) || *v > static_cast<double>(max)) {
    error(n, what + ": expected a whole number in " + std::to_string(min) + " .. " + std::to_string(max));
    return std::nullopt;
  }
  return static_cast<long>(*v);
}

bool SceneReader::expression_within_limits(const YAML::Node& n, const std::string& text, const std::string& what) {
  if (text.size() > limits::kMaxExpressionBytes) {
    error(n, what + ": an expression of " + std::to_string(text.size()) + " characters; at most " +
                 std::to_string(limits::kMaxExpressionBytes));
    return false;
  }
  int depth = 0, deepest = 0;
  for (const char c : text) {
    depth += c == '(' ? 1 : c == ')' ? -1 : 0;
    deepest = std::max(deepest, depth);
  }
  if (deepest > limits::kMaxExpressionNesting) {
    error(n, what + ": parentheses nested " + std::to_string(deepest) + " deep; at most " +
                 std::to_string(limits::kMaxExpressionNesting));
    return false;
  }
  return true;
}

static bool parse_plain_number(const std::string& s, double* v) {
  if (s.empty()) return false;
  const char* b = s.c_str();
  char* end = nullptr;
  *v = std::strtod(b, &end);
  if (end == b) return false;
  while (*end == ' ') ++end;
  return *end == '\0' && std::isfinite(*v);
}

std::optional<double> SceneReader::number(const YAML::Node& n, const std::string& what, bool angle) {
  if (n.IsMap() && (n["deg"] || n["rad"])) {
    if (!angle) {
      error(n, what + ": '{deg: ...}' is only allowed for angles; expected a number");
      return std::nullopt;
    }
    if (!check_map(n, what, {"deg", "rad"})) return std::nullopt;
    if (n.size() != 1) {
      error(n, what + ": expected one of {deg: ...} or {rad: ...}");
      return std::nullopt;
    }
    const bool deg = static_cast<bool>(n["deg"]);
    const auto v = number(deg ? n["deg"] : n["rad"], what, false);
    if (!v) return std::nullopt;
    return deg ? *v * (M_PI / 180.0) : *v;
  }
  if (!n.IsScalar()) {
    error(n, what + ": expected a number" + std::string(angle ? " (rad), or {deg: ...}" : "") +
                 " or an expression string of parameters");
    return std::nullopt;
  }
  double v = 0;
  if (parse_plain_number(n.Scalar(), &v)) return v;
  if (!expression_within_limits(n, n.Scalar(), what)) return std::nullopt;
  Expr e;
  e.text = n.Scalar();
  e.loc = loc(n);
  if (e.text.find('\n') == std::string::npos) e.text_offset = n.Tag() == "!" ? 1 : 0;
  ExprContext ctx;
  if (!check_expr(e, what, kVarsNone, params_, &ctx)) return std::nullopt;
  const double value = e.value;
  if (!std::isfinite(value)) {
    error(n, what + ": expression '" + e.text + "' is not a finite number");
    return std::nullopt;
  }
  return value;
}

std::optional<std::vector<double>> SceneReader::numbers(const YAML::Node& n, const std::string& what,
                                                        size_t min_n, size_t max_n) {
  const std::string count = min_n == max_n ? std::to_string(min_n) : std::to_string(min_n) + " to " +
                                                                       std::to_string(max_n);
  if (!n.IsSequence() || n.size() < min_n || n.size() > max_n) {
    error(n, what + ": expected a list of " + count + " numbers");
    return std::nullopt;
  }
  std::vector<double> out;
  bool ok = true;
  for (size_t k = 0; k < n.size(); ++k) {
    const auto v = number(n[k], what);
    ok = ok && v.has_value();
    out.push_back(v.value_or(0.0));
  }
  if (!ok) return std::nullopt;
  return out;
}

std::optional<Vec3> SceneReader::vec3(const YAML::Node& n, const std::string& what) {
  const auto v = numbers(n, what, 3, 3);
  if (!v) return std::nullopt;
  return Vec3((*v)[0], (*v)[1], (*v)[2]);
}

std::optional<Expr> SceneReader::expr(const YAML::Node& n, const std::string& what, bool angle) {
  if (n.IsMap() && (n["deg"] || n["rad"]) && angle) {
    if (!check_map(n, what, {"deg", "rad"}) || n.size() != 1) return std::nullopt;
    const bool deg = static_cast<bool>(n["deg"]);
    auto inner = expr(deg ? n["deg"] : n["rad"], what, false);
    if (!inner || !deg) return inner;
    if (inner->is_constant()) inner->value *= M_PI / 180.0;
    else inner->text = "(" + inner->text + ")*pi/180";
    return inner;
  }
  if (!n.IsScalar()) {
    if (n.IsMap() && (n["deg"] || n["rad"]))
      error(n, what + ": '{deg: ...}' is only allowed for angles; expected a number");
    else
      error(n, what + ": expected a number or an expression string");
    return std::nullopt;
  }
  Expr e;
  e.loc = loc(n);
  double v = 0;
  if (parse_plain_number(n.Scalar(), &v)) {
    e.value = v;
  } else {
    if (!expression_within_limits(n, n.Scalar(), what)) return std::nullopt;
    e.text = n.Scalar();
    // a one-line scalar starts at the mark, or one past it when quoted (yaml-cpp tags those "!")
    if (e.text.find('\n') == std::string::npos) e.text_offset = n.Tag() == "!" ? 1 : 0;
  }
  return e;
}

bool SceneReader::check_expr(Expr& e, const std::string& what, unsigned vars, const ExprScope& scope,
                             ExprContext* ctx) {
  if (e.is_constant()) return true;
  std::string avail = "pi";
  if (vars & kVarT) avail += ", t";
  if (vars & kVarSpring) avail += ", l, ldot";
  if (vars & kVarTorsion) avail += ", theta, thetadot";
  if (vars & kVarAero) avail += ", alpha, beta, mach";
  const auto is_parameter = [&](const std::string& id) {
    for (const auto& p : scope.parameters)
      if (p.first == id) return true;
    return false;
  };
  for (const auto& p : scope.parameters) avail += ", " + p.first;
  if (vars & kVarMeasures) avail += ", system measures x(body) ... state(name), px(body, point), element quantities";
  const ExprNames names = scan_expression(e.text, &scope);
  bool ok = true;
  for (const auto& id : names.free) {
    const bool spring = id == "l" || id == "ldot", torsion = id == "theta" || id == "thetadot";
    const bool aero = is_aero_variable(id);
    if (aero && (vars & kVarAero) && is_parameter(id)) {
      error(e.loc, what + ": expression '" + e.text + "': the parameter '" + id + "' hides the aerodynamic variable '" +
                       id + "' here; rename the parameter");
      ok = false;
      continue;
    }
    if ((id == "t" && !(vars & kVarT)) || (spring && !(vars & kVarSpring)) ||
        (torsion && !(vars & kVarTorsion)) || (aero && !(vars & kVarAero) && !is_parameter(id))) {
      error(e.loc, what + ": expression '" + e.text + "': '" + id +
                              "' is not available here; available variables: " + avail);
      ok = false;
    }
  }
  if (!names.measures.empty() && !(vars & kVarMeasures)) {
    error(e.loc, what + ": expression '" + e.text + "': system measure '" + names.measures[0] +
                            "()' is not available here; available variables: " + avail);
    ok = false;
  }
  if (!ok) return false;
  try {
    CompiledExpr c(e, scope, ctx);
    e.value = c.evaluate();
    return true;
  } catch (const ExprError& err) {
    error(err.loc, what + ": " + err.message + "; available variables: " + avail);
    return false;
  } catch (const InputError& err) {
    std::string msg = err.what();
    const std::string prefix = e.loc.str() + ": error: ";
    if (msg.compare(0, prefix.size(), prefix) == 0) msg = msg.substr(prefix.size());
    // muparser's "available variables" lists everything; ours is per field
    const auto cut = msg.find("; available variables: ");
    if (cut != std::string::npos) msg = msg.substr(0, cut);
    error(e.loc, what + ": " + msg + "; available variables: " + avail);
    return false;
  }
}

}  // namespace gimbal
