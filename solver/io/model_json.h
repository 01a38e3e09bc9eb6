#pragma once
// model.json of the run directory (docs/run_directory.md): the compiled model as the renderer needs
// it, and the copies of the mesh files it names.
#include <filesystem>

#include <nlohmann/json.hpp>

#include "common/run_format.h"
#include "solver/model/model.h"

namespace gimbal {

// Mesh files become "meshes/<file name>" (a second file with the same name: "<stem>-2<ext>", ...).
nlohmann::json model_to_json(const Model& model);

// model.json's "columns": {"trajectory.csv": [{name, unit, quantity}...], "outputs.csv": [...]}
// with `outputs` the outputs.csv columns after t (output_column_info).
nlohmann::json columns_json(const Model& model, const std::vector<run_format::Column>& outputs);

// Copies every mesh the model uses to run_dir/meshes/ under the name model_to_json() gives it.
// Throws InputError when a copy fails.
void copy_meshes(const Model& model, const std::filesystem::path& run_dir);

// The full extents of the uniform box with the mass and principal moments of J (in the order of
// J's diagonal when J is diagonal; else of its ascending eigenvalues), each at least 1e-3 of the
// largest: a² = 6 (Jyy + Jzz − Jxx) / m, and cyclically.
Vec3 equivalent_box(double mass, const Mat3& J);

}  // namespace gimbal
