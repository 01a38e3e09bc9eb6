cmake_minimum_required(VERSION 3.20)
project(gimbal VERSION 0.1.0 LANGUAGES CXX C)

# Gimbal: dynamics of large mechanical systems (Nikravesh/DADS method) and a headless renderer.
# Two stages meet only at the run directory (docs/run_directory.md): solver/ writes it, render/ reads it.

option(GIMBAL_BUILD_RENDER "Build the OSMesa render stage" ON)
option(GIMBAL_BUILD_TESTS "Build the GoogleTest suites" ON)
option(GIMBAL_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(GIMBAL_WERROR "Treat warnings as errors" OFF)
# GIMBAL_SANITIZE (ASan + UBSan) and GIMBAL_FUZZ (libFuzzer harnesses, clang): cmake/GimbalSanitize.cmake

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(GimbalWarnings)
include(GimbalSanitize)
include(GimbalDependencies)

add_subdirectory(common)
add_subdirectory(solver)
add_subdirectory(sweep)
if(GIMBAL_BUILD_RENDER)
  add_subdirectory(render)
endif()
add_subdirectory(cli)
add_subdirectory(examples/user_elements)  # the example library of C++ user elements

if(GIMBAL_BUILD_TESTS)
  enable_testing()
  include(GimbalTest)
  add_subdirectory(tests)
endif()
if(GIMBAL_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(GIMBAL_FUZZ)
  add_subdirectory(fuzz)
endif()
