#pragma once
// The "roads" of model.json (docs/run_directory.md, "Roads"): each road's frame, drawn extent,
// obstacles and its surface sampled on a rectilinear (ξ, η) grid fine enough to show every
// obstacle, with samples on both sides of every wall (a pothole's ends, a step) so the renderer
// draws walls vertical without knowing the road's formulas.
#include <vector>

#include <nlohmann/json.hpp>

#include "solver/models/road.h"

namespace gimbal {

nlohmann::json roads_to_json(const std::vector<models::NamedRoad>& roads);

// The ξ and η samples of a road's drawn surface (ascending, within the extent).
void road_samples(const models::NamedRoad& road, std::vector<double>* xi, std::vector<double>* eta);

}  // namespace gimbal
