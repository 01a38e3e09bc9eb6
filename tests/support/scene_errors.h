#pragma once
// What loading a scene reports: the InputError's text (one "file:line:col: error: …" line per
// error), or "(no error)". The scene-reader tests compare their expected messages with it.
#include <string>
#include <utility>
#include <vector>

#include "common/errors.h"
#include "solver/spec/load_scene.h"

namespace gimbal::test {

inline std::string errors_of(const std::string& text,
                             const std::vector<std::pair<std::string, double>>& overrides = {},
                             const std::string& file = "bad.yaml") {
  try {
    load_scene_from_string(text, file, overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace gimbal::test
