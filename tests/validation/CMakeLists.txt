# Scenarios shared by the CI-size tests and the full-resolution ladle-validate.
add_library(ladle_validation STATIC scenarios.cpp)
target_include_directories(ladle_validation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(ladle_validation PUBLIC ladle_integrate ladle_io)
ladle_test(validation SOURCES test_still_water.cpp test_seed_fill.cpp test_inverted_cup.cpp test_impacts.cpp test_fluidity.cpp LIBS ladle_validation ladle_geometry)
add_executable(ladle-validate validate_main.cpp)
target_link_libraries(ladle-validate PRIVATE ladle_validation)
add_executable(ladle-seed-measure seed_measure.cpp)
target_link_libraries(ladle-seed-measure PRIVATE ladle_analysis)
