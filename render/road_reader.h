#pragma once
// model.json "roads" (docs/run_directory.md, "Roads") into RoadSpec: the road's frame, its sampled
// surface and its obstacles' extents. Errors are RenderErrors naming model.json and the field.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "render/run_reader.h"

namespace gimbal::render {

RoadSpec read_road(const nlohmann::json& j, const std::string& where, const std::filesystem::path& file);

}  // namespace gimbal::render
