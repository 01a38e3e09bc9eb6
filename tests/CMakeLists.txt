# Three tiers, told apart by folder and CTest label: unit, validation, golden.
add_library(gimbal_test_support INTERFACE)
target_include_directories(gimbal_test_support INTERFACE ${PROJECT_SOURCE_DIR})
target_compile_definitions(gimbal_test_support INTERFACE
  GIMBAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GIMBAL_BINARY_DIR="${PROJECT_BINARY_DIR}")

include(solver_tests.cmake)       # tests/unit/solver/*, dynamics
include(spec_tests.cmake)         # scene reader, expressions, model.json
include(models_tests.cmake)       # solver/models: tables, atmosphere, roads, tires, friction, aero
include(validation_tests.cmake)   # tests/validation/*
include(forces_tests.cmake)       # solver/forces in scenes: tests/validation/forces/*
include(flex_tests.cmake)         # solver/flex: tests/unit/solver/flex, tests/validation/flex
include(user_tests.cmake)         # solver/user: C++ user elements, in-process and from libraries
include(sweep_tests.cmake)        # tests/unit/sweep/*, tests/validation/sweep/*, Slurm
if(GIMBAL_BUILD_RENDER)
  include(render_tests.cmake)     # tests/unit/render/*, tests/golden/*
  include(cli_tests.cmake)        # tests/unit/cli/*: the gimbal program end to end
endif()

# The docs in line with the code: method.md sections cited, docs/cli.md, no outside references.
add_test(NAME Docs.InLineWithTheCode COMMAND bash ${PROJECT_SOURCE_DIR}/tests/docs/check_docs.sh
         ${PROJECT_SOURCE_DIR} $<TARGET_FILE:gimbal>)
set_tests_properties(Docs.InLineWithTheCode PROPERTIES LABELS unit TIMEOUT 60)
