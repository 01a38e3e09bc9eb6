#pragma once
// Collects every problem found while reading and compiling a scene, so a user fixes them all in
// one pass. Messages use the compiler format:  file:line:col: error: message
#include <string>
#include <vector>

#include "common/errors.h"
#include "common/source_loc.h"

namespace gimbal {

class Diagnostics {
 public:
  void error(const SourceLoc& where, std::string message);
  void warning(const SourceLoc& where, std::string message);
  bool has_errors() const { return num_errors_ > 0; }
  const std::vector<std::string>& warnings() const { return warnings_; }
  std::string format() const;   // one line per error
  void throw_if_errors() const; // throws an InputError carrying every located error

 private:
  std::vector<LocatedMessage> errors_;
  std::vector<std::string> warnings_;
  int num_errors_ = 0;
};

// "did you mean 'x'?" from a list of known names (edit distance <= 2), or "" when none is close.
std::string did_you_mean(const std::string& word, const std::vector<std::string>& known);

}  // namespace gimbal
