#pragma once
// The scene reader: a YAML scene file (format gimbal-scene/1, docs/scene_format.md) to a compiled
// Model. Every problem in the file is collected first; then one InputError lists them all as
// `file:line:col: error: ...` lines. Exit code 2 in the CLI.
#include <string>
#include <utility>
#include <vector>

#include "solver/model/model.h"

namespace gimbal {

// `overrides` are the CLI's `--set name=value`: each must name a parameter of the scene.
Model load_scene(const std::string& path,
                 const std::vector<std::pair<std::string, double>>& overrides = {});

// The same from text; `file_name` is used in messages, and relative mesh paths are resolved
// against its folder (the current directory when it has none).
Model load_scene_from_string(const std::string& text, const std::string& file_name,
                             const std::vector<std::pair<std::string, double>>& overrides = {});

}  // namespace gimbal
