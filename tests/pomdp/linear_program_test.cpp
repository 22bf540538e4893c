// The simplex solver against hand-solved programs and a brute-force enumeration of vertices.
#include "pomdp/linear_program.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "core/errors.hpp"
#include "core/rng.hpp"

namespace rl::pomdp {
namespace {

TEST(LinearProgram, TextbookExample) {
  // max 3x + 5y  s.t.  x ≤ 4, 2y ≤ 12, 3x + 2y ≤ 18: the optimum is (2, 6) with value 36.
  Eigen::VectorXd c(2);
  c << 3, 5;
  Eigen::MatrixXd a(3, 2);
  a << 1, 0, 0, 2, 3, 2;
  Eigen::VectorXd b(3);
  b << 4, 12, 18;
  const LpResult r = maximize(c, a, b);
  ASSERT_EQ(r.status, LpStatus::optimal);
  EXPECT_NEAR(r.value, 36.0, 1e-12);
  EXPECT_NEAR(r.x(0), 2.0, 1e-12);
  EXPECT_NEAR(r.x(1), 6.0, 1e-12);
}

TEST(LinearProgram, Unbounded) {
  Eigen::VectorXd c(2);
  c << 1, 1;
  Eigen::MatrixXd a(1, 2);
  a << 1, -1;
  Eigen::VectorXd b(1);
  b << 1;
  EXPECT_EQ(maximize(c, a, b).status, LpStatus::unbounded);
}

TEST(LinearProgram, DegenerateProgramTerminates) {
  // Beale's cycling example (in ≤ form with b = 0 on the first rows): Bland's rule ends it.
  Eigen::VectorXd c(4);
  c << 0.75, -150, 0.02, -6;
  Eigen::MatrixXd a(3, 4);
  a << 0.25, -60, -0.04, 9, 0.5, -90, -0.02, 3, 0, 0, 1, 0;
  Eigen::VectorXd b(3);
  b << 0, 0, 1;
  const LpResult r = maximize(c, a, b);
  ASSERT_EQ(r.status, LpStatus::optimal);
  EXPECT_NEAR(r.value, 0.05, 1e-12);  // x = (0.04, 0, 1, 0)
}

// The best vertex by brute force: every choice of n tight constraints among the m + n (rows of A
// and x ≥ 0), solved, kept if feasible.
double brute_force(const Eigen::VectorXd& c, const Eigen::MatrixXd& a, const Eigen::VectorXd& b) {
  const int n = static_cast<int>(a.cols());
  const int m = static_cast<int>(a.rows());
  Eigen::MatrixXd all(m + n, n);
  all << a, -Eigen::MatrixXd::Identity(n, n);
  Eigen::VectorXd rhs(m + n);
  rhs << b, Eigen::VectorXd::Zero(n);
  double best = -std::numeric_limits<double>::infinity();
  const int rows = m + n;
  for (int mask = 0; mask < (1 << rows); ++mask) {
    if (__builtin_popcount(static_cast<unsigned>(mask)) != n) continue;
    Eigen::MatrixXd sub(n, n);
    Eigen::VectorXd sub_b(n);
    int k = 0;
    for (int i = 0; i < rows; ++i) {
      if ((mask >> i) & 1) {
        sub.row(k) = all.row(i);
        sub_b(k++) = rhs(i);
      }
    }
    Eigen::FullPivLU<Eigen::MatrixXd> lu(sub);
    if (lu.rank() < n) continue;
    const Eigen::VectorXd x = lu.solve(sub_b);
    if (((all * x).array() <= (rhs.array() + 1e-9)).all()) best = std::max(best, c.dot(x));
  }
  return best;
}

TEST(LinearProgram, MatchesVertexEnumerationOnRandomPrograms) {
  Rng rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 2 + trial % 3;
    const int m = 3 + trial % 4;
    Eigen::VectorXd c(n);
    Eigen::MatrixXd a(m, n);
    Eigen::VectorXd b(m);
    for (int j = 0; j < n; ++j) c(j) = u(rng);
    for (int i = 0; i < m; ++i) {
      for (int j = 0; j < n; ++j) a(i, j) = u(rng);
      b(i) = 0.5 * (u(rng) + 1.0);
    }
    // A box keeps every program bounded.
    Eigen::MatrixXd boxed(m + 1, n);
    boxed << a, Eigen::RowVectorXd::Ones(n);
    Eigen::VectorXd boxed_b(m + 1);
    boxed_b << b, 3.0;
    const LpResult r = maximize(c, boxed, boxed_b);
    ASSERT_EQ(r.status, LpStatus::optimal) << "trial " << trial;
    EXPECT_NEAR(r.value, brute_force(c, boxed, boxed_b), 1e-9) << "trial " << trial;
  }
}

TEST(LinearProgram, RejectsBadInput) {
  Eigen::VectorXd c(2);
  c << 1, 1;
  Eigen::MatrixXd a = Eigen::MatrixXd::Identity(2, 2);
  Eigen::VectorXd b(2);
  b << 1, -1;
  EXPECT_THROW(maximize(c, a, b), InvalidModel);
  EXPECT_THROW(maximize(c, a, Eigen::VectorXd::Ones(3)), InvalidModel);
}

}  // namespace
}  // namespace rl::pomdp
