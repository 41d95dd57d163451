// The fluid grid's parallel HDF5 output (fluid/grid_writer.hpp) and checkpoints
// (fluid/checkpoint.hpp), on whatever number of ranks ctest starts: bit-exact round trips on
// uneven boxes, decomposition independence (P ranks write, 1 or Q read), the errors a user sees,
// and a GridWriter file read back with the plain HDF5 C API.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <mpi.h>
#include <stdlib.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "common/error.hpp"
#include "common/h5_handle.hpp"
#include "fluid/cell_field.hpp"
#include "fluid/checkpoint.hpp"
#include "fluid/decomposition.hpp"
#include "fluid/grid_writer.hpp"

namespace urosim::fluid {
namespace {

namespace fs = std::filesystem;

int world_rank() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

int world_size() {
  int n = 0;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

std::uint64_t bits(double v) {
  return std::bit_cast<std::uint64_t>(v);
}

// Values that a conversion or a float round trip would change: -0, subnormals, a NaN with a
// payload, the largest double, and thirds that no decimal prints exactly. Field f, global cell.
double value(int f, int i, int j, int k) {
  const long n = ((static_cast<long>(k) * 64 + j) * 64 + i) * 8 + f;
  switch (n % 6) {
    case 0:
      return -0.0;
    case 1:
      return std::numeric_limits<double>::denorm_min() * static_cast<double>(n);
    case 2:
      return std::bit_cast<double>(std::uint64_t{0x7ff8000000000000} + static_cast<unsigned>(n));
    case 3:
      return std::numeric_limits<double>::max() / static_cast<double>(n);
    default:
      return static_cast<double>(n) / 3.0 + std::sin(static_cast<double>(n));
  }
}

// The box of face component d: the cells plus the upper wall's faces (none across a periodic
// face, where the first face stands for the last).
Box face_box(const Decomposition& dec, int d) {
  Box b = dec.local();
  if (!dec.periodic()[d] && b.hi[d] == dec.cells()[d]) b.hi[d] += 1;
  return b;
}

// A field over one box (a whole-box decomposition's patch).
PatchField over(const Box& b, int ghosts) {
  return PatchField(std::vector<Box>{b}, ghosts);
}

std::array<int, 3> face_extent(const Decomposition& dec, int d) {
  auto e = dec.cells();
  if (!dec.periodic()[d]) e[d] += 1;
  return e;
}

void fill(PatchField& f, int id) {
  assign(f, [&](int i, int j, int k) { return value(id, i, j, k); });
}

/// The fields of a 13 x 7 x 5 grid (walls in x and z, periodic in y): a cell field and the two
/// face components that differ from it in extent. Filled with value(), or with a sentinel.
struct Fields {
  PatchField p, ux, uz;
  explicit Fields(const Decomposition& dec)
      : p(dec.patches(), 1), ux(over(face_box(dec, 0), 1)), uz(over(face_box(dec, 2), 2)) {}
  std::vector<CheckpointField> list(const Decomposition& dec) {
    return {
        {"p", &p, dec.cells()}, {"ux", &ux, face_extent(dec, 0)}, {"uz", &uz, face_extent(dec, 2)}};
  }
  void fill_values() {
    fill(p, 0);
    fill(ux, 1);
    fill(uz, 2);
  }
};

/// Every cell of f's patches holds value(id) bit for bit; the ghosts still hold `ghost`.
void expect_values(const PatchField& pf, int id, double ghost, const char* name) {
  long wrong = 0, ghosts_touched = 0;
  for (const CellField& f : pf)
    for_each_cell(f.grown(), [&](int i, int j, int k) {
      if (f.box().contains(i, j, k))
        wrong += bits(f(i, j, k)) != bits(value(id, i, j, k));
      else
        ghosts_touched += bits(f(i, j, k)) != bits(ghost);
    });
  EXPECT_EQ(wrong, 0) << name;
  EXPECT_EQ(ghosts_touched, 0) << name;
}

void expect_fields(Fields& f, double ghost) {
  expect_values(f.p, 0, ghost, "p");
  expect_values(f.ux, 1, ghost, "ux");
  expect_values(f.uz, 2, ghost, "uz");
}

void set_all(Fields& f, double v) {
  for (PatchField* pf : {&f.p, &f.ux, &f.uz})
    for (CellField& c : *pf)
      std::fill(c.data().begin(), c.data().end(), v);
}

const std::array<int, 3> kCells{13, 7, 5};
const std::array<bool, 3> kPeriodic{false, true, false};
const std::map<std::string, double> kScalars{{"time", 0.1}, {"step", 42}, {"dt", 1e-4 / 3}};

void expect_scalars(const std::map<std::string, double>& got) {
  ASSERT_EQ(got.size(), kScalars.size());
  for (const auto& [name, v] : kScalars) {
    ASSERT_EQ(got.count(name), 1u) << name;
    EXPECT_EQ(bits(got.at(name)), bits(v)) << name;
  }
}

/// A directory under /tmp unique to this run: rank 0 makes it, every rank learns its name.
class GridIo : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string name;
    if (world_rank() == 0) {
      std::string pattern = "/tmp/urosim_grid_io_XXXXXX";
      ASSERT_NE(mkdtemp(pattern.data()), nullptr);
      name = pattern;
    }
    int n = static_cast<int>(name.size());
    MPI_Bcast(&n, 1, MPI_INT, 0, MPI_COMM_WORLD);
    name.resize(static_cast<std::size_t>(n));
    MPI_Bcast(name.data(), n, MPI_CHAR, 0, MPI_COMM_WORLD);
    dir_ = name;
  }
  void TearDown() override {
    MPI_Barrier(MPI_COMM_WORLD);
    if (world_rank() == 0) fs::remove_all(dir_);
  }
  fs::path dir_;
};

/// The message of the InputError that f throws, or "" (with a failure) when it throws none.
template <typename F>
std::string input_error(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return {};
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

TEST_F(GridIo, CheckpointRoundTripIsBitExactOnUnevenBoxes) {
  const Decomposition dec(MPI_COMM_WORLD, kCells, kPeriodic);
  const fs::path file = dir_ / "out" / "cp.h5";
  Fields out(dec);
  set_all(out, 7.0);
  out.fill_values();
  write_checkpoint(file, dec, out.list(dec), kScalars);
  EXPECT_TRUE(fs::is_regular_file(file));
  EXPECT_FALSE(fs::exists(fs::path(file.string() + ".tmp")));

  Fields in(dec);
  const double sentinel = -123.25;
  set_all(in, sentinel);
  // Keys given are required; every stored scalar comes back.
  std::map<std::string, double> scalars{{"time", 0.0}, {"dt", 0.0}};
  read_checkpoint(file, dec, in.list(dec), scalars);
  expect_fields(in, sentinel);
  expect_scalars(scalars);
}

// Rank 0 alone, on a communicator of its own: reads what all ranks wrote, then writes what all
// ranks read. Kept in one function so that a failed ASSERT still reaches the world's barrier.
void alone_on_rank_0(const fs::path& written_by_all, const fs::path& written_alone) {
  MPI_Comm self = MPI_COMM_NULL;
  MPI_Comm_split(MPI_COMM_WORLD, world_rank() == 0 ? 0 : MPI_UNDEFINED, 0, &self);
  if (self == MPI_COMM_NULL) return;
  {
    const Decomposition one(self, kCells, kPeriodic);
    EXPECT_EQ(one.local().num_cells(), 13L * 7 * 5);
    Fields in(one);
    set_all(in, 0.5);
    std::map<std::string, double> scalars;
    EXPECT_NO_THROW(read_checkpoint(written_by_all, one, in.list(one), scalars));
    expect_fields(in, 0.5);
    expect_scalars(scalars);

    Fields out(one);
    out.fill_values();
    EXPECT_NO_THROW(write_checkpoint(written_alone, one, out.list(one), kScalars));
  }
  MPI_Comm_free(&self);
}

TEST_F(GridIo, CheckpointIsDecompositionIndependent) {
  const fs::path by_all = dir_ / "all.h5", alone = dir_ / "alone.h5";
  {
    const Decomposition dec(MPI_COMM_WORLD, kCells, kPeriodic);
    Fields out(dec);
    out.fill_values();
    write_checkpoint(by_all, dec, out.list(dec), kScalars);
  }
  alone_on_rank_0(by_all, alone);
  MPI_Barrier(MPI_COMM_WORLD);

  // One rank's checkpoint, read back on all ranks, split along x only (on 4 ranks not the
  // default 2 x 2 x 1 of the writers above either).
  const Decomposition slabs(MPI_COMM_WORLD, kCells, kPeriodic, {world_size(), 1, 1});
  Fields in(slabs);
  set_all(in, 0.5);
  std::map<std::string, double> scalars;
  read_checkpoint(alone, slabs, in.list(slabs), scalars);
  expect_fields(in, 0.5);
  expect_scalars(scalars);
}

TEST_F(GridIo, CheckpointErrorsNameTheFileAndWhatWasExpected) {
  const fs::path file = dir_ / "cp.h5";
  const Decomposition dec(MPI_COMM_WORLD, kCells, kPeriodic);
  PatchField u(dec.patches(), 0);
  fill(u, 0);
  write_checkpoint(file, dec, {{"u", &u, dec.cells()}}, {{"time", 1.0}});

  // Another grid: one cell more in x.
  const Decomposition wider(MPI_COMM_WORLD, {14, 7, 5}, kPeriodic);
  PatchField v(wider.patches(), 0);
  std::map<std::string, double> scalars;
  std::string e = input_error([&] {
    read_checkpoint(file, wider, {{"u", &v, wider.cells()}}, scalars);
  });
  EXPECT_TRUE(contains(e, "checkpoint " + file.string() + ": field 'u' has 13 x 7 x 5 cells, " +
                              "the scene's grid needs 14 x 7 x 5"))
      << e;

  const fs::path missing = dir_ / "nowhere" / "cp.h5";
  e = input_error([&] { read_checkpoint(missing, dec, {{"u", &u, dec.cells()}}, scalars); });
  EXPECT_TRUE(contains(e, "checkpoint " + missing.string() + ": no such file")) << e;

  e = input_error([&] { read_checkpoint(file, dec, {{"w", &u, dec.cells()}}, scalars); });
  EXPECT_TRUE(contains(e, file.string() + ": no field 'w' (it holds u)")) << e;

  std::map<std::string, double> want_dt{{"dt", 0.0}};
  e = input_error([&] { read_checkpoint(file, dec, {{"u", &u, dec.cells()}}, want_dt); });
  EXPECT_TRUE(contains(e, file.string() + ": no scalar 'dt' (it holds time)")) << e;

  // A text file, and an HDF5 file that is not ours.
  const fs::path text = dir_ / "notes.h5", other = dir_ / "other.h5";
  if (world_rank() == 0) {
    std::ofstream(text) << "not HDF5\n";
    H5Handle h(H5Fcreate(other.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose,
               "creating other.h5");
  }
  MPI_Barrier(MPI_COMM_WORLD);
  e = input_error([&] { read_checkpoint(text, dec, {{"u", &u, dec.cells()}}, scalars); });
  EXPECT_TRUE(contains(e, text.string() + ": not an HDF5 file")) << e;
  e = input_error([&] { read_checkpoint(other, dec, {{"u", &u, dec.cells()}}, scalars); });
  EXPECT_TRUE(contains(e, other.string() + ": not a urosim checkpoint")) << e;
}

TEST_F(GridIo, CheckpointRejectsBoxesThatDoNotTileOnEveryRank) {
  const Decomposition dec(MPI_COMM_WORLD, kCells, kPeriodic);
  // The last rank's box reaches a face beyond the upper wall's: every rank throws, none waits in
  // HDF5.
  Box b = face_box(dec, 0);
  if (dec.rank() == dec.size() - 1 && b.hi[0] == kCells[0] + 1) b.hi[0] += 1;
  PatchField ux = over(b, 0);
  EXPECT_THROW(write_checkpoint(dir_ / "bad.h5", dec, {{"ux", &ux, face_extent(dec, 0)}}, {}),
               std::logic_error);
  // Rank 0 holds its patch twice: more cells than the extent (overlapping writes), on every rank.
  std::vector<Box> boxes{dec.local()};
  if (dec.rank() == 0) boxes.push_back(dec.local());
  PatchField p(boxes, 0);
  EXPECT_THROW(write_checkpoint(dir_ / "bad.h5", dec, {{"p", &p, dec.cells()}}, {}),
               std::logic_error);
  std::map<std::string, double> scalars;
  EXPECT_THROW(read_checkpoint(dir_ / "bad.h5", dec, {{"p", &p, dec.cells()}}, scalars),
               std::logic_error);
}

// p = t + i + 100 j + 10000 k, and u = (p, 2 p, 3 p): each cell's value says where it is.
double p_at(double t, int i, int j, int k) {
  return t + i + 100.0 * j + 10000.0 * k;
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int count(const std::string& s, const std::string& part) {
  int n = 0;
  for (auto at = s.find(part); at != std::string::npos; at = s.find(part, at + 1))
    ++n;
  return n;
}

std::vector<double> read_dataset(hid_t file, const std::string& path, std::vector<hsize_t>& dims) {
  H5Handle set(H5Dopen2(file, path.c_str(), H5P_DEFAULT), H5Dclose, "opening " + path);
  H5Handle space(H5Dget_space(set.get()), H5Sclose, "space of " + path);
  dims.assign(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space.get())), 0);
  H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  std::vector<double> v(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space.get())));
  EXPECT_GE(H5Dread(set.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), 0);
  return v;
}

double read_time(hid_t file, const std::string& group) {
  H5Handle attr(H5Aopen_by_name(file, group.c_str(), "time", H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
                "opening time of " + group);
  double t = -1;
  EXPECT_GE(H5Aread(attr.get(), H5T_NATIVE_DOUBLE, &t), 0);
  return t;
}

// Rank 0, after the writer closed the file: a serial open with the default driver.
void check_written_file(const fs::path& h5) {
  H5Handle file(H5Fopen(h5.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose,
                "opening " + h5.string());
  EXPECT_EQ(read_time(file.get(), "/step_000000"), 0.0);
  EXPECT_EQ(read_time(file.get(), "/step_000001"), 0.5);
  std::vector<hsize_t> dims;
  const auto p = read_dataset(file.get(), "/step_000001/p", dims);
  ASSERT_EQ(dims, (std::vector<hsize_t>{5, 7, 13}));
  const auto u = read_dataset(file.get(), "/step_000001/u", dims);
  ASSERT_EQ(dims, (std::vector<hsize_t>{5, 7, 13, 3}));
  const auto p0 = read_dataset(file.get(), "/step_000000/p", dims);
  for (const auto& [i, j, k] :
       {std::array<int, 3>{0, 0, 0}, {12, 6, 4}, {6, 3, 2}, {11, 1, 3}, {0, 6, 4}, {12, 0, 0}}) {
    const std::size_t n = (static_cast<std::size_t>(k) * 7 + j) * 13 + i;
    EXPECT_EQ(p[n], p_at(0.5, i, j, k)) << i << " " << j << " " << k;
    EXPECT_EQ(p0[n], p_at(0.0, i, j, k)) << i << " " << j << " " << k;
    for (int c = 0; c < 3; ++c)
      EXPECT_EQ(u[3 * n + c], (c + 1) * p_at(0.5, i, j, k))
          << i << " " << j << " " << k << " " << c;
  }
  // Every cell, too: a misplaced box or slab would show somewhere.
  long wrong = 0;
  for (int k = 0; k < 5; ++k)
    for (int j = 0; j < 7; ++j)
      for (int i = 0; i < 13; ++i) {
        const std::size_t n = (static_cast<std::size_t>(k) * 7 + j) * 13 + i;
        wrong += p[n] != p_at(0.5, i, j, k);
        for (int c = 0; c < 3; ++c)
          wrong += u[3 * n + c] != (c + 1) * p_at(0.5, i, j, k);
      }
  EXPECT_EQ(wrong, 0);
}

// Vectors go in slabs of planes: one slab a patch (the default), or one plane a slab, so that
// ranks make different numbers of writes of their own (5 planes over up to 4 ranks).
class GridWriterSlabs : public GridIo, public ::testing::WithParamInterface<long> {};

TEST_P(GridWriterSlabs, WritesStepsThatTheHdf5ApiAndTheIndexAgreeOn) {
  const Decomposition dec(MPI_COMM_WORLD, kCells, kPeriodic);
  PatchField p(dec.patches(), 1), ux(dec.patches(), 0), uy(dec.patches(), 0), uz(dec.patches(), 0);
  auto set = [&](double t) {
    for_each_cell(dec.local(), [&](int i, int j, int k) {
      p[0](i, j, k) = p_at(t, i, j, k);
      ux[0](i, j, k) = p_at(t, i, j, k);
      uy[0](i, j, k) = 2 * p_at(t, i, j, k);
      uz[0](i, j, k) = 3 * p_at(t, i, j, k);
    });
  };
  const std::vector<GridField> fields{GridField::scalar("p", p),
                                      GridField::vector("u", {&ux, &uy, &uz})};
  fs::path h5, xdmf;
  {
    GridWriter writer(dec, {-1.5, 0.25, 2.0}, {0.1, 0.2, 0.3}, dir_ / "viz", "fluid", GetParam());
    h5 = writer.h5_path();
    xdmf = writer.xdmf_path();
    set(0.0);
    writer.write(0.0, fields);
    // The index lists exactly the steps written so far.
    if (world_rank() == 0) {
      EXPECT_EQ(count(read_text(xdmf), "<Grid Name=\"step_"), 1);
    }
    set(0.5);
    writer.write(0.5, fields);
    EXPECT_EQ(writer.steps_written(), 2);
  }
  if (world_rank() == 0) {
    check_written_file(h5);
    const std::string x = read_text(xdmf);
    EXPECT_FALSE(fs::exists(fs::path(xdmf.string() + ".tmp")));
    EXPECT_EQ(count(x, "<Grid Name=\"step_"), 2);
    EXPECT_TRUE(contains(x, "CollectionType=\"Temporal\"")) << x;
    EXPECT_TRUE(contains(x, "<Time Value=\"0.5\"/>")) << x;
    EXPECT_EQ(count(x, "TopologyType=\"3DCoRectMesh\" Dimensions=\"6 8 14\""), 2) << x;
    EXPECT_EQ(count(x, "GeometryType=\"ORIGIN_DXDYDZ\""), 2) << x;
    EXPECT_TRUE(contains(x, ">2 0.25 -1.5</DataItem>")) << x;
    EXPECT_TRUE(contains(x, ">0.3 0.2 0.1</DataItem>")) << x;
    EXPECT_EQ(count(x, "Center=\"Cell\""), 4) << x;
    EXPECT_TRUE(contains(x,
                         "Dimensions=\"5 7 13\" NumberType=\"Float\" Precision=\"8\" "
                         "Format=\"HDF\">fluid.h5:/step_000001/p<"))
        << x;
    EXPECT_TRUE(contains(x, "AttributeType=\"Vector\"")) << x;
    EXPECT_TRUE(contains(x,
                         "Dimensions=\"5 7 13 3\" NumberType=\"Float\" Precision=\"8\" "
                         "Format=\"HDF\">fluid.h5:/step_000001/u<"))
        << x;
    EXPECT_TRUE(contains(x, "</Xdmf>")) << x;
  }
}

INSTANTIATE_TEST_SUITE_P(GridIo, GridWriterSlabs, ::testing::Values(1L << 20, 1L));

// Two cells in z over 3 or 4 ranks along z: some ranks own none, and still take part in every
// collective call with an empty selection.
TEST_F(GridIo, RanksWithoutCellsTakePart) {
  if (world_size() < 3) GTEST_SKIP() << "needs 3 ranks";
  const Decomposition dec(MPI_COMM_WORLD, {6, 5, 2}, {false, false, false}, {1, 1, world_size()},
                          0);
  PatchField p(dec.patches(), 1);
  fill(p, 0);
  write_checkpoint(dir_ / "cp.h5", dec, {{"p", &p, dec.cells()}}, {{"time", 2.0}});
  PatchField q(dec.patches(), 1);
  std::map<std::string, double> scalars;
  read_checkpoint(dir_ / "cp.h5", dec, {{"p", &q, dec.cells()}}, scalars);
  expect_values(q, 0, 0.0, "p");
  EXPECT_EQ(scalars.at("time"), 2.0);

  fs::path h5;
  {
    GridWriter writer(dec, {0, 0, 0}, {1, 1, 1}, dir_, "sparse");
    h5 = writer.h5_path();
    writer.write(1.0, {GridField::scalar("p", p)});
  }
  if (world_rank() == 0) {
    H5Handle file(H5Fopen(h5.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "opening sparse.h5");
    std::vector<hsize_t> dims;
    const auto v = read_dataset(file.get(), "/step_000000/p", dims);
    ASSERT_EQ(dims, (std::vector<hsize_t>{2, 5, 6}));
    long wrong = 0;
    for (int k = 0; k < 2; ++k)
      for (int j = 0; j < 5; ++j)
        for (int i = 0; i < 6; ++i)
          wrong +=
              bits(v[(static_cast<std::size_t>(k) * 5 + j) * 6 + i]) != bits(value(0, i, j, k));
    EXPECT_EQ(wrong, 0);
  }
}

TEST_F(GridIo, GridWriterRejectsAWrongBoxOnEveryRank) {
  const Decomposition dec(MPI_COMM_WORLD, kCells, kPeriodic);
  GridWriter writer(dec, {0, 0, 0}, {1, 1, 1}, dir_, "bad");
  Box b = dec.local();
  if (dec.rank() == dec.size() - 1) b.hi[0] += 1;  // a face box, not the cells
  PatchField p = over(b, 0);
  EXPECT_THROW(writer.write(0.0, {GridField::scalar("p", p)}), std::logic_error);
  EXPECT_EQ(writer.steps_written(), 0);
}

}  // namespace
}  // namespace urosim::fluid
