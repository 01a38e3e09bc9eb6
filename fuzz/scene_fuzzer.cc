// libFuzzer harness of the scene reader: YAML text, its expressions and --set overrides, through
// load_scene_from_string as `gimbal check` calls it, then the compiled Model into model.json and
// the assembled system at t = 0 (what every Model the reader accepts must survive).
// Input: a scene file; leading lines "#set NAME=VALUE" (YAML comments) are --set arguments.
// A finding: a crash, a sanitizer report, a hang, an exception other than InputError, or an
// InputError whose lines do not start with the file name (or "--set", for an argument).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "common/errors.h"
#include "solver/assemble/system.h"
#include "solver/cli/simulate_command.h"
#include "solver/io/model_json.h"
#include "solver/spec/load_scene.h"

namespace {

void check_located(const std::string& message) {
  size_t start = 0;
  while (start < message.size()) {
    size_t end = message.find('\n', start);
    if (end == std::string::npos) end = message.size();
    const std::string line = message.substr(start, end - start);
    if (line.rfind("fuzz.yaml", 0) != 0 && line.rfind("--set ", 0) != 0) {
      std::fprintf(stderr, "a rejection without a location: \"%s\"\n", line.c_str());
      std::abort();
    }
    start = end + 1;
  }
  if (message.empty()) {
    std::fprintf(stderr, "an empty rejection\n");
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> sets;
  size_t pos = 0;
  while (text.compare(pos, 5, "#set ") == 0) {
    const size_t end = text.find('\n', pos);
    sets.push_back(text.substr(pos + 5, end == std::string::npos ? std::string::npos : end - pos - 5));
    if (end == std::string::npos) break;
    pos = end + 1;
  }
  try {
    const gimbal::Model model = gimbal::load_scene_from_string(text, "fuzz.yaml", gimbal::parse_sets(sets));
    const std::string json = gimbal::model_to_json(model).dump();
    gimbal::MultibodySystem sys(model);
    sys.set_state(sys.initial_state());
    sys.evaluate_constraints(false, false);
  } catch (const gimbal::InputError& e) {
    check_located(e.what());
  }
  return 0;
}
