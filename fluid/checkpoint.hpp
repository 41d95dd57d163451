#pragma once
/// Restart files of the fluid: every field as one global (nz, ny, nx) dataset of doubles, each
/// rank writing or reading its own box of it with collective MPI-IO, so a checkpoint written on P
/// ranks reads back on any Q ranks. Values round-trip bit-exactly (IEEE double, no conversion).
///
/// Layout of the HDF5 file: a root attribute `urosim_checkpoint` (the format version, 1), one
/// dataset /fields/<name> per field and one double attribute of /scalars per scalar.
#include <array>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace urosim::fluid {

class PatchField;
class Decomposition;

/// One field of a checkpoint. `field`'s patches are this rank's parts; all ranks' parts lie in
/// the field's index range [0, global_extent) (x y z cells: the grid's cells for cell-centred
/// fields, cells + e_d for face component d next to a wall) and do not overlap; a reduced
/// domain leaves the removed blocks unwritten. Ghosts are not stored.
struct CheckpointField {
  std::string name;  ///< non-empty, without '/'
  PatchField* field;
  std::array<int, 3> global_extent;
};

/// Writes `file` atomically: to `file`.tmp, then renamed by rank 0 once every rank has written,
/// so a run killed mid-write never leaves a half checkpoint under the real name. The parent
/// directory is created if missing. Collective over dec.comm().
/// @param scalars  time (s), step, dt of the last step (s), ...; the same on every rank
/// @pre the same fields, in the same order, on every rank
/// @throws std::logic_error on every rank when any rank's boxes do not tile the extents;
/// RunError when the file cannot be written or renamed
void write_checkpoint(const std::filesystem::path& file, const Decomposition& dec,
                      const std::vector<CheckpointField>& fields,
                      const std::map<std::string, double>& scalars);

/// Reads every patch of every field from `file` (ghosts untouched) and the scalars.
/// Every scalar the file holds is put into `scalars`; the keys present on entry are required.
/// All checks come before any value is read, so on an error the fields are unchanged.
/// Collective over dec.comm().
/// @throws InputError (on every rank, naming the file, what is wrong and what was expected) for a
/// missing file, a file that is not a checkpoint, a missing field or scalar, or a field whose
/// extent differs from `global_extent`
void read_checkpoint(const std::filesystem::path& file, const Decomposition& dec,
                     const std::vector<CheckpointField>& fields,
                     std::map<std::string, double>& scalars);

}  // namespace urosim::fluid
