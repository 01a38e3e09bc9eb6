# render/: run directory -> frames, videos, strips, plots, image diffs. Owned by the render work.
add_library(gimbal_render STATIC cli/render_commands.cc)
target_link_libraries(gimbal_render PUBLIC gimbal_core CLI11::CLI11)
gimbal_set_warnings(gimbal_render)
