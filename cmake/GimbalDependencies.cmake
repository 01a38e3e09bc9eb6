# Every third-party dependency is found here, from Debian 12 packages (scripts/install-deps.sh).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 QUIET)
if(NOT CLI11_FOUND)
  find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)
  add_library(CLI11::CLI11 INTERFACE IMPORTED)
  target_include_directories(CLI11::CLI11 INTERFACE ${CLI11_INCLUDE_DIR})
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(MUPARSER REQUIRED IMPORTED_TARGET muparser)

# SuiteSparse 5.12 ships no CMake config on Debian: KLU (+ AMD, COLAMD, BTF) by hand.
find_path(SUITESPARSE_INCLUDE_DIR klu.h PATH_SUFFIXES suitesparse REQUIRED)
foreach(lib klu amd colamd btf suitesparseconfig)
  find_library(SUITESPARSE_${lib}_LIBRARY ${lib} REQUIRED)
  list(APPEND SUITESPARSE_LIBRARIES ${SUITESPARSE_${lib}_LIBRARY})
endforeach()
add_library(gimbal_suitesparse INTERFACE)
target_include_directories(gimbal_suitesparse SYSTEM INTERFACE ${SUITESPARSE_INCLUDE_DIR})
target_link_libraries(gimbal_suitesparse INTERFACE ${SUITESPARSE_LIBRARIES})

# SUNDIALS 6.4: CVODE (Adams and BDF) on serial vectors with the dense direct solver.
find_path(SUNDIALS_INCLUDE_DIR cvode/cvode.h REQUIRED)
foreach(lib sundials_cvode sundials_nvecserial sundials_sunmatrixdense sundials_sunlinsoldense
            sundials_sunnonlinsolfixedpoint sundials_sunnonlinsolnewton)
  find_library(SUNDIALS_${lib}_LIBRARY ${lib} REQUIRED)
  list(APPEND SUNDIALS_LIBRARIES ${SUNDIALS_${lib}_LIBRARY})
endforeach()
add_library(gimbal_sundials INTERFACE)
target_include_directories(gimbal_sundials SYSTEM INTERFACE ${SUNDIALS_INCLUDE_DIR})
target_link_libraries(gimbal_sundials INTERFACE ${SUNDIALS_LIBRARIES})

# Mesh files (common/mesh_file.cc): the scene reader checks them, the renderer draws them.
find_package(assimp REQUIRED)

if(GIMBAL_BUILD_RENDER)
  # OpenGL through a context backend chosen at run time (render/gl_context.h): libOSMesa and libEGL
  # are opened with dlopen, so only the headers are needed here (libegl-dev, libgl-dev).
  find_path(EGL_INCLUDE_DIR EGL/egl.h REQUIRED)
  find_path(GL_COREARB_INCLUDE_DIR GL/glcorearb.h REQUIRED)
  find_package(glm REQUIRED)
  find_path(STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb REQUIRED)
  # PNG deflate: libdeflate is ~3x faster than zlib at level 1 (bench/render/results.md).
  pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
endif()
