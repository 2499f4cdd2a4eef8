// SPDX-License-Identifier: MIT
// ladle-mpi-pingpong: this machine's MPI latency and bandwidth between ranks 0 and 1, in the
// manner of the OSU micro-benchmarks' osu_latency (half the round trip of a blocking
// send/receive pair, averaged over many), for message sizes from 8 B to 8 MB. The figures
// feed the weak-scaling model of docs/performance.md (scripts/bench-mpi).
//
//   mpirun -n 2 ladle-mpi-pingpong
#include <mpi.h>

#include <cstdio>
#include <vector>

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  if (ranks != 2) {
    if (rank == 0) std::fprintf(stderr, "ladle-mpi-pingpong: needs exactly 2 ranks (mpirun -n 2)\n");
    MPI_Finalize();
    return 2;
  }
  if (rank == 0) std::printf("bytes,one_way_latency_us,bandwidth_MB_s\n");
  for (size_t bytes = 8; bytes <= (size_t(8) << 20); bytes *= 4) {
    std::vector<char> buffer(bytes, 1);
    const int repeats = bytes < 65536 ? 2000 : 50;
    const int warmup = repeats / 10;
    double t0 = 0;
    for (int k = 0; k < repeats + warmup; ++k) {
      if (k == warmup) {
        MPI_Barrier(MPI_COMM_WORLD);
        t0 = MPI_Wtime();
      }
      if (rank == 0) {
        MPI_Send(buffer.data(), int(bytes), MPI_CHAR, 1, 0, MPI_COMM_WORLD);
        MPI_Recv(buffer.data(), int(bytes), MPI_CHAR, 1, 0, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      } else {
        MPI_Recv(buffer.data(), int(bytes), MPI_CHAR, 0, 0, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        MPI_Send(buffer.data(), int(bytes), MPI_CHAR, 0, 0, MPI_COMM_WORLD);
      }
    }
    const double one_way = (MPI_Wtime() - t0) / (2.0 * repeats);
    if (rank == 0) std::printf("%zu,%.3f,%.1f\n", bytes, one_way * 1e6, double(bytes) / one_way / 1e6);
  }
  MPI_Finalize();
  return 0;
}
