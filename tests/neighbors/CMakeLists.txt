ladle_test(neighbors SOURCES test_cell_grid.cpp)
