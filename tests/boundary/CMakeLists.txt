ladle_test(boundary SOURCES test_ghost_update.cpp test_wall_guard.cpp)
