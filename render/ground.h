#pragma once
// Where the ground plane goes, from the model alone (not from the motion): the scene's fixed
// geometry, the bodies' sizes and the joints that tie them to it, and gravity. Two runs of one
// scene with different parameters get the same ground, so an image diff shows only where the
// mechanism differs (docs/render.md, "Ground").
//
// A body reached from the ground through joints that keep two points together (revolute,
// spherical, universal, fixed) or at a fixed distance (distance) stays inside a sphere about a
// ground point: radius = the lengths along the chain plus the body's own reach from its joint
// point. The lowest point of that sphere along up bounds how low the body can go. Bodies not
// reached that way (free, or on sliders only) are taken at their initial pose.
#include <vector>

#include "render/camera.h"
#include "render/run_reader.h"

namespace gimbal::render {

struct GroundPlacement {
  double height = 0;          // the plane's height along up
  Bounds envelope;            // a box the mechanism cannot leave (shadow map, grid, clip planes)
  double scale = 1;           // the envelope's diagonal
};

// body_points_local[b]: body b's geometry in body coordinates (visual box corners, named and
// joint points); fixed_points: the ground's geometry in global coordinates. `initial` gives the
// poses of the bodies the joints do not bound. `floor`: a height along up the plane must stay below
// (the lowest point of the roads, which lie on it; +inf: none).
GroundPlacement place_ground(const RunData& run, const std::vector<std::vector<Vec3>>& body_points_local,
                             const std::vector<Vec3>& fixed_points, const PoseTable& initial,
                             double floor = 1e300);

}  // namespace gimbal::render
