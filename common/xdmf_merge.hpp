#pragma once
/// One XDMF of several (issue 6: the coupled run's fluid grid, solid mesh and IB points in one
/// file ParaView opens as a multiblock): the grids of each part's Domain, in order, under one
/// Domain. The parts' HDF5 paths are relative to their folder, which must be the output's.
#include <filesystem>
#include <vector>

namespace urosim {

/// Writes `out` atomically from the parts that exist (a missing part is skipped).
/// @throws RunError when a part has no Domain or `out` cannot be written.
void merge_xdmf(const std::vector<std::filesystem::path>& parts, const std::filesystem::path& out);

}  // namespace urosim
