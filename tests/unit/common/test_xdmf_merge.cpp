// The coupled run's one XDMF: each part's grids under one Domain, in order; a missing part is
// skipped; a part without a Domain is an error naming it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/error.hpp"
#include "common/xdmf_merge.hpp"

namespace urosim {
namespace {

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(XdmfMerge, TheGridsOfEachPartUnderOneDomain) {
  const auto dir = std::filesystem::temp_directory_path() / "urosim_xdmf_merge";
  std::filesystem::create_directories(dir);
  for (const char* name : {"a", "b"})
    std::ofstream(dir / (std::string(name) + ".xdmf"))
        << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n  <Domain>\n    <Grid Name=\"" << name
        << "\"/>\n  </Domain>\n</Xdmf>\n";
  merge_xdmf({dir / "a.xdmf", dir / "missing.xdmf", dir / "b.xdmf"}, dir / "all.xdmf");
  const std::string all = read(dir / "all.xdmf");
  const auto a = all.find("<Grid Name=\"a\"/>"), b = all.find("<Grid Name=\"b\"/>");
  ASSERT_NE(a, std::string::npos);
  ASSERT_NE(b, std::string::npos);
  EXPECT_LT(a, b);
  EXPECT_EQ(all.find("<Domain>"), all.rfind("<Domain>"));  // one Domain

  std::ofstream(dir / "bad.xdmf") << "<Xdmf/>\n";
  try {
    merge_xdmf({dir / "bad.xdmf"}, dir / "all.xdmf");
    FAIL() << "no error";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.xdmf has no <Domain>"), std::string::npos);
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace urosim
