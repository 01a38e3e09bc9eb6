# Benchmarks (not tests): see bench/README.md and bench/results.md.

# --- render benchmark (bench/render/, results in bench/render/results.md) ---
if(TARGET gimbal_render)  # render section
  add_executable(gimbal_render_bench render/render_bench.cc)
  target_link_libraries(gimbal_render_bench PRIVATE gimbal_render glm::glm PkgConfig::OSMESA)
  gimbal_set_warnings(gimbal_render_bench)
endif()
