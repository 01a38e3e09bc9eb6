# libFuzzer harnesses (scripts/fuzz.sh NAME SECONDS; docs/testing.md, "Fuzzing"). Built with clang
# and -DGIMBAL_FUZZ=ON, which also turns on GIMBAL_SANITIZE and instruments every library for
# coverage (-fsanitize=fuzzer-no-link); each harness links libFuzzer's main.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "GIMBAL_FUZZ needs clang (libFuzzer): configure with CC=clang CXX=clang++")
endif()
foreach(h scene run_reader mesh)
  add_executable(fuzz_${h} ${h}_fuzzer.cc)
  target_link_options(fuzz_${h} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${h} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endforeach()
target_link_libraries(fuzz_scene PRIVATE gimbal_solver_cli)
target_link_libraries(fuzz_run_reader PRIVATE gimbal_render)
target_link_libraries(fuzz_mesh PRIVATE gimbal_render)
