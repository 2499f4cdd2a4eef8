ladle_test(io SOURCES test_case_config.cpp test_case_keys.cpp test_point_cloud.cpp)
