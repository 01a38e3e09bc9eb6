#pragma once
// The run directory as a place on disk (docs/run_directory.md, "Writing a run directory"): made
// fresh for each simulation, never mixed with what an earlier run left there, and written so that
// no reader ever sees half a file.
#include <filesystem>
#include <string>

namespace gimbal {

// Makes `dir` ready for a new run: creates it (and its parents) when missing; when it is a run
// directory already (its model.json says gimbal-model/1), removes everything an earlier run and
// its renders wrote (model.json, the CSVs, summary.json, meshes/, frames/, plots/, strip.png,
// ghost.png, videos) and keeps any other file. InputError (exit 2) when `dir` is a file, cannot
// be created or written, or is a folder with other contents that is not a run directory.
void prepare_run_directory(const std::filesystem::path& dir);

// Writes `text` to `file` through a temporary file in the same folder and a rename, so that the
// file is always either the old one or the new one, complete. When the temporary cannot be
// written (a full disk) it overwrites `file` in place, whose space is then reused. Returns "" or
// the reason it failed (strerror).
std::string write_file_atomically(const std::filesystem::path& file, const std::string& text);

}  // namespace gimbal
