#include "coupler/partner.hpp"

#include <algorithm>
#include <array>
#include <set>
#include <vector>

#include "common/error.hpp"

namespace urosim::coupler {

namespace {
constexpr int kTag = 5301;
constexpr std::size_t kHashChars = 64;
}  // namespace

const char* role_name(Role role) {
  return role == Role::kFluid ? "fluid" : "solid";
}

Partner::Comm::~Comm() {
  if (comm != MPI_COMM_NULL) MPI_Comm_free(&comm);
}

Partner::Partner(Role role, const std::string& scene_hash, MPI_Comm world) : role_(role) {
  UROSIM_CHECK(scene_hash.size() < kHashChars, "coupler: a scene hash of ", scene_hash.size(),
               " characters (at most ", kHashChars - 1, ")");
  // mpirun's MPMD launch numbers its programs (MPI_APPNUM); srun --multi-prog need not, and
  // there each rank's role tells the programs apart (two of one role then look like one).
  int* attribute = nullptr;
  int present = 0;
  MPI_Comm_get_attr(MPI_COMM_WORLD, MPI_APPNUM, &attribute, &present);
  const int mine_pair[2] = {present ? *attribute : 0, role == Role::kFluid ? 0 : 1};
  int rank = 0, size = 0;
  MPI_Comm_rank(world, &rank);
  MPI_Comm_size(world, &size);
  std::vector<int> pairs(2 * static_cast<std::size_t>(size));
  MPI_Allgather(mine_pair, 2, MPI_INT, pairs.data(), 2, MPI_INT, world);
  std::vector<int> apps(static_cast<std::size_t>(size)), roles(apps.size());
  for (std::size_t r = 0; r < apps.size(); ++r) {
    apps[r] = pairs[2 * r];
    roles[r] = pairs[2 * r + 1];
  }
  if (std::set<int>(apps.begin(), apps.end()).size() < 2) apps = roles;
  const int app = apps[static_cast<std::size_t>(rank)];
  const std::set<int> programs(apps.begin(), apps.end());
  UROSIM_CHECK(programs.size() == 2, "coupler: the ", role_name(role), " was launched in a job of ",
               programs.size(), " program(s); a coupled scene runs as one MPMD job of two: ",
               "mpirun -np NF fluid SCENE : -np 1 solid SCENE (./run builds the line)");
  MPI_Comm_split(world, app, rank, &local_.comm);
  const int remote_leader = static_cast<int>(
      std::find_if(apps.begin(), apps.end(), [&](int a) { return a != app; }) - apps.begin());
  MPI_Intercomm_create(local_.comm, 0, world, remote_leader, kTag, &inter_.comm);

  // Leaders swap role and hash, and tell their own ranks, so every rank decides alike.
  std::array<char, kHashChars + 1> mine{}, theirs{};
  mine[0] = role == Role::kFluid ? 'F' : 'S';
  std::copy(scene_hash.begin(), scene_hash.end(), mine.begin() + 1);
  int local_rank = 0;
  MPI_Comm_rank(local_.comm, &local_rank);
  if (local_rank == 0)
    MPI_Sendrecv(mine.data(), static_cast<int>(mine.size()), MPI_CHAR, 0, kTag, theirs.data(),
                 static_cast<int>(theirs.size()), MPI_CHAR, 0, kTag, inter_.comm,
                 MPI_STATUS_IGNORE);
  MPI_Bcast(theirs.data(), static_cast<int>(theirs.size()), MPI_CHAR, 0, local_.comm);
  UROSIM_CHECK(theirs[0] != mine[0], "coupler: both programs of the job run the ", role_name(role),
               "; launch one fluid and one solid");
  const std::string partner_hash(theirs.data() + 1);
  const bool fluid = role == Role::kFluid;
  UROSIM_CHECK(partner_hash == scene_hash, "coupler: the fluid read scene ",
               fluid ? scene_hash : partner_hash, ", the solid scene ",
               fluid ? partner_hash : scene_hash,
               ": both must run the same scene file with the same --set overrides");
}

int Partner::broadcast_root() const {
  int rank = 0;
  MPI_Comm_rank(local_.comm, &rank);
  return rank == 0 ? MPI_ROOT : MPI_PROC_NULL;
}

int Partner::partner_size() const {
  int n = 0;
  MPI_Comm_remote_size(inter_.comm, &n);
  return n;
}

}  // namespace urosim::coupler
