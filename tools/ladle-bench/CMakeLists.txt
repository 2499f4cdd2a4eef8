# SPDX-License-Identifier: MIT
# ladle-bench: solver throughput on box dam breaks (scripts/bench). Uses the CAD-free box
# builder of tests/support.
add_executable(ladle-bench main.cpp)
target_include_directories(ladle-bench PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(ladle-bench PRIVATE ladle_integrate)
if(LADLE_MPI)
  target_link_libraries(ladle-bench PRIVATE ladle_parallel)
  target_compile_definitions(ladle-bench PRIVATE LADLE_MPI)
endif()
