# SPDX-License-Identifier: MIT
# ladle-mpi-pingpong: MPI latency and bandwidth between two ranks (MPI builds only; scripts/bench-mpi).
if(LADLE_MPI)
  add_executable(ladle-mpi-pingpong main.cpp)
  target_link_libraries(ladle-mpi-pingpong PRIVATE MPI::MPI_CXX ladle_options)
endif()
