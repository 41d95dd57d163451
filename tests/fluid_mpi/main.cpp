// The fluid's MPI tests: one binary, run by ctest on 1, 2, 3 and 4 ranks. Every rank runs every
// test; the process fails if any rank's test failed. Only rank 0 prints.
#include <HYPRE_utilities.h>
#include <gtest/gtest.h>
#include <mpi.h>

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  HYPRE_Init();
  ::testing::InitGoogleTest(&argc, argv);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank != 0) {
    auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  int failed = RUN_ALL_TESTS() != 0, any = 0;
  MPI_Allreduce(&failed, &any, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  HYPRE_Finalize();
  MPI_Finalize();
  return any;
}
