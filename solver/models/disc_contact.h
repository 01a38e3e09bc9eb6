#pragma once
// Contact of a wheel's disc with a road (docs/method.md §8.3): not only the point
// below the centre, so a wheel meeting a step or a pothole edge is touched where its rim really
// meets the edge, ahead of or behind the centre.
//
// Model: a radial-spring disc (the wheel plane's rays from the centre as radial springs, after
// Davis's radial-spring tire, 1974). Along the ray e(φ) = cos φ d + sin φ f (d the in-plane down
// direction, −up with its axial part removed; f = a × d), λ(φ) is the road material inside the
// disc, |{s ∈ [0, R] : c + s e(φ) is below the surface}|: the spring's deflection.
//   depth   δ = max_φ λ(φ)                            (= R − distance to the road, when the
//                                                       material beyond the closest point
//                                                       reaches the rim: steps, potholes, ground)
//   normal  n_p = −∫ λ(φ) e(φ) dφ / |∫ λ(φ) e(φ) dφ|   (in the plane: the springs' resultant)
//   point   p = c − (R − δ) n_p
//   n = sqrt(1 − s²) n_p + s a, s = n_surface(p)·a      (the surface's tilt across the wheel)
// λ is continuous in φ and in the wheel's position (the ends of its material intervals move
// continuously, across walls too), so δ, n and p are continuous in time: rolling onto a step the
// normal turns smoothly from the ground's towards the corner's as the springs there load up.
//
// Numerics:
//  1. A fan of rays symmetric about d (including d) samples χ(φ) = λ(φ), or, where λ = 0, the
//     clearance R − ρ(φ) < 0 (ρ the distance to the first material, looked for to 1.5 R), so a
//     corner reaching into the disc between two rays is seen as a peak of χ before it penetrates.
//  2. Each sampled local maximum of χ is refined by Brent's method (parabolic where smooth,
//     golden-section at a corner's kink); δ is the highest refined peak.
//  3. Around each penetrating peak the interval where λ > 0 is bracketed by the samples and its
//     ends found as roots of χ; ∫ λ e dφ is a 10-point Gauss–Legendre sum on each piece between
//     interval ends and peaks (λ is smooth on each piece; its kinks are at the peaks).
// Along a ray every crossing of the surface is found: the ray is cut at the road's walls and, on
// the smooth pieces between, intervals are halved until the road's slope bound proves they hold
// no crossing (or they are thinner than 1e-9 R); each crossing is then a bracketed root. So λ is
// continuous to ~1e-9 R even for slivers (a ray grazing a crest or passing a corner). On level
// ground δ = R − h/cos γ exactly (h the centre's height, γ the camber) and n is the ground's
// normal to round-off. Limits: peaks closer than the ray spacing merge into one (which moves n by
// the quadrature error only); at most 24 walls per ray. Allocation-free.
#include "common/math/types.h"
#include "solver/models/road.h"

namespace gimbal::models {

struct DiscContactSettings {
  int rays = 41;                      // odd (so the down ray is one of them), ≤ kMaxRays; 4.5°
  double half_angle = 0.5 * 3.14159265358979323846;  // fan from −half_angle to +half_angle
  double angle_tolerance = 1e-8;      // Brent and interval-end stop (rad)
  static constexpr int kMaxRays = 255;
  static constexpr int kMaxPeaks = 16;  // penetrating peaks (the deepest are kept)
};

struct DiscContact {
  bool in_contact = false;
  double depth = 0;                   // δ (m), ≥ 0
  Vec3 point = Vec3::Zero();          // p, global
  Vec3 normal = Vec3::Zero();         // n, unit, global
  Vec3 longitudinal = Vec3::Zero();   // x_c = a × n / |a × n|: the rolling direction (ISO/Fiala)
  Vec3 lateral = Vec3::Zero();        // y_c = n × x_c
  int peaks = 0;                      // penetrating peaks of λ (contact regions, before merging)
};

// centre c and unit spin axis a in global components, radius R > 0. No contact when no material
// is inside the disc or the disc lies flat (a parallel to up).
DiscContact disc_contact(const Road& road, const Vec3& centre, const Vec3& axis, double radius,
                         const DiscContactSettings& settings = DiscContactSettings());

// One ray from c_road along e_road (road coordinates): λ, the material within [0, R], and ρ, the
// distance to the first material within [0, range] (range when there is none).
struct RayHit {
  double inside = 0;
  double first = 0;
};
RayHit cast_ray(const Road& road, const Vec3& c_road, const Vec3& e_road, double R, double range);

}  // namespace gimbal::models
