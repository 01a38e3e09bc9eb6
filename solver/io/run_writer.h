#pragma once
// Writes the run directory of docs/run_directory.md as the simulation goes: each frame reaches
// trajectory.csv and outputs.csv as soon as it is computed (flushed), so a failed, interrupted or
// killed run keeps them; a frame is written whole or not at all (a failed write is cut back to
// the last complete row).
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "solver/integrate/simulate.h"

namespace gimbal {

// A run-directory file could not be written (a full disk, an I/O error) during the run.
struct RunWriteError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// How a run ended, when not by its own result: interrupted by a signal, or stopped by a failed write.
struct RunEnd {
  std::string status;       // "interrupted" or "failed"
  double t = 0;             // simulated time of the last frame written
  std::string signal;       // interrupted: "SIGINT" or "SIGTERM"
  std::string error;        // failed: why
};

class RunWriter : public FrameSink {
 public:
  // Prepares run_dir (prepare_run_directory: a fresh or an earlier run directory, never one with
  // other contents), writes model.json, meshes/ and a summary.json with status "running", opens
  // the CSV files. Throws InputError when the folder cannot be used or written.
  RunWriter(const Model& model, const std::filesystem::path& run_dir);
  ~RunWriter() override;
  // Throws RunWriteError when a row cannot be written (the files then end at the last frame).
  void on_frame(const FrameData& frame) override;
  // summary.json from the result (or from `end` when the run was interrupted or its writes failed).
  // Returns "" or why summary.json could not be written.
  std::string write_summary(const SimulationResult& result, double end_time, const RunEnd* end = nullptr);

  int frames_written() const { return frames_; }
  double last_time() const { return last_t_; }

 private:
  struct CsvFile {
    std::filesystem::path path;
    std::FILE* f = nullptr;
    long complete = 0;      // bytes up to the end of the last complete row
  };
  void open_csv(CsvFile* csv, const std::string& header);
  bool append_row(CsvFile* csv, const std::string& row);  // false (and cut back) on a failed write
  void cut_back(CsvFile* csv);

  const Model& model_;
  std::filesystem::path dir_;
  CsvFile traj_, out_;
  std::string line_;
  int frames_ = 0;
  double last_t_ = 0;
};

}  // namespace gimbal
