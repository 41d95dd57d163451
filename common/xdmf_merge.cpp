#include "common/xdmf_merge.hpp"

#include <fstream>
#include <sstream>
#include <string>

#include "common/error.hpp"

namespace urosim {

void merge_xdmf(const std::vector<std::filesystem::path>& parts, const std::filesystem::path& out) {
  std::string grids;
  for (const auto& part : parts) {
    if (!std::filesystem::exists(part)) continue;
    std::ifstream in(part);
    std::stringstream text;
    text << in.rdbuf();
    const std::string s = text.str();
    const auto open = s.find("<Domain>"), close = s.rfind("</Domain>");
    if (open == std::string::npos || close == std::string::npos || close < open)
      throw RunError(cat("xdmf merge: ", part.string(), " has no <Domain>"));
    grids += s.substr(open + 8, close - open - 8);
  }
  const auto tmp = out.string() + ".part";
  {
    std::ofstream file(tmp);
    file << "<?xml version=\"1.0\" ?>\n"
         << "<Xdmf Version=\"3.0\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n  <Domain>"
         << grids << "</Domain>\n</Xdmf>\n";
    if (!file) throw RunError(cat("xdmf merge: cannot write ", tmp));
  }
  std::filesystem::rename(tmp, out);
}

}  // namespace urosim
