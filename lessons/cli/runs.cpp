#include "lessons/cli/runs.hpp"

#include <cmath>

namespace rl::cli {

std::vector<std::vector<double>> fill_each_run(
    int runs, int size, int threads, const std::function<void(int, std::vector<double>&)>& fill) {
  return for_each_run<std::vector<double>>(runs, threads, [&](int r) {
    std::vector<double> result(static_cast<std::size_t>(size), 0.0);
    fill(r, result);
    return result;
  });
}

std::vector<double> mean_of(const std::vector<std::vector<double>>& per_run) {
  if (per_run.empty()) return {};
  std::vector<double> mean(per_run.front().size(), 0.0);
  for (const std::vector<double>& run : per_run) {
    for (std::size_t i = 0; i < mean.size(); ++i) mean[i] += run[i];
  }
  for (double& m : mean) m /= static_cast<double>(per_run.size());
  return mean;
}

RunMean mean_over_runs(const std::vector<std::vector<double>>& per_run) {
  RunMean m{mean_of(per_run), {}};
  m.std_error.assign(m.mean.size(), 0.0);
  const double n = static_cast<double>(per_run.size());
  if (per_run.size() < 2) return m;
  for (std::size_t i = 0; i < m.mean.size(); ++i) {
    double squares = 0.0;  // Σ (x − mean)², then the sample variance / n
    for (const std::vector<double>& run : per_run)
      squares += (run[i] - m.mean[i]) * (run[i] - m.mean[i]);
    m.std_error[i] = std::sqrt(squares / (n - 1.0) / n);
  }
  return m;
}

std::vector<double> mean_of_runs(int runs, int size, int threads,
                                 const std::function<void(int, std::vector<double>&)>& fill) {
  return mean_of(fill_each_run(runs, size, threads, fill));
}

std::vector<double> smooth(const std::vector<double>& y, int width) {
  std::vector<double> out(y.size());
  const int n = static_cast<int>(y.size());
  for (int i = 0; i < n; ++i) {
    const int lo = std::max(0, i - width / 2);
    const int hi = std::min(n, lo + width);
    double sum = 0.0;
    for (int j = lo; j < hi; ++j) sum += y[static_cast<std::size_t>(j)];
    out[static_cast<std::size_t>(i)] = sum / (hi - lo);
  }
  return out;
}

double mean_of_range(const std::vector<double>& y, std::size_t from, std::size_t to) {
  double sum = 0.0;
  for (std::size_t i = from; i < to; ++i) sum += y[i];
  return sum / static_cast<double>(to - from);
}

}  // namespace rl::cli
