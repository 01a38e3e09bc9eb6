# Render stage tests (docs/render.md): unit tests of the pure parts, GL tests that need no
# baseline, golden images, and the encode test. Each test binary reuses one GL context.
set(GIMBAL_RENDER_TEST_LIBS gimbal_render nlohmann_json::nlohmann_json glm::glm)

gimbal_add_test(render_golden_test SOURCES golden/golden_test.cc LIBS ${GIMBAL_RENDER_TEST_LIBS}
                LABELS golden TIMEOUT 120)
# The same baselines through the EGL backend (surfaceless Mesa, llvmpipe): OSMesa is gone from
# Mesa 25.1, and the pixels must not depend on the backend.
add_test(NAME render_golden_test_egl COMMAND render_golden_test)
set_tests_properties(render_golden_test_egl PROPERTIES ENVIRONMENT GIMBAL_GL=egl LABELS golden TIMEOUT 120
                     WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# The render subcommands alone, for CLI tests (the full `gimbal` also needs the solver).
add_executable(gimbal_render_cli unit/render/cli_driver.cc)
target_link_libraries(gimbal_render_cli PRIVATE gimbal_render)
set_target_properties(gimbal_render_cli PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
gimbal_set_warnings(gimbal_render_cli)

gimbal_add_test(render_run_reader_test SOURCES unit/render/run_reader_test.cc LIBS ${GIMBAL_RENDER_TEST_LIBS} LABELS unit TIMEOUT 60)
gimbal_add_test(render_camera_test SOURCES unit/render/camera_test.cc LIBS ${GIMBAL_RENDER_TEST_LIBS} LABELS unit TIMEOUT 60)
gimbal_add_test(render_primitives_test SOURCES unit/render/primitives_test.cc LIBS ${GIMBAL_RENDER_TEST_LIBS} LABELS unit TIMEOUT 60)
gimbal_add_test(render_flexible_draw_test SOURCES unit/render/flexible_draw_test.cc LIBS ${GIMBAL_RENDER_TEST_LIBS} LABELS unit TIMEOUT 60)
gimbal_add_test(render_image_test SOURCES unit/render/image_test.cc LIBS ${GIMBAL_RENDER_TEST_LIBS} LABELS unit TIMEOUT 60)
gimbal_add_test(render_gl_test SOURCES unit/render/gl_render_test.cc LIBS ${GIMBAL_RENDER_TEST_LIBS} LABELS unit TIMEOUT 120)
gimbal_add_test(render_cli_test SOURCES unit/render/cli_test.cc LIBS ${GIMBAL_RENDER_TEST_LIBS} LABELS unit TIMEOUT 120)
add_dependencies(render_cli_test gimbal_render_cli)
gimbal_add_test(render_encode_test SOURCES unit/render/encode_test.cc LIBS ${GIMBAL_RENDER_TEST_LIBS} LABELS unit TIMEOUT 120)

# The contract between the stages: scenes simulated by the solver, read back by the renderer.
gimbal_add_test(run_contract_test SOURCES unit/contract/run_contract_test.cc
                LIBS gimbal_solver_cli gimbal_render ${GIMBAL_RENDER_TEST_LIBS} LABELS unit TIMEOUT 300)
gimbal_add_test(render_settings_test SOURCES unit/render/settings_test.cc LIBS ${GIMBAL_RENDER_TEST_LIBS} LABELS unit TIMEOUT 120)
gimbal_add_test(render_plot_test SOURCES unit/render/plot_test.cc LIBS ${GIMBAL_RENDER_TEST_LIBS} LABELS unit TIMEOUT 120)
gimbal_add_test(mesh_packaging_test SOURCES unit/contract/mesh_packaging_test.cc
                LIBS gimbal_solver_cli gimbal_render ${GIMBAL_RENDER_TEST_LIBS} LABELS unit TIMEOUT 120)
gimbal_add_test(framing_test SOURCES unit/contract/framing_test.cc
                LIBS gimbal_solver_cli gimbal_render ${GIMBAL_RENDER_TEST_LIBS} LABELS unit TIMEOUT 300)
gimbal_add_test(parameter_diff_test SOURCES unit/contract/parameter_diff_test.cc
                LIBS gimbal_solver_cli gimbal_render ${GIMBAL_RENDER_TEST_LIBS} LABELS unit TIMEOUT 300)
gimbal_add_test(render_gl_teardown_test SOURCES unit/render/gl_teardown_test.cc LIBS ${GIMBAL_RENDER_TEST_LIBS} LABELS unit TIMEOUT 300)
