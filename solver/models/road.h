#pragma once
// Road and runway surfaces (docs/method.md §8.3): a height field ζ = h(ξ, η) in a road frame
// whose ζ axis is "up" (−gravity) and whose ξ axis runs along the path (η = ζ × ξ, to the left).
// The base is flat, a longitudinal profile table ξ → ζ, or a height grid (ξ, η) → ζ (bilinear);
// obstacles placed along ξ add to it. Height and gradient are evaluated without allocation.
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "common/math/types.h"
#include "common/source_loc.h"
#include "solver/models/table.h"

namespace gimbal::models {

// Global position and axes of a road: columns of A_road are the ξ, η, ζ axes in global components.
struct RoadFrame {
  Vec3 origin = Vec3::Zero();
  Mat3 A_road = Mat3::Identity();

  // ζ = −gravity/|gravity|; ξ = `along` with its up component removed (global x, or y if x is
  // vertical, when `along` is zero or vertical). `origin` is a point of the base surface ζ = 0.
  static RoadFrame from_gravity(const Vec3& gravity, const Vec3& along, const Vec3& origin);
  Vec3 up() const { return A_road.col(2); }
};

enum class ObstacleType {
  kBump,     // ζ += (H/2)(1 − cos(2π s/D)) for 0 ≤ s ≤ D, s = ξ − at   (docs/method.md [D])
  kPothole,  // ζ −= depth for at ≤ ξ < at + D (vertical walls), or the 1−cos dip when cosine
  kRamp,     // rises linearly by H over `length` (0: a vertical step), stays at H for `top`, then
             // comes down the same way; top = ∞ (default) keeps it raised
};

struct Obstacle {
  ObstacleType type = ObstacleType::kBump;
  double at = 0;        // ξ of the leading edge (m)
  double length = 0;    // bump and pothole: diameter D; ramp: length of the rise (m)
  double height = 0;    // bump and ramp: H (m, may be negative); pothole: depth (m, > 0)
  double top = std::numeric_limits<double>::infinity();  // ramp: plateau length (m)
  bool cosine = false;  // pothole: 1−cos profile instead of vertical walls
  double lateral_min = -std::numeric_limits<double>::infinity();  // η band (vertical side walls)
  double lateral_max = std::numeric_limits<double>::infinity();
};

class Road {
 public:
  // Flat base ζ = 0.
  explicit Road(RoadFrame frame, std::vector<Obstacle> obstacles = {});
  // Longitudinal profile ζ = profile(ξ), the same across η.
  Road(RoadFrame frame, std::shared_ptr<const Curve> profile, std::vector<Obstacle> obstacles = {});
  // Height grid ζ = grid(ξ, η).
  Road(RoadFrame frame, std::shared_ptr<const Grid> grid, std::vector<Obstacle> obstacles = {});

  const RoadFrame& frame() const { return frame_; }
  const std::vector<Obstacle>& obstacles() const { return obstacles_; }

  // Height ζ of the surface and its slopes ∂h/∂ξ, ∂h/∂η at road coordinates (ξ, η). At a wall
  // (a jump in h) the slopes are those of the piece the point falls on.
  void height(double xi, double eta, double* h, double* dh_dxi, double* dh_deta) const;

  // The surface below (or above) a global point P: its height along up, measured from the road
  // origin, and its unit normal n = A_road (−h_ξ, −h_η, 1)/|·| (global).
  void surface_at(const Vec3& P, double* h, Vec3* n) const;

  // ζ_P − h(ξ_P, η_P): how far P is above the surface along up (< 0: below). Road coordinates.
  double gap_local(const Vec3& P_road) const;

  // A bound L on |∇h| away from walls over the box spanned by P0 and P1 (road coordinates): the
  // base's largest slope plus that of every obstacle reaching into the box (bump πH/D, cosine
  // pothole π depth/D, ramp H/length). Along a unit direction e the gap then changes at most at
  // |e_ζ| + L |e_ξη| per metre, which lets a ray find every crossing.
  double max_slope_along(const Vec3& P0, const Vec3& P1) const;
  // Where the segment P0 → P1 (road coordinates) crosses a wall (a jump of h: a box pothole's two
  // ends, a step's rise and fall, any obstacle's lateral edges) or a crease (a jump of the slope:
  // a ramp's four ends). Ascending in t ∈ (0, 1); at most max_out of them.
  struct Edge {
    double t;     // P0 + t (P1 − P0) lies on it
    int axis;     // 0: the line ξ = value, 1: η = value
    double value;
    bool wall;    // a jump of h (else of its slope)
  };
  int edges_between(const Vec3& P0, const Vec3& P1, Edge* out, int max_out) const;
  Vec3 to_road(const Vec3& P) const { return frame_.A_road.transpose() * (P - frame_.origin); }

 private:
  RoadFrame frame_;
  std::shared_ptr<const Curve> profile_;
  std::shared_ptr<const Grid> grid_;
  std::vector<Obstacle> obstacles_;
  double base_slope_ = 0;
};

// A road of the scene (`roads:`), shared by the tires on it, and the part of it the renderer draws.
struct NamedRoad {
  std::string name;
  std::shared_ptr<const Road> road;
  std::string base = "flat";   // flat | profile (ξ → ζ) | grid ((ξ, η) → ζ)
  std::string source;          // the table or file of a profile or grid base
  std::shared_ptr<const Curve> profile;  // the base's data (also inside `road`), for drawing
  std::shared_ptr<const Grid> grid;
  double along[2] = {0, 0};    // drawn extent along ξ (m, road coordinates)
  double across[2] = {0, 0};   // drawn extent along η (m)
  SourceLoc loc;
};

}  // namespace gimbal::models
