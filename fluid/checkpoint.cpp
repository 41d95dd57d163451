#include "fluid/checkpoint.hpp"

#include <hdf5.h>
#include <mpi.h>

#include <set>
#include <stdexcept>

#include "common/error.hpp"
#include "common/h5_handle.hpp"
#include "fluid/cell_field.hpp"
#include "fluid/decomposition.hpp"

namespace urosim::fluid {
namespace {

constexpr const char* kMarker = "urosim_checkpoint";
constexpr int kVersion = 1;

/// Silences HDF5's printing of its error stack while we probe a file whose failures we report
/// ourselves (a foreign file would otherwise spill a page of HDF5 internals on every rank).
class QuietH5Errors {
 public:
  QuietH5Errors() {
    H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~QuietH5Errors() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }
  QuietH5Errors(const QuietH5Errors&) = delete;
  QuietH5Errors& operator=(const QuietH5Errors&) = delete;

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

std::string extent_text(const std::array<int, 3>& e) {
  return cat(e[0], " x ", e[1], " x ", e[2]);
}

/// The patches of all ranks must lie inside each field's extent and hold no more cells than it
/// (a reduced domain holds fewer; the patches never overlap by construction). Checked on every
/// rank together, so a wrong box on one rank throws on all.
void check_fields(const char* where, const std::vector<CheckpointField>& fields, MPI_Comm comm) {
  std::string error;
  std::set<std::string> seen;
  std::vector<long> mine, total(fields.size(), 0);
  for (const auto& f : fields) {
    long cells = 0;
    if (f.field != nullptr)
      for (const CellField& c : *f.field)
        cells += c.box().empty() ? 0 : c.box().num_cells();
    mine.push_back(cells);
    if (!error.empty()) continue;
    if (f.name.empty() || f.name.find('/') != std::string::npos)
      error = cat(where, ": field name '", f.name, "' must be non-empty, without '/'");
    else if (!seen.insert(f.name).second)
      error = cat(where, ": field '", f.name, "' given twice");
    else if (f.field == nullptr)
      error = cat(where, ": field '", f.name, "' has no PatchField");
    else
      for (const CellField& c : *f.field)
        for (int d = 0; d < 3; ++d) {
          const Box& b = c.box();
          if (f.global_extent[d] < 1 ||
              (!b.empty() && (b.lo[d] < 0 || b.hi[d] > f.global_extent[d])))
            error =
                cat(where, ": field '", f.name, "': a patch of this rank is outside its extent ",
                    extent_text(f.global_extent));
        }
  }
  int bad = error.empty() ? 0 : 1, any = 0;
  MPI_Allreduce(&bad, &any, 1, MPI_INT, MPI_MAX, comm);
  if (any != 0)
    throw std::logic_error(bad != 0 ? error : cat(where, ": bad fields on another rank"));
  MPI_Allreduce(mine.data(), total.data(), static_cast<int>(mine.size()), MPI_LONG, MPI_SUM, comm);
  for (std::size_t n = 0; n < fields.size(); ++n) {
    const auto& e = fields[n].global_extent;
    if (total[n] > static_cast<long>(e[0]) * e[1] * e[2])
      throw std::logic_error(cat(where, ": the ranks' patches of field '", fields[n].name,
                                 "' hold ", total[n], " cells, more than its extent ",
                                 extent_text(e), " has"));
  }
}

/// The most patches any rank holds of a field: each rank joins that many collective transfers.
int transfer_calls(const PatchField& f, MPI_Comm comm) {
  int mine = static_cast<int>(f.size()), most = 0;
  MPI_Allreduce(&mine, &most, 1, MPI_INT, MPI_MAX, comm);
  return most;
}

/// Selects box b of a (nz, ny, nx) file space, and makes the matching contiguous memory space; a
/// rank with an empty box selects nothing but still joins the collective transfer.
H5Handle select_box(hid_t file_space, const Box& b) {
  const std::array<hsize_t, 3> start{static_cast<hsize_t>(b.lo[2]), static_cast<hsize_t>(b.lo[1]),
                                     static_cast<hsize_t>(b.lo[0])};
  std::array<hsize_t, 3> count{};
  for (int d = 0; d < 3; ++d)
    count[2 - d] = static_cast<hsize_t>(b.empty() ? 0 : b.size(d));
  H5Handle memory(H5Screate_simple(3, count.data(), nullptr), H5Sclose, "creating a memory space");
  if (b.empty()) {
    H5Sselect_none(file_space);
    H5Sselect_none(memory.get());
  } else if (H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start.data(), nullptr, count.data(),
                                 nullptr) < 0) {
    throw RunError("HDF5: selecting this rank's box failed");
  }
  return memory;
}

/// Some HDF5 versions reject a null buffer even for an empty selection.
double* nonnull(std::vector<double>& buf) {
  static double none = 0.0;
  return buf.empty() ? &none : buf.data();
}

/// The names of the links of a group or the attributes of an object, for "it holds ..." hints.
herr_t collect_name(hid_t, const char* name, const void*, void* out) {
  static_cast<std::vector<std::string>*>(out)->push_back(name);
  return 0;
}
herr_t collect_link(hid_t g, const char* name, const H5L_info_t* info, void* out) {
  return collect_name(g, name, info, out);
}
herr_t collect_attribute(hid_t o, const char* name, const H5A_info_t* info, void* out) {
  return collect_name(o, name, info, out);
}

std::string listing(const std::vector<std::string>& names) {
  if (names.empty()) return "nothing";
  std::string s;
  for (const auto& n : names)
    s += (s.empty() ? "" : ", ") + n;
  return s;
}

}  // namespace

void write_checkpoint(const std::filesystem::path& file, const Decomposition& dec,
                      const std::vector<CheckpointField>& fields,
                      const std::map<std::string, double>& scalars) {
  const MPI_Comm comm = dec.comm();
  check_fields("write_checkpoint", fields, comm);
  for (const auto& [name, value] : scalars)
    if (name.empty()) throw std::logic_error("write_checkpoint: a scalar without a name");
  auto tmp = file;
  tmp += ".tmp";

  int ok = 1;
  if (dec.rank() == 0 && file.has_parent_path()) {
    std::error_code ec;
    std::filesystem::create_directories(file.parent_path(), ec);
    ok = std::filesystem::is_directory(file.parent_path()) ? 1 : 0;
  }
  MPI_Bcast(&ok, 1, MPI_INT, 0, comm);
  if (ok == 0) throw RunError(cat("checkpoint ", file.string(), ": cannot create its directory"));

  {
    H5Handle access = mpio_file_access(comm);
    H5Handle h5(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.get()), H5Fclose,
                cat("creating ", tmp.string(), " (is the directory writable?)"));
    {
      // Attributes and groups are metadata: every rank makes the same calls with the same values.
      H5Handle scalar(H5Screate(H5S_SCALAR), H5Sclose, "creating a scalar space");
      {
        H5Handle marker(
            H5Acreate2(h5.get(), kMarker, H5T_STD_I32LE, scalar.get(), H5P_DEFAULT, H5P_DEFAULT),
            H5Aclose, "creating the checkpoint marker");
        if (H5Awrite(marker.get(), H5T_NATIVE_INT, &kVersion) < 0)
          throw RunError(cat("HDF5: writing the marker of ", tmp.string(), " failed"));
      }
      H5Handle group(H5Gcreate2(h5.get(), "fields", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                     H5Gclose, "creating group fields");
      H5Handle transfer = collective_transfer();
      H5Handle create(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "creating a dataset list");
      // Every value is written right after: filling the dataset first would write it twice.
      H5Pset_fill_time(create.get(), H5D_FILL_TIME_NEVER);
      std::vector<double> buf;
      for (const auto& f : fields) {
        const std::array<hsize_t, 3> dims{static_cast<hsize_t>(f.global_extent[2]),
                                          static_cast<hsize_t>(f.global_extent[1]),
                                          static_cast<hsize_t>(f.global_extent[0])};
        H5Handle space(H5Screate_simple(3, dims.data(), nullptr), H5Sclose, "creating a space");
        H5Handle set(H5Dcreate2(group.get(), f.name.c_str(), H5T_IEEE_F64LE, space.get(),
                                H5P_DEFAULT, create.get(), H5P_DEFAULT),
                     H5Dclose, cat("creating dataset ", f.name));
        const int calls = transfer_calls(*f.field, comm);
        for (int call = 0; call < calls; ++call) {
          const bool mine = call < static_cast<int>(f.field->size());
          const Box box = mine ? (*f.field)[call].box() : Box{};
          H5Handle memory = select_box(space.get(), box);
          buf.clear();
          if (mine) pack((*f.field)[call], box, buf);
          if (H5Dwrite(set.get(), H5T_NATIVE_DOUBLE, memory.get(), space.get(), transfer.get(),
                       nonnull(buf)) < 0)
            throw RunError(
                cat("HDF5: writing field ", f.name, " to ", tmp.string(), " failed (disk full?)"));
        }
      }
      H5Handle values(H5Gcreate2(h5.get(), "scalars", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                      H5Gclose, "creating group scalars");
      for (const auto& [name, value] : scalars) {
        H5Handle attr(H5Acreate2(values.get(), name.c_str(), H5T_IEEE_F64LE, scalar.get(),
                                 H5P_DEFAULT, H5P_DEFAULT),
                      H5Aclose, cat("creating scalar ", name));
        if (H5Awrite(attr.get(), H5T_NATIVE_DOUBLE, &value) < 0)
          throw RunError(cat("HDF5: writing scalar ", name, " failed"));
      }
    }
    // Every object is closed before the file: MPI-IO files refuse to close with objects open.
    if (H5Fflush(h5.get(), H5F_SCOPE_GLOBAL) < 0)
      throw RunError(cat("HDF5: flushing ", tmp.string(), " failed (disk full?)"));
  }
  // All ranks have closed the file; only then may it take the real name.
  MPI_Barrier(comm);
  std::string error;
  if (dec.rank() == 0) {
    std::error_code ec;
    std::filesystem::rename(tmp, file, ec);
    if (ec)
      error = cat("checkpoint: cannot rename ", tmp.string(), " to ", file.string(), ": ",
                  ec.message());
  }
  ok = error.empty() ? 1 : 0;
  MPI_Bcast(&ok, 1, MPI_INT, 0, comm);
  if (ok == 0)
    throw RunError(dec.rank() == 0
                       ? error
                       : cat("checkpoint ", file.string(), ": rank 0 could not rename it"));
}

void read_checkpoint(const std::filesystem::path& file, const Decomposition& dec,
                     const std::vector<CheckpointField>& fields,
                     std::map<std::string, double>& scalars) {
  const MPI_Comm comm = dec.comm();
  check_fields("read_checkpoint", fields, comm);
  const std::string where = cat("checkpoint ", file.string(), ": ");
  QuietH5Errors quiet;

  // Rank 0 looks, the others learn the verdict, so that every rank throws the same error.
  enum { kOk, kMissing, kForeign };
  int status = kOk;
  if (dec.rank() == 0) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec))
      status = kMissing;
    else if (H5Fis_hdf5(file.c_str()) <= 0)
      status = kForeign;
  }
  MPI_Bcast(&status, 1, MPI_INT, 0, comm);
  if (status == kMissing)
    throw InputError(where + "no such file (expected a checkpoint written by a urosim run)");
  if (status == kForeign)
    throw InputError(where + "not an HDF5 file (expected a urosim checkpoint)");

  H5Handle access = mpio_file_access(comm);
  H5Handle h5(H5Fopen(file.c_str(), H5F_ACC_RDONLY, access.get()), H5Fclose,
              cat("opening ", file.string()));
  const char* not_ours =
      "not a urosim checkpoint (no 'urosim_checkpoint' attribute, /fields and "
      "/scalars expected)";
  if (H5Aexists(h5.get(), kMarker) <= 0 || H5Lexists(h5.get(), "fields", H5P_DEFAULT) <= 0 ||
      H5Lexists(h5.get(), "scalars", H5P_DEFAULT) <= 0)
    throw InputError(where + not_ours);
  {
    H5Handle marker(H5Aopen(h5.get(), kMarker, H5P_DEFAULT), H5Aclose, "opening the marker");
    int version = 0;
    if (H5Aread(marker.get(), H5T_NATIVE_INT, &version) < 0 || version != kVersion)
      throw InputError(cat(where, "format version ", version, ", this build reads ", kVersion));
  }

  // Every check first, then the reads: an error leaves the fields as they were.
  H5Handle group(H5Gopen2(h5.get(), "fields", H5P_DEFAULT), H5Gclose, "opening group fields");
  std::vector<H5Handle> sets;
  for (const auto& f : fields) {
    if (H5Lexists(group.get(), f.name.c_str(), H5P_DEFAULT) <= 0) {
      std::vector<std::string> names;
      H5Literate(group.get(), H5_INDEX_NAME, H5_ITER_INC, nullptr, collect_link, &names);
      throw InputError(cat(where, "no field '", f.name, "' (it holds ", listing(names), ")"));
    }
    H5Handle set(H5Dopen2(group.get(), f.name.c_str(), H5P_DEFAULT), H5Dclose,
                 cat("opening field ", f.name));
    H5Handle type(H5Dget_type(set.get()), H5Tclose, "reading a field's type");
    H5Handle space(H5Dget_space(set.get()), H5Sclose, "reading a field's space");
    if (H5Tget_class(type.get()) != H5T_FLOAT || H5Tget_size(type.get()) != sizeof(double))
      throw InputError(cat(where, "field '", f.name, "' is not of doubles"));
    std::array<hsize_t, 3> dims{};
    if (H5Sget_simple_extent_ndims(space.get()) != 3 ||
        H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr) != 3)
      throw InputError(cat(where, "field '", f.name, "' is not a 3D array of cells"));
    const std::array<int, 3> stored{static_cast<int>(dims[2]), static_cast<int>(dims[1]),
                                    static_cast<int>(dims[0])};
    if (stored != f.global_extent)
      throw InputError(cat(where, "field '", f.name, "' has ", extent_text(stored),
                           " cells, the scene's grid needs ", extent_text(f.global_extent)));
    sets.push_back(std::move(set));
  }

  H5Handle values(H5Gopen2(h5.get(), "scalars", H5P_DEFAULT), H5Gclose, "opening group scalars");
  std::vector<std::string> names;
  H5Aiterate2(values.get(), H5_INDEX_NAME, H5_ITER_INC, nullptr, collect_attribute, &names);
  std::map<std::string, double> stored;
  for (const auto& name : names) {
    H5Handle attr(H5Aopen(values.get(), name.c_str(), H5P_DEFAULT), H5Aclose,
                  cat("opening scalar ", name));
    H5Handle type(H5Aget_type(attr.get()), H5Tclose, "reading a scalar's type");
    H5Handle space(H5Aget_space(attr.get()), H5Sclose, "reading a scalar's space");
    double v = 0.0;
    if (H5Tget_class(type.get()) != H5T_FLOAT || H5Sget_simple_extent_npoints(space.get()) != 1 ||
        H5Aread(attr.get(), H5T_NATIVE_DOUBLE, &v) < 0)
      throw InputError(cat(where, "scalar '", name, "' is not one double"));
    stored[name] = v;
  }
  for (const auto& [name, value] : scalars)
    if (stored.count(name) == 0)
      throw InputError(cat(where, "no scalar '", name, "' (it holds ", listing(names), ")"));

  H5Handle transfer = collective_transfer();
  std::vector<double> buf;
  for (std::size_t n = 0; n < fields.size(); ++n) {
    PatchField& f = *fields[n].field;
    const int calls = transfer_calls(f, dec.comm());
    for (int call = 0; call < calls; ++call) {
      const bool mine = call < static_cast<int>(f.size());
      const Box box = mine ? f[call].box() : Box{};
      H5Handle space(H5Dget_space(sets[n].get()), H5Sclose, "reading a field's space");
      H5Handle memory = select_box(space.get(), box);
      buf.resize(static_cast<std::size_t>(box.empty() ? 0 : box.num_cells()));
      if (H5Dread(sets[n].get(), H5T_NATIVE_DOUBLE, memory.get(), space.get(), transfer.get(),
                  nonnull(buf)) < 0)
        throw RunError(
            cat("HDF5: reading field ", fields[n].name, " of ", file.string(), " failed"));
      if (mine) unpack(f[call], box, buf, 0);
    }
  }
  for (const auto& [name, v] : stored)
    scalars[name] = v;
}

}  // namespace urosim::fluid
