#pragma once
// The numeric CSV tables of a run directory (trajectory.csv, outputs.csv: docs/run_directory.md),
// read strictly: every error is a RenderError naming file:line and the problem.
#include <filesystem>
#include <string>
#include <vector>

namespace gimbal::render {

// A numeric CSV table: header names and row-major values.
struct Table {
  std::filesystem::path file;
  std::vector<std::string> columns;
  std::vector<double> values;
  int rows = 0;
  std::string warning;  // "file: N: ..." when an incomplete last line was left out (else "")

  int cols() const { return static_cast<int>(columns.size()); }
  // Column index, or -1.
  int find(const std::string& name) const;
  // Column index; RenderError naming the file when missing.
  int require(const std::string& name) const;
  double at(int row, int col) const { return values[static_cast<size_t>(row) * columns.size() + col]; }
};

// Reads a CSV (header + numbers). Errors name file:line: unreadable file, empty file, ragged rows,
// text or NaN/inf in a number field. `allow_truncated_last_line` leaves out a last line without
// its end of line (a run killed while writing it: gimbal ends every row with one), and says so in
// Table::warning; a complete line is never left out.
Table read_csv(const std::filesystem::path& file, bool allow_truncated_last_line = false);

}  // namespace gimbal::render
