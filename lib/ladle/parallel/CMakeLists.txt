# SPDX-License-Identifier: MIT
# parallel: ladle-solve on MPI ranks (-DLADLE_MPI=ON). OpenMPI and Zoltan stay private: no
# header under lib/ladle names them.
ladle_module(parallel SOURCES mpi_exchange.cpp DEPS core io domain integrate
  PRIVATE_LIBS MPI::MPI_CXX Zoltan::zoltan)
