// Scene text the YAML parser would take but a scene must not be (solver/spec/scene_guard.h, the
// limits of docs/scene_format.md): each is rejected with file:line:col and what was expected, as
// InputError (exit 2). The duplicate-key cases are issue 15's reproducers.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "common/errors.h"
#include "common/limits.h"
#include "solver/spec/load_scene.h"
#include "tests/support/scene_errors.h"

namespace gimbal {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

using test::errors_of;

int lines_of(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

// One good body on lines 1..5; each case adds what it breaks from line 6.
const std::string kBody = R"Y(format: gimbal-scene/1
bodies:
  - name: b
    mass: 1
    inertia: [0.1, 0.1, 0.1]
)Y";

TEST(SceneGuard, DuplicateParameterIsAnErrorNotTheLastValue) {
  // issue 15: parameters: {m: 1, m: -5} gave a mass of -5
  const std::string e = errors_of("format: gimbal-scene/1\nparameters: {m: 1, m: -5}\n"
                                  "bodies:\n  - {name: b, mass: m, inertia: [1, 1, 1]}\n");
  EXPECT_THAT(e, HasSubstr("bad.yaml:2:20: error: key 'm' is given twice in this map (first on line 2)"));
}

TEST(SceneGuard, DuplicatePointsAndCamerasAreErrors) {
  const std::string e = errors_of(kBody + "    points: {p: [0, 0, 0], p: [1, 0, 0]}\n"
                                          "render:\n  cameras:\n    c: {position: [0, -3, 0]}\n"
                                          "    c: {position: [3, 0, 0]}\n");
  EXPECT_THAT(e, HasSubstr("bad.yaml:6:28: error: key 'p' is given twice in this map (first on line 6)"));
  EXPECT_THAT(e, HasSubstr("bad.yaml:10:5: error: key 'c' is given twice in this map (first on line 9)"));
}

TEST(SceneGuard, DuplicateKeyOfAnElementNamesTheElement) {
  const std::string e = errors_of(kBody + "    mass: 2\n");
  EXPECT_THAT(e, HasSubstr("bad.yaml:6:5: error: body 'b': key 'mass' is given twice (first on line 4)"));
  EXPECT_EQ(lines_of(e), 1) << e;  // once, in context, not again by the text check
}

TEST(SceneGuard, ThousandsOfDuplicateKeysGiveOneScreenOfErrors) {
  // issue 15: 3,000 duplicate keys took more than 15 s (every pair was compared and reported).
  // 30,000 here: a quadratic path would take minutes and gigabytes (the test's timeout stops it).
  std::string text = kBody + "parameters:\n";
  for (int k = 0; k < 30000; ++k) text += "  a: " + std::to_string(k) + "\n";
  const std::string e = errors_of(text);
  EXPECT_THAT(e, HasSubstr("bad.yaml:8:3: error: key 'a' is given twice in this map (first on line 7)"));
  EXPECT_THAT(e, HasSubstr("29949 more errors not shown"));
  EXPECT_LE(lines_of(e), 60);
}

TEST(SceneGuard, InvalidUtf8IsLocated) {
  // issue 15: a name with invalid UTF-8 failed later in a JSON library with no file or line
  EXPECT_THAT(errors_of(kBody + "  - {name: \"c\xff\", mass: 1, inertia: [1, 1, 1]}\n"),
              HasSubstr("bad.yaml:6:14: error: invalid UTF-8 byte 0xff (a scene file is UTF-8 text)"));
  EXPECT_THAT(errors_of("name: \xc0\xaf\n"), HasSubstr("bad.yaml:1:7: error: invalid UTF-8 byte 0xc0"));   // overlong
  EXPECT_THAT(errors_of("name: \xed\xa0\x80\n"), HasSubstr("bad.yaml:1:7: error: invalid UTF-8 byte 0xed")); // surrogate
  EXPECT_THAT(errors_of("name: a\x01\n"), HasSubstr("bad.yaml:1:8: error: control character 0x01"));
  EXPECT_THAT(errors_of(kBody + "description: \"Zürich, 東京 ✓\"\n"), Not(HasSubstr("UTF-8")));
}

TEST(SceneGuard, AliasCycleAndAliasBombAreRejected) {
  EXPECT_THAT(errors_of("format: gimbal-scene/1\nbodies: &a\n  - {name: b, mass: 1, inertia: [1,1,1], x: *a}\n"),
              HasSubstr("bad.yaml:3:45: error: an alias inside the node its anchor names: a cycle"));
  // ten levels of ten aliases: 10^10 nodes expanded
  std::string bomb = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int k = 1; k <= 10; ++k) {
    bomb += "a" + std::to_string(k) + ": &a" + std::to_string(k) + " [";
    for (int j = 0; j < 10; ++j) bomb += (j ? ", *a" : "*a") + std::to_string(k - 1);
    bomb += "]\n";
  }
  EXPECT_THAT(errors_of(bomb), HasSubstr("nodes with its aliases expanded"));
  // ordinary reuse is fine
  EXPECT_THAT(errors_of(kBody + "  - {name: c, mass: 1, inertia: &J [1, 1, 1]}\n  - {name: d, mass: 1, inertia: *J}\n"),
              HasSubstr("(no error)"));
}

TEST(SceneGuard, DepthOneDocumentAndKeysAreLimited) {
  const std::string deep = "bodies: " + std::string(100, '[') + "1" + std::string(100, ']') + "\n";
  EXPECT_THAT(errors_of(deep), HasSubstr("bad.yaml:1:72: error: maps and lists nested more than 64 deep"));
  EXPECT_THAT(errors_of(kBody + "---\nname: second\n"),
              HasSubstr("bad.yaml:6:1: error: a second YAML document starts here"));
  EXPECT_THAT(errors_of(kBody + "? [a, b]\n: 1\n"), HasSubstr("bad.yaml:6:3: error: a key must be a plain name, not a list or map"));
  const std::string long_name(limits::kMaxNameBytes + 1, 'n');
  EXPECT_THAT(errors_of(kBody + "  - {name: " + long_name + ", mass: 1, inertia: [1, 1, 1]}\n"),
              HasSubstr("bad.yaml:6:12: error: a name of 1025 bytes: at most 1024"));
}

TEST(SceneGuard, ExpressionsAreLimitedInLengthAndNesting) {
  const std::string sum = "1" + [] { std::string s; for (int k = 0; k < 5000; ++k) s += "+1"; return s; }();
  EXPECT_THAT(errors_of("format: gimbal-scene/1\nparameters: {m: \"" + sum + "\"}\n"),
              HasSubstr("bad.yaml:2:17: error: parameter 'm': an expression of 10001 characters; at most 10000"));
  const std::string nested = std::string(101, '(') + "1" + std::string(101, ')');
  EXPECT_THAT(errors_of("format: gimbal-scene/1\nparameters: {m: \"" + nested + "\"}\n"),
              HasSubstr("bad.yaml:2:17: error: parameter 'm': parentheses nested 101 deep; at most 100"));
}

TEST(SceneGuard, OverflowingSimulationSettingsAreRejected) {
  // issue 15: these finished with "completed" and one frame
  EXPECT_THAT(errors_of(kBody + "simulation: {end_time: 1, frame_rate: 1e300}\n"),
              HasSubstr("bad.yaml:6:13: error: simulation: end_time 1 s at frame_rate 1e+300 gives 1e+300 frames; "
                        "at most 1000000"));
  EXPECT_THAT(errors_of(kBody + "simulation: {end_time: 1e10, frame_rate: 1}\n"), HasSubstr("gives 1e+10 frames"));
  EXPECT_THAT(errors_of(kBody + "simulation: {end_time: 1e400}\n"), HasSubstr("bad.yaml:6:24: error:"));
  // issue 15: render.strip.count: 1e300 was stored as -2147483648
  EXPECT_THAT(errors_of(kBody + "render: {strip: {count: 1e300}}\n"),
              HasSubstr("bad.yaml:6:25: error: render strip: count must be a whole number in 1..1000"));
}

}  // namespace
}  // namespace gimbal
