#pragma once
/// The coupled run's start-up (ARCHITECTURE.md, protocol 1): one MPMD job of two programs. Each
/// splits MPI_COMM_WORLD by MPI_APPNUM into its own ranks, joins the other's through one
/// inter-communicator (leader to leader), and checks with it that the two take the two roles
/// and read the same scene (its hash after --set overrides).
#include <mpi.h>

#include <string>

namespace urosim::coupler {

enum class Role { kFluid, kSolid };
const char* role_name(Role role);

class Partner {
 public:
  /// Collective over `world`. @throws InputError, on every rank of both programs alike (no side
  /// waits on a partner that stopped), when the job is not two programs, both take one role, or
  /// their scene hashes differ.
  Partner(Role role, const std::string& scene_hash, MPI_Comm world = MPI_COMM_WORLD);

  MPI_Comm local() const { return local_.comm; }  ///< this program's ranks
  MPI_Comm inter() const { return inter_.comm; }  ///< to the partner's ranks
  int partner_size() const;
  /// The root argument of a broadcast from this program's leader over inter(): MPI_ROOT on the
  /// leader, MPI_PROC_NULL on the other ranks of its program.
  int broadcast_root() const;
  Role role() const { return role_; }

 private:
  struct Comm {  // freed with the Partner, or when its constructor throws
    MPI_Comm comm = MPI_COMM_NULL;
    Comm() = default;
    Comm(const Comm&) = delete;
    Comm& operator=(const Comm&) = delete;
    ~Comm();
  };
  Role role_;
  Comm local_, inter_;
};

}  // namespace urosim::coupler
