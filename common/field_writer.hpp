#pragma once
/// Fields to HDF5 with an XDMF index that ParaView opens directly: an unstructured tetrahedral mesh
/// (or a point cloud, e.g. IB points) with point and cell fields over time.
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace urosim {

/// One field of a step. Layout: value c of entity i at data[i * components + c].
struct FieldView {
  std::string name;
  int components;  ///< 1 (scalar), 3 (vector) or 9 (tensor, row-major)
  std::span<const double> data;
};

/// Writes `<dir>/<stem>.h5` and `<dir>/<stem>.xdmf` (a temporal collection). The XDMF index is
/// rewritten after every step, so it always lists exactly the steps the .h5 holds.
class TetFieldWriter {
 public:
  /// @param tets  4 node indices per tetrahedron (0-based); empty for a point cloud (XDMF
  /// Polyvertex)
  TetFieldWriter(const std::filesystem::path& dir, const std::string& stem, std::size_t num_nodes,
                 std::span<const int> tets);
  ~TetFieldWriter();
  TetFieldWriter(const TetFieldWriter&) = delete;
  TetFieldWriter& operator=(const TetFieldWriter&) = delete;

  /// One time step: current node positions (3 per node, cm) and the fields.
  void write(double time, std::span<const double> positions,
             const std::vector<FieldView>& point_fields, const std::vector<FieldView>& cell_fields);

  int steps_written() const;
  std::filesystem::path xdmf_path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// A CSV time series: a header line, then one row per call; flushed per row.
class CsvWriter {
 public:
  CsvWriter(const std::filesystem::path& file, const std::vector<std::string>& columns);
  void row(std::span<const double> values);
  void row(std::initializer_list<double> values);

 private:
  std::unique_ptr<std::ofstream> out_;
  std::size_t columns_;
};

}  // namespace urosim
