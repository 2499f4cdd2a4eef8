target_sources(ladle_core PRIVATE cell_grid.cpp)
