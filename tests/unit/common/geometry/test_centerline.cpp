// Centre lines (common/geometry/centerline.hpp): arc length, curvature and rotation-minimising
// frames against straight lines, circular arcs and helices; the shipped default line; bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "common/geometry/centerline.hpp"

namespace urosim::geometry {
namespace {

namespace fs = std::filesystem;
using Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;

fs::path write_file(const std::string& name, const std::string& text) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path d = fs::temp_directory_path() /
                     (std::string("urosim_") + info->test_suite_name() + "_" + info->name());
  fs::create_directories(d);
  std::ofstream(d / name) << text;
  return d / name;
}

std::string csv_of(const std::vector<Vector3d>& p) {
  std::ostringstream s;
  s.precision(17);
  s << "# x, y, z (cm)\n";
  for (const auto& q : p)
    s << q.x() << ", " << q.y() << ", " << q.z() << "\n";
  return s.str();
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

#define EXPECT_CONTAINS(text, fragment) \
  EXPECT_NE(std::string(text).find(fragment), std::string::npos) << (text)

// A circular arc of radius r in the x-y plane about the origin, from (r, 0, 0) (tangent +y)
// through `angle`, as n + 1 points.
std::vector<Vector3d> arc_points(double r, double angle, int n) {
  std::vector<Vector3d> p;
  for (int k = 0; k <= n; ++k) {
    const double phi = angle * k / n;
    p.emplace_back(r * std::cos(phi), r * std::sin(phi), 0.0);
  }
  return p;
}

TEST(CenterlineStraight, FramesAreTheFixedBasis) {
  std::vector<Vector3d> p;
  for (int k = 0; k <= 10; ++k)
    p.emplace_back(0, 0, 0.7 * k);
  const Centerline line(p);
  EXPECT_NEAR(line.length(), 7.0, 1e-13);
  for (double s = 0; s <= 7.0; s += 0.0371) {
    const Frame f = line.frame(s);
    EXPECT_NEAR((f.position - Vector3d(0, 0, s)).norm(), 0, 1e-13) << s;
    EXPECT_NEAR((f.tangent - Vector3d::UnitZ()).norm(), 0, 1e-15) << s;
    EXPECT_NEAR((f.u - Vector3d::UnitX()).norm(), 0, 1e-15) << s;
    EXPECT_NEAR((f.v - Vector3d::UnitY()).norm(), 0, 1e-15) << s;
    EXPECT_EQ(line.curvature(s), 0.0);
  }
  EXPECT_TRUE(std::isinf(line.tightest_bend().radius));
}

TEST(CenterlineStraight, ObliqueLineKeepsItsFirstFrame) {
  const Vector3d d = Vector3d(1, 2, 3).normalized(), o(0.3, -1, 2);
  std::vector<Vector3d> p;
  for (int k = 0; k < 9; ++k)
    p.push_back(o + 0.5 * k * d);
  const Centerline line(p);
  const Frame f0 = line.frame(0);
  EXPECT_NEAR(f0.u.dot(d), 0, 1e-15);
  EXPECT_GT(f0.u.x(), 0);  // the +x hint, projected normal to the line
  for (double s = 0; s <= line.length(); s += 0.093) {
    const Frame f = line.frame(s);
    EXPECT_NEAR((f.position - (o + s * d)).norm(), 0, 1e-12);
    EXPECT_NEAR((f.tangent - d).norm(), 0, 1e-14);
    EXPECT_NEAR((f.u - f0.u).norm(), 0, 1e-13);
    EXPECT_NEAR((f.u.cross(f.v) - f.tangent).norm(), 0, 1e-15);
  }
}

TEST(CenterlineArc, ArcLengthCurvatureAndPosition) {
  const double r = 2.0, angle = 1.5 * kPi;
  const Centerline line(arc_points(r, angle, 2000));
  EXPECT_NEAR(line.length() / (r * angle), 1.0, 1e-12);
  for (int i = 0; i <= 997; ++i) {
    const double s = line.length() * i / 997, phi = s / r;
    EXPECT_NEAR(line.curvature(s) * r, 1.0, 1e-6) << s;
    EXPECT_NEAR((line.position(s) - Vector3d(r * std::cos(phi), r * std::sin(phi), 0)).norm(), 0,
                1e-11)
        << s;
    EXPECT_NEAR((line.tangent(s) - Vector3d(-std::sin(phi), std::cos(phi), 0)).norm(), 0, 1e-9);
  }
  const Bend b = line.tightest_bend();
  EXPECT_NEAR(b.radius / r, 1.0, 1e-6);
}

TEST(CenterlineArc, DoubleReflectionIsParallelTransport) {
  // On a planar curve the rotation-minimising frame is parallel transport: the plane's normal
  // stays fixed, and an in-plane normal turns with the tangent (here: stays radial).
  const double r = 2.0, angle = 1.5 * kPi;
  const auto p = arc_points(r, angle, 2000);
  const Centerline out_of_plane(p, "arc", Vector3d::UnitZ());
  const Centerline in_plane(p, "arc", Vector3d::UnitX());
  for (int i = 0; i <= 501; ++i) {
    const double s = out_of_plane.length() * i / 501, phi = s / r;
    const Frame a = out_of_plane.frame(s), b = in_plane.frame(s);
    // The in-plane normal follows the spline's tangent, which is O(h^3) (1e-10) off the circle's;
    // the frames themselves add no twist.
    EXPECT_NEAR((a.u - Vector3d::UnitZ()).norm(), 0, 1e-14) << s;
    EXPECT_NEAR((b.u - Vector3d(std::cos(phi), std::sin(phi), 0)).norm(), 0, 1e-9) << s;
    EXPECT_NEAR((b.v + Vector3d::UnitZ()).norm(), 0, 1e-14) << s;
  }
}

TEST(CenterlineHelix, FramesTurnAgainstTheTorsionOnly) {
  // Helix (a cos phi, a sin phi, b phi): s = c phi, c = sqrt(a^2 + b^2), curvature a / c^2,
  // torsion b / c^2. A rotation-minimising normal U = cos(alpha) N + sin(alpha) B satisfies
  // alpha' = -torsion (U' has no N or B part): zero twist about the tangent.
  const double a = 1.0, b = 0.3, c = std::hypot(a, b), turns = 1;
  std::vector<Vector3d> p;
  const int n = 8000;
  for (int k = 0; k <= n; ++k) {
    const double phi = 2 * kPi * turns * k / n;
    p.emplace_back(a * std::cos(phi), a * std::sin(phi), b * phi);
  }
  const Centerline line(p, "helix");
  EXPECT_NEAR(line.length() / (c * 2 * kPi * turns), 1.0, 1e-12);
  auto normal = [&](double phi) -> Vector3d { return Vector3d(-std::cos(phi), -std::sin(phi), 0); };
  auto binormal = [&](double phi) -> Vector3d {
    return Vector3d(b * std::sin(phi), -b * std::cos(phi), a) / c;
  };
  const Frame f0 = line.frame(0);
  const double alpha0 = std::atan2(f0.u.dot(binormal(0)), f0.u.dot(normal(0)));
  const double torsion = b / (c * c);
  double worst = 0;
  for (int i = 0; i <= 400; ++i) {
    const double s = line.length() * i / 400, phi = s / c, alpha = alpha0 - torsion * s;
    EXPECT_NEAR(line.curvature(s) * c * c / a, 1.0, 1e-6) << s;
    const Vector3d u = std::cos(alpha) * normal(phi) + std::sin(alpha) * binormal(phi);
    worst = std::max(worst, (line.frame(s).u - u).norm());
  }
  EXPECT_LT(worst, 1e-9);
}

TEST(CenterlineDefault, FitsTheBoxAndMeetsTheEndFacesSquarely) {
  const Centerline line =
      Centerline::read_csv(fs::path(UROSIM_SOURCE_DIR) / "configs/geometry/centerline_default.csv");
  EXPECT_GE(line.length(), 22.99);
  EXPECT_LE(line.length(), 23.01);
  EXPECT_NEAR((line.tangent(0) - Vector3d::UnitZ()).norm(), 0, 1e-6);
  EXPECT_NEAR((line.tangent(line.length()) - Vector3d::UnitZ()).norm(), 0, 1e-6);
  const double wall = 0.25;
  for (int i = 0; i <= 2000; ++i) {
    const double s = line.length() * i / 2000;
    const Frame f = line.frame(s);
    // The box 0.5 x 4 x 22.5 cm: x in [-0.25, 0.25], y in [-2, 2], z in [0, 22.5]; the wall is
    // a disc of radius 0.25 in the frame's plane.
    for (int j = 0; j < 16; ++j) {
      const double t = 2 * kPi * j / 16;
      const Vector3d q = f.place(wall * Eigen::Vector2d(std::cos(t), std::sin(t)));
      EXPECT_LE(std::abs(q.x()), 0.25 + 1e-12);
      EXPECT_LE(std::abs(q.y()), 2.0);
      EXPECT_GE(q.z(), 0.0);
      EXPECT_LE(q.z(), 22.5);
    }
    // Planar in y-z: the frame's u stays +x (parallel transport of the plane's normal).
    EXPECT_NEAR((f.u - Vector3d::UnitX()).norm(), 0, 1e-12) << s;
  }
  EXPECT_NO_THROW(line.check_bends(wall));
  EXPECT_GT(line.tightest_bend().radius, 4 * wall);
}

TEST(CenterlineChecks, TightBendIsRefusedWithItsArcLength) {
  std::vector<Vector3d> p;
  for (int k = 0; k <= 50; ++k)
    p.emplace_back(0, 0, 0.1 * k);  // 5 cm straight along z
  const double r = 0.15;
  for (int k = 1; k <= 8; ++k) {  // a quarter turn of radius 0.15 cm towards +y
    const double phi = 0.5 * kPi * k / 8;
    p.emplace_back(0, r - r * std::cos(phi), 5.0 + r * std::sin(phi));
  }
  for (int k = 1; k <= 20; ++k)
    p.emplace_back(0, r + 0.1 * k, 5.0 + r);
  const fs::path file = write_file("tight.csv", csv_of(p));
  const Centerline line = Centerline::read_csv(file);
  const std::string e = error_of([&] { line.check_bends(0.25); });
  EXPECT_CONTAINS(e, "tight.csv: bend of radius ");
  EXPECT_CONTAINS(e, "is tighter than the wall's outer radius 0.25 cm");
  EXPECT_CONTAINS(e, "accepted: radius of curvature > 0.25 cm");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(e, m, std::regex("radius ([0-9.e-]+) cm at arc length ([0-9.]+)")));
  EXPECT_LT(std::stod(m[1]), 0.25);
  EXPECT_GT(std::stod(m[1]), 0.05);
  const double s = std::stod(m[2]);  // the quarter turn spans 5 .. 5.236 cm
  EXPECT_GT(s, 4.9);
  EXPECT_LT(s, 5.34);
  EXPECT_NO_THROW(line.check_bends(0.05));
  EXPECT_CONTAINS(error_of([&] { line.check_bends(0.05, 3.0); }), "3 x the wall's outer radius");
}

TEST(CenterlineChecks, BadFilesNameTheFileAndLine) {
  EXPECT_CONTAINS(error_of([] { Centerline::read_csv("/nonexistent/line.csv"); }), "not found");
  const fs::path dup =
      write_file("dup.csv", "# header\n0, 0, 0\n0, 0, 1\n0, 0, 1\n0, 0, 2\n0,0,3\n");
  EXPECT_CONTAINS(error_of([&] { Centerline::read_csv(dup); }),
                  "dup.csv:4: duplicate of the point on line 3");
  const fs::path few = write_file("few.csv", "0, 0, 0\n0, 0, 1\n0, 0, 2\n");
  EXPECT_CONTAINS(error_of([&] { Centerline::read_csv(few); }),
                  "few.csv: a centre line needs at "
                  "least 4 points (got 3)");
  const fs::path bad = write_file("bad.csv", "0 0 0\n0 0 1\n0 0\n");
  EXPECT_CONTAINS(error_of([&] { Centerline::read_csv(bad); }), "bad.csv:3: expected 'x, y, z'");
  EXPECT_CONTAINS(error_of([] {
                    Centerline({{0, 0, 0}, {0, 0, 1}, {0, 0, 1}, {0, 0, 2}}, "mem");
                  }),
                  "mem: points 2 and 3 are the same point");
}

}  // namespace
}  // namespace urosim::geometry
