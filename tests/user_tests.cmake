# C++ user elements (solver/user, docs/user_elements.md): the in-process registry, and libraries
# loaded from scenes (the example library, and libraries that fail in each way a test pins).
gimbal_add_test(user_elements_test SOURCES unit/solver/user/user_elements_test.cc LIBS gimbal_solver LABELS unit)

foreach(lib no_entry_point other_version faulty_elements bad_declarations)
  add_library(gimbal_test_${lib} MODULE unit/solver/user/plugins/${lib}.cc)
  target_include_directories(gimbal_test_${lib} PRIVATE ${PROJECT_SOURCE_DIR})
  set_target_properties(gimbal_test_${lib} PROPERTIES CXX_VISIBILITY_PRESET hidden)
  gimbal_set_warnings(gimbal_test_${lib})
endforeach()
# The example library's source is compiled into plugin_test too: the same element registered in
# process, against which the loaded library's trajectory is compared.
gimbal_add_test(plugin_test SOURCES unit/solver/user/plugin_test.cc ../examples/user_elements/example_elements.cc
                LIBS gimbal_solver_cli LABELS unit)
add_dependencies(plugin_test gimbal_example_elements gimbal_test_no_entry_point gimbal_test_other_version
                 gimbal_test_faulty_elements gimbal_test_bad_declarations)
target_compile_definitions(plugin_test PRIVATE
  GIMBAL_EXAMPLE_ELEMENTS="$<TARGET_FILE:gimbal_example_elements>"
  GIMBAL_TEST_NO_ENTRY_POINT="$<TARGET_FILE:gimbal_test_no_entry_point>"
  GIMBAL_TEST_OTHER_VERSION="$<TARGET_FILE:gimbal_test_other_version>"
  GIMBAL_TEST_FAULTY_ELEMENTS="$<TARGET_FILE:gimbal_test_faulty_elements>"
  GIMBAL_TEST_BAD_DECLARATIONS="$<TARGET_FILE:gimbal_test_bad_declarations>")
