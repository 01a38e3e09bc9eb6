#include "common/run_format.h"

namespace gimbal::run_format {

const std::vector<std::string>& view_presets() {
  static const std::vector<std::string> presets = {"iso", "side", "front", "top", "side-ortho", "front-ortho", "top-ortho"};
  return presets;
}

bool is_view_preset(const std::string& name) {
  for (const auto& p : view_presets())
    if (p == name) return true;
  return false;
}

}  // namespace gimbal::run_format
