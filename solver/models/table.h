#pragma once
// Tabulated functions (docs/method.md §8.1): a curve y(x) through points, interpolated
// linearly, by a natural cubic spline or by Akima's (1970) local cubic, and a grid z(x, y),
// interpolated bilinearly. Each carries its extrapolation rule. Constant after make(); evaluation
// does a binary search and a few flops and never allocates.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/source_loc.h"

namespace gimbal::models {

enum class Interpolation {
  kLinear,  // C0: straight segments
  kCubic,   // C2: natural cubic spline (f'' = 0 at both ends)
  kAkima,   // C1: Akima's local cubic, no overshoot next to flat or straight runs
};
enum class Extrapolation {
  kConstant,  // hold the end value (f' = 0 outside)
  kLinear,    // continue with the end slope of the interpolant
};

const char* interpolation_name(Interpolation i);
const char* extrapolation_name(Extrapolation e);

// What make() rejected: the index of the offending point (or -1) and what was expected.
struct TableProblem {
  int index = -1;  // along `axis`
  char axis = 0;   // 'x', 'y' (grid) or 'z' (grid value), 0 when no one value is at fault
  std::string message;
};

// y(x) through n points with strictly increasing x. Every method is stored as a piecewise cubic
// Hermite curve (the knot values y_i and knot slopes m_i), so one evaluator serves all three.
class Curve {
 public:
  // Needs n >= 2 (linear) or n >= 3 (cubic, Akima), finite values, x strictly increasing.
  static std::optional<Curve> make(std::vector<double> x, std::vector<double> y, Interpolation interp,
                                   Extrapolation extrap, TableProblem* problem);

  double value(double x) const;
  // f(x), f'(x) and f''(x); any pointer may be null. At a knot the right-hand piece is used.
  void evaluate(double x, double* f, double* df, double* d2f) const;

  Interpolation interpolation() const { return interp_; }
  Extrapolation extrapolation() const { return extrap_; }
  // max |f'| over the whole line (pieces and extrapolation): a Lipschitz bound of the curve.
  double max_abs_slope() const;
  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }
  const std::vector<double>& slopes() const { return m_; }  // m_i = f'(x_i)

 private:
  Curve() = default;
  std::vector<double> x_, y_, m_;
  Interpolation interp_ = Interpolation::kLinear;
  Extrapolation extrap_ = Extrapolation::kConstant;
};

// z(x, y) on a rectangular grid: x (nx >= 2) and y (ny >= 2) strictly increasing, z row-major,
// z[i * ny + j] = z(x_i, y_j). Bilinear inside a cell (C0 across cell edges).
class Grid {
 public:
  static std::optional<Grid> make(std::vector<double> x, std::vector<double> y, std::vector<double> z,
                                  Extrapolation extrap, TableProblem* problem);

  double value(double x, double y) const;
  // z and its gradient; any pointer may be null. Outside the grid: constant holds the edge value
  // (gradient 0 across the edge), linear continues the edge cell's bilinear form.
  void evaluate(double x, double y, double* z, double* dz_dx, double* dz_dy) const;

  Extrapolation extrapolation() const { return extrap_; }
  // A bound on |∇z| over the plane (the largest cell-edge slopes along x and along y combined).
  double max_abs_gradient() const;
  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }
  const std::vector<double>& z() const { return z_; }

 private:
  Grid() = default;
  std::vector<double> x_, y_, z_;
  Extrapolation extrap_ = Extrapolation::kConstant;
};

// A table of the scene (`tables:`), shared by every expression that reads it: exactly one of
// curve (table(name, x)) or grid (table(name, x, y)) is set.
struct NamedTable {
  std::string name;
  std::shared_ptr<const Curve> curve;
  std::shared_ptr<const Grid> grid;
  std::string source;  // the file as given, or "points" / "grid" for inline data
  SourceLoc loc;
  int arity() const { return grid ? 2 : 1; }
};

}  // namespace gimbal::models
