# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.22)
project(ladle VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(LADLE_WERROR "Treat warnings as errors" OFF)
option(LADLE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LADLE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(LADLE_BUILD_TOOLS "Build ladle-mesh, ladle-solve and ladle-post" ON)
option(LADLE_FUZZ "Build only the libFuzzer targets of tests/fuzz (clang; scripts/fuzz)" OFF)
option(LADLE_MPI "Build ladle-solve for MPI ranks (Debian's OpenMPI and Zoltan; lib/ladle/parallel)" OFF)

# Every dependency comes from Debian's packages; nothing is downloaded at configure time.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 QUIET CONFIG)
# ladle-post's rendered pictures (lib/ladle/render): VTK's OpenGL renderer under X (Debian's VTK
# has no EGL or OSMesa build), X11 to find a display, libwebp for the animated fill.
set(LADLE_RENDER_VTK_MODULES VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingFreeType
    VTK::RenderingAnnotation VTK::FiltersCore VTK::FiltersGeneral VTK::ImagingGeneral)
find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML IOImage RenderingCore RenderingOpenGL2
             RenderingFreeType RenderingAnnotation FiltersCore FiltersGeneral ImagingGeneral)
# io and analysis link only VTK's data and file modules (VTK_LIBRARIES would be all of the above).
set(LADLE_VTK_IO_LIBRARIES VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::IOImage)
find_package(X11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(WEBP REQUIRED IMPORTED_TARGET libwebpmux libwebp)
pkg_check_modules(WEBPDEMUX REQUIRED IMPORTED_TARGET libwebpdemux)  # the tests decode the animation
set(LADLE_RENDER_LIBRARIES ${LADLE_RENDER_VTK_MODULES} X11::X11 PkgConfig::WEBP)
find_package(CGAL REQUIRED)
find_package(assimp REQUIRED)
if(LADLE_MPI)
  # OpenMPI (libopenmpi-dev) and Zoltan's recursive coordinate bisection (libtrilinos-zoltan-dev,
  # headers in include/trilinos). Zoltan's CMake package names Scotch libraries Debian splits
  # into other packages, so the library is found directly.
  find_package(MPI REQUIRED COMPONENTS CXX)
  find_path(ZOLTAN_INCLUDE_DIR zoltan.h PATH_SUFFIXES trilinos REQUIRED)
  find_library(ZOLTAN_LIBRARY NAMES trilinos_zoltan zoltan REQUIRED)
  add_library(Zoltan::zoltan UNKNOWN IMPORTED)
  set_target_properties(Zoltan::zoltan PROPERTIES IMPORTED_LOCATION "${ZOLTAN_LIBRARY}"
                        INTERFACE_INCLUDE_DIRECTORIES "${ZOLTAN_INCLUDE_DIR}")
  find_program(LADLE_MPIEXEC NAMES mpirun mpiexec REQUIRED)
endif()

# One INTERFACE target carries the language level and the warning policy.
add_library(ladle_options INTERFACE)
target_compile_features(ladle_options INTERFACE cxx_std_20)
# -Wno-restrict: GCC 12 reports false positives inside std::string concatenation (GCC bug 105329).
target_compile_options(ladle_options INTERFACE -Wall -Wextra -Wpedantic $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
if(LADLE_WERROR)
  target_compile_options(ladle_options INTERFACE -Werror)
endif()
if(LADLE_SANITIZE)
  # GCC 12 reports -Wmaybe-uninitialized false positives inside std::regex and std::function
  # once the sanitizers change its inlining; the Release build keeps the warning.
  target_compile_options(ladle_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
    $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  target_link_options(ladle_options INTERFACE -fsanitize=address,undefined)
endif()

if(LADLE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "LADLE_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_subdirectory(tests/fuzz)
  return()
endif()

add_subdirectory(lib)
if(LADLE_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(LADLE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
