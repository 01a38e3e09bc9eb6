#include "solver/models/table_csv.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <utility>

#include "common/data_file.h"

namespace gimbal::models {

namespace {

struct Field {
  std::string text;
  int column = 1;  // 1-based
};

bool blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

// The fields of one line (comment stripped); empty when the line holds no data.
std::vector<Field> split(const std::string& line_in) {
  std::string line = line_in.substr(0, line_in.find('#'));
  std::vector<Field> out;
  const bool delimited = line.find_first_of(",;") != std::string::npos;
  bool any = false;
  for (char c : line) any = any || !blank(c);
  if (!any) return out;
  size_t i = 0;
  const size_t n = line.size();
  if (delimited) {
    size_t start = 0;
    while (true) {
      size_t end = line.find_first_of(",;", start);
      if (end == std::string::npos) end = n;
      size_t b = start, e = end;
      while (b < e && blank(line[b])) ++b;
      while (e > b && blank(line[e - 1])) --e;
      out.push_back({line.substr(b, e - b), static_cast<int>(b == e ? start : b) + 1});
      if (end == n) break;
      start = end + 1;
    }
    return out;
  }
  while (i < n) {
    while (i < n && blank(line[i])) ++i;
    if (i >= n) break;
    const size_t b = i;
    while (i < n && !blank(line[i])) ++i;
    out.push_back({line.substr(b, i - b), static_cast<int>(b) + 1});
  }
  return out;
}

bool parse_number(const std::string& s, double* v) {
  if (s.empty()) return false;
  char* end = nullptr;
  *v = std::strtod(s.c_str(), &end);
  return end != s.c_str() && *end == '\0' && std::isfinite(*v);
}

SourceLoc at(const std::string& file, int line, int column) {
  SourceLoc l;
  l.file = file;
  l.line = line;
  l.column = column;
  return l;
}

std::string quoted(const std::string& s) { return s.empty() ? std::string("an empty field") : "'" + s + "'"; }

// Reads the data lines of a file: (line number, fields).
bool read_lines(const std::string& path, const std::string& shown_as, const SourceLoc& named_at,
                std::vector<std::pair<int, std::vector<Field>>>* rows, std::vector<CsvProblem>* problems) {
  if (const std::string why = data_file_problem(path); !why.empty() && why != "not found") {  // not found: the open below says so
    problems->push_back({named_at, "table file '" + shown_as + "' " + why});
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    problems->push_back({named_at, "cannot open table file '" + shown_as + "'"});
    return false;
  }
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    // a text file: a NUL byte is a binary file named by mistake (and would cut the field early)
    if (const size_t nul = line.find('\0'); nul != std::string::npos) {
      problems->push_back({at(shown_as, number, static_cast<int>(nul) + 1), "a NUL byte: a table file is text"});
      return false;
    }
    std::vector<Field> f = split(line);
    if (!f.empty()) rows->emplace_back(number, std::move(f));
  }
  if (in.bad()) {
    problems->push_back({at(shown_as, number + 1, 1), "read error after line " + std::to_string(number)});
    return false;
  }
  if (rows->empty()) {
    problems->push_back({at(shown_as, number > 0 ? 1 : 0, 0), "table file '" + shown_as + "' holds no data"});
    return false;
  }
  return true;
}

}  // namespace

bool read_curve_file(const std::string& path, const std::string& shown_as, const SourceLoc& named_at,
                     CurveRows* out, std::vector<CsvProblem>* problems) {
  std::vector<std::pair<int, std::vector<Field>>> rows;
  if (!read_lines(path, shown_as, named_at, &rows, problems)) return false;
  const size_t before = problems->size();
  double v = 0;
  for (size_t r = 0; r < rows.size(); ++r) {
    const int line = rows[r].first;
    const auto& f = rows[r].second;
    if (r == 0 && !parse_number(f[0].text, &v)) continue;  // a header line of names
    if (f.size() != 2) {
      problems->push_back({at(shown_as, line, f[0].column),
                           "expected 2 values (x, y), got " + std::to_string(f.size())});
      continue;
    }
    double xy[2];
    bool ok = true;
    for (int k = 0; k < 2; ++k) {
      if (!parse_number(f[static_cast<size_t>(k)].text, &xy[k])) {
        problems->push_back({at(shown_as, line, f[static_cast<size_t>(k)].column),
                             std::string("expected a number for ") + (k == 0 ? "x" : "y") + ", got " +
                                 quoted(f[static_cast<size_t>(k)].text)});
        ok = false;
      }
    }
    if (!ok) continue;
    out->x.push_back(xy[0]);
    out->y.push_back(xy[1]);
    out->where.push_back(at(shown_as, line, f[0].column));
  }
  return problems->size() == before;
}

bool read_grid_file(const std::string& path, const std::string& shown_as, const SourceLoc& named_at,
                    GridRows* out, std::vector<CsvProblem>* problems) {
  std::vector<std::pair<int, std::vector<Field>>> rows;
  if (!read_lines(path, shown_as, named_at, &rows, problems)) return false;
  const size_t before = problems->size();
  const auto& head = rows[0].second;
  double v = 0;
  for (size_t k = 1; k < head.size(); ++k) {
    if (!parse_number(head[k].text, &v)) {
      problems->push_back({at(shown_as, rows[0].first, head[k].column),
                           "expected a number for y (the first row is a corner cell, then y_1 .. y_n), got " +
                               quoted(head[k].text)});
      continue;
    }
    out->y.push_back(v);
    out->y_where.push_back(at(shown_as, rows[0].first, head[k].column));
  }
  const size_t ny = head.size() - 1;
  for (size_t r = 1; r < rows.size(); ++r) {
    const int line = rows[r].first;
    const auto& f = rows[r].second;
    if (f.size() != ny + 1) {
      problems->push_back({at(shown_as, line, f[0].column), "expected " + std::to_string(ny + 1) +
                                                                 " values (x, then one z per y), got " +
                                                                 std::to_string(f.size())});
      continue;
    }
    for (size_t k = 0; k < f.size(); ++k) {
      if (!parse_number(f[k].text, &v)) {
        problems->push_back({at(shown_as, line, f[k].column), std::string("expected a number for ") +
                                                                  (k == 0 ? "x" : "z") + ", got " +
                                                                  quoted(f[k].text)});
        v = 0;
      }
      if (k == 0) {
        out->x.push_back(v);
        out->x_where.push_back(at(shown_as, line, f[0].column));
      } else {
        out->z.push_back(v);
      }
    }
  }
  return problems->size() == before;
}

}  // namespace gimbal::models
