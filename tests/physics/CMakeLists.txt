ladle_test(physics SOURCES test_physics.cpp)
