#pragma once
// The draw elements of a scene (draw_list.h): one class per kind of thing drawn. Each keeps a
// reference to the SceneBuilder's context (its size is set once the bodies' motion is known).
#include <memory>
#include <vector>

#include "render/draw_list.h"

namespace gimbal::render {

// A body's shapes in body coordinates (a unit mesh and its local transform).
struct BodyPart {
  int mesh = 0;
  glm::mat4 local{1.0f};
  glm::vec4 color{1.0f};
  bool cull = true;
  glm::vec3 lo{-0.5f}, hi{0.5f};   // the mesh's box (for framing)
};
// The parts of each body (visuals, or the equivalent box) and of the ground.
std::vector<std::vector<BodyPart>> body_parts(const SceneContext& ctx);
std::vector<BodyPart> ground_parts(const SceneContext& ctx);
// The corners of a part's box, placed by `body` (identity: in body coordinates).
void part_corners(const BodyPart& part, const glm::mat4& body, const PointSink& sink);

std::unique_ptr<DrawElement> make_bodies(const SceneContext& ctx, std::vector<std::vector<BodyPart>> parts,
                                         std::vector<BodyPart> ground);
// Force elements drawn as coils or lines (forces[].draw), and distance joints as lines.
std::unique_ptr<DrawElement> make_links(const SceneContext& ctx);
std::unique_ptr<DrawElement> make_flexible(const SceneContext& ctx);
std::unique_ptr<DrawElement> make_joint_markers(const SceneContext& ctx);
// Reaction arrows of outputs.csv <joint>.fx .fy .fz at body2's joint point, `scale` m/N.
std::unique_ptr<DrawElement> make_arrows(const SceneContext& ctx, double scale);
std::unique_ptr<DrawElement> make_trails(const SceneContext& ctx);

// The largest reaction force of the run (N), 0 when there are none.
double largest_reaction(const RunData& run);

// A coil's drawing for a spring of initial length l0 in a scene of `size`: the coil radius and
// the number of turns (a long spring gets more turns, not a thinner coil).
struct CoilShape { float radius = 0, turns = 8, wire = 0; };
CoilShape coil_shape(double l0, double size, double radius = 0, double turns = 0);

// The colour of reaction arrows (the legend uses it too).
extern const glm::vec4 kArrowColor;

}  // namespace gimbal::render
