#include "common/diagnostics.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "common/errors.h"

namespace gimbal {

std::string SourceLoc::str() const {
  std::string s = file.empty() ? std::string("<input>") : file;
  if (line > 0) s += ":" + std::to_string(line);
  if (line > 0 && column > 0) s += ":" + std::to_string(column);
  return s;
}

static std::string error_line(const LocatedMessage& e) { return e.where.str() + ": error: " + e.message; }

static std::string error_lines(const std::vector<LocatedMessage>& at) {
  std::string out;
  for (const auto& e : at) out += error_line(e) + "\n";
  return out;
}

InputError::InputError(std::vector<LocatedMessage> at)
    : std::runtime_error(error_lines(at)), located(std::move(at)) {}

InputError input_error_at(const SourceLoc& where, const std::string& message) {
  return InputError(std::vector<LocatedMessage>{{where, message}});
}

void Diagnostics::error(const SourceLoc& where, std::string message) {
  errors_.push_back({where, std::move(message)});
  ++num_errors_;
}

void Diagnostics::warning(const SourceLoc& where, std::string message) {
  warnings_.push_back(where.str() + ": warning: " + message);
}

std::string Diagnostics::format() const { return error_lines(errors_); }

void Diagnostics::throw_if_errors() const {
  if (has_errors()) throw InputError(errors_);
}

static int edit_distance(const std::string& a, const std::string& b) {
  std::vector<int> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j) {
      const int sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string did_you_mean(const std::string& word, const std::vector<std::string>& known) {
  int best = 3;
  std::string best_name;
  if (word.size() > 64) return std::string();  // no typo of a name this long is worth the quadratic cost
  for (const auto& k : known) {
    // the distance is at least the difference in length: only names within 2 can be suggested
    if (k.size() + 2 < word.size() || word.size() + 2 < k.size()) continue;
    const int d = edit_distance(word, k);
    if (d < best) { best = d; best_name = k; }
  }
  return best_name.empty() ? std::string() : " (did you mean '" + best_name + "'?)";
}

void demand_failed(const char* condition, const char* file, int line) {
  std::fprintf(stderr, "gimbal: internal error: %s failed at %s:%d\n", condition, file, line);
  std::abort();
}

}  // namespace gimbal
