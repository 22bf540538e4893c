#include "pomdp/linear_program.hpp"

#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "core/errors.hpp"

namespace rl::pomdp {

namespace {
constexpr double kEps = 1e-9;  // a reduced cost or pivot entry this small counts as 0
}

LpResult maximize(const Eigen::VectorXd& c, const Eigen::MatrixXd& a, const Eigen::VectorXd& b) {
  const int m = static_cast<int>(a.rows());
  const int n = static_cast<int>(a.cols());
  if (c.size() != n || b.size() != m) {
    throw InvalidModel(fmt::format("linear program: c has {} entries, A is {}x{}, b has {}",
                                   c.size(), m, n, b.size()));
  }
  if (!c.allFinite() || !a.allFinite() || !b.allFinite()) {
    throw InvalidModel("linear program: an entry of c, A or b is not finite");
  }
  for (int i = 0; i < m; ++i) {
    if (b(i) < 0.0) {
      throw InvalidModel(fmt::format("linear program: b({}) = {}: allowed: ≥ 0", i, b(i)));
    }
  }
  // The condensed (Tucker) tableau: one row per basic variable and one column per non-basic
  // variable, plus the right-hand side, so a pivot costs O(m·n) rather than O(m·(m + n)) (the
  // slack columns of the full tableau are never stored). Row i says
  //   x_B(i) + Σ_j t(i,j) x_N(j) = t(i,n),
  // and the last row holds the reduced costs and the objective: z + Σ_j t(m,j) x_N(j) = t(m,n).
  // At the start the variables are non-basic (labels 0..n−1) and the slacks basic (n..n+m−1).
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  RowMajor t(m + 1, n + 1);
  t.topLeftCorner(m, n) = a;
  t.col(n).head(m) = b;
  t.row(m).head(n) = -c.transpose();
  t(m, n) = 0.0;
  std::vector<int> basic(static_cast<std::size_t>(m));
  std::vector<int> nonbasic(static_cast<std::size_t>(n));
  for (int i = 0; i < m; ++i) basic[static_cast<std::size_t>(i)] = n + i;
  for (int j = 0; j < n; ++j) nonbasic[static_cast<std::size_t>(j)] = j;

  LpResult result;
  // Dantzig's rule (the most negative reduced cost) takes few pivots, so little rounding builds
  // up; after many pivots without end it falls back to Bland's rule, which cannot cycle.
  const int bland_after = 10 * (m + n);
  for (;;) {
    const bool bland = result.pivots >= bland_after;
    int enter = -1;
    for (int j = 0; j < n; ++j) {
      if (!(t(m, j) < -kEps)) continue;
      if (enter < 0 ||
          (bland ? nonbasic[static_cast<std::size_t>(j)] < nonbasic[static_cast<std::size_t>(enter)]
                 : t(m, j) < t(m, enter))) {
        enter = j;
      }
    }
    if (enter < 0) break;  // optimal
    // The ratio test. Among rows whose ratio ties with the least, the largest pivot entry (the
    // numerically safest), or with Bland's rule the lowest basic label.
    double least = std::numeric_limits<double>::infinity();
    for (int i = 0; i < m; ++i) {
      if (t(i, enter) > kEps) least = std::min(least, t(i, n) / t(i, enter));
    }
    int leave = -1;
    for (int i = 0; i < m; ++i) {
      if (!(t(i, enter) > kEps) || t(i, n) / t(i, enter) > least + kEps) continue;
      if (leave < 0 ||
          (bland ? basic[static_cast<std::size_t>(i)] < basic[static_cast<std::size_t>(leave)]
                 : t(i, enter) > t(leave, enter))) {
        leave = i;
      }
    }
    if (leave < 0) {
      result.status = LpStatus::unbounded;
      return result;
    }
    // Exchange x_B(leave) and x_N(enter).
    const double p = t(leave, enter);
    for (int i = 0; i <= m; ++i) {
      if (i == leave) continue;
      const double f = t(i, enter) / p;
      if (f == 0.0) continue;
      t.row(i) -= f * t.row(leave);
      t(i, enter) = -f;
    }
    t.row(leave) /= p;
    t(leave, enter) = 1.0 / p;
    std::swap(basic[static_cast<std::size_t>(leave)], nonbasic[static_cast<std::size_t>(enter)]);
    ++result.pivots;
  }
  result.x = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < m; ++i) {
    const int label = basic[static_cast<std::size_t>(i)];
    if (label < n) result.x(label) = t(i, n);
  }
  result.value = c.dot(result.x);
  return result;
}

}  // namespace rl::pomdp
