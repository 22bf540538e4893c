#include "tabular/policy_iteration.hpp"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "dp_test_models.hpp"
#include "mdp/gridworlds.hpp"
#include "mdp/jacks_car_rental.hpp"
#include "tabular/policy_evaluation.hpp"

namespace rl::tabular {
namespace {

using mdp::TabularPolicy;
using ::testing::ElementsAre;

TEST(PolicyIteration, SmallGridworld41) {
  const auto mdp = mdp::small_gridworld_4_1();
  for (EvaluationMethod method : {EvaluationMethod::Exact, EvaluationMethod::Iterative}) {
    const PolicyIterationResult r =
        policy_iteration(mdp, {.gamma = 1.0, .evaluation = method, .theta = 1e-12});
    ASSERT_TRUE(r.converged);
    // v*(s) = −(steps to the nearer terminal corner).
    for (int row = 0; row < 4; ++row) {
      for (int col = 0; col < 4; ++col) {
        const int d = std::min(row + col, 6 - row - col);
        EXPECT_NEAR(r.values[4 * row + col], -d, 1e-9);
      }
    }
    // Fig 4.1: the greedy policy w.r.t. v_random is already optimal, so one improvement and
    // a second evaluation that confirms it.
    EXPECT_EQ(r.improvements, 1);
    EXPECT_EQ(r.iterations, 2);
    EXPECT_EQ(r.changed_states.back(), 0);
    EXPECT_THAT(r.optimal_actions[5], ElementsAre(0, 2));  // (1,1): up and left
  }
}

TEST(PolicyIteration, StartingFromAnOptimalTieChoiceIsStableAtOnce) {
  // In every state pick the *last* of the optimal actions: a different optimal policy from the
  // uniform-over-ties one PI would produce. The stable test must accept it without a change.
  const auto mdp = mdp::small_gridworld_4_1();
  const PolicyIterationResult reference = policy_iteration(mdp, {.gamma = 1.0});
  std::vector<Action> last(16, 0);
  for (State s = 0; s < 16; ++s) {
    if (!reference.optimal_actions[s].empty()) {
      last[static_cast<std::size_t>(s)] = reference.optimal_actions[s].back();
    }
  }
  const PolicyIterationResult r =
      policy_iteration(mdp, {.gamma = 1.0}, TabularPolicy::deterministic(mdp, last));
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(r.iterations, 1);
  EXPECT_EQ(r.improvements, 0);
}

TEST(PolicyIteration, ManyTiesDoNotMakeItOscillate) {
  // The open gridworld has two optimal moves almost everywhere; a PI that flips between tied
  // actions would never stop. From the uniform policy it must stabilize quickly.
  const auto mdp = mdp::open_gridworld(12);
  const PolicyIterationResult r = policy_iteration(mdp, {.gamma = 0.99, .max_iterations = 50});
  EXPECT_TRUE(r.converged);
  EXPECT_LT(r.iterations, 30);
  EXPECT_EQ(r.changed_states.back(), 0);
  EXPECT_THAT(r.optimal_actions[0], ElementsAre(1, 3));  // (0,0): down or right
}

TEST(PolicyIteration, IterativeEvaluationAgreesWithExact) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const auto mdp = testing::random_test_mdp(40, 3, seed, 2);
    const PolicyIterationResult exact = policy_iteration(mdp, {.gamma = 0.9});
    const PolicyIterationResult iterative = policy_iteration(
        mdp, {.gamma = 0.9, .evaluation = EvaluationMethod::Iterative, .theta = 1e-12});
    ASSERT_TRUE(exact.converged && iterative.converged);
    EXPECT_LT((exact.values - iterative.values).lpNorm<Eigen::Infinity>(), 1e-9);
    EXPECT_EQ(exact.optimal_actions, iterative.optimal_actions);
    // Brute force over all 3^38 policies is out of reach; v* satisfies the optimality equation.
    const Values v_star = exact.values;
    const Values v_pi = testing::dense_policy_values(mdp, exact.policy, 0.9);
    EXPECT_LT((v_star - v_pi).lpNorm<Eigen::Infinity>(), 1e-9);
  }
}

TEST(PolicyIteration, ObserverSeesEveryIteration) {
  const auto mdp = mdp::small_gridworld_4_1();
  std::vector<int> changed;
  std::vector<int> sweep_iterations;
  const PolicyIterationResult r = policy_iteration(
      mdp, {.gamma = 1.0, .evaluation = EvaluationMethod::Iterative, .theta = 1e-6},
      [&](const PolicyIterationStep& step) {
        EXPECT_EQ(step.iteration, static_cast<int>(changed.size()));
        EXPECT_EQ(step.values.size(), 16);
        changed.push_back(step.changed_states);
      },
      [&](const SweepInfo& info) { sweep_iterations.push_back(info.iteration); });
  EXPECT_EQ(changed, r.changed_states);
  EXPECT_EQ(changed.front(), 14);  // the random policy takes some non-greedy action everywhere
  EXPECT_EQ(sweep_iterations.size(), r.residuals.size());
  EXPECT_EQ(sweep_iterations.front(), 0);
  EXPECT_EQ(sweep_iterations.back(), r.iterations - 1);
}

TEST(PolicyIteration, JacksCarRentalStopsAfterFourImprovements) {
  // Fig 4.2 shows π₀ (move nothing) … π₄, and π₄ is optimal: four improvements, five
  // evaluations.
  const auto mdp = mdp::jacks_car_rental();
  std::vector<Action> move_nothing(static_cast<std::size_t>(mdp.num_states()),
                                   mdp::jacks_action(0));
  const PolicyIterationResult r =
      policy_iteration(mdp, {.gamma = 0.9}, TabularPolicy::deterministic(mdp, move_nothing));
  ASSERT_TRUE(r.converged);
  EXPECT_EQ(r.improvements, 4);
  EXPECT_EQ(r.iterations, 5);
  // Fig 4.2's v_{π₄} plot spans about 420 to 612; this exact Poisson model (no truncation of
  // the tails) reaches somewhat higher at the top, see tests/mdp/jacks_car_rental_test.cpp.
  EXPECT_NEAR(r.values.minCoeff(), 420, 10);
  EXPECT_GT(r.values.maxCoeff(), 600);
  EXPECT_LT(r.values.maxCoeff(), 650);
  // π₄ of Fig 4.2: 5 cars from a full location 1 to an empty location 2; none when both are empty.
  EXPECT_THAT(r.optimal_actions[mdp::jacks_state(20, 0)], ElementsAre(mdp::jacks_action(5)));
  EXPECT_THAT(r.optimal_actions[mdp::jacks_state(0, 0)], ElementsAre(mdp::jacks_action(0)));
}

TEST(PolicyIteration, NeverTerminatingPolicyIsReported) {
  const auto mdp = testing::two_state_model();
  const auto stay = TabularPolicy::deterministic(mdp, {0, 0});
  // Exact evaluation: the singular system is an error that says why.
  EXPECT_THROW(policy_iteration(mdp, {.gamma = 1.0}, stay), InvalidModel);
  // Iterative evaluation: non-convergence after max_sweeps, not an endless loop.
  const PolicyIterationResult r = policy_iteration(
      mdp, {.gamma = 1.0, .evaluation = EvaluationMethod::Iterative, .max_sweeps = 200}, stay);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.iterations, 1);
  EXPECT_EQ(r.sweeps_per_iteration, std::vector<int>{200});
}

TEST(PolicyIteration, ModifiedEvaluationEndsAsPolicyIterationDoes) {
  // Early improvement changes the path, not the end: the same stable policy and v_π* as the
  // exact solve (and as a dense solve of the final policy), for any check interval.
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const auto mdp = testing::random_test_mdp(40, 3, seed, 2);
    const PolicyIterationResult exact = policy_iteration(mdp, {.gamma = 0.9});
    for (int check : {1, 3, 32}) {
      const PolicyIterationResult modified =
          policy_iteration(mdp, {.gamma = 0.9,
                                 .evaluation = EvaluationMethod::Modified,
                                 .theta = 1e-12,
                                 .sweeps_per_check = check});
      ASSERT_TRUE(modified.converged);
      EXPECT_LT((exact.values - modified.values).lpNorm<Eigen::Infinity>(), 1e-9);
      EXPECT_EQ(exact.optimal_actions, modified.optimal_actions);
      const Values v_pi = testing::dense_policy_values(mdp, modified.policy, 0.9);
      EXPECT_LT((modified.values - v_pi).lpNorm<Eigen::Infinity>(), 1e-9);
      // It stops only after an evaluation that converged and found the policy stable.
      EXPECT_LT(modified.residuals.back(), 1e-12);
      EXPECT_EQ(modified.changed_states.back(), 0);
    }
  }
}

TEST(PolicyIteration, ModifiedSolvesExample41) {
  const auto mdp = mdp::small_gridworld_4_1();
  const PolicyIterationResult r = policy_iteration(mdp, {.gamma = 1.0,
                                                         .evaluation = EvaluationMethod::Modified,
                                                         .theta = 1e-12,
                                                         .sweeps_per_check = 2});
  ASSERT_TRUE(r.converged);
  for (int row = 0; row < 4; ++row) {
    for (int col = 0; col < 4; ++col) {
      EXPECT_NEAR(r.values[4 * row + col], -std::min(row + col, 6 - row - col), 1e-9);
    }
  }
  EXPECT_THAT(r.optimal_actions[5], ElementsAre(0, 2));  // (1,1): up and left, a tie kept
  // The random policy takes every action, so it stops being greedy as soon as neighbouring
  // values differ: it is improved at the first check, after 2 sweeps.
  EXPECT_EQ(r.sweeps_per_iteration.front(), 2);
}

TEST(PolicyIteration, ModifiedNeedsFarFewerSweepsOnTheOpenGridworld) {
  // From the random policy at γ = 0.99 every full evaluation mixes slowly; modified evaluation
  // improves the policy as soon as it is no longer greedy.
  const auto mdp = mdp::open_gridworld(30);
  const PolicyIterationOptions base{.gamma = 0.99,
                                    .evaluation = EvaluationMethod::Iterative,
                                    .theta = 1e-8,
                                    .order = StateOrder::BackwardFromTerminals};
  PolicyIterationOptions modified_options = base;
  modified_options.evaluation = EvaluationMethod::Modified;
  const PolicyIterationResult full = policy_iteration(mdp, base);
  const PolicyIterationResult modified = policy_iteration(mdp, modified_options);
  ASSERT_TRUE(full.converged && modified.converged);
  auto total = [](const std::vector<int>& sweeps) {
    int n = 0;
    for (int s : sweeps) n += s;
    return n;
  };
  EXPECT_LT(2 * total(modified.sweeps_per_iteration), total(full.sweeps_per_iteration));
  EXPECT_EQ(full.optimal_actions, modified.optimal_actions);
  // v*(s) = −(1 − γ^d) / (1 − γ) with d the Manhattan distance to the goal.
  for (int row = 0; row < 30; ++row) {
    for (int col = 0; col < 30; ++col) {
      const int d = (29 - row) + (29 - col);
      EXPECT_NEAR(modified.values[30 * row + col], -(1 - std::pow(0.99, d)) / 0.01, 1e-6);
    }
  }
}

TEST(PolicyIteration, BadOptions) {
  const auto mdp = mdp::small_gridworld_4_1();
  EXPECT_THROW(policy_iteration(mdp, {.gamma = 2.0}), InvalidOption);
  EXPECT_THROW(policy_iteration(mdp, {.max_iterations = 0}), InvalidOption);
  EXPECT_THROW(policy_iteration(mdp, {.tie_tolerance = -1e-3}), InvalidOption);
  EXPECT_THROW(policy_iteration(mdp, {.sweeps_per_check = 0}), InvalidOption);
  EXPECT_THROW(policy_iteration(mdp, {}, TabularPolicy(16, 4)), InvalidModel);
}

}  // namespace
}  // namespace rl::tabular
