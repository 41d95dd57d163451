// Cross-sections (common/geometry/cross_section.hpp): the stellate lumen's area, circles, sampling
// along rays and arc length, CSV contour checks, scene keys.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "common/geometry/cross_section.hpp"
#include "common/scene.hpp"

namespace urosim::geometry {
namespace {

namespace fs = std::filesystem;
using Eigen::Vector2d;
constexpr double kPi = std::numbers::pi;

fs::path temp_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path d = fs::temp_directory_path() /
                     (std::string("urosim_") + info->test_suite_name() + "_" + info->name());
  fs::create_directories(d);
  return d;
}

fs::path write_file(const std::string& name, const std::string& text) {
  const fs::path p = temp_dir() / name;
  std::ofstream(p) << text;
  return p;
}

std::string csv_of(const std::vector<Vector2d>& p) {
  std::ostringstream s;
  s.precision(17);
  s << "# u, v (cm)\n";
  for (const auto& q : p)
    s << q.x() << ", " << q.y() << "\n";
  return s.str();
}

std::vector<Vector2d> regular(int n, double r, double phase = 0) {
  std::vector<Vector2d> p;
  for (int k = 0; k < n; ++k)
    p.emplace_back(r * std::cos(phase + 2 * kPi * k / n), r * std::sin(phase + 2 * kPi * k / n));
  return p;
}

// Runs f and returns its InputError message ("" when nothing is thrown).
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

Node node_of(const std::string& yaml) {
  return Node(YAML::Load(yaml), "mesh.cross_section");
}

TEST(CrossSectionStar, DefaultLumenAreaIsTheClinicalTwoSquareMillimetres) {
  const CrossSection cs = CrossSection::star();
  EXPECT_NEAR(cs.lumen_area() / 0.02, 1.0, 1e-10);  // 2 mm^2 at full diuresis (1.5.2)
  EXPECT_DOUBLE_EQ(cs.outer_extent(), 0.25);
  // Check the closed form independently: (1/2) int r^2 dtheta by the periodic trapezoidal rule,
  // which is exact for trigonometric polynomials of degree < m (r^2 has degree 2 n = 10).
  const Contour& star = cs.inner();
  for (int m : {16, 64, 256}) {
    double a = 0;
    for (int k = 0; k < m; ++k)
      a += 0.5 * std::pow(star.radius(2 * kPi * k / m), 2) * 2 * kPi / m;
    EXPECT_NEAR(a / 0.02, 1.0, 1e-13) << m;
  }
  // The inscribed polygon's area converges to it at second order.
  double previous_error = 0;
  for (int n : {100, 200, 400, 800}) {
    const double error = 0.02 - polygon_area(cs.points(n).inner);
    EXPECT_GT(error, 0);
    if (previous_error > 0) {
      EXPECT_NEAR(previous_error / error, 4.0, 0.05) << n;
    }
    previous_error = error;
  }
}

TEST(CrossSectionStar, MeanRadiusFromAreaForEveryTipCountAndDepth) {
  for (int n = 3; n <= 6; ++n)
    for (double d : {0.0, 0.2, 0.4, 0.7}) {
      const CrossSection cs = CrossSection::star(n, 0.02, d);
      EXPECT_NEAR(cs.lumen_area() / 0.02, 1.0, 1e-12);
      const double r0 = Contour::star_mean_radius(0.02, d);
      EXPECT_NEAR(cs.inner().radius(0.0), r0 * (1 + d), 1e-15);  // first tip on +u
      EXPECT_NEAR(cs.inner().radius(kPi / n), r0 * (1 - d), 1e-15);
      EXPECT_TRUE(cs.inner().star_shaped());
    }
}

TEST(CrossSectionStar, PerimeterMatchesRefinedPolygons) {
  const Contour star = Contour::star(5, 0.08, 0.4);
  double previous_error = 0;
  for (int n : {200, 400, 800, 1600}) {
    const double error = star.perimeter() - polygon_perimeter(star.polyline(n));
    EXPECT_GT(error, 0);
    if (previous_error > 0) {
      EXPECT_NEAR(previous_error / error, 4.0, 0.05) << n;
    }
    previous_error = error;
  }
  // Richardson extrapolation of the inscribed polygons lands on the quadrature's perimeter.
  const double p1 = polygon_perimeter(star.polyline(1600));
  const double p2 = polygon_perimeter(star.polyline(3200));
  EXPECT_NEAR((4 * p2 - p1) / 3 / star.perimeter(), 1.0, 1e-10);
}

TEST(CrossSectionCircle, AreaAndPerimeterExactAndPolygonsToSamplingOrder) {
  const CrossSection cs = CrossSection::circle(0.1, 0.25);
  EXPECT_DOUBLE_EQ(cs.lumen_area(), kPi * 0.01);
  EXPECT_DOUBLE_EQ(cs.inner().perimeter(), 2 * kPi * 0.1);
  EXPECT_DOUBLE_EQ(cs.wall_area(), kPi * (0.0625 - 0.01));
  EXPECT_EQ(cs.inner().centroid(), Vector2d::Zero());
  for (int n : {8, 61, 420}) {
    const SectionPoints p = cs.points(n);
    // The inscribed n-gon: exact formulas, O(n^-2) short of the circle.
    EXPECT_NEAR(polygon_area(p.inner), 0.5 * n * 0.01 * std::sin(2 * kPi / n), 1e-15);
    EXPECT_NEAR(polygon_perimeter(p.outer), 2 * n * 0.25 * std::sin(kPi / n), 1e-14);
  }
}

TEST(CrossSectionSampling, EqualAnglePutsInnerAndOuterOnTheSameRay) {
  const CrossSection cs = CrossSection::star(5, 0.02, 0.4);
  const int n = 40;
  const SectionPoints p = cs.points(n);
  ASSERT_EQ(p.inner.size(), 40u);
  for (int k = 0; k < n; ++k) {
    const double theta = 2 * kPi * k / n;
    EXPECT_NEAR(std::remainder(std::atan2(p.inner[k].y(), p.inner[k].x()) - theta, 2 * kPi), 0,
                1e-12);
    EXPECT_NEAR(p.inner[k].x() * p.outer[k].y() - p.inner[k].y() * p.outer[k].x(), 0, 1e-15);
    EXPECT_GT(p.inner[k].dot(p.outer[k]), 0);
    EXPECT_NEAR(p.outer[k].norm(), 0.25, 1e-15);
    const Vector2d mid = p.layer(k, 0.5);
    EXPECT_NEAR((mid - 0.5 * (p.inner[k] + p.outer[k])).norm(), 0, 1e-16);
  }
}

TEST(CrossSectionSampling, LumenArcLengthSpacesTheLumenEvenly) {
  const CrossSection cs = CrossSection::star(5, 0.02, 0.4);
  const int n = 50;
  const SectionPoints p = cs.points(n, Sampling::lumen_arc_length);
  const double h = cs.inner().perimeter() / n;
  // The arc between consecutive points, by an independent fine quadrature of the star's
  // ds/dtheta = sqrt(r^2 + r'^2) (midpoint rule, second order, 20000 steps per arc).
  const double r0 = Contour::star_mean_radius(0.02, 0.4), d = 0.4;
  auto arc = [&](double a, double b) {
    const int m = 20000;
    double sum = 0;
    for (int i = 0; i < m; ++i) {
      const double t = a + (b - a) * (i + 0.5) / m;
      sum += std::hypot(r0 * (1 + d * std::cos(5 * t)), r0 * d * 5 * std::sin(5 * t));
    }
    return sum * (b - a) / m;
  };
  for (int k = 0; k < n; ++k) {
    double a = std::atan2(p.inner[k].y(), p.inner[k].x());
    double b = std::atan2(p.inner[(k + 1) % n].y(), p.inner[(k + 1) % n].x());
    if (a < 0) a += 2 * kPi;
    if (b <= a) b += 2 * kPi;
    EXPECT_NEAR(arc(a, b) / h, 1.0, 1e-8) << k;
    EXPECT_NEAR(p.inner[k].x() * p.outer[k].y() - p.inner[k].y() * p.outer[k].x(), 0, 1e-15);
    EXPECT_NEAR(p.outer[k].norm(), 0.25, 1e-15);
  }
  // Equal angles space it far less evenly: the flanks are longer than the tips and valleys.
  const SectionPoints q = cs.points(n, Sampling::equal_angle);
  double q_short = 1, q_long = 0;
  for (int k = 0; k < n; ++k) {
    const double c = (q.inner[(k + 1) % n] - q.inner[k]).norm();
    q_short = std::min(q_short, c);
    q_long = std::max(q_long, c);
  }
  EXPECT_GT(q_long / q_short, 2.0);
  // Arc-length positions agree with the contour's own arc length: the first point is the tip.
  EXPECT_NEAR((p.inner[0] - cs.inner().at_angle(0)).norm(), 0, 1e-15);
}

TEST(CrossSectionCsv, ReadsCounterClockwiseAndReordersClockwise) {
  std::vector<Vector2d> outer = regular(60, 0.25), inner = regular(30, 0.1);
  const fs::path ccw = write_file("ccw.csv", csv_of(inner));
  std::reverse(inner.begin(), inner.end());
  const fs::path cw = write_file("cw.csv", csv_of(inner));
  const fs::path out = write_file("outer.csv", csv_of(outer) + "\n# closed explicitly:\n" +
                                                   cat(outer[0].x(), ", ", outer[0].y(), "\n"));
  const CrossSection a(Contour::read_csv(ccw), Contour::read_csv(out));
  const CrossSection b(Contour::read_csv(cw), Contour::read_csv(out));
  const double exact = 0.5 * 30 * 0.01 * std::sin(2 * kPi / 30);
  EXPECT_NEAR(a.lumen_area(), exact, 1e-15);
  EXPECT_NEAR(b.lumen_area(), exact, 1e-15);
  EXPECT_NEAR(a.outer().perimeter(), 2 * 60 * 0.25 * std::sin(kPi / 60), 1e-14);
  EXPECT_LT(b.inner().centroid().norm(), 1e-15);
  // Ray sampling on polygons: point k of both on ray k, the lumen's exactly on its edges.
  const SectionPoints p = b.points(45);
  for (int k = 0; k < 45; ++k) {
    EXPECT_NEAR(p.inner[k].x() * p.outer[k].y() - p.inner[k].y() * p.outer[k].x(), 0, 1e-15);
    EXPECT_TRUE(b.outer().contains(0.999 * p.outer[k]));
    EXPECT_FALSE(b.inner().contains(1.001 * p.inner[k]));
  }
  // Arc-length sampling walks the polygon from the +u crossing.
  const SectionPoints q = a.points(30, Sampling::arc_length);
  for (int k = 0; k < 30; ++k)
    EXPECT_NEAR((q.inner[k] - regular(30, 0.1)[k]).norm(), 0, 1e-15);
}

TEST(CrossSectionCsv, EachCheckNamesTheFile) {
  const fs::path outer = write_file("outer.csv", csv_of(regular(40, 0.25)));
  auto inner_error = [&](const std::string& name, const std::string& text) {
    const fs::path f = write_file(name, text);
    const std::string e =
        error_of([&] { (void)CrossSection(Contour::read_csv(f), Contour::read_csv(outer)); });
    EXPECT_CONTAINS(e, name);
    return e;
  };
  EXPECT_CONTAINS(error_of([&] { Contour::read_csv(temp_dir() / "none.csv"); }), "not found");
  EXPECT_CONTAINS(inner_error("bad_line.csv", "0.1, 0\n0, 0.1, 7\n-0.1, 0\n"), "bad_line.csv:2");
  EXPECT_CONTAINS(inner_error("words.csv", "u, v\n0.1, 0\n"), "expected 'u, v'");
  EXPECT_CONTAINS(inner_error("two.csv", "0.1, 0\n0, 0.1\n"), "at least 3 points");
  EXPECT_CONTAINS(inner_error("dup.csv", "0.1, 0\n0, 0.1\n0, 0.1\n-0.1, 0\n0, -0.1\n"),
                  "same point");
  // Half a circle: the closing gap is the diameter.
  std::vector<Vector2d> half;
  for (int k = 0; k <= 20; ++k)
    half.push_back(0.1 * Vector2d(std::cos(kPi * k / 20 - 0.3), std::sin(kPi * k / 20 - 0.3)));
  EXPECT_CONTAINS(inner_error("open.csv", csv_of(half)), "not closed");
  EXPECT_CONTAINS(inner_error("bowtie.csv", "0.1, 0.1\n-0.1, -0.1\n0.1, -0.1\n-0.1, 0.1\n"),
                  "crosses itself");
  EXPECT_CONTAINS(
      inner_error(
          "fold.csv",
          csv_of({{0.1, 0}, {0, 0.1}, {-0.1, 0}, {0, -0.1}, {0.05, -0.15}, {0.025, -0.125}})),
      "folds back");
  EXPECT_CONTAINS(inner_error("offset.csv", csv_of({{0.2, 0.1}, {0.3, 0.1}, {0.3, 0.2}})),
                  "(0, 0) is not inside");
  EXPECT_CONTAINS(inner_error("crossing.csv", csv_of(regular(12, 0.24, 0.1)) + "0.3, 0.0\n"),
                  "crosses or touches the outer contour");
  EXPECT_CONTAINS(inner_error("big.csv", csv_of(regular(30, 0.3))), "strictly inside");
  // A circular lumen against a CSV outer: touching counts as crossing.
  const std::string touch = error_of([&] {
    (void)CrossSection(Contour::circle(0.25 * std::cos(kPi / 40) + 1e-6), Contour::read_csv(outer));
  });
  EXPECT_CONTAINS(touch, "outer.csv");
  // A crescent-like lumen that rays cross twice: refused for ray sampling, fine along arc length.
  const std::vector<Vector2d> notch = {{0.1, 0},      {0.1, 0.1},    {-0.1, 0.1},
                                       {-0.1, 0.05},  {-0.03, 0.05}, {-0.03, -0.05},
                                       {-0.1, -0.05}, {-0.1, -0.1},  {0.1, -0.1}};
  const fs::path nf = write_file("notch.csv", csv_of(notch));
  EXPECT_CONTAINS(
      error_of([&] { (void)CrossSection(Contour::read_csv(nf), Contour::read_csv(outer)); }),
      "notch.csv: some ray");
  const CrossSection ok(Contour::read_csv(nf), Contour::read_csv(outer), Sampling::arc_length);
  EXPECT_EQ(ok.points(24).inner.size(), 24u);
}

TEST(CrossSectionScene, DefaultsAreTheFivePointStarOfTwoSquareMillimetres) {
  const CrossSection cs = CrossSection::from_scene(node_of("{}"));
  EXPECT_NEAR(cs.lumen_area() / 0.02, 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(cs.outer_extent(), 0.25);
  EXPECT_CONTAINS(cs.describe(), "5-point star");
  EXPECT_CONTAINS(cs.describe(), "depth 0.4");
  EXPECT_EQ(cs.sampling(), Sampling::equal_angle);
}

TEST(CrossSectionScene, KeysWithUnits) {
  const CrossSection a = CrossSection::from_scene(
      node_of("{shape: star, points: 4, lumen_area: 1.5 mm2, depth: 0.3, outer_radius: 3 mm, "
              "sampling: lumen_arc_length}"));
  EXPECT_NEAR(a.lumen_area(), 0.015, 1e-15);
  EXPECT_DOUBLE_EQ(a.outer_extent(), 0.3);
  EXPECT_CONTAINS(a.describe(), "4-point star");
  EXPECT_EQ(a.sampling(), Sampling::lumen_arc_length);
  const CrossSection b = CrossSection::from_scene(node_of("{shape: circle, lumen_radius: 1 mm}"));
  EXPECT_DOUBLE_EQ(b.lumen_area(), kPi * 0.01);
  const CrossSection c = CrossSection::from_scene(node_of("{shape: star, lumen_radius: 0.08}"));
  EXPECT_NEAR(c.inner().radius(0), 0.08 * 1.4, 1e-15);
}

TEST(CrossSectionScene, CsvFilesRelativeToTheSceneFolder) {
  write_file("lumen.csv", csv_of(regular(24, 0.08)));
  write_file("wall.csv", csv_of(regular(48, 0.26)));
  const CrossSection cs = CrossSection::from_scene(
      node_of("{shape: csv, inner_csv: lumen.csv, outer_csv: wall.csv}"), temp_dir());
  EXPECT_NEAR(cs.outer_extent(), 0.26, 1e-15);
  const CrossSection circle_outer = CrossSection::from_scene(
      node_of("{shape: csv, inner_csv: lumen.csv, outer_radius: 0.2 cm}"), temp_dir());
  EXPECT_DOUBLE_EQ(circle_outer.outer_extent(), 0.2);
  EXPECT_CONTAINS(error_of([&] {
                    CrossSection::from_scene(node_of("{shape: csv, inner_csv: missing.csv}"),
                                             temp_dir());
                  }),
                  "missing.csv: contour file not found");
}

TEST(CrossSectionScene, BadValuesNameTheKey) {
  auto e = [](const std::string& yaml) {
    return error_of([&] { CrossSection::from_scene(node_of(yaml)); });
  };
  EXPECT_CONTAINS(e("{points: 7}"), "mesh.cross_section.points: 7; accepted: 3 to 6");
  EXPECT_CONTAINS(e("{depth: 1.2}"), "mesh.cross_section.depth");
  EXPECT_CONTAINS(e("{shape: hexagon}"), "mesh.cross_section.shape");
  EXPECT_CONTAINS(e("{lumen_area: 2 mm2, lumen_radius: 1 mm}"), "not both");
  EXPECT_CONTAINS(e("{lumen_area: 2 cm}"), "mesh.cross_section.lumen_area");
  EXPECT_CONTAINS(e("{shape: circle, depth: 0.3}"), "mesh.cross_section.depth: not used");
  EXPECT_CONTAINS(e("{shape: csv}"), "mesh.cross_section.inner_csv: required");
  EXPECT_CONTAINS(e("{lumen_area: 30 mm2}"), "strictly inside the outer contour");
  EXPECT_CONTAINS(e("{lumen_area: 30 mm2}"), "mesh.cross_section: star inside circle");
  EXPECT_CONTAINS(e("{depht: 0.3}"), "did you mean 'depth'");
  EXPECT_CONTAINS(e("{sampling: rays}"), "mesh.cross_section.sampling");
}

}  // namespace
}  // namespace urosim::geometry
