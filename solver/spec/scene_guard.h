#pragma once
// Checks of a scene's text before it becomes a YAML tree, in one linear pass over the bytes and
// one over the parser's events (docs/scene_format.md, "Limits"): the text is UTF-8 without
// control characters; one document; maps and lists nested at most limits::kMaxYamlDepth deep;
// no key twice in one map (returned to the reader) (YAML leaves the winner unspecified: `{m: 1, m: -5}` must not quietly
// give a mass of -5); keys are plain scalars; names and keys at most limits::kMaxNameBytes; no
// alias inside its own anchor (a cycle), and at most limits::kMaxYamlNodes nodes with every alias
// expanded. Each problem is reported at its file:line:col.
#include <string>
#include <vector>

#include "common/diagnostics.h"

namespace gimbal {

// A key given a second time in one map, at line:column (1-based); the first was on first_line.
struct DuplicateKey {
  std::string key;
  int line = 0, column = 0, first_line = 0;
};

// Reports the problems found into diag (at most a few dozen, then a line saying that more follow)
// and returns false when there were any: the caller then stops before building the tree (a tree
// over the limits could cost unbounded time). Duplicate keys are not reported here but returned,
// so that the reader names the element they are in (SceneReader::check_map) and goes on.
bool check_scene_text(const std::string& text, const std::string& file, Diagnostics* diag,
                      std::vector<DuplicateKey>* duplicates);

// The bytes of a scene file, reading at most limits::kMaxSceneBytes + 1 of them (so /dev/zero or
// a huge file is refused, not swallowed). InputError `path: error: ...` when it is missing, a
// folder or unreadable.
std::string read_scene_file(const std::string& path);

}  // namespace gimbal
