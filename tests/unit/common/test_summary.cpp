#include "common/summary.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

namespace urosim {
namespace {

class SummaryTest : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("urosim_summary_" + std::to_string(::getpid()) + "_" +
            testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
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

TEST_F(SummaryTest, FreshSummaryIsOkWithNullError) {
  Summary s("healthy_ureter");
  s.write(dir_ / "summary.yaml");
  const YAML::Node y = YAML::LoadFile((dir_ / "summary.yaml").string());
  EXPECT_EQ(y["scene"].as<std::string>(), "healthy_ureter");
  EXPECT_EQ(y["status"].as<std::string>(), "ok");
  ASSERT_TRUE(y["error"]);
  EXPECT_TRUE(y["error"].IsNull());
  EXPECT_FALSE(std::filesystem::exists(dir_ / "summary.yaml.tmp"));
}

TEST_F(SummaryTest, RoundTripKeepsValuesOrderAndFullPrecision) {
  Summary s("001");  // a scene name that a reader would take for a number unless quoted
  s.set_wall_seconds(812.4);
  s.set("steps", "fluid", 10000L);
  s.set("steps", "solid", 100000);  // an int: must not be ambiguous
  s.set("resolution", "solid_elements", std::size_t{6700});
  s.result("peak_contact_pressure_mmHg", 0.1234567890123);
  s.result("one_third", 1.0 / 3.0);
  s.result("big", 1e20);
  s.result("whole", 1000.0);
  s.set("files", "fields", "fields.xdmf");  // a literal: must not become a bool
  s.set("files", "note", std::string("true"));
  s.set("flags", "converged", true);
  s.set_list("files", "plots", {"pressure_vs_time.png", "reflux.png"});
  EXPECT_FALSE(s.failed());
  s.write(dir_ / "summary.yaml");

  const YAML::Node y = YAML::LoadFile((dir_ / "summary.yaml").string());
  EXPECT_EQ(y["scene"].as<std::string>(), "001");
  EXPECT_EQ(y["scene"].Tag(), "!") << "scene must be quoted:\n" << read(dir_ / "summary.yaml");
  EXPECT_EQ(y["wall_seconds"].as<double>(), 812.4);
  EXPECT_EQ(y["steps"]["fluid"].as<long>(), 10000);
  EXPECT_EQ(y["steps"]["solid"].as<long>(), 100000);
  EXPECT_EQ(y["resolution"]["solid_elements"].as<long>(), 6700);
  EXPECT_EQ(y["results"]["peak_contact_pressure_mmHg"].as<double>(), 0.1234567890123);
  EXPECT_EQ(y["results"]["one_third"].as<double>(), 1.0 / 3.0);
  EXPECT_EQ(y["results"]["big"].as<double>(), 1e20);
  EXPECT_EQ(y["results"]["whole"].Scalar(), "1000.0");  // stays a float for YAML 1.1 readers
  EXPECT_EQ(y["results"]["big"].Scalar(), "1.0e+20");
  EXPECT_EQ(y["files"]["fields"].as<std::string>(), "fields.xdmf");
  EXPECT_EQ(y["files"]["note"].Tag(), "!");
  EXPECT_EQ(y["flags"]["converged"].as<bool>(), true);
  ASSERT_TRUE(y["files"]["plots"].IsSequence());
  EXPECT_EQ(y["files"]["plots"][1].as<std::string>(), "reflux.png");

  // Sections in the order first set, after the fixed head.
  std::vector<std::string> keys;
  for (const auto& kv : y)
    keys.push_back(kv.first.as<std::string>());
  const std::vector<std::string> expected = {"scene",        "status", "error",
                                             "wall_seconds", "steps",  "resolution",
                                             "results",      "files",  "flags"};
  EXPECT_EQ(keys, expected);
}

TEST_F(SummaryTest, FailedCarriesOneLineErrorAndCanBeReset) {
  Summary s("blowup");
  s.set_failed("solid: dt 1e-3 s above the stable limit\nreduce solid.dt");
  EXPECT_TRUE(s.failed());
  s.write(dir_ / "summary.yaml");
  const YAML::Node y = YAML::LoadFile((dir_ / "summary.yaml").string());
  EXPECT_EQ(y["status"].as<std::string>(), "failed");
  EXPECT_EQ(y["error"].as<std::string>(),
            "solid: dt 1e-3 s above the stable limit reduce solid.dt");

  s.set_ok();
  EXPECT_FALSE(s.failed());
  EXPECT_TRUE(s.yaml()["error"].IsNull());
}

TEST_F(SummaryTest, MergeWhenBothSidesDiedSaysSoWithoutAScene) {
  // A coupled job killed before either side wrote its summary: run merges nothing into a
  // failed summary that names both missing files.
  merge_summaries(dir_ / "summary.fluid.yaml", dir_ / "summary.solid.yaml", dir_ / "summary.yaml");
  const YAML::Node y = YAML::LoadFile((dir_ / "summary.yaml").string());
  EXPECT_TRUE(y["scene"].IsNull());
  EXPECT_EQ(y["status"].as<std::string>(), "failed");
  EXPECT_NE(y["error"].as<std::string>().find("no summary.fluid.yaml"), std::string::npos);
  EXPECT_NE(y["error"].as<std::string>().find("no summary.solid.yaml"), std::string::npos);
}

TEST_F(SummaryTest, MergeOfTwoSidesIsFailedIfOneFailed) {
  Summary fluid("healthy_ureter");
  fluid.set_wall_seconds(10.5);
  fluid.set("steps", "fluid", 100L);
  fluid.set("peak_memory_mb", "fluid", 42.0);
  fluid.result("max_wall_shear_stress", 4.2);
  fluid.set_list("files", "plots", {"a.png"});
  fluid.write(dir_ / "summary.fluid.yaml");

  Summary solid("healthy_ureter");
  solid.set_wall_seconds(12.25);
  solid.set("steps", "solid", 1000L);
  solid.set("peak_memory_mb", "solid", 7.5);
  solid.result("peak_contact_pressure_mmHg", 21.3);
  solid.set_list("files", "plots", {"a.png", "b.png"});
  solid.set_failed("solid: element 17 inverted");
  solid.write(dir_ / "summary.solid.yaml");

  merge_summaries(dir_ / "summary.fluid.yaml", dir_ / "summary.solid.yaml", dir_ / "summary.yaml");
  const YAML::Node y = YAML::LoadFile((dir_ / "summary.yaml").string());
  EXPECT_EQ(y["scene"].as<std::string>(), "healthy_ureter");
  EXPECT_EQ(y["status"].as<std::string>(), "failed");
  EXPECT_EQ(y["error"].as<std::string>(), "solid: element 17 inverted");
  EXPECT_EQ(y["wall_seconds"].as<double>(), 12.25);
  EXPECT_EQ(y["steps"]["fluid"].as<long>(), 100);
  EXPECT_EQ(y["steps"]["solid"].as<long>(), 1000);
  EXPECT_EQ(y["peak_memory_mb"]["fluid"].as<double>(), 42.0);
  EXPECT_EQ(y["peak_memory_mb"]["solid"].as<double>(), 7.5);
  EXPECT_EQ(y["results"]["max_wall_shear_stress"].as<double>(), 4.2);
  EXPECT_EQ(y["results"]["peak_contact_pressure_mmHg"].as<double>(), 21.3);
  ASSERT_EQ(y["files"]["plots"].size(), 2u);
  EXPECT_EQ(y["files"]["plots"][1].as<std::string>(), "b.png");
}

TEST_F(SummaryTest, MergeOfTwoOkSidesIsOk) {
  Summary a("s");
  a.set_wall_seconds(3);
  a.write(dir_ / "a.yaml");
  Summary b("s");
  b.set_wall_seconds(2);
  b.write(dir_ / "b.yaml");
  merge_summaries(dir_ / "a.yaml", dir_ / "b.yaml", dir_ / "summary.yaml");
  const YAML::Node y = YAML::LoadFile((dir_ / "summary.yaml").string());
  EXPECT_EQ(y["status"].as<std::string>(), "ok");
  EXPECT_TRUE(y["error"].IsNull());
  EXPECT_EQ(y["wall_seconds"].as<double>(), 3.0);
}

TEST_F(SummaryTest, MergeWithAMissingSideIsFailedAndNamesIt) {
  Summary a("s");
  a.result("x", 1.5);
  a.write(dir_ / "summary.fluid.yaml");
  merge_summaries(dir_ / "summary.fluid.yaml", dir_ / "summary.solid.yaml", dir_ / "summary.yaml");
  const YAML::Node y = YAML::LoadFile((dir_ / "summary.yaml").string());
  EXPECT_EQ(y["scene"].as<std::string>(), "s");
  EXPECT_EQ(y["status"].as<std::string>(), "failed");
  EXPECT_NE(y["error"].as<std::string>().find("summary.solid.yaml"), std::string::npos);
  EXPECT_EQ(y["results"]["x"].as<double>(), 1.5);
}

TEST(SummaryMemory, PeakMemoryIsPositiveOnLinux) {
  const double mb = peak_memory_mb();
  EXPECT_GT(mb, 0.1);
  EXPECT_LT(mb, 1e6);
}

}  // namespace
}  // namespace urosim
