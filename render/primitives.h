#pragma once
// Triangle meshes of the primitive shapes, in the shape's local frame (pure C++, no GL).
// Unit shapes are scaled by the draw item's model matrix (box, sphere/ellipsoid, cylinder, cone,
// plane, helix); the capsule depends on radius/length and is built per size.
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace gimbal::render {

struct TriMesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<uint32_t> indices;   // triangles, counter-clockwise seen from outside
  bool closed = true;              // back faces may be culled

  size_t triangles() const { return indices.size() / 3; }
  void append(const TriMesh& other);
  // Axis-aligned bounds of the vertices (min, max); zero when empty.
  void bounds(glm::vec3& lo, glm::vec3& hi) const;
};

TriMesh make_box();                                // unit cube, [-0.5, 0.5]^3, flat normals
TriMesh make_sphere(int slices = 32, int stacks = 16);   // unit radius
TriMesh make_cylinder(int slices = 32);            // radius 1, z in [-0.5, 0.5], with caps
TriMesh make_cone(int slices = 32);                // base radius 1 at z = -0.5, apex at z = 0.5
TriMesh make_capsule(float radius, float length, int slices = 32, int stacks = 8);  // end to end along z
TriMesh make_plane();                              // unit square in x-y, normal +z, two-sided
// A coil spring: coil radius 1, from z = -0.5 to 0.5, `turns` turns, wire radius `wire` (in coil radii).
TriMesh make_helix(float turns = 8, float wire = 0.1f, int segments_per_turn = 24, int wire_sides = 8);
// The same coil with absolute sizes (coil radius, length along z, wire radius), written into `mesh`
// reusing its buffers: springs change length every frame, and scaling a unit coil would flatten
// the wire.
void build_helix(TriMesh& mesh, float radius, float length, float wire, float turns = 8,
                 int segments_per_turn = 24, int wire_sides = 8);

}  // namespace gimbal::render
