# SPDX-License-Identifier: MIT
# The run loop (snapshots, logs, checkpoint scheduling) is the program's own: solve_app.cpp.
add_executable(ladle-solve main.cpp solve_app.cpp)
target_link_libraries(ladle-solve PRIVATE ladle_integrate ladle_io CLI11::CLI11)
if(LADLE_MPI)
  target_link_libraries(ladle-solve PRIVATE ladle_parallel)
  target_compile_definitions(ladle-solve PRIVATE LADLE_MPI)
endif()
