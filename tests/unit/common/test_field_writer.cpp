#include "common/field_writer.hpp"

#include "common/error.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace urosim {
namespace {

class FieldWriterTest : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("urosim_fields_" + std::to_string(::getpid()) + "_" +
            testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  static std::string read(const std::filesystem::path& f) {
    std::ifstream in(f);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

  std::filesystem::path dir_;
};

/// Reads a whole 2-D dataset; dims gives its shape.
template <typename T>
std::vector<T> read_dataset(const std::filesystem::path& h5, const std::string& name,
                            hid_t mem_type, std::vector<hsize_t>& dims) {
  std::vector<T> out;
  const hid_t file = H5Fopen(h5.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  EXPECT_GE(file, 0) << h5;
  if (file < 0) return out;
  const hid_t set = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
  EXPECT_GE(set, 0) << name;
  if (set >= 0) {
    const hid_t space = H5Dget_space(set);
    dims.assign(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space)), 0);
    H5Sget_simple_extent_dims(space, dims.data(), nullptr);
    hsize_t n = 1;
    for (hsize_t d : dims)
      n *= d;
    out.resize(n);
    if (n > 0) {
      EXPECT_GE(H5Dread(set, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), 0);
    }
    H5Sclose(space);
    H5Dclose(set);
  }
  H5Fclose(file);
  return out;
}

bool has_dataset(const std::filesystem::path& h5, const std::string& path) {
  const hid_t file = H5Fopen(h5.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) return false;
  bool ok = true;
  // Each link of the path must exist before the next is asked for.
  std::size_t pos = 0;
  while (ok && (pos = path.find('/', pos + 1)) != std::string::npos)
    ok = H5Lexists(file, path.substr(0, pos).c_str(), H5P_DEFAULT) > 0;
  ok = ok && H5Lexists(file, path.c_str(), H5P_DEFAULT) > 0;
  H5Fclose(file);
  return ok;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1))
    ++n;
  return n;
}

TEST_F(FieldWriterTest, TwoTetsTwoStepsReadBack) {
  // Two tets sharing the face 1-2-3.
  const std::vector<int> tets = {0, 1, 2, 3, 1, 2, 3, 4};
  const std::size_t nodes = 5;
  TetFieldWriter w(dir_, "solid", nodes, tets);
  EXPECT_EQ(w.steps_written(), 0);
  EXPECT_EQ(w.xdmf_path(), dir_ / "solid.xdmf");

  for (int k = 0; k < 2; ++k) {
    std::vector<double> x(3 * nodes), v(3 * nodes), p(nodes), stress(9 * 2), j(2);
    for (std::size_t i = 0; i < x.size(); ++i)
      x[i] = 0.1 * static_cast<double>(i) + k;
    for (std::size_t i = 0; i < v.size(); ++i)
      v[i] = -1.0 / (1.0 + static_cast<double>(i)) - k;
    for (std::size_t i = 0; i < p.size(); ++i)
      p[i] = 1e5 + static_cast<double>(i) + k;
    for (std::size_t i = 0; i < stress.size(); ++i)
      stress[i] = 0.3 * static_cast<double>(i) * k;
    j = {1.0 + k, 1.0 / 3.0};
    w.write(0.5 * k, x, {{"velocity", 3, v}, {"pressure", 1, p}},
            {{"stress", 9, stress}, {"J", 1, j}});
    EXPECT_EQ(w.steps_written(), k + 1);

    const auto h5 = dir_ / "solid.h5";
    std::vector<hsize_t> dims;
    const auto topo = read_dataset<int>(h5, "/mesh/topology", H5T_NATIVE_INT, dims);
    EXPECT_EQ(dims, (std::vector<hsize_t>{2, 4}));
    EXPECT_EQ(topo, tets);
    const std::string step = "/step_" + std::to_string(k);
    EXPECT_EQ(read_dataset<double>(h5, step + "/positions", H5T_NATIVE_DOUBLE, dims), x);
    EXPECT_EQ(dims, (std::vector<hsize_t>{5, 3}));
    EXPECT_EQ(read_dataset<double>(h5, step + "/point/velocity", H5T_NATIVE_DOUBLE, dims), v);
    EXPECT_EQ(dims, (std::vector<hsize_t>{5, 3}));
    EXPECT_EQ(read_dataset<double>(h5, step + "/point/pressure", H5T_NATIVE_DOUBLE, dims), p);
    EXPECT_EQ(dims, (std::vector<hsize_t>{5, 1}));
    EXPECT_EQ(read_dataset<double>(h5, step + "/cell/stress", H5T_NATIVE_DOUBLE, dims), stress);
    EXPECT_EQ(dims, (std::vector<hsize_t>{2, 9}));
    EXPECT_EQ(read_dataset<double>(h5, step + "/cell/J", H5T_NATIVE_DOUBLE, dims), j);
  }

  const std::string xdmf = read(dir_ / "solid.xdmf");
  EXPECT_EQ(count(xdmf, "CollectionType=\"Temporal\""), 1u);
  // The collection plus one uniform grid per step.
  EXPECT_EQ(count(xdmf, "<Grid Name="), 3u);
  EXPECT_EQ(count(xdmf, "GridType=\"Uniform\""), 2u);
  EXPECT_EQ(count(xdmf, "TopologyType=\"Tetrahedron\""), 2u);
  EXPECT_NE(xdmf.find("<Time Value=\"0.5\"/>"), std::string::npos);
  EXPECT_NE(xdmf.find("AttributeType=\"Tensor\" Center=\"Cell\""), std::string::npos);
  EXPECT_NE(xdmf.find("Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\""),
            std::string::npos);
  EXPECT_EQ(xdmf.find(dir_.string()), std::string::npos) << "the .h5 must be named relatively";

  // Every reference names a dataset that exists, with the shape the DataItem claims.
  const std::regex item(
      "<DataItem Dimensions=\"(\\d+) (\\d+)\"[^>]*Format=\"HDF\">([^:<]+):([^<]+)<");
  std::size_t items = 0;
  for (std::sregex_iterator it(xdmf.begin(), xdmf.end(), item), end; it != end; ++it, ++items) {
    const std::string file = (*it)[3], path = (*it)[4];
    EXPECT_EQ(file, "solid.h5");
    ASSERT_TRUE(has_dataset(dir_ / file, path)) << path;
    std::vector<hsize_t> dims;
    read_dataset<double>(dir_ / file, path, H5T_NATIVE_DOUBLE, dims);
    EXPECT_EQ(dims, (std::vector<hsize_t>{std::stoull((*it)[1]), std::stoull((*it)[2])})) << path;
  }
  EXPECT_EQ(items, 2u * 6u);  // topology, positions, 2 point and 2 cell fields per step
  EXPECT_FALSE(std::filesystem::exists(dir_ / "solid.xdmf.tmp"));
}

TEST_F(FieldWriterTest, PointCloudIsPolyvertex) {
  const std::size_t nodes = 4;
  TetFieldWriter w(dir_, "ib_points", nodes, {});
  std::vector<double> x = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  std::vector<double> f = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  w.write(0.0, x, {{"force", 3, f}}, {});
  w.write(1e-4, x, {{"force", 3, f}}, {});
  EXPECT_EQ(w.steps_written(), 2);

  std::vector<hsize_t> dims;
  EXPECT_EQ(
      read_dataset<double>(dir_ / "ib_points.h5", "/step_1/point/force", H5T_NATIVE_DOUBLE, dims),
      f);
  EXPECT_EQ(
      read_dataset<double>(dir_ / "ib_points.h5", "/step_1/positions", H5T_NATIVE_DOUBLE, dims), x);
  const auto topo =
      read_dataset<int>(dir_ / "ib_points.h5", "/mesh/topology", H5T_NATIVE_INT, dims);
  EXPECT_EQ(topo, (std::vector<int>{0, 1, 2, 3}));

  const std::string xdmf = read(w.xdmf_path());
  EXPECT_EQ(count(xdmf, "TopologyType=\"Polyvertex\""), 2u);
  EXPECT_EQ(count(xdmf, "Tetrahedron"), 0u);
  EXPECT_EQ(count(xdmf, "<Grid Name="), 3u);
  EXPECT_NE(xdmf.find("<Time Value=\"1e-04\"/>"), std::string::npos);
  EXPECT_NE(xdmf.find("ib_points.h5:/step_1/point/force"), std::string::npos);
}

TEST_F(FieldWriterTest, WrongSizesAreRejected) {
  const std::vector<int> tets = {0, 1, 2, 3};
  TetFieldWriter w(dir_, "m", 4, tets);
  std::vector<double> x(12), short_field(3);
  EXPECT_THROW(w.write(0, std::span<const double>(x).first(9), {}, {}), std::logic_error);
  EXPECT_THROW(w.write(0, x, {{"p", 1, short_field}}, {}), std::logic_error);
  EXPECT_EQ(w.steps_written(), 0);
  const std::vector<int> bad = {0, 1, 2, 7};
  EXPECT_THROW(TetFieldWriter w2(dir_, "bad", 4, bad), InputError);
}

TEST_F(FieldWriterTest, CsvHasHeaderAndFullPrecisionRows) {
  std::filesystem::create_directories(dir_);
  const auto file = dir_ / "probes.csv";
  {
    CsvWriter csv(file, {"t", "pressure", "force (dyn, total)"});
    csv.row({0.0, 0.1234567890123, 1.0 / 3.0});
    const std::vector<double> r = {1e-5, -2.5, 1e20};
    csv.row(r);
    // Flushed per row: readable before the writer goes away.
    EXPECT_EQ(read(file),
              "t,pressure,\"force (dyn, total)\"\n0,0.1234567890123,0.3333333333333333\n"
              "1e-05,-2.5,1e+20\n");
    EXPECT_THROW(csv.row({1.0, 2.0}), std::logic_error);
  }
}

}  // namespace
}  // namespace urosim
