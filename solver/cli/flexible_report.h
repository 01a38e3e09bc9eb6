#pragma once
// What `gimbal check` says about each flexible body: its model, the modes kept and dropped, and the
// reduced model's mass and first moment (docs/flexible.md), so a user sees what the reduction did.
#include <cstdio>

#include "solver/model/model.h"

namespace gimbal {

void print_flexible_bodies(const Model& model, std::FILE* out);

}  // namespace gimbal
