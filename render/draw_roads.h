#pragma once
// Roads (model.json "roads", RunData::roads) drawn as real geometry on the ground: each road's
// sampled surface triangulated (smooth on the profile, flat on the vertical walls the samples mark:
// a box pothole's ends, a step, an obstacle's lateral edges), its obstacles in their own colour, and
// side walls down to the ground plane, so the road is a slab lying on the endless ground. Roads are
// fixed: built once, not framed (a runway is longer than any view of the mechanism on it).
#include <memory>
#include <vector>

#include "render/draw_list.h"

namespace gimbal::render {

// The surface colours (the road test looks for them).
extern const glm::vec4 kRoadColor, kRoadSideColor, kObstacleColor;

// The road's triangles, split into its base surface (out[0]), its obstacles (out[1]) and its side
// walls down to the plane at height `floor` along `up` (out[2]); global coordinates, open meshes.
std::vector<TriMesh> road_meshes(const RoadSpec& road, const Vec3& up, double floor);

// The lowest point of every road's surface along up (+inf without roads): the ground goes below it.
double lowest_road_point(const std::vector<RoadSpec>& roads, const Vec3& up);

std::unique_ptr<DrawElement> make_roads(const SceneContext& ctx, double floor);

}  // namespace gimbal::render
