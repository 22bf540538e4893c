#include "deep/cem.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "deep/option_check.hpp"
#include "deep/policy_heads.hpp"

namespace rl::deep {

CemPlanner::CemPlanner(const CemOptions& o, const ActionBox& box) : options_(o), box_(box) {
  const OptionCheck check("CemOptions");
  check.at_least("horizon", o.horizon, 1);
  check.at_least("population", o.population, 2);
  if (!(o.elite_fraction > 0.0 && o.elite_fraction <= 1.0))
    check.fail("elite_fraction", fmt::format("{}", o.elite_fraction), "(0, 1]");
  check.at_least("iterations", o.iterations, 1);
  check.positive("initial_std", o.initial_std);
  if (!(o.smoothing >= 0.0 && o.smoothing < 1.0))
    check.fail("smoothing", fmt::format("{}", o.smoothing), "[0, 1)");
  validate_action_box(box, "CemPlanner box");
  d_ = box.size();
  elites_ = std::max(1, static_cast<int>(std::ceil(o.elite_fraction * o.population - 1e-9)));
  const Eigen::Index n = static_cast<Eigen::Index>(d_) * o.horizon;
  middle_.resize(n);
  initial_std_.resize(n);
  for (int t = 0; t < o.horizon; ++t) {
    middle_.segment(t * d_, d_) = 0.5 * (box.low + box.high);
    initial_std_.segment(t * d_, d_) = o.initial_std * 0.5 * (box.high - box.low);
  }
  population_.resize(n, o.population);
  returns_.resize(o.population);
  order_.resize(static_cast<std::size_t>(o.population));
  elite_mean_.resize(n);
  elite_var_.resize(n);
  plan_.iterations.resize(static_cast<std::size_t>(o.iterations));
  for (CemIteration& it : plan_.iterations) {
    it.elite_first_mean.resize(d_);
    it.elite_first_std.resize(d_);
  }
  plan_.action.resize(d_);
  plan_.mean.resize(n);
  reset();
}

void CemPlanner::reset() {
  mean_ = middle_;
  std_ = initial_std_;
}

void CemPlanner::set_mean(const Eigen::Ref<const Eigen::VectorXd>& mean) {
  if (mean.size() != mean_.size())
    throw InvalidOption(fmt::format("CemPlanner::set_mean: {} entries, the plan has {} (d·H)",
                                    mean.size(), mean_.size()));
  mean_ = mean;
}

void CemPlanner::shift() {
  const Eigen::Index n = mean_.size();
  for (Eigen::Index r = 0; r + d_ < n; ++r) mean_(r) = mean_(r + d_);  // forward: no overlap hazard
  mean_.tail(d_) = middle_.tail(d_);
  std_ = initial_std_;
}

const CemPlan& CemPlanner::plan(BatchModel& model, const Eigen::Ref<const Eigen::VectorXd>& state,
                                Rng& rng) {
  if (model.action_size() != d_)
    throw InvalidOption(fmt::format("CemPlanner: the model has {} action components, the box {}",
                                    model.action_size(), d_));
  const Eigen::Index n = mean_.size();
  const int p = options_.population;
  const double alpha = options_.smoothing;
  for (int it = 0; it < options_.iterations; ++it) {
    // Sample the population, clipped to the box.
    for (int i = 0; i < p; ++i) {
      for (Eigen::Index r = 0; r < n; ++r) {
        const Eigen::Index c = r % d_;
        const double a = mean_(r) + std_(r) * standard_normal(rng);
        population_(r, i) = std::clamp(a, box_.low(c), box_.high(c));
      }
    }
    evaluator_.evaluate(model, state, population_, returns_);
    // The elites: the largest returns, ties to the lower index (a total order: deterministic).
    std::iota(order_.begin(), order_.end(), 0);
    std::partial_sort(order_.begin(), order_.begin() + elites_, order_.end(), [&](int a, int b) {
      const double ra = returns_(a), rb = returns_(b);
      return ra > rb || (ra == rb && a < b);
    });
    elite_mean_.setZero();
    double elite_return = 0.0;
    for (int e = 0; e < elites_; ++e) {
      const int i = order_[static_cast<std::size_t>(e)];
      elite_mean_ += population_.col(i);
      elite_return += returns_(i);
    }
    elite_mean_ /= elites_;
    elite_var_.setZero();
    for (int e = 0; e < elites_; ++e)
      elite_var_ += (population_.col(order_[static_cast<std::size_t>(e)]) - elite_mean_)
                        .array()
                        .square()
                        .matrix();
    elite_var_ /= elites_;
    mean_ = alpha * mean_ + (1.0 - alpha) * elite_mean_;
    std_ = alpha * std_ + (1.0 - alpha) * elite_var_.cwiseSqrt();

    CemIteration& record = plan_.iterations[static_cast<std::size_t>(it)];
    record.elite_mean_return = elite_return / elites_;
    record.best_return = returns_(order_.front());
    record.elite_first_mean = elite_mean_.head(d_);
    record.elite_first_std = elite_var_.head(d_).cwiseSqrt();
  }
  plan_.action = mean_.head(d_);
  plan_.mean = mean_;
  shift();
  return plan_;
}

std::span<const double> CemPlanner::act(BatchModel& model,
                                        const Eigen::Ref<const Eigen::VectorXd>& state, Rng& rng) {
  const CemPlan& p = plan(model, state, rng);
  return {p.action.data(), static_cast<std::size_t>(p.action.size())};
}

}  // namespace rl::deep
