#include "deep/random_shooting.hpp"

#include <fmt/format.h>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "deep/option_check.hpp"

namespace rl::deep {

RandomShootingPlanner::RandomShootingPlanner(const RandomShootingOptions& o, const ActionBox& box)
    : options_(o), box_(box) {
  const OptionCheck check("RandomShootingOptions");
  check.at_least("horizon", o.horizon, 1);
  check.at_least("population", o.population, 1);
  validate_action_box(box, "RandomShootingPlanner box");
  d_ = box.size();
  population_.resize(static_cast<Eigen::Index>(d_) * o.horizon, o.population);
  returns_.resize(o.population);
  plan_.action.resize(d_);
}

const RandomShootingPlan& RandomShootingPlanner::plan(
    BatchModel& model, const Eigen::Ref<const Eigen::VectorXd>& state, Rng& rng) {
  if (model.action_size() != d_)
    throw InvalidOption(
        fmt::format("RandomShootingPlanner: the model has {} action components, the box {}",
                    model.action_size(), d_));
  for (Eigen::Index i = 0; i < population_.cols(); ++i) {
    for (Eigen::Index r = 0; r < population_.rows(); ++r) {
      const Eigen::Index c = r % d_;
      population_(r, i) = box_.low(c) + (box_.high(c) - box_.low(c)) * uniform01(rng);
    }
  }
  evaluator_.evaluate(model, state, population_, returns_);
  int best = 0;
  for (int i = 1; i < returns_.size(); ++i)
    if (returns_(i) > returns_(best)) best = i;  // strict: ties keep the lower index
  plan_.best = best;
  plan_.best_return = returns_(best);
  plan_.mean_return = returns_.mean();
  plan_.action = population_.col(best).head(d_);
  return plan_;
}

std::span<const double> RandomShootingPlanner::act(BatchModel& model,
                                                   const Eigen::Ref<const Eigen::VectorXd>& state,
                                                   Rng& rng) {
  const RandomShootingPlan& p = plan(model, state, rng);
  return {p.action.data(), static_cast<std::size_t>(p.action.size())};
}

}  // namespace rl::deep
