#include "solver/model/attachment.h"

#include "common/math/euler_params.h"
#include "solver/flex/attachment.h"
#include "solver/model/model.h"

namespace gimbal {

double attachment_tolerance(const Body& b) {
  if (!b.flexible) return 0;
  double size = 0;
  for (const Vec3& s : b.flexible->nodes_local) size = std::max(size, s.norm());
  return 1e-6 * std::max(size, 1e-3);
}

std::shared_ptr<const AttachmentModes> attachment_modes(const Body& b, const Vec3& s_local,
                                                        const Mat3& C_local, const SourceLoc& loc) {
  if (!b.flexible) return nullptr;
  const flex::AttachmentRows rows = flex::point_rows(*b.flexible, s_local, attachment_tolerance(b), loc);
  auto modes = std::make_shared<AttachmentModes>();
  modes->point = rows.Phi;
  modes->rotation = rows.Psi;
  for (int c = 0; c < 3; ++c) modes->axis[c] = -tilde(C_local.col(c)) * rows.Psi;  // ∂ā/∂a = −ã Ψ
  return modes;
}

}  // namespace gimbal
