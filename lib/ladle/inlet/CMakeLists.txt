target_sources(ladle_core PRIVATE gate_inlet.cpp)
