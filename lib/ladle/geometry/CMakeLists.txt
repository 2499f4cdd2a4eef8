# SPDX-License-Identifier: MIT
# ladle_geometry: mold import, CGAL checks and repairs, 2D slicing and composite-boundary sampling
# (seed paper section 2.3). CGAL and assimp stay PRIVATE: no header under lib/ladle names them.
add_library(ladle_geometry STATIC
  mold_import.cpp
  mold_surface.cpp
  polyline_query.cpp
  boundary_sampling.cpp
  mesher.cpp)
add_library(Ladle::geometry ALIAS ladle_geometry)
target_include_directories(ladle_geometry PUBLIC ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(ladle_geometry PUBLIC ladle_core PRIVATE CGAL::CGAL assimp::assimp)
