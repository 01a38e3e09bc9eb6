#include "render/draw_roads.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gimbal::render {

const glm::vec4 kRoadColor(0.54f, 0.55f, 0.56f, 1.0f);       // concrete
const glm::vec4 kRoadSideColor(0.40f, 0.41f, 0.43f, 1.0f);
const glm::vec4 kObstacleColor(0.69f, 0.42f, 0.16f, 1.0f);    // ochre: bumps, potholes, ramps

namespace {

glm::vec3 gv(const Vec3& v) { return glm::vec3(float(v.x()), float(v.y()), float(v.z())); }

void add_triangle(TriMesh& m, const Vec3 (&p)[3], const Vec3 (&n)[3]) {
  const uint32_t base = static_cast<uint32_t>(m.positions.size());
  for (int k = 0; k < 3; ++k) {
    m.positions.push_back(gv(p[k]));
    m.normals.push_back(gv(n[k]));
    m.indices.push_back(base + uint32_t(k));
  }
}

// A quad a b c d (counter-clockwise seen from its front) with one normal.
void add_flat_quad(TriMesh& m, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  Vec3 n = (b - a).cross(c - a);
  if (n.norm() < 1e-300) n = (c - a).cross(d - a);
  n = n.norm() > 0 ? n.normalized() : Vec3::UnitZ();
  add_triangle(m, {a, b, c}, {n, n, n});
  add_triangle(m, {a, c, d}, {n, n, n});
}

class RoadGrid {
 public:
  explicit RoadGrid(const RoadSpec& r) : r_(r) {
    // the walls the samples mark are 2e-5 x the extent wide (docs/run_directory.md, "Roads")
    const double extent = std::max(r.xi.back() - r.xi.front(), r.eta.back() - r.eta.front());
    thin_ = 1e-4 * extent;
  }
  size_t nx() const { return r_.xi.size(); }
  size_t ny() const { return r_.eta.size(); }
  bool wall_x(size_t i) const { return r_.xi[i + 1] - r_.xi[i] < thin_; }
  bool wall_y(size_t j) const { return r_.eta[j + 1] - r_.eta[j] < thin_; }
  // The surface normal at sample (i, j), global: slopes of the neighbouring intervals that are not
  // walls, averaged (one side at a wall's top or foot, so the wall does not smear into the surface).
  Vec3 normal(size_t i, size_t j) const {
    const double hx = slope(i, nx(), [&](size_t k) { return r_.xi[k]; }, [&](size_t k) { return r_.h(k, j); },
                            [&](size_t k) { return wall_x(k); });
    const double hy = slope(j, ny(), [&](size_t k) { return r_.eta[k]; }, [&](size_t k) { return r_.h(i, k); },
                            [&](size_t k) { return wall_y(k); });
    return (r_.axes * Vec3(-hx, -hy, 1)).normalized();
  }

 private:
  template <class X, class H, class W>
  static double slope(size_t i, size_t n, const X& x, const H& h, const W& wall) {
    double sum = 0;
    int count = 0;
    if (i > 0 && !wall(i - 1)) { sum += (h(i) - h(i - 1)) / (x(i) - x(i - 1)); ++count; }
    if (i + 1 < n && !wall(i)) { sum += (h(i + 1) - h(i)) / (x(i + 1) - x(i)); ++count; }
    return count ? sum / count : 0.0;
  }
  const RoadSpec& r_;
  double thin_ = 0;
};

bool on_obstacle(const RoadSpec& r, double xi, double eta) {
  for (const RoadObstacleSpec& o : r.obstacles)
    if (xi >= o.from && xi <= o.to && eta >= o.lateral_min && eta <= o.lateral_max) return true;
  return false;
}

}  // namespace

std::vector<TriMesh> road_meshes(const RoadSpec& r, const Vec3& up_in, double floor) {
  std::vector<TriMesh> out(3);
  for (TriMesh& m : out) m.closed = false;
  const RoadGrid grid(r);
  const Vec3 up = up_in.normalized();
  for (size_t i = 0; i + 1 < grid.nx(); ++i)
    for (size_t j = 0; j + 1 < grid.ny(); ++j) {
      const double xc = 0.5 * (r.xi[i] + r.xi[i + 1]), yc = 0.5 * (r.eta[j] + r.eta[j + 1]);
      TriMesh& m = out[on_obstacle(r, xc, yc) ? 1 : 0];
      const Vec3 p00 = r.point(i, j), p10 = r.point(i + 1, j), p11 = r.point(i + 1, j + 1), p01 = r.point(i, j + 1);
      if (grid.wall_x(i) || grid.wall_y(j)) {   // a vertical wall: flat
        add_flat_quad(m, p00, p10, p11, p01);
        continue;
      }
      const Vec3 n00 = grid.normal(i, j), n10 = grid.normal(i + 1, j), n11 = grid.normal(i + 1, j + 1),
                 n01 = grid.normal(i, j + 1);
      add_triangle(m, {p00, p10, p11}, {n00, n10, n11});   // ξ × η = ζ: counter-clockwise from above
      add_triangle(m, {p00, p11, p01}, {n00, n11, n01});
    }
  // Side walls from the surface's edge down to the ground plane.
  const auto down = [&](const Vec3& p) { return p - up * (p.dot(up) - floor); };
  TriMesh& sides = out[2];
  const size_t nx = grid.nx(), ny = grid.ny();
  for (size_t i = 0; i + 1 < nx; ++i) {
    const Vec3 a = r.point(i, 0), b = r.point(i + 1, 0);            // η = η_min: faces −η
    add_flat_quad(sides, down(a), down(b), b, a);
    const Vec3 c = r.point(i + 1, ny - 1), d = r.point(i, ny - 1);  // η = η_max: faces +η
    add_flat_quad(sides, down(c), down(d), d, c);
  }
  for (size_t j = 0; j + 1 < ny; ++j) {
    const Vec3 a = r.point(0, j + 1), b = r.point(0, j);            // ξ = ξ_min: faces −ξ
    add_flat_quad(sides, down(a), down(b), b, a);
    const Vec3 c = r.point(nx - 1, j), d = r.point(nx - 1, j + 1);  // ξ = ξ_max: faces +ξ
    add_flat_quad(sides, down(c), down(d), d, c);
  }
  return out;
}

double lowest_road_point(const std::vector<RoadSpec>& roads, const Vec3& up_in) {
  const Vec3 up = up_in.normalized();
  double lowest = std::numeric_limits<double>::infinity();
  for (const RoadSpec& r : roads)
    for (size_t i = 0; i < r.xi.size(); ++i)
      for (size_t j = 0; j < r.eta.size(); ++j) lowest = std::min(lowest, r.point(i, j).dot(up));
  return lowest;
}

namespace {

class Roads final : public DrawElement {
 public:
  Roads(const SceneContext& ctx, double floor) {
    const glm::vec4 colors[3] = {kRoadColor, kObstacleColor, kRoadSideColor};
    for (const RoadSpec& r : ctx.run->roads) {
      std::vector<TriMesh> meshes = road_meshes(r, ctx.run->up, floor);
      for (size_t k = 0; k < meshes.size(); ++k) {
        if (meshes[k].indices.empty()) continue;
        DrawItem item{ctx.meshes->add(std::move(meshes[k])), glm::mat4(1.0f), colors[k], false};
        item.framed = false;
        items_.push_back(item);
      }
    }
  }
  void build(int, FrameScene& out) const override { out.items.insert(out.items.end(), items_.begin(), items_.end()); }
  void frame_points(int, const PointSink&) const override {}

 private:
  std::vector<DrawItem> items_;
};

}  // namespace

std::unique_ptr<DrawElement> make_roads(const SceneContext& ctx, double floor) {
  return std::make_unique<Roads>(ctx, floor);
}

}  // namespace gimbal::render
