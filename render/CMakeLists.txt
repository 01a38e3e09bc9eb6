# render/: run directory -> frames, videos, strips, plots, image diffs (docs/render.md).
find_package(Threads REQUIRED)
# Reads only the run directory: links gimbal_common (errors, Euler parameters, the run format), never the dynamics.
add_library(gimbal_render STATIC
  run_reader.cc
  csv_table.cc
  road_reader.cc
  primitives.cc
  mesh_loader.cc
  camera.cc
  draw_list.cc
  draw_elements.cc
  draw_roads.cc
  ground.cc
  overlay.cc
  gl_context.cc
  gl_renderer.cc
  gl_shaders.cc
  gl_frame_slots.cc
  image.cc
  png_writer.cc
  png_reader.cc
  view.cc
  frames.cc
  progress.cc
  video.cc
  strip.cc
  plot.cc
  diff.cc
  cli/render_commands.cc
)
target_link_libraries(gimbal_render PUBLIC gimbal_common CLI11::CLI11
                      PRIVATE nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS} assimp::assimp glm::glm Threads::Threads PkgConfig::LIBDEFLATE)
target_include_directories(gimbal_render PUBLIC ${PROJECT_SOURCE_DIR} SYSTEM PRIVATE ${STB_INCLUDE_DIR})
gimbal_set_warnings(gimbal_render)
