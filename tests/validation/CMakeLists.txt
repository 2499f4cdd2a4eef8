ladle_test(validation SOURCES test_still_water.cpp)
target_include_directories(test_validation PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
