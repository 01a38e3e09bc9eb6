// The hardening of issue 15 over the scene blocks and files that came after it: `flexible_bodies:`,
// `roads:`, `tables:`, their data files (table and road CSVs, modal files) and plug-in library
// names. Each bad input is an InputError (exit 2) naming file:line:col and what was expected, found
// before any work that its size could make unbounded (the limits of common/limits.h).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/errors.h"
#include "common/limits.h"
#include "solver/spec/load_scene.h"
#include "tests/support/paths.h"
#include "tests/support/scene_errors.h"

namespace gimbal {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// The error text of loading the scene file `scene` (in `dir`), or "(no error)".
std::string errors_of_file(const fs::path& dir, const std::string& scene) {
  std::ofstream(dir / "scene.yaml") << scene;
  try {
    load_scene((dir / "scene.yaml").string());
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

using test::errors_of;

const std::string kWheel = "bodies:\n  - {name: wheel, mass: 5, inertia: [0.1, 0.2, 0.1], position: [0, 0, 0.3]}\n";

std::string beam_scene(const std::string& elements) {
  return "flexible_bodies:\n"
         "  - name: beam\n"
         "    beam:\n"
         "      nodes: [[0, 0, 0], [1, 0, 0], [2, 0, 0]]\n"
         "      elements: " + elements + "\n"
         "      section: {circle: 0.05}\n"
         "      material: {E: 2.1e11, G: 8.1e10, density: 7850}\n"
         "    modes: 2\n";
}

TEST(SceneDataLimits, DuplicateKeysInTheNewBlocksAreErrors) {
  // issue 15's duplicate keys ("last wins") in the blocks main added since: each is located
  EXPECT_THAT(errors_of(beam_scene("4") + "    modes: 3\n"),
              HasSubstr("bad.yaml:9:5: error: flexible body 'beam': key 'modes' is given twice (first on line 8)"));
  EXPECT_THAT(errors_of(kWheel + "roads:\n  - {name: r, profile: flat, profile: flat}\n"),
              HasSubstr("bad.yaml:4:30: error: "));
  EXPECT_THAT(errors_of(kWheel + "roads:\n  - {name: r, profile: flat, profile: flat}\n"),
              HasSubstr("'profile' is given twice"));
  EXPECT_THAT(errors_of(kWheel + "tables:\n  - {name: t, points: [[0, 0], [1, 1]], points: [[0, 5], [1, 5]]}\n"),
              HasSubstr("bad.yaml:4:41: error: "));
}

TEST(SceneDataLimits, BeamSizeIsBoundedBeforeItsEigenproblem) {
  // 2 segments x 10000 elements passed the per-segment bound and asked for a dense eigenproblem of
  // 120 006 DOF (hours, ~100 GiB); now an error at the count, at once
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_THAT(errors_of(beam_scene("10000")),
              HasSubstr("bad.yaml:5:17: error: flexible body 'beam' beam: 20000 elements; a flexible body has at most " +
                        std::to_string(limits::kMaxBeamElements)));
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
  EXPECT_THAT(errors_of(beam_scene("[100, 101]")), HasSubstr("201 elements"));
  EXPECT_EQ(errors_of(beam_scene("[100, 100]")), "(no error)");  // at the limit: accepted
}

TEST(SceneDataLimits, TableAndRoadFilesMustBeTextFiles) {
  const fs::path dir = test::scratch_dir("scene_data_limits_tables");
  fs::create_directories(dir / "folder.csv");
  std::string e = errors_of_file(dir, kWheel + "tables:\n  - {name: t, file: folder.csv}\n");
  EXPECT_THAT(e, HasSubstr("scene.yaml:4:21: error: table 't': table file '"));  // the value's column
  EXPECT_THAT(e, HasSubstr("folder.csv' is a folder, not a file"));
  e = errors_of_file(dir, kWheel + "roads:\n  - {name: r, profile_file: folder.csv}\n");
  EXPECT_THAT(e, HasSubstr("scene.yaml:4:29: error: "));
  EXPECT_THAT(e, HasSubstr("is a folder, not a file"));
  // a NUL byte (a binary file named by mistake) at its line and column
  std::ofstream(dir / "binary.csv", std::ios::binary) << std::string("0, 1\n1, 2\n2,\0 3\n", 15);
  e = errors_of_file(dir, kWheel + "tables:\n  - {name: t, file: binary.csv}\n");
  EXPECT_THAT(e, HasSubstr("binary.csv:3:3: error: table 't': a NUL byte: a table file is text"));
  // a last row cut mid-line or holding text: the file's own line, never dropped
  std::ofstream(dir / "cut.csv") << "0, 1\n1, 2\n2,";
  e = errors_of_file(dir, kWheel + "tables:\n  - {name: t, file: cut.csv}\n");
  EXPECT_THAT(e, HasSubstr("cut.csv:3:3: error: table 't': expected a number for y, got an empty field"));
  std::ofstream(dir / "nan.csv") << "0, 1\n1, 2\n2, nan\n";
  e = errors_of_file(dir, kWheel + "roads:\n  - {name: r, profile_file: nan.csv}\n");
  EXPECT_THAT(e, HasSubstr("nan.csv:3:4: error: "));
  EXPECT_THAT(e, HasSubstr("expected a number for y, got 'nan'"));
}

TEST(SceneDataLimits, ModalFileCountsAreBoundedAndIntegersChecked) {
  const fs::path dir = test::scratch_dir("scene_data_limits_modal");
  const auto scene = [](const std::string& file) {
    return "flexible_bodies:\n  - {name: panel, modal_file: " + file + "}\n";
  };
  // "modes 2000000000" made the first mode block allocate 6 N x 2e9 doubles (std::bad_alloc: a crash)
  std::ofstream(dir / "modes.modal") << "gimbal_modal 1\nnodes 1\n0 0 0 0\nmodes 2000000000\nmode 1\n0 1 0 0 0 0 0\n";
  std::string e = errors_of_file(dir, scene("modes.modal"));
  EXPECT_THAT(e, HasSubstr("modes.modal:4:7: error: 'modes' takes at most " + std::to_string(limits::kMaxModalFileModes)));
  std::ofstream(dir / "range.modal") << "gimbal_modal 1\nnodes 99999999999999999999\n";
  e = errors_of_file(dir, scene("range.modal"));
  EXPECT_THAT(e, HasSubstr("range.modal:2:7: error: '99999999999999999999' is out of range"));
  fs::create_directories(dir / "folder.modal");
  e = errors_of_file(dir, scene("folder.modal"));
  EXPECT_THAT(e, HasSubstr("the modal file is a folder, not a file"));
  // matrices only: Gimbal would solve a dense eigenproblem of 6 DOF per node (the error at the
  // stiffness_matrix line, 306, which makes the file one of matrices only)
  std::string big = "gimbal_modal 1\nnodes 300\n";
  for (int k = 0; k < 300; ++k) big += std::to_string(k) + " " + std::to_string(k) + " 0 0\n";
  big += "modes 2\nmass_matrix 1\n0 0 1\nstiffness_matrix 1\n0 0 1\n";
  std::ofstream(dir / "big.modal") << big;
  e = errors_of_file(dir, scene("big.modal"));
  EXPECT_THAT(e, HasSubstr("big.modal:306:1: error: 300 nodes without mode blocks: Gimbal computes the modes of at most " +
                           std::to_string(limits::kMaxComputedModalNodes) + " nodes"));
}

TEST(SceneDataLimits, PluginLibraryNamesMustNameSharedObjects) {
  // a scene must not make Gimbal dlopen (and run the constructors of) an arbitrary file
  const std::string head = kWheel + "forces:\n  - {name: e, type: user, element: hardening_spring, library: ";
  const std::string tail = ", parameters: {}}\n";
  EXPECT_THAT(errors_of(head + "/etc/passwd" + tail),
              HasSubstr("bad.yaml:4:63: error: force 'e': library '/etc/passwd': expected a shared object (a file name "
                        "ending in .so or .so.N)"));
  EXPECT_THAT(errors_of(head + "\"lib\\x01x.so\"" + tail), HasSubstr("library 'lib\\x01x.so': a control character"));
  EXPECT_THAT(errors_of(head + "\"lib\\0x.so\"" + tail), HasSubstr("library 'lib\\x00x.so': a control character"));
  // a shared object's name passes this check and is then looked for as before
  EXPECT_THAT(errors_of(head + "libnot_here.so.1" + tail), HasSubstr("library 'libnot_here.so.1' not found"));
}

}  // namespace
}  // namespace gimbal
