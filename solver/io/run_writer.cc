#include "solver/io/run_writer.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <nlohmann/json.hpp>

#include "common/errors.h"
#include "common/run_format.h"
#include "solver/io/model_json.h"
#include "solver/io/run_directory.h"

namespace gimbal {

namespace fs = std::filesystem;

namespace {
// 17 significant digits: numbers read back exactly (docs/run_directory.md).
void append(std::string* line, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, ",%.17g", v);
  line->append(buf);
}

// JSON text; invalid UTF-8 (a file name given on the command line) becomes U+FFFD, never an exception.
std::string json_text(const nlohmann::json& j) {
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}
}  // namespace

RunWriter::RunWriter(const Model& model, const fs::path& run_dir) : model_(model), dir_(run_dir) {
  prepare_run_directory(dir_);
  nlohmann::json model_j = model_to_json(model);
  model_j["columns"] = columns_json(model, output_column_info(model));
  if (const std::string why = write_file_atomically(dir_ / "model.json", json_text(model_j)); !why.empty())
    throw InputError((dir_ / "model.json").string() + ": cannot write: " + why);
  copy_meshes(model, dir_);
  SimulationResult running;
  RunEnd start{"running", 0, "", ""};
  if (const std::string why = write_summary(running, model.simulation.end_time, &start); !why.empty())
    throw InputError((dir_ / "summary.json").string() + ": cannot write: " + why);
  std::string h = "t";
  // In the order of q: each body's 7 pose columns, then a flexible body's modal coordinates.
  for (const auto& b : model.bodies) {
    for (int k = 0; k < 7; ++k) h += "," + run_format::pose_column(b.name, k);
    for (int k = 0; k < b.num_modes(); ++k) h += "," + run_format::modal_column(b.name, k);
  }
  for (const auto& s : model.states) h += "," + s.name;
  for (const auto& f : model.forces)  // the elements' own states, as expressions name them (Model::expr_scope)
    for (const auto& s : f.states) h += "," + f.name + "." + s.name;
  open_csv(&traj_, h);
  h = "t";
  for (const auto& c : output_columns(model)) h += "," + c;
  open_csv(&out_, h);
}

RunWriter::~RunWriter() {
  for (CsvFile* c : {&traj_, &out_})
    if (c->f) std::fclose(c->f);
}

void RunWriter::open_csv(CsvFile* csv, const std::string& header) {
  csv->path = dir_ / (csv == &traj_ ? "trajectory.csv" : "outputs.csv");
  csv->f = std::fopen(csv->path.c_str(), "w");
  if (!csv->f) throw InputError(csv->path.string() + ": cannot open for writing: " + std::strerror(errno));
  if (!append_row(csv, header)) throw InputError(csv->path.string() + ": cannot write: " + std::strerror(errno));
}

bool RunWriter::append_row(CsvFile* csv, const std::string& row) {
  const bool ok = std::fwrite(row.data(), 1, row.size(), csv->f) == row.size() && std::fputc('\n', csv->f) != EOF &&
                  std::fflush(csv->f) == 0;
  if (!ok) return false;
  csv->complete += static_cast<long>(row.size()) + 1;
  return true;
}

// After a failed write: the file ends at its last complete row again (a reader never sees half a
// row), and the stream's buffer with the rest of the failed row is dropped.
void RunWriter::cut_back(CsvFile* csv) {
  const int saved = errno;
  std::fclose(csv->f);
  csv->f = nullptr;
  if (truncate(csv->path.c_str(), csv->complete) != 0) {
  }  // nothing more can be done about a file that cannot even be cut
  errno = saved;
}

void RunWriter::on_frame(const FrameData& f) {
  if (!traj_.f || !out_.f) throw RunWriteError("the run directory's files are closed after a failed write");
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", f.t);
  line_.assign(buf);
  for (Eigen::Index k = 0; k < f.q.size(); ++k) append(&line_, f.q[k]);
  for (Eigen::Index k = 0; k < f.states.size(); ++k) append(&line_, f.states[k]);
  const long traj_before = traj_.complete;
  bool ok = append_row(&traj_, line_);
  CsvFile* failed = ok ? nullptr : &traj_;
  if (ok) {
    line_.assign(buf);
    for (double v : f.outputs) append(&line_, v);
    ok = append_row(&out_, line_);
    if (!ok) failed = &out_;
  }
  if (!ok) {
    const std::string why = std::strerror(errno);
    traj_.complete = traj_before;  // this frame's trajectory row goes too: both files end at the last frame
    cut_back(&traj_);
    cut_back(&out_);
    throw RunWriteError(failed->path.string() + ": write failed: " + why);
  }
  ++frames_;
  last_t_ = f.t;
}

std::string RunWriter::write_summary(const SimulationResult& r, double end_time, const RunEnd* end) {
  nlohmann::json j;
  j["format"] = run_format::kSummaryFormat;
  j["status"] = end ? end->status : r.ok ? "completed" : "failed";
  j["error"] = end ? end->error : r.error;
  const bool failed = end ? end->status == "failed" : !r.ok;
  j["failed_at"] = failed ? nlohmann::json(end ? end->t : r.failed_at) : nlohmann::json(nullptr);
  if (end && end->status == "interrupted") {
    j["interrupted_at"] = end->t;
    j["signal"] = end->signal;
  }
  j["end_time"] = end_time;
  j["frames"] = end ? frames_ : r.frames;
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
  return write_file_atomically(dir_ / "summary.json", json_text(j));
}

}  // namespace gimbal
