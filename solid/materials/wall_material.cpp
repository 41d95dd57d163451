#include "solid/materials/wall_material.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <string>
#include <string_view>
#include <utility>

#include "common/error.hpp"

namespace urosim::solid {
namespace {

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

/// from_chars rather than strtod: locale-independent, and it reports trailing garbage ("0.1x").
bool parse_number(std::string_view cell, double& value) {
  cell = trim(cell);
  if (!cell.empty() && cell.front() == '+') cell.remove_prefix(1);  // from_chars rejects '+'
  if (cell.empty()) return false;
  const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
  return ec == std::errc() && end == cell.data() + cell.size() && std::isfinite(value);
}

/// One row's checks against its predecessor, shared by the constructor and the CSV reader so the
/// two cannot disagree; returns an empty string when the row is valid.
std::string row_error(double eps, double g, const double* prev_eps) {
  if (eps < 0) return cat("equivalent strains must be >= 0 (", eps, ")");
  if (prev_eps && !(eps > *prev_eps))
    return cat("equivalent strains must increase strictly (", eps, " after ", *prev_eps, ")");
  if (!(g > 0)) return cat("shear moduli must be > 0 (", g, " Ba at strain ", eps, ")");
  return {};
}

}  // namespace

ShearModulusTable::ShearModulusTable(std::vector<double> strains, std::vector<double> moduli)
    : eps_(std::move(strains)), g_(std::move(moduli)) {
  UROSIM_CHECK(eps_.size() == g_.size(), "shear-modulus table: ", eps_.size(), " strains but ",
               g_.size(), " moduli");
  UROSIM_CHECK(eps_.size() >= 2, "shear-modulus table: needs at least 2 rows, has ", eps_.size());
  for (std::size_t i = 0; i < eps_.size(); ++i) {
    const std::string err = row_error(eps_[i], g_[i], i ? &eps_[i - 1] : nullptr);
    UROSIM_CHECK(err.empty(), "shear-modulus table, row ", i + 1, ": ", err);
  }
  const double spacing = (eps_.back() - eps_.front()) / static_cast<double>(eps_.size() - 1);
  bool even = true;
  for (std::size_t i = 1; i < eps_.size(); ++i)
    even = even && std::abs(eps_[i] - eps_[i - 1] - spacing) <= 1e-9 * spacing;
  if (even) inv_spacing_ = 1.0 / spacing;
  running_max_.resize(g_.size());
  for (std::size_t i = 0; i < g_.size(); ++i)
    running_max_[i] = i ? std::max(running_max_[i - 1], g_[i]) : g_[i];
}

ShearModulusTable ShearModulusTable::from_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  UROSIM_CHECK(in, "material table '", file.string(), "' not found");
  const std::string name = file.string();
  std::vector<double> eps, g;
  std::string line;
  bool header_allowed = true;
  for (int lineno = 1; std::getline(in, line); ++lineno) {
    std::string_view text = line;
    if (const auto hash = text.find('#'); hash != std::string_view::npos)
      text = text.substr(0, hash);
    text = trim(text);
    if (text.empty()) continue;
    const auto comma = text.find(',');
    const std::string_view first = text.substr(0, comma);
    double e = 0, m = 0;
    // Column names, once, before any data. A line with any numeric cell is data, so that a typo in
    // the first row ("0.0x, 1000") is reported rather than skipped as a header.
    const bool header =
        header_allowed && !parse_number(first, e) &&
        (comma == std::string_view::npos || !parse_number(text.substr(comma + 1), m));
    header_allowed = false;
    if (header) continue;
    UROSIM_CHECK(
        comma != std::string_view::npos && text.find(',', comma + 1) == std::string_view::npos,
        name, ":", lineno, ": expected two comma-separated values (strain, modulus), got '", text,
        "'");
    const std::string_view second = text.substr(comma + 1);
    UROSIM_CHECK(parse_number(first, e), name, ":", lineno, ": '", trim(first),
                 "' is not a number (equivalent strain)");
    UROSIM_CHECK(parse_number(second, m), name, ":", lineno, ": '", trim(second),
                 "' is not a number (shear modulus, Ba)");
    const std::string err = row_error(e, m, eps.empty() ? nullptr : &eps.back());
    UROSIM_CHECK(err.empty(), name, ":", lineno, ": ", err);
    eps.push_back(e);
    g.push_back(m);
  }
  UROSIM_CHECK(eps.size() >= 2, name, ": a material table needs at least 2 rows, found ",
               eps.size());
  return ShearModulusTable(std::move(eps), std::move(g));
}

// `clamped` is only ever raised, never cleared, so one flag can collect a whole element loop.
double ShearModulusTable::operator()(double eps, bool& clamped) const {
  if (!(eps >= eps_.front())) {  // also catches NaN, which must not reach the search below
    clamped = true;
    return g_.front();
  }
  if (eps >= eps_.back()) {
    if (eps > eps_.back()) clamped = true;
    return g_.back();
  }
  const std::size_t i = row_above(eps);
  const double t = (eps - eps_[i - 1]) / (eps_[i] - eps_[i - 1]);
  return g_[i - 1] + t * (g_[i] - g_[i - 1]);
}

std::size_t ShearModulusTable::row_above(double eps) const {
  // The bound lies in [1, size - 1].
  if (inv_spacing_ == 0)
    return static_cast<std::size_t>(std::upper_bound(eps_.begin(), eps_.end(), eps) - eps_.begin());
  const std::size_t last = eps_.size() - 1;
  std::size_t i = std::min(
      last, 1 + static_cast<std::size_t>(static_cast<long>((eps - eps_.front()) * inv_spacing_)));
  // Rounding can put the guess one row off: the same row as the search, exactly.
  while (i > 1 && eps_[i - 1] > eps)
    --i;
  while (i < last && eps_[i] <= eps)
    ++i;
  return i;
}

double ShearModulusTable::max_modulus() const {
  return *std::max_element(g_.begin(), g_.end());
}

double ShearModulusTable::max_modulus_up_to(double eps) const {
  bool clamped = false;
  const double g = (*this)(eps, clamped);
  // Rows at or below eps: none below the table, all beyond it.
  const std::size_t rows = !(eps >= eps_.front()) ? 0
                           : eps >= eps_.back()   ? eps_.size()
                                                  : row_above(eps);
  return rows > 0 ? std::max(g, running_max_[rows - 1]) : g;
}

double ShearModulusTable::min_modulus() const {
  return *std::min_element(g_.begin(), g_.end());
}

}  // namespace urosim::solid
