#include "common/field_writer.hpp"

#include <hdf5.h>

#include <array>
#include <charconv>
#include <cstdint>
#include <numeric>
#include <sstream>
#include <utility>

#include "common/error.hpp"
#include "common/h5_handle.hpp"

namespace urosim {
namespace {

static_assert(sizeof(int) == sizeof(std::int32_t), "the topology is written as int32 from int");

H5Handle make_group(hid_t parent, const std::string& name) {
  return {H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
          cat("creating group ", name)};
}

/// A rows x cols dataset written in one go from contiguous memory.
void write_dataset(hid_t parent, const std::string& name, hid_t file_type, hid_t mem_type,
                   std::size_t rows, std::size_t cols, const void* data) {
  const std::array<hsize_t, 2> dims = {rows, cols};
  H5Handle space(H5Screate_simple(2, dims.data(), nullptr), H5Sclose, "creating a dataspace");
  H5Handle set(H5Dcreate2(parent, name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT,
                          H5P_DEFAULT),
               H5Dclose, cat("creating dataset ", name, " (a duplicate field name?)"));
  // An empty selection has nothing to transfer, and some HDF5 versions reject a null buffer.
  if (rows * cols == 0) return;
  if (H5Dwrite(set.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    throw RunError(cat("HDF5: writing dataset ", name, " failed (disk full?)"));
}

std::string format_double(double v) {
  std::array<char, 32> buf{};
  auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  UROSIM_ASSERT(ec == std::errc());
  return std::string(buf.data(), end);
}

std::string xml_escape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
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

const char* attribute_type(int components) {
  switch (components) {
    case 1:
      return "Scalar";
    case 3:
      return "Vector";
    case 6:
      return "Tensor6";
    case 9:
      return "Tensor";
    default:
      return "Matrix";
  }
}

/// A DataItem pointing into the .h5 by a relative name, so that the out dir can be moved.
std::string data_item(const std::string& h5_name, const std::string& path, std::size_t rows,
                      std::size_t cols, bool is_int, const std::string& indent) {
  std::ostringstream s;
  s << indent << "<DataItem Dimensions=\"" << rows << ' ' << cols << "\" NumberType=\""
    << (is_int ? "Int" : "Float") << "\" Precision=\"" << (is_int ? 4 : 8) << "\" Format=\"HDF\">"
    << xml_escape(h5_name) << ':' << xml_escape(path) << "</DataItem>\n";
  return s.str();
}

void check_field(const FieldView& f, std::size_t count, const char* where) {
  if (f.name.empty() || f.name.find('/') != std::string::npos)
    throw std::logic_error(cat("TetFieldWriter: ", where, " field name '", f.name,
                               "' must be non-empty, without '/'"));
  if (f.components < 1 || f.data.size() != count * static_cast<std::size_t>(f.components))
    throw std::logic_error(cat("TetFieldWriter: ", where, " field '", f.name, "' has ",
                               f.data.size(), " values, expected ", count, " x ", f.components));
}

}  // namespace

struct TetFieldWriter::Impl {
  std::filesystem::path dir;
  std::string stem;
  std::size_t num_nodes = 0;
  std::size_t num_tets = 0;
  H5Handle file;
  int steps = 0;
  // The <Grid> elements of the steps so far: each step only formats its own, the rest is reused.
  std::string grids;

  std::string h5_name() const { return stem + ".h5"; }
  std::filesystem::path xdmf() const { return dir / (stem + ".xdmf"); }

  std::string grid(int k, double time, const std::vector<FieldView>& point_fields,
                   const std::vector<FieldView>& cell_fields) const;
  void write_xdmf() const;
};

std::string TetFieldWriter::Impl::grid(int k, double time,
                                       const std::vector<FieldView>& point_fields,
                                       const std::vector<FieldView>& cell_fields) const {
  const std::string step = "/step_" + std::to_string(k);
  const std::string in3(6, ' '), in4(8, ' '), in5(10, ' ');
  std::ostringstream s;
  s << in3 << "<Grid Name=\"step_" << k << "\" GridType=\"Uniform\">\n";
  s << in4 << "<Time Value=\"" << format_double(time) << "\"/>\n";
  if (num_tets > 0) {
    s << in4 << "<Topology TopologyType=\"Tetrahedron\" NumberOfElements=\"" << num_tets
      << "\" NodesPerElement=\"4\">\n";
    s << data_item(h5_name(), "/mesh/topology", num_tets, 4, true, in5);
  } else {
    s << in4 << "<Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << num_nodes
      << "\" NodesPerElement=\"1\">\n";
    s << data_item(h5_name(), "/mesh/topology", num_nodes, 1, true, in5);
  }
  s << in4 << "</Topology>\n";
  s << in4 << "<Geometry GeometryType=\"XYZ\">\n";
  s << data_item(h5_name(), step + "/positions", num_nodes, 3, false, in5);
  s << in4 << "</Geometry>\n";
  auto attributes = [&](const std::vector<FieldView>& fields, const char* center, const char* group,
                        std::size_t count) {
    for (const auto& f : fields) {
      s << in4 << "<Attribute Name=\"" << xml_escape(f.name) << "\" AttributeType=\""
        << attribute_type(f.components) << "\" Center=\"" << center << "\">\n";
      s << data_item(h5_name(), step + "/" + group + "/" + f.name, count,
                     static_cast<std::size_t>(f.components), false, in5);
      s << in4 << "</Attribute>\n";
    }
  };
  attributes(point_fields, "Node", "point", num_nodes);
  attributes(cell_fields, "Cell", "cell", num_tets);
  s << in3 << "</Grid>\n";
  return s.str();
}

void TetFieldWriter::Impl::write_xdmf() const {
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
    if (!f) throw RunError(cat("TetFieldWriter: cannot write ", tmp, " (disk full?)"));
  }
  std::error_code ec;
  std::filesystem::rename(tmp, xdmf(), ec);
  if (ec) throw RunError(cat("TetFieldWriter: cannot rename ", tmp, ": ", ec.message()));
}

TetFieldWriter::TetFieldWriter(const std::filesystem::path& dir, const std::string& stem,
                               std::size_t num_nodes, std::span<const int> tets)
    : impl_(std::make_unique<Impl>()) {
  UROSIM_CHECK(tets.size() % 4 == 0, "TetFieldWriter '", stem, "': ", tets.size(),
               " tet indices is not a multiple of 4");
  for (int v : tets)
    UROSIM_CHECK(v >= 0 && static_cast<std::size_t>(v) < num_nodes, "TetFieldWriter '", stem,
                 "': tet node index ", v, " outside 0..", num_nodes, " (mesh and nodes disagree)");
  impl_->dir = dir;
  impl_->stem = stem;
  impl_->num_nodes = num_nodes;
  impl_->num_tets = tets.size() / 4;

  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const auto h5 = dir / impl_->h5_name();
  // Default (sec2) file access: works alike whether or not MPI is initialised, as only one rank
  // writes a given file.
  impl_->file = H5Handle(H5Fcreate(h5.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose,
                         cat("creating ", h5.string(), " (is the out dir writable?)"));

  H5Handle mesh = make_group(impl_->file.get(), "mesh");
  if (impl_->num_tets > 0) {
    write_dataset(mesh.get(), "topology", H5T_STD_I32LE, H5T_NATIVE_INT32, impl_->num_tets, 4,
                  tets.data());
  } else {
    // Polyvertex with explicit connectivity: ParaView's XDMF readers differ on implicit vertices.
    std::vector<std::int32_t> ids(num_nodes);
    std::iota(ids.begin(), ids.end(), 0);
    write_dataset(mesh.get(), "topology", H5T_STD_I32LE, H5T_NATIVE_INT32, num_nodes, 1,
                  ids.data());
  }
  if (H5Fflush(impl_->file.get(), H5F_SCOPE_GLOBAL) < 0)
    throw RunError(cat("HDF5: flushing ", h5.string(), " failed"));
}

TetFieldWriter::~TetFieldWriter() = default;

void TetFieldWriter::write(double time, std::span<const double> positions,
                           const std::vector<FieldView>& point_fields,
                           const std::vector<FieldView>& cell_fields) {
  Impl& m = *impl_;
  if (positions.size() != 3 * m.num_nodes)
    throw std::logic_error(cat("TetFieldWriter::write: ", positions.size(),
                               " position values, expected 3 x ", m.num_nodes));
  for (const auto& f : point_fields)
    check_field(f, m.num_nodes, "point");
  if (m.num_tets == 0 && !cell_fields.empty())
    throw std::logic_error("TetFieldWriter::write: a point cloud has no cells for cell fields");
  for (const auto& f : cell_fields)
    check_field(f, m.num_tets, "cell");

  const int k = m.steps;
  {
    H5Handle step = make_group(m.file.get(), "step_" + std::to_string(k));
    write_dataset(step.get(), "positions", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, m.num_nodes, 3,
                  positions.data());
    auto fields = [&](const std::vector<FieldView>& list, const char* name, std::size_t count) {
      H5Handle group = make_group(step.get(), name);
      for (const auto& f : list)
        write_dataset(group.get(), f.name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, count,
                      static_cast<std::size_t>(f.components), f.data.data());
    };
    fields(point_fields, "point", m.num_nodes);
    fields(cell_fields, "cell", m.num_tets);
  }
  // The data reach the disk before the index names them: a run that dies leaves an .xdmf that
  // only lists complete steps.
  if (H5Fflush(m.file.get(), H5F_SCOPE_GLOBAL) < 0)
    throw RunError(cat("HDF5: flushing ", (m.dir / m.h5_name()).string(), " failed"));
  m.grids += m.grid(k, time, point_fields, cell_fields);
  m.steps = k + 1;
  m.write_xdmf();
}

int TetFieldWriter::steps_written() const {
  return impl_->steps;
}

std::filesystem::path TetFieldWriter::xdmf_path() const {
  return impl_->xdmf();
}

CsvWriter::CsvWriter(const std::filesystem::path& file, const std::vector<std::string>& columns)
    : out_(std::make_unique<std::ofstream>(file, std::ios::trunc)), columns_(columns.size()) {
  UROSIM_CHECK(columns_ > 0, "CsvWriter ", file, ": no columns");
  UROSIM_CHECK(out_->is_open(), "CsvWriter: cannot open ", file, " (is the out dir writable?)");
  std::string header;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    const std::string& c = columns[i];
    if (i > 0) header += ',';
    // RFC 4180 quoting, so a column like "force (dyn, total)" stays one column.
    if (c.find_first_of(",\"\n") != std::string::npos) {
      header += '"';
      for (char ch : c)
        header += ch == '"' ? std::string("\"\"") : std::string(1, ch);
      header += '"';
    } else {
      header += c;
    }
  }
  *out_ << header << '\n' << std::flush;
}

void CsvWriter::row(std::span<const double> values) {
  if (values.size() != columns_)
    throw std::logic_error(
        cat("CsvWriter::row: ", values.size(), " values for ", columns_, " columns"));
  std::string line;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) line += ',';
    line += format_double(values[i]);
  }
  // Flushed per row: a plot script may read the file while the run goes on, or after it died.
  *out_ << line << '\n' << std::flush;
  if (!*out_) throw RunError("CsvWriter: write failed (disk full?)");
}

void CsvWriter::row(std::initializer_list<double> values) {
  row(std::span<const double>(values.begin(), values.size()));
}

}  // namespace urosim
