#include "common/geometry/number_rows.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "common/error.hpp"

namespace urosim::geometry {

std::vector<NumberRow> read_number_rows(const std::filesystem::path& file, const std::string& what,
                                        std::size_t columns, const std::string& expected) {
  UROSIM_CHECK(std::filesystem::exists(file), file.string(), ": ", what, " not found");
  std::ifstream in(file);
  UROSIM_CHECK(in.good(), file.string(), ": cannot read the ", what);
  std::vector<NumberRow> rows;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    std::string body = line.substr(0, line.find('#'));
    std::replace(body.begin(), body.end(), ',', ' ');
    std::istringstream fields(body);
    NumberRow row{number, {}};
    bool ok = true;
    for (std::string token; fields >> token;) {
      char* end = nullptr;
      const double x = std::strtod(token.c_str(), &end);
      ok = ok && *end == '\0' && std::isfinite(x);
      row.values.push_back(x);
    }
    if (row.values.empty() && ok) continue;  // blank or comment line
    UROSIM_CHECK(ok && row.values.size() == columns, file.string(), ":", number, ": expected ",
                 expected, ", got '", line, "'");
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace urosim::geometry
