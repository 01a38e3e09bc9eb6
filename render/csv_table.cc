#include "render/csv_table.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "common/errors.h"

namespace gimbal::render {
namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const fs::path& file, const std::string& what) {
  throw RenderError(file.string() + ": " + what);
}

std::vector<std::string> split_commas(const std::string& line) {
  std::vector<std::string> out;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    out.push_back(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  for (auto& s : out) {
    while (!s.empty() && (s.back() == ' ' || s.back() == '\r' || s.back() == '"')) s.pop_back();
    size_t b = 0;
    while (b < s.size() && (s[b] == ' ' || s[b] == '"')) ++b;
    s.erase(0, b);
  }
  return out;
}

// One data line into *row (the header's column count): "" or what is wrong with it.
std::string parse_row(const std::string& line, const std::vector<std::string>& columns, std::vector<double>* row) {
  const size_t ncol = columns.size();
  const auto field = [&](size_t n) { return "field " + std::to_string(n + 1) + " (" + (n < ncol ? columns[n] : "?") + ")"; };
  const char* p = line.c_str();
  size_t n = 0;
  while (true) {
    char* end = nullptr;
    while (*p == ' ') ++p;
    const double v = std::strtod(p, &end);
    if (end == p) return field(n) + " is not a number";
    if (!std::isfinite(v)) return field(n) + " is " + std::string(p, static_cast<size_t>(end - p)) + ", not a finite number";
    if (n < ncol) (*row)[n] = v;
    ++n;
    p = end;
    while (*p == ' ') ++p;
    if (*p != ',') break;
    ++p;
  }
  if (*p != '\0') return "unexpected text \"" + std::string(p) + "\" in field " + std::to_string(n);
  if (n != ncol) return std::to_string(n) + " fields, the header has " + std::to_string(ncol);
  return "";
}

}  // namespace

int Table::find(const std::string& name) const {
  for (size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return static_cast<int>(i);
  return -1;
}

int Table::require(const std::string& name) const {
  const int c = find(name);
  if (c < 0) fail(file, "missing column \"" + name + "\"");
  return c;
}

Table read_csv(const fs::path& file, bool allow_truncated_last_line) {
  std::ifstream in(file, std::ios::binary);
  if (!in) fail(file, "cannot open (" + std::string(std::strerror(errno)) + ")");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  Table t;
  t.file = file;
  size_t pos = 0;
  int line_no = 0;
  bool complete = true;  // the line just read ended with '\n'
  auto next_line = [&](std::string& line) {
    if (pos >= text.size()) return false;
    size_t end = text.find('\n', pos);
    complete = end != std::string::npos;
    if (!complete) end = text.size();
    line.assign(text, pos, end - pos);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    pos = complete ? end + 1 : end;
    ++line_no;
    return true;
  };
  std::string line;
  if (!next_line(line) || line.empty()) fail(file, "empty file (no header row)");
  t.columns = split_commas(line);
  for (size_t i = 0; i < t.columns.size(); ++i)
    if (t.columns[i].empty()) fail(file, "1: empty column name (column " + std::to_string(i + 1) + ")");
  const size_t ncol = t.columns.size();
  std::vector<double> row(ncol);
  while (next_line(line)) {
    if (line.empty()) continue;
    if (!complete && allow_truncated_last_line) {
      t.warning = file.string() + ": " + std::to_string(line_no) +
                  ": the last line is incomplete (no end of line: the run was stopped while writing it); left out, " +
                  std::to_string(t.rows) + " complete rows read";
      break;
    }
    const std::string problem = parse_row(line, t.columns, &row);
    if (!problem.empty()) fail(file, std::to_string(line_no) + ": " + problem);
    t.values.insert(t.values.end(), row.begin(), row.end());
    ++t.rows;
  }
  return t;
}

}  // namespace gimbal::render
