// A stand-in for either executable of a coupled job: joins its partner and says whom it found,
// or fails as the executables do (one line, exit 2). check_partner.sh launches it MPMD.
#include <mpi.h>

#include <cstdio>
#include <string>

#include "common/error.hpp"
#include "coupler/partner.hpp"

int main(int argc, char** argv) {
  using namespace urosim::coupler;
  MPI_Init(&argc, &argv);
  const std::string role_text = argc > 1 ? argv[1] : "", hash = argc > 2 ? argv[2] : "";
  const Role role = role_text == "solid" ? Role::kSolid : Role::kFluid;
  int status = 0;
  try {
    const Partner partner(role, hash);
    int rank = 0;
    MPI_Comm_rank(partner.local(), &rank);
    if (rank == 0)
      std::printf("%s: partner on %d rank(s)\n", role_name(role), partner.partner_size());
  } catch (const urosim::InputError& e) {
    std::fprintf(stderr, "%s: error: %s\n", role_name(role), e.what());
    status = 2;
  }
  MPI_Finalize();
  return status;
}
