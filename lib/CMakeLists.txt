# SPDX-License-Identifier: MIT
# ladle_core: everything the solver and post-processor need. It never sees CGAL or assimp.
# ladle_geometry: mold import, repair and particle sampling (CGAL, assimp), used by ladle-mesh.
# ladle_geometry is declared in lib/ladle/geometry/CMakeLists.txt.
# Each module lists its own sources in lib/ladle/<module>/CMakeLists.txt.
add_library(ladle_core STATIC)
add_library(Ladle::core ALIAS ladle_core)
target_include_directories(ladle_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ladle_core
  PUBLIC ladle_options Eigen3::Eigen OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json
  PRIVATE tomlplusplus::tomlplusplus ${VTK_LIBRARIES})

foreach(module core io kernels neighbors particles physics boundary inlet integrate analysis geometry)
  add_subdirectory(ladle/${module})
endforeach()
