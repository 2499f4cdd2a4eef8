# ladle_geometry: add_library(ladle_geometry STATIC ...) linking ladle_core, CGAL::CGAL, assimp::assimp
