#include "common/log.hpp"

#include <gtest/gtest.h>

#include <thread>
#include <vector>

namespace urosim {
namespace {

std::size_t count_lines(const std::string& s) {
  std::size_t n = 0;
  for (char c : s)
    n += c == '\n';
  return n;
}

TEST(LogLine, CarriesThePrefix) {
  set_log_prefix("[solid] ");
  testing::internal::CaptureStderr();
  log_info("dt ", 0.5, " s");
  const std::string out = testing::internal::GetCapturedStderr();
  set_log_prefix("");
  EXPECT_EQ(out, "[solid] dt 0.5 s\n");
}

TEST(LogLine, ThreadsDoNotInterleaveLines) {
  set_log_prefix("[p] ");
  testing::internal::CaptureStderr();
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([t] {
      for (int i = 0; i < 50; ++i)
        log_line("thread " + std::to_string(t) + " line");
    });
  for (auto& th : threads)
    th.join();
  const std::string out = testing::internal::GetCapturedStderr();
  set_log_prefix("");
  EXPECT_EQ(count_lines(out), 200u);
  std::size_t pos = 0;
  while (pos < out.size()) {
    const auto nl = out.find('\n', pos);
    const std::string line = out.substr(pos, nl - pos);
    EXPECT_EQ(line.rfind("[p] thread ", 0), 0u) << line;
    EXPECT_EQ(line.substr(line.size() - 5), " line") << line;
    pos = nl + 1;
  }
}

TEST(LogTimers, AccumulateAndDefaultToZero) {
  Timers timers;
  timers.add("contact", 0.25);
  timers.add("contact", 0.5);
  EXPECT_DOUBLE_EQ(timers.total("contact"), 0.75);
  EXPECT_EQ(timers.total("nothing"), 0.0);
  { ScopedTimer scope(timers, "scope"); }
  EXPECT_GE(timers.total("scope"), 0.0);
  EXPECT_EQ(timers.all().size(), 2u);
  const double t0 = wall_now();
  EXPECT_GE(wall_now(), t0);
}

TEST(LogProgress, NonTerminalPrintsOneLinePerDecile) {
  testing::internal::CaptureStderr();
  {
    Progress p(1.0, "solid");
    for (long i = 0; i <= 1000; ++i)
      p.update(static_cast<double>(i) / 1000, i);
    p.finish(1.0, 1000);
  }
  const std::string out = testing::internal::GetCapturedStderr();
  EXPECT_EQ(count_lines(out), 10u) << out;
  EXPECT_EQ(out.find('\r'), std::string::npos);
  EXPECT_NE(out.find("solid: t = 0.1 s / 1 s (10%)"), std::string::npos) << out;
  EXPECT_NE(out.find("(90%)"), std::string::npos) << out;
  EXPECT_NE(out.find("ETA"), std::string::npos) << out;
  EXPECT_NE(out.find("(100%)"), std::string::npos) << out;
  EXPECT_EQ(out.back(), '\n');
}

TEST(LogProgress, JumpsAcrossDecilesPrintOnce) {
  testing::internal::CaptureStderr();
  Progress p(2.0, "");
  p.update(0.0, 0);
  p.update(1.5, 10);  // 75%: one line, not seven
  p.update(1.55, 11);
  const std::string out = testing::internal::GetCapturedStderr();
  EXPECT_EQ(count_lines(out), 1u) << out;
  EXPECT_NE(out.find("(75%)"), std::string::npos) << out;
}

}  // namespace
}  // namespace urosim
