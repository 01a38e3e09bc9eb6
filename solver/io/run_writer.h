#pragma once
// Writes the run directory of docs/run_directory.md as the simulation goes: each frame reaches
// trajectory.csv and outputs.csv as soon as it is computed (flushed), so a failed run keeps them.
#include <cstdio>
#include <filesystem>
#include <string>

#include "solver/integrate/simulate.h"

namespace gimbal {

class RunWriter : public FrameSink {
 public:
  // Creates run_dir, writes model.json and meshes/, opens the CSV files. Throws InputError when
  // the folder cannot be written.
  RunWriter(const Model& model, const std::filesystem::path& run_dir);
  ~RunWriter() override;
  void on_frame(const FrameData& frame) override;
  // summary.json from the result.
  void write_summary(const SimulationResult& result, double end_time);

 private:
  const Model& model_;
  std::filesystem::path dir_;
  std::FILE* traj_ = nullptr;
  std::FILE* out_ = nullptr;
  std::string line_;
};

}  // namespace gimbal
