// The disc contact: exact on flat ground, a step and a pothole edge touched where the rim meets
// the edge (ahead of or behind the centre), continuous as the wheel rolls onto a step, no
// allocation.
#include "solver/models/disc_contact.h"

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include <gtest/gtest.h>

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

// GCC (-Wmismatched-new-delete, with inlining) takes the free() below for a free of memory from
// the standard operator new; these replacements pair malloc with free.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace gimbal::models {
namespace {

const RoadFrame kLevel = RoadFrame::from_gravity(Vec3(0, 0, -9.81), Vec3::UnitX(), Vec3::Zero());
const Vec3 kAxis = Vec3::UnitY();  // rolls along +x when spinning about +y
constexpr double kR = 0.3;

Obstacle step_up(double at, double height) {
  Obstacle o;
  o.type = ObstacleType::kRamp;
  o.at = at;
  o.length = 0;
  o.height = height;
  return o;
}

TEST(DiscContact, FlatGroundIsExact) {
  const Road road(kLevel);
  const DiscContact c = disc_contact(road, Vec3(3.0, -1.0, 0.28), kAxis, kR);
  ASSERT_TRUE(c.in_contact);
  EXPECT_NEAR(c.depth, 0.02, 1e-15);
  EXPECT_NEAR((c.normal - Vec3::UnitZ()).norm(), 0, 1e-15);
  EXPECT_NEAR((c.point - Vec3(3.0, -1.0, 0.0)).norm(), 0, 1e-15);
  EXPECT_NEAR((c.longitudinal - Vec3::UnitX()).norm(), 0, 1e-15);  // a × n
  EXPECT_NEAR((c.lateral - Vec3::UnitY()).norm(), 0, 1e-15);
  EXPECT_FALSE(disc_contact(road, Vec3(0, 0, 0.3000001), kAxis, kR).in_contact);
  // cambered by γ: the disc's radial penetration R − h/cos γ, the force along the ground normal
  const double g = 0.2;
  const DiscContact t = disc_contact(road, Vec3(0, 0, 0.28), Vec3(0, std::cos(g), std::sin(g)), kR);
  ASSERT_TRUE(t.in_contact);
  EXPECT_NEAR(t.depth, kR - 0.28 / std::cos(g), 1e-14);
  EXPECT_NEAR((t.normal - Vec3::UnitZ()).norm(), 0, 1e-14);
  EXPECT_NEAR(t.point.z(), 0.0, 1e-14);
  // a wheel lying flat has no contact direction
  EXPECT_FALSE(disc_contact(road, Vec3(0, 0, 0.01), Vec3::UnitZ(), kR).in_contact);
}

TEST(DiscContact, InclinedPlaneGivesTheRadialPenetration) {
  // the ramp's rising part is a plane of slope 0.2: distance of the centre from it, along its normal
  Obstacle ramp;
  ramp.type = ObstacleType::kRamp;
  ramp.at = 0;
  ramp.length = 10;
  ramp.height = 2;
  const Road road(kLevel, {ramp});
  const Vec3 centre(5.0, 0, 1.0 + 0.29);
  const Vec3 n_plane = Vec3(-0.2, 0, 1).normalized();
  const double distance = (centre - Vec3(5.0, 0, 1.0)).dot(n_plane);
  const DiscContact c = disc_contact(road, centre, kAxis, kR);
  ASSERT_TRUE(c.in_contact);
  // the peak of ψ(φ) is refined to 1e-10 rad: depth to its square, the normal to 1e-10
  EXPECT_NEAR(c.depth, kR - distance, 1e-12);
  EXPECT_NEAR((c.normal - n_plane).norm(), 0, 1e-9);
  EXPECT_NEAR((c.point - (centre - distance * n_plane)).norm(), 0, 1e-9);
}

// The radial-spring resultant for a corner: the material is the quarter plane {x ≥ x_e, z ≤ z_e}
// (in the wheel plane y = 0), which a ray c + s (e_x, e_z) with e_x > 0, e_z < 0 enters at
// s_in = max((x_e − c_x)/e_x, (z_e − c_z)/e_z) and never leaves, so λ = max(0, R − s_in) in closed
// form. A 200 001-point trapezoid sum of −λ e over the lower half gives the direction, an
// independent check of the fan, peaks, saddles and Gauss–Legendre pieces.
Vec3 corner_resultant_direction(const Vec3& c, double x_e, double z_e) {
  const int n = 200000;
  Vec3 sum = Vec3::Zero();
  for (int i = 0; i <= n; ++i) {
    const double phi = -0.5 * M_PI + M_PI * i / n;  // from down, towards +x
    const Vec3 e(std::sin(phi), 0, -std::cos(phi));
    if (e.x() <= 0 || e.z() >= 0) continue;
    const double s_in = std::max((x_e - c.x()) / e.x(), (z_e - c.z()) / e.z());
    const double lambda = std::max(0.0, kR - s_in);
    sum -= (i == 0 || i == n ? 0.5 : 1.0) * lambda * e;
  }
  return sum.normalized();
}

TEST(DiscContact, StepIsTouchedAheadOfTheCentreWhereTheRimMeetsTheEdge) {
  // Step of 0.1 m at x = 0.2; the centre at height 0.32 (the ground below is out of reach,
  // 0.32 > R) and 0.2 m behind the edge: the corner (0.2, 0.1) lies 0.29732 m from the centre,
  // 2.68 mm inside the rim. A point follower (the point below the centre) sees no contact.
  const Road road(kLevel, {step_up(0.2, 0.1)});
  const Vec3 centre(0.0, 0.0, 0.32), corner(0.2, 0.0, 0.1);
  const double delta = kR - (corner - centre).norm();
  const DiscContact c = disc_contact(road, centre, kAxis, kR);
  ASSERT_TRUE(c.in_contact);
  EXPECT_EQ(c.peaks, 1);
  EXPECT_NEAR(c.depth, delta, 1e-9);  // the deepest spring: the one through the corner
  EXPECT_GT(c.point.x(), centre.x() + 0.19);  // ahead of the centre, at the corner to O(δ):
  EXPECT_LT((c.point - corner).norm(), 0.1 * delta);  // measured 0.17 mm = 0.06 δ
  // the springs' resultant is the direction of corner → centre to O(δ/R) (measured 5.6e-4) and
  // equals the closed-form integral
  EXPECT_LT((c.normal - (centre - corner).normalized()).norm(), 0.25 * delta / kR);
  EXPECT_NEAR((c.normal - corner_resultant_direction(centre, 0.2, 0.1)).norm(), 0, 1e-7);
  EXPECT_LT(c.normal.x(), -0.6);  // it pushes the wheel back as well as up
}

TEST(DiscContact, PotholeEdges) {
  Obstacle hole;
  hole.type = ObstacleType::kPothole;
  hole.at = 60;
  hole.length = 0.4;
  hole.height = 0.08;
  const Road road(kLevel, {hole});
  // Centred over the hole at height 0.22: both edges 0.29732 m away, the bottom just out of reach
  // (0.22 + 0.08 = 0.30). The wheel rests on the two edges: the normal is up by symmetry, the depth
  // that of the edges.
  const DiscContact both = disc_contact(road, Vec3(60.2, 0, 0.22), kAxis, kR);
  ASSERT_TRUE(both.in_contact);
  EXPECT_EQ(both.peaks, 2);
  EXPECT_NEAR((both.normal - Vec3::UnitZ()).norm(), 0, 1e-9);
  EXPECT_NEAR(both.depth, kR - std::hypot(0.2, 0.22), 1e-9);
  // Inside the hole near its far edge (0.1 m behind it, centre at 0.25): only the far edge's
  // corner (60.4, 0) is within reach, ahead of the centre, 30.7 mm deep.
  const Vec3 centre(60.3, 0, 0.25), corner(60.4, 0, 0);
  const DiscContact far = disc_contact(road, centre, kAxis, kR);
  ASSERT_TRUE(far.in_contact);
  const double delta = kR - (corner - centre).norm();
  EXPECT_EQ(far.peaks, 1);
  EXPECT_NEAR(far.depth, delta, 1e-9);
  EXPECT_GT(far.point.x(), centre.x());
  EXPECT_NEAR((far.normal - corner_resultant_direction(centre, 60.4, 0.0)).norm(), 0, 1e-7);
  // a deep corner contact: the springs' resultant leans 3.3° off corner → centre (measured)
  EXPECT_LT((far.normal - (centre - corner).normalized()).norm(), 0.07);
  EXPECT_LT(far.normal.x(), -0.3);
}

TEST(DiscContact, BumpCrest) {
  Obstacle bump;
  bump.type = ObstacleType::kBump;
  bump.at = 1.0;
  bump.length = 0.3;
  bump.height = 0.05;
  const Road road(kLevel, {bump});
  // Right above the crest the fan is symmetric about the crest: δ = R − (h_c − H) exactly, n = up.
  const DiscContact c = disc_contact(road, Vec3(1.15, 0, 0.33), kAxis, kR);
  ASSERT_TRUE(c.in_contact);
  EXPECT_NEAR(c.depth, kR - (0.33 - 0.05), 1e-15);
  EXPECT_NEAR((c.normal - Vec3::UnitZ()).norm(), 0, 1e-15);
}

// Max |Δn| and |Δδ| between positions dx apart, x in [x0, x1], centre height z.
void scan(const Road& road, double x0, double x1, double z, double dx, double* dn, double* dd, double* x_at) {
  *dn = *dd = 0;
  DiscContact prev = disc_contact(road, Vec3(x0, 0, z), kAxis, kR);
  for (int i = 1; x0 + i * dx <= x1; ++i) {
    const double x = x0 + i * dx;
    const DiscContact c = disc_contact(road, Vec3(x, 0, z), kAxis, kR);
    if (c.in_contact && prev.in_contact && (c.normal - prev.normal).norm() > *dn) {
      *dn = (c.normal - prev.normal).norm();
      *x_at = x;
    }
    *dd = std::max(*dd, std::abs(c.depth - prev.depth));
    prev = c;
  }
}

TEST(DiscContact, ContinuousAsTheWheelRollsOntoAStep) {
  // The centre 0.29 m above the ground (10 mm deflection) moves at fixed height over a 50 mm step
  // at x = 0.3, from 0.4 m before it to 0.05 m after the edge passed below the centre. The normal
  // turns from up towards the corner and back to up on the plateau. Continuity: where the normal
  // changes most per 0.1 mm, a 10 times finer scan must show 10 times smaller changes (a jump
  // would stay the same size).
  const Road road(kLevel, {step_up(0.3, 0.05)});
  double dn, dd, x_worst = 0, min_nx = 0;
  for (double x = -0.1; x <= 0.35; x += 0.005) min_nx = std::min(min_nx, disc_contact(road, Vec3(x, 0, 0.29), kAxis, kR).normal.x());
  EXPECT_LT(min_nx, -0.3);  // the corner really pushed back (measured −0.309)
  scan(road, -0.1, 0.35, 0.29, 1e-4, &dn, &dd, &x_worst);
  EXPECT_LT(dd, 1e-4 * 1.0);  // |dδ/dx| ≤ 1 (the corner's approach rate)
  double dn_fine, dd_fine, x_fine = 0;
  scan(road, x_worst - 1e-3, x_worst + 1e-3, 0.29, 1e-5, &dn_fine, &dd_fine, &x_fine);
  EXPECT_LT(dn_fine, 0.2 * dn) << "a jump in the normal near x = " << x_worst;
  EXPECT_NEAR(disc_contact(road, Vec3(0.35, 0, 0.29), kAxis, kR).depth, 0.06, 1e-12);  // plateau
}

TEST(DiscContact, ContinuousOverAPotholeAndABump) {
  Obstacle hole;
  hole.type = ObstacleType::kPothole;
  hole.at = 0.5;
  hole.length = 0.4;
  hole.height = 0.08;
  Obstacle bump;
  bump.type = ObstacleType::kBump;
  bump.at = 1.5;
  bump.length = 0.3;
  bump.height = 0.05;
  const Road road(kLevel, {hole, bump});
  double dn, dd, x_worst = 0;
  scan(road, 0.0, 2.2, 0.29, 2e-4, &dn, &dd, &x_worst);
  EXPECT_LT(dd, 2e-4 * 1.0);
  double dn_fine, dd_fine, x_fine = 0;
  scan(road, x_worst - 2e-3, x_worst + 2e-3, 0.29, 2e-5, &dn_fine, &dd_fine, &x_fine);
  EXPECT_LT(dn_fine, 0.2 * dn) << "a jump in the normal near x = " << x_worst;
}

TEST(DiscContact, DoesNotAllocate) {
  Obstacle hole;
  hole.type = ObstacleType::kPothole;
  hole.at = 1;
  hole.length = 0.4;
  hole.height = 0.08;
  const Road road(kLevel, {hole, step_up(2.0, 0.05)});
  double sum = 0;
  const long before = g_allocations.load();
  for (int i = 0; i < 200; ++i) sum += disc_contact(road, Vec3(0.01 * i, 0, 0.27), kAxis, kR).depth;
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_GT(sum, 0);
}

}  // namespace
}  // namespace gimbal::models
