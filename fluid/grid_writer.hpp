#pragma once
/// Cell-centred fields of the fluid grid over time to HDF5 with an XDMF index that ParaView opens
/// directly (a 3DCoRectMesh: origin and spacing, no coordinate arrays). Every rank writes its own
/// box into the global datasets with collective MPI-IO, so there is one file however many ranks.
#include <array>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace urosim::fluid {

class PatchField;
class Decomposition;

/// One field of a step: 1 component (XDMF Scalar) or 3 (Vector, x y z), cell-centred. Either
/// a scalar's storage (a PatchField over the rank's patches, Decomposition::patches(), written
/// from where it lies), or a row function that the writer calls as it packs a few planes at a
/// time: so a derived field or an interleaved vector never needs a whole-field copy.
/// Face-centred velocities are averaged to the cells by the row function.
struct GridField {
  /// Fills out[0 .. nx * components) with cells (lo_x .. hi_x - 1, j, k) of local patch q,
  /// components interleaved.
  using Row = std::function<void(std::size_t q, int j, int k, double* out)>;
  std::string name;  ///< the dataset and ParaView array name; non-empty, no '/'
  int components = 1;
  const PatchField* storage = nullptr;  ///< a scalar's values, or null (then `row`)
  Row row = {};

  static GridField scalar(std::string name, const PatchField& values);
  /// Three stored fields as one vector.
  static GridField vector(std::string name, const std::array<const PatchField*, 3>& values);
};

/// Writes `<dir>/<stem>.h5` (one group /step_000000, /step_000001, ... per step, each with a
/// `time` attribute and one dataset per field: (nz, ny, nx) for scalars, (nz, ny, nx, 3) for
/// vectors) and `<dir>/<stem>.xdmf` (a temporal collection). Rank 0 rewrites the index after every
/// step, aside and renamed, so it always lists exactly the steps the .h5 holds.
/// Construction, write() and destruction are collective over the decomposition's communicator.
class GridWriter {
 public:
  /// @param lower    the grid's lower corner (x, y, z), cm
  /// @param spacing  the cell size (dx, dy, dz), cm, each > 0
  /// @param slab_values  about how many values a packed field's slab holds (its buffer; at
  ///                     least one plane a slab)
  /// @throws InputError for a non-positive spacing; RunError when the file cannot be created
  GridWriter(const Decomposition& dec, std::array<double, 3> lower, std::array<double, 3> spacing,
             const std::filesystem::path& dir, const std::string& stem,
             long slab_values = 1L << 20);
  /// Closes the .h5 (collective).
  ~GridWriter();
  GridWriter(const GridWriter&) = delete;
  GridWriter& operator=(const GridWriter&) = delete;

  /// Appends one step at `time` (s). The data are flushed before the index names them.
  /// @pre the same field names, in the same order, on every rank; each component's box() is the
  /// rank's box of the decomposition given to the constructor.
  /// @throws std::logic_error on every rank when any rank's fields break the precondition;
  /// RunError when HDF5 or the index write fails.
  void write(double time, const std::vector<GridField>& fields);

  int steps_written() const;
  std::filesystem::path xdmf_path() const;
  std::filesystem::path h5_path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace urosim::fluid
