#pragma once
// Typed access to the YAML tree of a scene file: every accessor reports what it expected, with the
// node's file:line:col, into one Diagnostics, and returns nullopt (or a default) on error so the
// reader goes on and finds every problem in one pass.
#include <initializer_list>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "common/diagnostics.h"
#include "common/math/types.h"
#include "solver/expr/expression.h"
#include "solver/spec/scene_guard.h"

namespace gimbal {

// Which variables an expression field may read (docs/scene_format.md, "Expressions").
enum ExprVars : unsigned {
  kVarsNone = 0,       // parameters only: evaluated once at load
  kVarT = 1u << 0,
  kVarSpring = 1u << 1,     // l, ldot
  kVarTorsion = 1u << 2,    // theta, thetadot
  kVarMeasures = 1u << 3,   // x(body), angle(joint), ...
  kVarAero = 1u << 4,       // alpha, beta, mach (aerodynamic coefficients)
};

// Identifiers an expression uses: free names (variables, parameters, constants) and the names of
// the system-measure functions it calls. Function names followed by '(' are not free names.
// With a scope, a quantity name of any of its force elements (fz(tire), ...) is a measure too.
struct ExprNames {
  std::vector<std::string> free;
  std::vector<std::string> measures;
};
ExprNames scan_expression(const std::string& text, const ExprScope* scope = nullptr);
bool is_measure_function(const std::string& name);

class SceneReader {
 public:
  // `duplicates`: the keys given twice (check_scene_text), reported by check_map with the element
  // they are in, or at flush() for a map no check_map saw.
  SceneReader(std::string file, Diagnostics* diag, std::vector<DuplicateKey> duplicates = {});

  SourceLoc loc(const YAML::Node& n) const;
  void error(const YAML::Node& n, const std::string& msg) { error(loc(n), msg); }
  void error(const SourceLoc& l, const std::string& msg) { errors_.emplace_back(l, msg); }
  // A problem that does not stop the load (file:line:col: warning: ...).
  void warning(const YAML::Node& n, const std::string& msg) { diag_->warning(loc(n), msg); }
  bool has_errors() const { return !errors_.empty(); }
  // Hands the errors to the Diagnostics in file order (line, then column; stable otherwise), at
  // most kMaxErrors of them and then one line with the number left out.
  void flush();
  static constexpr size_t kMaxErrors = 50;
  const std::string& file() const { return file_; }

  // A map whose keys are all in `allowed` (else: unknown key, did you mean). `what` names the
  // element in messages ("body 'crank'").
  bool check_map(const YAML::Node& n, const std::string& what, const std::vector<std::string>& allowed);
  // Reports a missing key at the map; true when present.
  bool require(const YAML::Node& map, const char* key, const std::string& what);

  std::optional<std::string> string(const YAML::Node& n, const std::string& what);
  std::optional<bool> boolean(const YAML::Node& n, const std::string& what);
  // Reports a simulation with more than limits::kMaxFrames frames (at the simulation block).
  void check_frame_count(const YAML::Node& simulation, double end_time, double frame_rate);
  // A whole number in [min, max] (a number or a parameter expression, as number()).
  std::optional<long> integer(const YAML::Node& n, const std::string& what, long min, long max);
  // A number, or an expression string of parameters evaluated now. angle: `{deg: x}` accepted.
  std::optional<double> number(const YAML::Node& n, const std::string& what, bool angle = false);
  std::optional<Vec3> vec3(const YAML::Node& n, const std::string& what);
  // n numbers (fixed count), or any count in [min_n, max_n].
  std::optional<std::vector<double>> numbers(const YAML::Node& n, const std::string& what, size_t min_n,
                                             size_t max_n);
  // One number as a list of one (a key that takes a number or a list).
  std::optional<std::vector<double>> numbers_of_scalar(const YAML::Node& n, const std::string& what) {
    const auto v = number(n, what);
    if (!v) return std::nullopt;
    return std::vector<double>{*v};
  }
  // A field kept as an expression (compiled and checked later against the full scope).
  std::optional<Expr> expr(const YAML::Node& n, const std::string& what, bool angle = false);

  // The scope of load-time numbers: the parameters read so far.
  ExprScope& parameter_scope() { return params_; }

  // Checks `e` reads only the variables in `vars`, compiles it against `scope` and returns its
  // value in `ctx` into e.value; false (reported) on error.
  bool check_expr(Expr& e, const std::string& what, unsigned vars, const ExprScope& scope,
                    ExprContext* ctx);

 private:
  // An expression's text within limits::kMaxExpressionBytes and kMaxExpressionNesting (else reported).
  bool expression_within_limits(const YAML::Node& n, const std::string& text, const std::string& what);

  std::string file_;
  Diagnostics* diag_;
  ExprScope params_;
  std::vector<std::pair<SourceLoc, std::string>> errors_;
  struct Duplicate {
    DuplicateKey key;
    bool reported = false;
  };
  std::unordered_map<long long, Duplicate> duplicates_;  // by line << 32 | column
};

}  // namespace gimbal
