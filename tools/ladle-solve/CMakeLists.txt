add_executable(ladle-solve main.cpp)
target_link_libraries(ladle-solve PRIVATE ladle_core CLI11::CLI11)
