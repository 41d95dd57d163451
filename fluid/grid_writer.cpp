#include "fluid/grid_writer.hpp"

#include <hdf5.h>
#include <mpi.h>

#include <algorithm>
#include <limits>

#include <charconv>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>
#include <stdexcept>

#include "common/error.hpp"
#include "common/h5_handle.hpp"
#include "fluid/cell_field.hpp"
#include "fluid/decomposition.hpp"

namespace urosim::fluid {
namespace {

std::string step_name(int k) {
  std::array<char, 32> buf{};
  std::snprintf(buf.data(), buf.size(), "step_%06d", k);
  return buf.data();
}

std::string format_double(double v) {
  std::array<char, 32> buf{};
  auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  UROSIM_ASSERT(ec == std::errc());
  return std::string(buf.data(), end);
}

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

/// The dataset's dimensions: z y x (C order, x fastest as in CellField), then the components.
std::vector<hsize_t> dataset_dims(const std::array<int, 3>& cells, std::size_t components) {
  std::vector<hsize_t> d{static_cast<hsize_t>(cells[2]), static_cast<hsize_t>(cells[1]),
                         static_cast<hsize_t>(cells[0])};
  if (components > 1) d.push_back(components);
  return d;
}

void write_attribute(hid_t obj, const std::string& name, hid_t file_type, hid_t mem_type, hsize_t n,
                     const void* data) {
  H5Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose, "creating an attribute space");
  H5Handle attr(H5Acreate2(obj, name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                H5Aclose, cat("creating attribute ", name));
  if (H5Awrite(attr.get(), mem_type, data) < 0)
    throw RunError(cat("HDF5: writing attribute ", name, " failed"));
}

/// Every rank learns whether any rank's fields are wrong before the first collective HDF5 call,
/// so a bad argument throws everywhere instead of leaving the other ranks waiting in HDF5.
void agree(MPI_Comm comm, const std::string& error) {
  int bad = error.empty() ? 0 : 1, any = 0;
  MPI_Allreduce(&bad, &any, 1, MPI_INT, MPI_MAX, comm);
  if (any != 0)
    throw std::logic_error(bad != 0 ? error : "GridWriter::write: bad fields on another rank");
}

std::string check_fields(const std::vector<GridField>& fields, const std::vector<Box>& local) {
  std::set<std::string> seen;
  for (const auto& f : fields) {
    if (f.name.empty() || f.name.find('/') != std::string::npos)
      return cat("GridWriter::write: field name '", f.name, "' must be non-empty, without '/'");
    if (!seen.insert(f.name).second)
      return cat("GridWriter::write: field '", f.name, "' given twice");
    if (f.components != 1 && f.components != 3)
      return cat("GridWriter::write: field '", f.name, "' has ", f.components,
                 " components, expected 1 or 3");
    if ((f.storage != nullptr) == static_cast<bool>(f.row) || (f.storage && f.components != 1))
      return cat("GridWriter::write: field '", f.name,
                 "' needs either a scalar's storage or a row function");
    if (const PatchField* c = f.storage) {
      bool over = c->size() == local.size();
      for (std::size_t p = 0; over && p < local.size(); ++p)
        over = (*c)[p].box().lo == local[p].lo && (*c)[p].box().hi == local[p].hi;
      if (!over)
        return cat("GridWriter::write: field '", f.name,
                   "' is not over the rank's cells (cell-centred values expected)");
    }
  }
  return {};
}

/// A hash of the names and component counts, so that ranks listing different fields (which
/// would pair unrelated collective calls) fail instead of writing garbage or hanging.
std::uint64_t fields_signature(const std::vector<GridField>& fields) {
  std::string s;
  for (const auto& f : fields)
    s += f.name + '/' + std::to_string(f.components) + '\n';
  return std::hash<std::string>{}(s);
}

}  // namespace

struct GridWriter::Impl {
  MPI_Comm comm = MPI_COMM_NULL;
  int rank = 0;
  std::array<int, 3> cells{};
  std::vector<Box> local;  // the patches
  int calls = 0;           // the most patches a rank has: each rank writes that many times
  // A packed field's pieces, a few planes of a patch each (a whole patch at once would be a
  // copy of the field), and the most any rank has: the number of collective writes.
  struct Slab {
    std::size_t patch;
    int k0, k1;
  };
  std::vector<Slab> slabs;
  int slab_calls = 0;
  bool holes = false;  // a reduced domain: removed blocks read as NaN
  std::array<double, 3> lower{}, spacing{};
  std::filesystem::path dir;
  std::string stem;
  H5Handle file, transfer;
  int steps = 0;
  // The <Grid> elements of the steps so far: each step only formats its own.
  std::string grids;

  ~Impl() {
    transfer.reset();
    file.reset();
    if (comm != MPI_COMM_NULL) MPI_Comm_free(&comm);
  }

  std::string h5_name() const { return stem + ".h5"; }
  std::filesystem::path xdmf() const { return dir / (stem + ".xdmf"); }
  void write_field(hid_t group, const GridField& f) const;
  void write_rows(hid_t set, hid_t space, const GridField& f) const;
  std::string grid(int k, double time, const std::vector<GridField>& fields) const;
  void write_xdmf() const;
};

void GridWriter::Impl::write_field(hid_t group, const GridField& f) const {
  const auto dims = dataset_dims(cells, f.components);
  const int rank_n = static_cast<int>(dims.size());
  H5Handle space(H5Screate_simple(rank_n, dims.data(), nullptr), H5Sclose, "creating a dataspace");
  H5Handle create(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "creating a dataset property list");
  // Every cell is written right after: filling the dataset first would write it twice.
  H5Pset_fill_time(create.get(), H5D_FILL_TIME_NEVER);
  if (holes) {
    // A reduced domain's removed blocks are never written: they read as NaN, which ParaView
    // shows as gaps, rather than whatever the disk held.
    const double nan = std::numeric_limits<double>::quiet_NaN();
    H5Pset_fill_value(create.get(), H5T_NATIVE_DOUBLE, &nan);
    H5Pset_fill_time(create.get(), H5D_FILL_TIME_ALLOC);
  }
  H5Handle set(H5Dcreate2(group, f.name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT,
                          create.get(), H5P_DEFAULT),
               H5Dclose, cat("creating dataset ", f.name));
  if (!f.storage) {
    write_rows(set.get(), space.get(), f);
    return;
  }
  // One collective write per patch straight from the field's storage (the memory space is the
  // patch with its ghosts, the interior selected). A rank with fewer patches joins the others'
  // writes with empty selections.
  for (int call = 0; call < calls; ++call) {
    const bool mine = call < static_cast<int>(local.size());
    const Box box = mine ? local[call] : Box{};
    std::vector<hsize_t> start{static_cast<hsize_t>(box.lo[2]), static_cast<hsize_t>(box.lo[1]),
                               static_cast<hsize_t>(box.lo[0])};
    std::vector<hsize_t> count{static_cast<hsize_t>(box.size(2)), static_cast<hsize_t>(box.size(1)),
                               static_cast<hsize_t>(box.size(0))};
    const CellField* field = mine ? &(*f.storage)[call] : nullptr;
    const Box grown = mine ? field->grown() : Box{};
    std::vector<hsize_t> mem_dims{static_cast<hsize_t>(std::max(grown.size(2), 1)),
                                  static_cast<hsize_t>(std::max(grown.size(1), 1)),
                                  static_cast<hsize_t>(std::max(grown.size(0), 1))};
    std::vector<hsize_t> mem_start{static_cast<hsize_t>(box.lo[2] - grown.lo[2]),
                                   static_cast<hsize_t>(box.lo[1] - grown.lo[1]),
                                   static_cast<hsize_t>(box.lo[0] - grown.lo[0])};
    H5Handle memory(H5Screate_simple(3, mem_dims.data(), nullptr), H5Sclose,
                    "creating a memory space");
    H5Handle file_space(H5Scopy(space.get()), H5Sclose, "copying a dataspace");
    if (box.empty()) {
      H5Sselect_none(file_space.get());
      H5Sselect_none(memory.get());
    } else if (H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start.data(), nullptr,
                                   count.data(), nullptr) < 0 ||
               H5Sselect_hyperslab(memory.get(), H5S_SELECT_SET, mem_start.data(), nullptr,
                                   count.data(), nullptr) < 0) {
      throw RunError(cat("HDF5: selecting this rank's cells of ", f.name, " failed"));
    }
    static const double none = 0.0;
    if (H5Dwrite(set.get(), H5T_NATIVE_DOUBLE, memory.get(), file_space.get(), transfer.get(),
                 mine ? field->data().data() : &none) < 0)
      throw RunError(cat("HDF5: writing field ", f.name, " failed (disk full?)"));
  }
}

// Packed fields go a slab of planes at a time: one contiguous write each (a strided write per
// component is far slower: 19.5 M cells, minutes), with a buffer of a slab, not of the field.
void GridWriter::Impl::write_rows(hid_t set, hid_t space, const GridField& f) const {
  const auto nc = static_cast<hsize_t>(f.components);
  std::vector<double> buf;
  for (int call = 0; call < slab_calls; ++call) {
    const bool mine = call < static_cast<int>(slabs.size());
    Box box{};
    if (mine) {
      box = local[slabs[call].patch];
      box.lo[2] = slabs[call].k0;
      box.hi[2] = slabs[call].k1;
    }
    std::vector<hsize_t> start{static_cast<hsize_t>(box.lo[2]), static_cast<hsize_t>(box.lo[1]),
                               static_cast<hsize_t>(box.lo[0]), 0};
    std::vector<hsize_t> count{static_cast<hsize_t>(box.size(2)), static_cast<hsize_t>(box.size(1)),
                               static_cast<hsize_t>(box.size(0)), nc};
    const std::size_t rank_n = nc > 1 ? 4 : 3;
    start.resize(rank_n);
    count.resize(rank_n);
    buf.resize(mine ? static_cast<std::size_t>(box.num_cells()) * nc : 0);
    if (mine) {
      const std::size_t row = static_cast<std::size_t>(box.size(0)) * nc;
      std::size_t at = 0;
      for (int k = box.lo[2]; k < box.hi[2]; ++k)
        for (int j = box.lo[1]; j < box.hi[1]; ++j, at += row)
          f.row(slabs[call].patch, j, k, buf.data() + at);
    }
    std::vector<hsize_t> mem{std::max<hsize_t>(buf.size(), 1)};
    H5Handle memory(H5Screate_simple(1, mem.data(), nullptr), H5Sclose, "creating a memory space");
    H5Handle file_space(H5Scopy(space), H5Sclose, "copying a dataspace");
    if (box.empty()) {
      H5Sselect_none(file_space.get());
      H5Sselect_none(memory.get());
    } else if (H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start.data(), nullptr,
                                   count.data(), nullptr) < 0) {
      throw RunError(cat("HDF5: selecting this rank's cells of ", f.name, " failed"));
    }
    static const double none = 0.0;
    if (H5Dwrite(set, H5T_NATIVE_DOUBLE, memory.get(), file_space.get(), transfer.get(),
                 buf.empty() ? &none : buf.data()) < 0)
      throw RunError(cat("HDF5: writing field ", f.name, " failed (disk full?)"));
  }
}

std::string GridWriter::Impl::grid(int k, double time, const std::vector<GridField>& fields) const {
  const std::string name = step_name(k);
  const std::string in3(6, ' '), in4(8, ' '), in5(10, ' ');
  const std::string cells_zyx = cat(cells[2], ' ', cells[1], ' ', cells[0]),
                    nodes_zyx = cat(cells[2] + 1, ' ', cells[1] + 1, ' ', cells[0] + 1);
  auto triple = [](const std::array<double, 3>& v) {
    return format_double(v[2]) + ' ' + format_double(v[1]) + ' ' + format_double(v[0]);
  };
  std::ostringstream s;
  s << in3 << "<Grid Name=\"" << name << "\" GridType=\"Uniform\">\n";
  s << in4 << "<Time Value=\"" << format_double(time) << "\"/>\n";
  // CoRectMesh dimensions count nodes, and XDMF lists them (and origin and spacing) z y x.
  s << in4 << "<Topology TopologyType=\"3DCoRectMesh\" Dimensions=\"" << nodes_zyx << "\"/>\n";
  s << in4 << "<Geometry GeometryType=\"ORIGIN_DXDYDZ\">\n";
  s << in5 << "<DataItem Name=\"Origin\" Dimensions=\"3\" NumberType=\"Float\" Precision=\"8\" "
    << "Format=\"XML\">" << triple(lower) << "</DataItem>\n";
  s << in5 << "<DataItem Name=\"Spacing\" Dimensions=\"3\" NumberType=\"Float\" Precision=\"8\" "
    << "Format=\"XML\">" << triple(spacing) << "</DataItem>\n";
  s << in4 << "</Geometry>\n";
  for (const auto& f : fields) {
    const bool vector = f.components == 3;
    s << in4 << "<Attribute Name=\"" << xml_escape(f.name) << "\" AttributeType=\""
      << (vector ? "Vector" : "Scalar") << "\" Center=\"Cell\">\n";
    // The .h5 is named relative to the index, so that the out dir can be moved.
    s << in5 << "<DataItem Dimensions=\"" << cells_zyx << (vector ? " 3" : "")
      << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << xml_escape(h5_name()) << ":/"
      << name << '/' << xml_escape(f.name) << "</DataItem>\n";
    s << in4 << "</Attribute>\n";
  }
  s << in3 << "</Grid>\n";
  return s.str();
}

void GridWriter::Impl::write_xdmf() const {
  // Written aside and renamed, so that ParaView opening it mid-run never sees half an index.
  auto tmp = xdmf();
  tmp += ".tmp";
  {
    std::ofstream f(tmp, std::ios::trunc);
    f << "<?xml version=\"1.0\" ?>\n"
      << "<Xdmf Version=\"3.0\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n"
      << "  <Domain>\n"
      << "    <Grid Name=\"" << xml_escape(stem)
      << "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n"
      << grids << "    </Grid>\n"
      << "  </Domain>\n"
      << "</Xdmf>\n";
    f.close();
    if (!f) throw RunError(cat("GridWriter: cannot write ", tmp, " (disk full?)"));
  }
  std::error_code ec;
  std::filesystem::rename(tmp, xdmf(), ec);
  if (ec) throw RunError(cat("GridWriter: cannot rename ", tmp, ": ", ec.message()));
}

GridWriter::GridWriter(const Decomposition& dec, std::array<double, 3> lower,
                       std::array<double, 3> spacing, const std::filesystem::path& dir,
                       const std::string& stem, long slab_values)
    : impl_(std::make_unique<Impl>()) {
  for (int d = 0; d < 3; ++d)
    UROSIM_CHECK(spacing[d] > 0, "GridWriter '", stem, "': cell size ", spacing[d],
                 " cm in direction ", "xyz"[d], " must be > 0");
  UROSIM_CHECK(!stem.empty(), "GridWriter in ", dir, ": empty file stem");
  Impl& m = *impl_;
  // Our own communicator: the writer may outlive the decomposition's, and its collectives never
  // match a message of the solver's.
  MPI_Comm_dup(dec.comm(), &m.comm);
  m.rank = dec.rank();
  m.cells = dec.cells();
  m.local = dec.patches();
  int mine = static_cast<int>(m.local.size());
  MPI_Allreduce(&mine, &m.calls, 1, MPI_INT, MPI_MAX, m.comm);
  // Slabs of a vector's slab_values (8 MB at the default 2^20), whatever the field.
  for (std::size_t q = 0; q < m.local.size(); ++q) {
    const Box& b = m.local[q];
    const long plane = 3L * b.size(0) * b.size(1);
    const int planes = static_cast<int>(std::max(1L, slab_values / std::max(plane, 1L)));
    for (int k0 = b.lo[2]; k0 < b.hi[2]; k0 += planes)
      m.slabs.push_back({q, k0, std::min(k0 + planes, b.hi[2])});
  }
  int slabs = static_cast<int>(m.slabs.size());
  MPI_Allreduce(&slabs, &m.slab_calls, 1, MPI_INT, MPI_MAX, m.comm);
  m.holes = dec.reduced();
  m.lower = lower;
  m.spacing = spacing;
  m.dir = dir;
  m.stem = stem;

  // Rank 0 makes the directory; the others learn whether it worked, so that all throw alike.
  int ok = 1;
  if (m.rank == 0) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    ok = std::filesystem::is_directory(dir) ? 1 : 0;
  }
  MPI_Bcast(&ok, 1, MPI_INT, 0, m.comm);
  if (ok == 0) throw RunError(cat("GridWriter: cannot create the out dir ", dir));

  H5Handle access = mpio_file_access(m.comm);
  const auto h5 = h5_path();
  m.file = H5Handle(H5Fcreate(h5.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.get()), H5Fclose,
                    cat("creating ", h5.string(), " (is the out dir writable?)"));
  m.transfer = collective_transfer();

  // The grid itself, so that the .h5 is readable without the index.
  write_attribute(m.file.get(), "cells", H5T_STD_I32LE, H5T_NATIVE_INT, 3, m.cells.data());
  write_attribute(m.file.get(), "lower", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 3, lower.data());
  write_attribute(m.file.get(), "spacing", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 3, spacing.data());
  if (H5Fflush(m.file.get(), H5F_SCOPE_GLOBAL) < 0)
    throw RunError(cat("HDF5: flushing ", h5.string(), " failed"));
}

GridWriter::~GridWriter() = default;

GridField GridField::scalar(std::string name, const PatchField& values) {
  return {std::move(name), 1, &values, {}};
}

GridField GridField::vector(std::string name, const std::array<const PatchField*, 3>& values) {
  return {std::move(name), 3, nullptr, [values](std::size_t q, int j, int k, double* out) {
            const Box& b = (*values[0])[q].box();
            for (int i = b.lo[0]; i < b.hi[0]; ++i)
              for (int c = 0; c < 3; ++c)
                *out++ = (*values[c])[q](i, j, k);
          }};
}

void GridWriter::write(double time, const std::vector<GridField>& fields) {
  Impl& m = *impl_;
  agree(m.comm, check_fields(fields, m.local));
  std::uint64_t sig = fields_signature(fields), lo = 0, hi = 0;
  MPI_Allreduce(&sig, &lo, 1, MPI_UINT64_T, MPI_MIN, m.comm);
  MPI_Allreduce(&sig, &hi, 1, MPI_UINT64_T, MPI_MAX, m.comm);
  if (lo != hi)
    throw std::logic_error(
        "GridWriter::write: the ranks list different fields (names, order or "
        "component counts)");

  const int k = m.steps;
  {
    const std::string name = step_name(k);
    H5Handle step(H5Gcreate2(m.file.get(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                  H5Gclose, cat("creating group ", name));
    // Attributes are metadata: every rank writes the same value, as parallel HDF5 requires.
    write_attribute(step.get(), "time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 1, &time);
    for (const auto& f : fields)
      m.write_field(step.get(), f);
  }
  // The data reach the file before the index names them: a run that dies leaves an .xdmf that
  // only lists complete steps.
  if (H5Fflush(m.file.get(), H5F_SCOPE_GLOBAL) < 0)
    throw RunError(cat("HDF5: flushing ", h5_path().string(), " failed"));
  m.grids += m.grid(k, time, fields);
  m.steps = k + 1;

  std::string error;
  if (m.rank == 0) {
    try {
      m.write_xdmf();
    } catch (const RunError& e) {
      error = e.what();
    }
  }
  int ok = error.empty() ? 1 : 0;
  MPI_Bcast(&ok, 1, MPI_INT, 0, m.comm);
  if (ok == 0)
    throw RunError(m.rank == 0 ? error
                               : cat("GridWriter: rank 0 could not write ", xdmf_path().string()));
}

int GridWriter::steps_written() const {
  return impl_->steps;
}

std::filesystem::path GridWriter::xdmf_path() const {
  return impl_->xdmf();
}

std::filesystem::path GridWriter::h5_path() const {
  return impl_->dir / impl_->h5_name();
}

}  // namespace urosim::fluid
