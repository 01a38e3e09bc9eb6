#pragma once
// How something attached to a flexible body moves with the body's modal coordinates a
// (docs/method.md §7.5): a joint frame (its point and axes f, g, h) or a force point at body
// point s̄ on node k (or between nodes, interpolated), with the nodal rows Φ_k, Ψ_k:
//   ∂s̄/∂a = Φ_k,   ∂ā/∂a = −ã Ψ_k for an axis ā (small nodal rotation Ψ_k a),   Ψ_k for couples.
// Constant; null for a rigid body.
#include <memory>

#include "common/math/types.h"
#include "common/source_loc.h"

namespace gimbal {

struct Body;
using Mat3X = Eigen::Matrix<double, 3, Eigen::Dynamic>;

struct AttachmentModes {
  Mat3X point;     // ∂s̄/∂a
  Mat3X axis[3];   // ∂f̄/∂a, ∂ḡ/∂a, ∂h̄/∂a
  Mat3X rotation;  // Ψ_k: the nodal rotation per modal coordinate (body axes)
};

// The deformation of an attached point or of frame axis 0..2 (f, g, h) per modal coordinate;
// null for a rigid attachment (m null).
inline const Mat3X* point_modes(const AttachmentModes* m) { return m ? &m->point : nullptr; }
inline const Mat3X* axis_modes(const AttachmentModes* m, int axis) { return m ? &m->axis[axis] : nullptr; }

// The attachment of the frame (s̄, C̄ = [f̄ ḡ h̄]) to body b: null for a rigid body. On a flexible
// body the point must lie on a node or on a beam element (InputError at loc otherwise).
std::shared_ptr<const AttachmentModes> attachment_modes(const Body& b, const Vec3& s_local,
                                                        const Mat3& C_local, const SourceLoc& loc);

// The distance within which a point counts as on a flexible body's node or beam axis (m).
double attachment_tolerance(const Body& b);

}  // namespace gimbal
