target_sources(ladle_core PRIVATE units.cpp atomic_file.cpp progress.cpp)
