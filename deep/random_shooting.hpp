// Random shooting for model-predictive control (Nagabandi, Kahn, Fearing & Levine 2018, "Neural
// network dynamics for model-based deep reinforcement learning with model-free fine-tuning",
// §IV.C; Rao 2009, "A survey of numerical methods for optimal control"):
//
//   a⁽ⁱ⁾_t ~ U[low, high]  independently for i = 1 … P, t < H
//   i*     = argmax_i R(a⁽ⁱ⁾)   (predicted return through the model; ties: the lower index)
//   apply a⁽ⁱ*⁾_0, observe, plan again from scratch
//
// No distribution is refined and nothing is kept between steps, which is its weakness against
// CEM (deep/cem.hpp) at long horizons: the chance that one of P uniform sequences is good falls
// quickly with H.
#pragma once

#include <Eigen/Core>
#include <span>
#include <string>

#include "deep/mpc_model.hpp"

namespace rl::deep {

struct RandomShootingOptions {
  int horizon = 30;      // H, >= 1
  int population = 300;  // P, >= 1
};

// What one plan did.
struct RandomShootingPlan {
  int best = 0;              // i*, the index of the chosen candidate
  double best_return = 0.0;  // its predicted return
  double mean_return = 0.0;  // the mean over the population
  Eigen::VectorXd action;    // a⁽ⁱ*⁾_0 (d)
};

class RandomShootingPlanner final : public MpcPlanner {
 public:
  RandomShootingPlanner(const RandomShootingOptions& options, const ActionBox& box);

  std::string name() const override { return "random shooting"; }
  int horizon() const override { return options_.horizon; }
  std::span<const double> act(BatchModel& model, const Eigen::Ref<const Eigen::VectorXd>& state,
                              Rng& rng) override;
  void reset() override {}  // nothing is kept between steps

  const RandomShootingPlan& plan(BatchModel& model, const Eigen::Ref<const Eigen::VectorXd>& state,
                                 Rng& rng);

  const RandomShootingOptions& options() const { return options_; }
  // The last plan's candidates ((d·H)×P, column i = a⁽ⁱ⁾) and their predicted returns (P).
  const Eigen::MatrixXd& population() const { return population_; }
  const Eigen::VectorXd& returns() const { return returns_; }

 private:
  RandomShootingOptions options_;
  ActionBox box_;
  int d_;
  Eigen::MatrixXd population_;
  Eigen::VectorXd returns_;
  SequenceEvaluator evaluator_;
  RandomShootingPlan plan_;
};

}  // namespace rl::deep
