target_sources(ladle_core PRIVATE case_config.cpp point_cloud.cpp state_file.cpp)
