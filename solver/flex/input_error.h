#pragma once
// The one way solver/flex reports bad input: an InputError "file:line:col: error: message" at loc
// (common/diagnostics.h), or the bare message when loc is unknown (a program, not a scene, gave it).
#include <string>

#include "common/diagnostics.h"
#include "common/errors.h"
#include "common/source_loc.h"

namespace gimbal::flex {

[[noreturn]] inline void fail_at(const SourceLoc& loc, const std::string& message) {
  if (loc.file.empty() && loc.line == 0) throw InputError(message);
  throw input_error_at(loc, message);
}

}  // namespace gimbal::flex
