target_sources(ladle_core PRIVATE simulation.cpp run_output.cpp)
