# GIMBAL_SANITIZE: every target (libraries, tests, tools) built with AddressSanitizer (with
# LeakSanitizer) and UndefinedBehaviorSanitizer, halting on the first report. GCC's
# -fsanitize=undefined leaves out float-cast-overflow (a double too large for the int it is cast to,
# e.g. a frame count from frame_rate: 1e300): it is added. cmake/lsan.supp says which leaks are
# not Gimbal's and why.
option(GIMBAL_SANITIZE "Build with ASan + UBSan (-fno-omit-frame-pointer, halt on error)" OFF)
option(GIMBAL_FUZZ "Build the libFuzzer harnesses of fuzz/ (clang; implies GIMBAL_SANITIZE)" OFF)
if(GIMBAL_FUZZ)
  set(GIMBAL_SANITIZE ON)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

if(GIMBAL_SANITIZE)
  # -O1 whatever the build type (compiles in about half the time of -O2 with the sanitizers, and
  # runs the tests fast enough), line tables for the reports' stacks, and assertions on: Eigen's
  # index checks are a bounds checker of their own.
  set(GIMBAL_SANITIZE_FLAGS -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all
                            -fno-omit-frame-pointer -O1 -g1 -UNDEBUG)
  add_compile_options(${GIMBAL_SANITIZE_FLAGS})
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
endif()

# The runtime options (halt, stacks) and cmake/lsan.supp are compiled into gimbal_common
# (common/CMakeLists.txt) as the sanitizers' default-option hooks, so every sanitized program, also
# the gimbal program a CLI test starts, runs with them whatever its environment. The linker is
# told to take that object from the library (--undefined).
if(GIMBAL_SANITIZE)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cmake/lsan.supp
               ${PROJECT_SOURCE_DIR}/cmake/sanitizer_defaults.cc.in)
  file(READ ${PROJECT_SOURCE_DIR}/cmake/lsan.supp GIMBAL_LSAN_SUPPRESSIONS)
  configure_file(${PROJECT_SOURCE_DIR}/cmake/sanitizer_defaults.cc.in
                 ${PROJECT_BINARY_DIR}/generated/sanitizer_defaults.cc @ONLY)
  add_link_options(-Wl,--undefined=__lsan_default_suppressions)
endif()
