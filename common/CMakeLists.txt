# common/: what both stages share, and nothing else: the error kinds of the CLI contract,
# diagnostics with file:line:col, the Eigen aliases and Euler-parameter kinematics, and the run
# directory's format (format tags, column names, view presets) and the render settings of a scene
# (one definition for the scene reader and the renderer), and mesh files (what a mesh needs, and
# loading it through assimp: the scene reader checks meshes, the renderer draws them). solver/ and render/ include it;
# it includes neither.
add_library(gimbal_common STATIC
  diagnostics.cc
  interrupt.cc
  math/euler_params.cc
  mesh_file.cc
  render_settings.cc
  run_format.cc
)
if(GIMBAL_SANITIZE)  # the sanitizers' options and leak suppressions (cmake/GimbalSanitize.cmake)
  target_sources(gimbal_common PRIVATE ${PROJECT_BINARY_DIR}/generated/sanitizer_defaults.cc)
endif()
target_include_directories(gimbal_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(gimbal_common PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE assimp::assimp)
gimbal_set_warnings(gimbal_common)
