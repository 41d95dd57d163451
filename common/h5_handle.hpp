#pragma once
/// RAII ownership of one HDF5 id (file, group, dataset, dataspace, property list, attribute,
/// type), shared by the writers of common/ and fluid/ so that no id outlives its scope; and the
/// two property lists of the fluid's parallel files, so that how they reach MPI-IO is decided
/// in one place.
#include <hdf5.h>

#include <string>
#include <utility>

#include "common/error.hpp"

namespace urosim {

/// Owns one HDF5 id; the close function depends on the kind of id (H5Fclose, H5Gclose, ...).
/// @throws RunError naming `what` when the call that made the id failed (a negative id).
class H5Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  H5Handle() = default;
  H5Handle(hid_t id, Closer close, const std::string& what) : id_(id), close_(close) {
    if (id_ < 0) throw RunError(cat("HDF5: ", what, " failed"));
  }
  H5Handle(H5Handle&& o) noexcept : id_(std::exchange(o.id_, -1)), close_(o.close_) {}
  H5Handle& operator=(H5Handle&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = std::exchange(o.id_, -1);
      close_ = o.close_;
    }
    return *this;
  }
  H5Handle(const H5Handle&) = delete;
  H5Handle& operator=(const H5Handle&) = delete;
  ~H5Handle() { reset(); }

  hid_t get() const { return id_; }

  /// Closes the id now (a file opened with MPI-IO must be closed collectively, at a known point).
  void reset() {
    if (id_ >= 0 && close_ != nullptr) close_(id_);
    id_ = -1;
  }

 private:
  hid_t id_ = -1;
  Closer close_ = nullptr;
};

#ifdef H5_HAVE_PARALLEL
/// File access through MPI-IO over `comm` (HDF5 duplicates the communicator). Files opened with
/// it are opened, closed and given objects collectively.
inline H5Handle mpio_file_access(MPI_Comm comm) {
  H5Handle access(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "creating a file access list");
  if (H5Pset_fapl_mpio(access.get(), comm, MPI_INFO_NULL) < 0)
    throw RunError("HDF5: selecting MPI-IO failed");
  return access;
}

/// A transfer list for H5Dread/H5Dwrite called by every rank together (collective at the HDF5
/// level: every rank calls, empty selections included).
inline H5Handle collective_transfer() {
  H5Handle transfer(H5Pcreate(H5P_DATASET_XFER), H5Pclose, "creating a transfer list");
  if (H5Pset_dxpl_mpio(transfer.get(), H5FD_MPIO_COLLECTIVE) < 0)
    throw RunError("HDF5: selecting collective transfers failed");
#ifdef OPEN_MPI
  // Open MPI's OMPIO (its default MPI-IO), with the fcoll/vulcan component it picks for local
  // file systems, corrupts collective transfers: in about half of the 3- and 4-rank test runs
  // here (Open MPI 4.1.4) some cells came back wrong, a few holding bytes of files written
  // earlier (open-mpi/ompi#12718). ROMIO and OMPIO's other fcoll components are correct. So each
  // rank moves its own data with independent MPI-IO inside the collective call; that gives up
  // two-phase aggregation, which pays on parallel file systems at scale, not at our sizes.
  if (H5Pset_dxpl_mpio_collective_opt(transfer.get(), H5FD_MPIO_INDIVIDUAL_IO) < 0)
    throw RunError("HDF5: selecting independent MPI-IO failed");
#endif
  return transfer;
}
#endif

}  // namespace urosim
