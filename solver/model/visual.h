#pragma once
// How a body looks: primitives and meshes in body coordinates. Written to model.json for render/.
#include <string>
#include <vector>

#include "common/math/types.h"

namespace gimbal {

// The shapes a scene's visual may have (and model.json's visual[].shape may name).
inline const std::vector<std::string>& visual_shapes() {
  static const std::vector<std::string> shapes = {"box",  "sphere", "ellipsoid", "cylinder", "capsule",
                                                  "cone", "helix",  "plane",     "mesh"};
  return shapes;
}

struct Visual {
  // box: size = full extents along local x,y,z.  sphere: radius.  ellipsoid: size = semi-axes.
  // cylinder, capsule, cone, helix: along the visual's local z, centred at its origin (cone: base at
  // z = -length/2, apex at +length/2).  plane: size[0] x size[1] in the local x-y plane.
  // mesh: file (path relative to the run directory once written), scale per axis.
  std::string shape;
  Vec3 size = Vec3::Zero();
  double radius = 0;
  double length = 0;
  std::string mesh_file;     // as resolved at compile time (absolute); copied into RUN/meshes/
  Vec3 scale = Vec3::Ones();
  Vec3 position_local = Vec3::Zero();                // origin of the visual in body coordinates
  Vec4 orientation_local = Vec4(1, 0, 0, 0);         // Euler parameters of the visual in the body
  Eigen::Vector4d color = Eigen::Vector4d(0.6, 0.6, 0.62, 1.0);  // RGBA in 0..1
  bool has_color = false;
};

}  // namespace gimbal
