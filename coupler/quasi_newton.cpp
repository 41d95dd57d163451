#include "coupler/quasi_newton.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "common/error.hpp"

namespace urosim::coupler {

QuasiNewton::QuasiNewton(double initial, int reuse, double filter)
    : initial_(initial), filter_(filter), reuse_(reuse) {
  UROSIM_CHECK(initial > 0 && initial <= 1, "coupling.relaxation: ", initial,
               "; accepted: 0 < relaxation <= 1");
  UROSIM_CHECK(reuse >= 0, "coupling.reuse: ", reuse, "; accepted: a whole number >= 0");
  windows_.emplace_front();
}

void QuasiNewton::begin_window() {
  windows_.emplace_front();
  while (static_cast<int>(windows_.size()) > reuse_ + 1)
    windows_.pop_back();
  last_r_.clear();
  last_g_.clear();
}

int QuasiNewton::columns() const {
  int n = 0;
  for (const Window& w : windows_)
    n += static_cast<int>(w.dr.size());
  return n;
}

void QuasiNewton::erase_column(int k) {
  for (Window& w : windows_) {
    if (k < static_cast<int>(w.dr.size())) {
      w.dr.erase(w.dr.begin() + k);
      w.dg.erase(w.dg.begin() + k);
      return;
    }
    k -= static_cast<int>(w.dr.size());
  }
}

double QuasiNewton::relax(std::vector<double>& x, const std::vector<double>& g) {
  UROSIM_CHECK(g.size() == x.size(), "coupler: ", g.size(), " values of G for ", x.size(),
               " unknown values");
  const std::size_t n = x.size();
  Eigen::VectorXd r(static_cast<Eigen::Index>(n));
  double largest = 0;
  for (std::size_t i = 0; i < n; ++i) {
    r(static_cast<Eigen::Index>(i)) = g[i] - x[i];
    largest = std::max(largest, std::abs(g[i] - x[i]));
  }
  if (!last_r_.empty()) {
    std::vector<double> dr(n), dg(n);
    double moved = 0;
    for (std::size_t i = 0; i < n; ++i) {
      dr[i] = r(static_cast<Eigen::Index>(i)) - last_r_[i];
      dg[i] = g[i] - last_g_[i];
      moved = std::max({moved, std::abs(dr[i]), std::abs(dg[i])});
    }
    if (moved == 0) {
      // The pair seen last time, again: the model, which proposed it, has nothing new to learn
      // and would propose it once more, to the cap (the coupled ureter under its contraction,
      // the fluid's forcing stalled). Start the model afresh from a relaxed step.
      for (Window& w : windows_) {
        w.dr.clear();
        w.dg.clear();
      }
      for (std::size_t i = 0; i < n; ++i)
        x[i] += initial_ * (g[i] - x[i]);
      return largest;
    }
    windows_.front().dr.push_front(std::move(dr));
    windows_.front().dg.push_front(std::move(dg));
  }
  last_r_.assign(r.data(), r.data() + n);
  last_g_ = g;

  // The model's columns, newest first; the filter drops a column whose QR diagonal is small
  // against the largest, the oldest such first, and factors again.
  for (;;) {
    const int m = columns();
    if (m == 0) {
      for (std::size_t i = 0; i < n; ++i)
        x[i] += initial_ * (g[i] - x[i]);
      return largest;
    }
    Eigen::MatrixXd v(static_cast<Eigen::Index>(n), m);
    int col = 0;
    for (const Window& w : windows_)
      for (const auto& c : w.dr)
        v.col(col++) = Eigen::Map<const Eigen::VectorXd>(c.data(), static_cast<Eigen::Index>(n));
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(v);
    const Eigen::MatrixXd rr = qr.matrixQR().topRows(m).triangularView<Eigen::Upper>();
    double top = 0;
    for (int j = 0; j < m; ++j)
      top = std::max(top, std::abs(rr(j, j)));
    int drop = -1;
    for (int j = m - 1; j >= 0 && drop < 0; --j)
      if (std::abs(rr(j, j)) < filter_ * top || top == 0) drop = j;
    if (drop >= 0) {
      erase_column(drop);
      continue;
    }
    const Eigen::VectorXd c = qr.solve(Eigen::VectorXd(-r));
    col = 0;
    for (std::size_t i = 0; i < n; ++i)
      x[i] = g[i];
    for (const Window& w : windows_)
      for (const auto& dgc : w.dg) {
        const double ci = c(col++);
        for (std::size_t i = 0; i < n; ++i)
          x[i] += ci * dgc[i];
      }
    return largest;
  }
}

}  // namespace urosim::coupler
