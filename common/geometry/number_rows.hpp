#pragma once
/// Rows of numbers from the small CSV files of the geometry (centre lines, contours): commas or
/// blanks between values, '#' starts a comment, blank lines skipped.
#include <filesystem>
#include <string>
#include <vector>

namespace urosim::geometry {

struct NumberRow {
  int line = 0;                ///< 1-based line number in the file, for messages
  std::vector<double> values;  ///< `columns` finite numbers
};

/// Reads every non-blank row of `file`, each exactly `columns` finite numbers.
/// @param what      the file's role in messages ("centre line file")
/// @param expected  what a row should hold, in messages ("'x, y, z' (three finite numbers, cm)")
/// @throws InputError "<file>: <what> not found", or "<file>:<line>: expected <expected>, got
/// '...'".
std::vector<NumberRow> read_number_rows(const std::filesystem::path& file, const std::string& what,
                                        std::size_t columns, const std::string& expected);

}  // namespace urosim::geometry
