#include "solver/io/run_writer.h"

#include <fstream>

#include <nlohmann/json.hpp>

#include "common/errors.h"
#include "common/run_format.h"
#include "solver/io/model_json.h"

namespace gimbal {

namespace fs = std::filesystem;

namespace {
std::FILE* open_or_throw(const fs::path& p) {
  std::FILE* f = std::fopen(p.c_str(), "w");
  if (!f) throw InputError(p.string() + ": cannot open for writing");
  return f;
}
// 17 significant digits: numbers read back exactly (DESIGN.md, run directory).
void append(std::string* line, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, ",%.17g", v);
  line->append(buf);
}
}  // namespace

RunWriter::RunWriter(const Model& model, const fs::path& run_dir) : model_(model), dir_(run_dir) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) throw InputError(dir_.string() + ": cannot create the run directory: " + ec.message());
  for (const char* stale : {"trajectory.csv", "outputs.csv", "summary.json"}) fs::remove(dir_ / stale, ec);
  {
    std::ofstream mj(dir_ / "model.json");
    if (!mj) throw InputError((dir_ / "model.json").string() + ": cannot open for writing");
    nlohmann::json j = model_to_json(model);
    j["columns"] = columns_json(model, output_column_info(model));
    mj << j.dump(2) << "\n";
  }
  copy_meshes(model, dir_);
  traj_ = open_or_throw(dir_ / "trajectory.csv");
  out_ = open_or_throw(dir_ / "outputs.csv");
  std::string h = "t";
  // In the order of q: each body's 7 pose columns, then a flexible body's modal coordinates.
  for (const auto& b : model.bodies) {
    for (int k = 0; k < 7; ++k) h += "," + run_format::pose_column(b.name, k);
    for (int k = 0; k < b.num_modes(); ++k) h += "," + run_format::modal_column(b.name, k);
  }
  for (const auto& s : model.states) h += "," + s.name;
  for (const auto& f : model.forces)  // the elements' own states, as expressions name them (Model::expr_scope)
    for (const auto& s : f.states) h += "," + f.name + "." + s.name;
  std::fprintf(traj_, "%s\n", h.c_str());
  h = "t";
  for (const auto& c : output_columns(model)) h += "," + c;
  std::fprintf(out_, "%s\n", h.c_str());
}

RunWriter::~RunWriter() {
  if (traj_) std::fclose(traj_);
  if (out_) std::fclose(out_);
}

void RunWriter::on_frame(const FrameData& f) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", f.t);
  line_.assign(buf);
  for (Eigen::Index k = 0; k < f.q.size(); ++k) append(&line_, f.q[k]);
  for (Eigen::Index k = 0; k < f.states.size(); ++k) append(&line_, f.states[k]);
  std::fprintf(traj_, "%s\n", line_.c_str());
  line_.assign(buf);
  for (double v : f.outputs) append(&line_, v);
  std::fprintf(out_, "%s\n", line_.c_str());
  std::fflush(traj_);
  std::fflush(out_);
}

void RunWriter::write_summary(const SimulationResult& r, double end_time) {
  nlohmann::json j;
  j["format"] = run_format::kSummaryFormat;
  j["status"] = r.ok ? "completed" : "failed";
  j["error"] = r.error;
  j["failed_at"] = r.ok ? nlohmann::json(nullptr) : nlohmann::json(r.failed_at);
  j["end_time"] = end_time;
  j["frames"] = r.frames;
  j["bodies"] = model_.bodies.size();
  j["coordinates"] = r.coordinates;
  j["constraint_rows"] = r.constraint_rows;
  j["degrees_of_freedom"] = r.dof;
  j["redundant_constraints"] = nlohmann::json::array();
  for (const auto& rc : r.redundant)
    j["redundant_constraints"].push_back({{"joint", rc.joint}, {"equation", rc.equation}, {"row", rc.row}});
  nlohmann::json moved = nlohmann::json::array();
  for (const auto& [name, d] : r.assembly.moved) moved.push_back({{"body", name}, {"distance", d}});
  j["assembly"] = {{"iterations", r.assembly.iterations}, {"max_body_move", r.assembly.max_body_move}, {"moved", moved}};
  j["steps"] = r.steps;
  j["rhs_evaluations"] = r.rhs_evaluations;
  j["repartitions"] = r.repartitions;
  j["singular_bridges"] = r.bridges;
  j["wall_time_s"] = r.wall_time_s;
  std::ofstream f(dir_ / "summary.json");
  f << j.dump(2) << "\n";
}

}  // namespace gimbal
