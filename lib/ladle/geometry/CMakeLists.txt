# SPDX-License-Identifier: MIT
# geometry: mold import, CGAL checks and repairs, 2D slicing and composite-boundary sampling
# (seed paper section 2.3). CGAL and assimp stay PRIVATE: no header under lib/ladle names them.
ladle_module(geometry
  SOURCES mold_import.cpp mold_surface.cpp polyline_query.cpp boundary_sampling.cpp mesher.cpp
  DEPS core io particles PRIVATE_LIBS CGAL::CGAL assimp::assimp)
