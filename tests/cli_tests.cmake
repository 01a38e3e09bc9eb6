# The real `gimbal` program end to end (tests/unit/cli/): hostile inputs and outputs, signals,
# determinism. Each test starts the program built in this tree.
set(GIMBAL_CLI_TEST_LIBS gimbal_render nlohmann_json::nlohmann_json)
foreach(t outputs signals hostile_input determinism)
  gimbal_add_test(cli_${t}_test SOURCES unit/cli/${t}_test.cc LIBS ${GIMBAL_CLI_TEST_LIBS} LABELS unit TIMEOUT 300)
  add_dependencies(cli_${t}_test gimbal)
endforeach()
