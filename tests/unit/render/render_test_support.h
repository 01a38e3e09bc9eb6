#pragma once
// Helpers of the render tests: one GL renderer per test process, rendering a frame of a stored
// case (tests/golden/cases/<case>/), and the golden-image check with its failure images.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <vector>

#include <nlohmann/json.hpp>
#include <filesystem>
#include <memory>
#include <string>

#include "render/draw_list.h"
#include "render/gl_renderer.h"
#include "render/image.h"
#include "render/run_reader.h"
#include "render/view.h"
#include "tests/support/paths.h"

namespace gimbal::render::test {

inline std::filesystem::path case_dir(const std::string& name) {
  return gimbal::test::source_dir() / "tests" / "golden" / "cases" / name;
}

inline GlRenderer& renderer() {
  static std::unique_ptr<GlRenderer> gl = [] {
    setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);
    return std::make_unique<GlRenderer>();
  }();
  return *gl;
}

struct CaseRender {
  std::string view;               // "" = the case's default
  int width = 0, height = 0;      // 0 = the case's render.size
  SceneOptions scene;
  FrameStyle style;
};

// Renders one frame of a run (read from disk) with the options. With `as_render`, the run's own
// picture settings apply as in `gimbal render` (render/frames.cc): render.wireframe (or the
// test's), shadows (render.shadows, "auto" by triangle count), ground and background.
inline Image render_run(const RunData& run, int frame, CaseRender opt, bool as_render = false) {
  MeshLibrary meshes;
  if (!opt.scene.show_forces) opt.scene.show_forces = run.render.show_forces;
  if (!opt.scene.show_joints) opt.scene.show_joints = run.render.show_joints;
  const SceneBuilder scene(run, meshes, opt.scene);
  if (as_render) {
    opt.style.wireframe = opt.style.wireframe || run.render.wireframe;
    opt.style.shadows = shadows_for(scene);
    opt.style.ground = run.render.ground;
    opt.style.background = run.render.background;
  }
  FrameRenderer fr(renderer(), scene);
  std::string view = opt.view;
  if (view.empty())
    for (const auto& v : run.render.views) view += (view.empty() ? "" : "+") + v;
  if (view.empty()) view = "iso";
  Image out;
  fr.render(frame, split_view(view), opt.width ? opt.width : run.render.width,
            opt.height ? opt.height : run.render.height, opt.style, out);
  return out;
}

// A stored case (tests/golden/cases/<name>) drawn as `gimbal render` draws it (render_run, as_render).
inline Image render_case(const std::string& name, int frame, CaseRender opt = {}) {
  const RunData run = read_run(case_dir(name));
  opt.scene.magnify = opt.scene.magnify == 1 ? run.render.magnify : opt.scene.magnify;
  return render_run(run, frame, opt, /*as_render=*/true);
}

// Compares with tests/golden/data/<name>.png. On failure writes actual, expected and diff images
// under the build tree and names them. GIMBAL_UPDATE_GOLDEN=1 rewrites the baseline instead.
inline void expect_golden(const std::string& name, const Image& actual, const DiffOptions& tol = {}) {
  namespace fs = std::filesystem;
  const fs::path expected_file = gimbal::test::source_dir() / "tests" / "golden" / "data" / (name + ".png");
  const fs::path out = gimbal::test::binary_dir() / "golden_output" / name;
  const char* update = std::getenv("GIMBAL_UPDATE_GOLDEN");
  if (update && std::string(update) == "1") {
    fs::create_directories(expected_file.parent_path());
    write_png(expected_file, actual);
    std::printf("updated baseline %s\n", expected_file.c_str());
    return;
  }
  fs::create_directories(out);
  if (!fs::exists(expected_file)) {
    write_png(out / "actual.png", actual);
    ADD_FAILURE() << "no baseline " << expected_file << "; the image is " << (out / "actual.png")
                  << " (GIMBAL_UPDATE_GOLDEN=1 writes the baselines)";
    return;
  }
  const Image expected = read_png(expected_file);
  Image diff;
  const DiffResult r = compare_images(actual, expected, tol, &diff);
  std::printf("golden %s: %s\n", name.c_str(), r.summary().c_str());
  if (!r.pass) {
    write_png(out / "actual.png", actual);
    write_png(out / "expected.png", expected);
    if (r.same_size) write_png(out / "diff.png", diff);
    ADD_FAILURE() << "image " << name << " differs from its baseline: " << r.summary() << " (limits: channel tolerance "
                  << tol.pixel_tolerance << ", " << 100 * tol.max_fraction << "% of pixels, rms " << tol.max_rms
                  << ")\n  actual:   " << (out / "actual.png") << "\n  expected: " << (out / "expected.png")
                  << "\n  diff:     " << (out / "diff.png");
  }
}

// A minimal model.json with one body per entry of `bodies` ({name, visual: [...]}), up = +z.
inline nlohmann::json tiny_model(const std::string& name, nlohmann::json bodies, nlohmann::json render) {
  nlohmann::json m = {{"format", "gimbal-model/1"}, {"name", name}, {"up", {0, 0, 1}},
                      {"simulation", {{"frame_rate", 30}}}, {"bodies", bodies}, {"joints", nlohmann::json::array()},
                      {"forces", nlohmann::json::array()}, {"render", render}};
  return m;
}

// Writes model.json and trajectory.csv (header `columns`, one line per row) into a fresh folder.
inline std::filesystem::path write_run_dir(const std::string& test_name, const nlohmann::json& model,
                                           const std::vector<std::string>& columns,
                                           const std::vector<std::vector<double>>& rows) {
  const auto dir = gimbal::test::scratch_dir(test_name);
  std::ofstream(dir / "model.json") << model.dump(1);
  std::ofstream csv(dir / "trajectory.csv");
  for (size_t i = 0; i < columns.size(); ++i) csv << (i ? "," : "") << columns[i];
  csv << "\n";
  char buf[64];
  for (const auto& r : rows) {
    for (size_t i = 0; i < r.size(); ++i) {
      std::snprintf(buf, sizeof buf, "%.17g", r[i]);
      csv << (i ? "," : "") << buf;
    }
    csv << "\n";
  }
  return dir;
}

// The 7 trajectory columns of a body.
inline std::vector<std::string> body_columns(const std::string& b) {
  return {b + ".x", b + ".y", b + ".z", b + ".e0", b + ".e1", b + ".e2", b + ".e3"};
}

// One red 0.5 m box body named "box" (the model.json body entry), and its trajectory header.
inline nlohmann::json red_box() {
  return {{"name", "box"},
          {"visual", {{{"shape", "box"}, {"size", {0.5, 0.5, 0.5}}, {"color", {0.9, 0.1, 0.1, 1.0}}}}}};
}
inline std::vector<std::string> box_columns() {
  std::vector<std::string> c = {"t"};
  for (const auto& s : body_columns("box")) c.push_back(s);
  return c;
}

}  // namespace gimbal::render::test
