target_sources(ladle_core PRIVATE particle_store.cpp)
