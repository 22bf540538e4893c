// A tiny program for the gdb pretty-printer test (print_eigen.cmake): Eigen matrices and vectors
// of the shapes the toolkit uses, with numbers a test can read back.
#include <string>

#include <fmt/format.h>
#include <Eigen/Core>

namespace {

// Kept out of line so the test can stop here, with every matrix filled and alive.
[[gnu::noinline]] double stop_here(
    const Eigen::MatrixXd& q, const Eigen::VectorXd& v,
    const Eigen::Matrix<double, 2, 3, Eigen::RowMajor>& fixed,
    const Eigen::Matrix<int, 3, 2>& counts, const Eigen::Vector3d& point,
    const Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor>& pairs,
    const Eigen::MatrixXd& tall, const Eigen::VectorXd& empty) {
  return q.sum() + v.sum() + fixed.sum() + counts.cast<double>().sum() + point.sum() + pairs.sum() +
         tall.sum() + empty.sum();
}

}  // namespace

int main() {
  // fmt's always-inline functions give this translation unit location lists, as in every lesson:
  // the case where gdb stops before the prologue unless -fno-var-tracking (the debug preset).
  const std::string title = fmt::format("{}x{}", 3, 4);
  // q(s, a) = -s - 0.5 a, a 3x4 action-value table (column-major, like rl::mdp::ActionValues).
  Eigen::MatrixXd q(3, 4);
  for (int s = 0; s < 3; ++s) {
    for (int a = 0; a < 4; ++a) q(s, a) = -s - 0.5 * a;
  }
  // v(s) = 10 s + 0.25, a value vector (like rl::mdp::Values).
  Eigen::VectorXd v(5);
  for (int s = 0; s < 5; ++s) v(s) = 10 * s + 0.25;
  Eigen::Matrix<double, 2, 3, Eigen::RowMajor> fixed;
  fixed << 1, 2, 3, 4, 5, 6;
  Eigen::Matrix<int, 3, 2> counts;
  counts << 7, 8, 9, 10, 11, 12;
  const Eigen::Vector3d point(0.125, -2, 1e-12);
  Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor> pairs(3, 2);
  pairs << 1, -1, 2, -2, 3, -3;
  // tall(i, j) = 100 i + j: 30 rows of 12, cut when printed.
  Eigen::MatrixXd tall(30, 12);
  for (int i = 0; i < 30; ++i) {
    for (int j = 0; j < 12; ++j) tall(i, j) = 100 * i + j;
  }
  const Eigen::VectorXd empty;
  return stop_here(q, v, fixed, counts, point, pairs, tall, empty) > 0.0 && title == "3x4" ? 0 : 1;
}
