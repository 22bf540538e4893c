// Maximum-entropy IRL against a hand-computed chain, path enumeration, Monte Carlo, finite
// differences of the log-likelihood, and the hidden reward of the feature gridworld.
#include "tabular/maxent_irl.hpp"

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "tabular/irl_problem.hpp"
#include "tabular/value_iteration.hpp"

namespace rl::tabular {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

// The chain 0 ⇄ 1 → 2 (terminal): in 0 "left" stays and "right" goes to 1; in 1 "left" goes back
// to 0 and "right" ends in 2. One feature, φ = (0, 1, 0).
mdp::FiniteMdp chain() {
  mdp::MdpBuilder b(3, 2);
  b.set_action_name(0, "left").set_action_name(1, "right");
  b.add_transition(0, 0, 1.0, 0, 0.0).add_transition(0, 1, 1.0, 1, 0.0);
  b.add_transition(1, 0, 1.0, 0, 0.0).add_transition(1, 1, 1.0, 2, 0.0);
  b.set_terminal(2).set_start(0);
  return b.build();
}

Eigen::MatrixXd chain_features() {
  return Eigen::Vector3d(0.0, 1.0, 0.0);
}

// The demonstration 0 → 1 → 2 (right, right).
std::vector<Demonstration> chain_demo() {
  return {Demonstration{{0, 1, 2}, {1, 1}}};
}

// By hand, θ = ln 2 (r = (0, ln 2, 0)), T = 3. The paths of at most 3 states from 0 and their
// weights exp(Σ r): 0-0-0: 1, 0-0-1: 2, 0-1-0: 2, 0-1-2: 2 (ends in the terminal), so Z(0) = 7.
// Backward: V_2 = r. t = 1: in 0, Q(left) = V_2(0) = 0, Q(right) = V_2(1) = ln 2, so
// π_1 = (1/3, 2/3), V_1(0) = ln 3; in 1, Q = (V_2(0), V_2(2)) = (0, 0), π_1 = (1/2, 1/2),
// V_1(1) = ln 2 + ln 2 = ln 4. t = 0: in 0, Q = (ln 3, ln 4), π_0 = (3/7, 4/7), V_0(0) = ln 7;
// in 1, Q = (V_1(0), V_1(2)) = (ln 3, 0), π_0 = (3/4, 1/4).
// Forward from D_0 = (1, 0, 0): D_1 = (3/7, 4/7, 0); D_2(0) = 3/7·1/3 + 4/7·1/2 = 3/7,
// D_2(1) = 3/7·2/3 = 2/7, D_2(2) = 4/7·1/2 = 2/7 (the path weights agree: 0-0-0 and 0-1-0 end in
// 0, 0-0-1 in 1, 0-1-2 in 2). D = (13/7, 6/7, 2/7), E[f] = D(1) = 6/7; the demonstration has
// f̃ = 1, so ∇L = 1 − 6/7 = 1/7, and L = log(4/7) + log(1/2) = log(2/7) = θ f̃ − log Z(0).
TEST(MaxEntIrl, HandComputedChain) {
  const mdp::FiniteMdp mdp = chain();
  const double ln2 = std::log(2.0);
  const SoftPolicy pi = maxent_backward_pass(mdp, Eigen::Vector3d(0.0, ln2, 0.0), 3);
  const int left0 = mdp.pair_index(0, 0), right0 = mdp.pair_index(0, 1);
  const int left1 = mdp.pair_index(1, 0), right1 = mdp.pair_index(1, 1);
  EXPECT_NEAR(std::exp(pi.log_prob(1, left0)), 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(std::exp(pi.log_prob(1, right0)), 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(std::exp(pi.log_prob(1, left1)), 0.5, 1e-12);
  EXPECT_NEAR(std::exp(pi.log_prob(0, left0)), 3.0 / 7.0, 1e-12);
  EXPECT_NEAR(std::exp(pi.log_prob(0, right0)), 4.0 / 7.0, 1e-12);
  EXPECT_NEAR(std::exp(pi.log_prob(0, left1)), 3.0 / 4.0, 1e-12);
  EXPECT_NEAR(std::exp(pi.log_prob(0, right1)), 1.0 / 4.0, 1e-12);
  EXPECT_NEAR(pi.log_partition[0], std::log(7.0), 1e-12);
  EXPECT_NEAR(pi.log_partition[1], std::log(8.0), 1e-12);
  EXPECT_NEAR(pi.log_partition[2], 0.0, 1e-12);

  const StateVisitation d = maxent_forward_pass(mdp, pi, Eigen::Vector3d(1.0, 0.0, 0.0));
  const double expected_per_step[3][3] = {
      {1.0, 0.0, 0.0}, {3.0 / 7.0, 4.0 / 7.0, 0.0}, {3.0 / 7.0, 2.0 / 7.0, 2.0 / 7.0}};
  for (int t = 0; t < 3; ++t) {
    for (int s = 0; s < 3; ++s) EXPECT_NEAR(d.per_step(s, t), expected_per_step[t][s], 1e-12);
  }
  EXPECT_NEAR(d.total[0], 13.0 / 7.0, 1e-12);
  EXPECT_NEAR(d.total[1], 6.0 / 7.0, 1e-12);
  EXPECT_NEAR(d.total[2], 2.0 / 7.0, 1e-12);

  const MaxEntIrlIteration it =
      maxent_evaluate(mdp, chain_features(), chain_demo(), Eigen::VectorXd::Constant(1, ln2), 3);
  EXPECT_NEAR(it.learner_features[0], 6.0 / 7.0, 1e-12);
  EXPECT_NEAR(it.gradient[0], 1.0 / 7.0, 1e-12);
  EXPECT_NEAR(it.gap, 1.0 / 7.0, 1e-12);
  EXPECT_NEAR(it.log_likelihood, std::log(2.0 / 7.0), 1e-12);
}

// The learner's feature expectation equals the weighted mean over every path, enumerated.
TEST(MaxEntIrl, ExpectedFeaturesEqualPathEnumeration) {
  const mdp::FiniteMdp mdp = chain();
  const double theta = -0.3;
  const int horizon = 6;
  // Depth-first over all paths from 0 of at most `horizon` states, ending early in 2.
  double z = 0.0, weighted_f = 0.0;
  std::function<void(State, int, double)> walk = [&](State s, int states, double f) {
    const double fs = f + (s == 1 ? 1.0 : 0.0);
    if (s == 2 || states == horizon) {
      z += std::exp(theta * fs);
      weighted_f += fs * std::exp(theta * fs);
      return;
    }
    walk(0, states + 1, fs);               // left: 0 stays, 1 goes back
    walk(s == 0 ? 1 : 2, states + 1, fs);  // right
  };
  walk(0, 1, 0.0);
  const MaxEntIrlIteration it = maxent_evaluate(mdp, chain_features(), chain_demo(),
                                                Eigen::VectorXd::Constant(1, theta), horizon);
  EXPECT_NEAR(it.learner_features[0], weighted_f / z, 1e-12);
  EXPECT_NEAR(maxent_backward_pass(mdp, Eigen::Vector3d(0.0, theta, 0.0), horizon).log_partition[0],
              std::log(z), 1e-12);
}

struct Gridworld {
  FeatureGridworld world = feature_gridworld();
  ValueIterationResult expert;
  std::vector<Demonstration> demos;
};

// The expert: optimal for θ* (value iteration, γ = 1, ties uniform), 50 demonstrations of at most
// 30 states from the lower-left starts.
const Gridworld& gridworld() {
  static const Gridworld g = [] {
    Gridworld out;
    out.expert = value_iteration(
        state_reward_mdp(out.world.mdp, out.world.features * out.world.true_theta), {.gamma = 1.0});
    Rng rng(2024);
    out.demos =
        sample_demonstrations(out.world.mdp, out.expert.policy, out.world.demo_starts, 50, 30, rng);
    return out;
  }();
  return g;
}

// MaxEnt's D(s) against the visits of trajectories sampled from its own time-dependent policy.
// Each trajectory's visit count X_s of state s has mean D(s); with N = 20000 the mean of X_s has
// standard error sd(X_s)/√N. Every state must agree within 4 SE: for 100 roughly normal
// estimates, P(some |z| > 4) ≈ 100 · 6.3e-5 < 1 %, and the seed is fixed. A state the samples
// never visit must have N·D(s) < 3 (expected visits).
TEST(MaxEntIrl, VisitationFrequenciesMatchMonteCarlo) {
  const Gridworld& g = gridworld();
  const mdp::FiniteMdp& mdp = g.world.mdp;
  const int horizon = 30;
  const Eigen::VectorXd theta = Eigen::Vector2d(-0.4, -1.0);
  const SoftPolicy pi = maxent_backward_pass(mdp, g.world.features * theta, horizon);
  const Eigen::VectorXd d0 = empirical_start_distribution(mdp.num_states(), g.demos);
  const StateVisitation d = maxent_forward_pass(mdp, pi, d0);

  const int n = 20000;
  Rng rng(99);
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(mdp.num_states());
  Eigen::VectorXd sum2 = Eigen::VectorXd::Zero(mdp.num_states());
  Eigen::VectorXd visits(mdp.num_states());
  for (int i = 0; i < n; ++i) {
    visits.setZero();
    State s = g.demos[static_cast<std::size_t>(i) % g.demos.size()].states.front();  // d0 exactly
    for (int t = 0; t < horizon; ++t) {
      visits[s] += 1.0;
      if (mdp.is_terminal(s) || t + 1 == horizon) break;
      const double u = uniform01(rng);
      double cumulative = 0.0;
      int chosen = mdp.pair_end(s) - 1;
      for (int k = mdp.pair_begin(s); k < mdp.pair_end(s); ++k) {
        cumulative += std::exp(pi.log_prob(t, k));
        if (u < cumulative) {
          chosen = k;
          break;
        }
      }
      s = mdp.pair_outcomes(chosen).front().next;  // deterministic moves
    }
    sum += visits;
    sum2 += visits.cwiseProduct(visits);
  }
  int compared = 0;
  for (State s = 0; s < mdp.num_states(); ++s) {
    const double mean = sum[s] / n;
    const double var = sum2[s] / n - mean * mean;
    const double se = std::sqrt(std::max(var, 0.0) / n);
    if (sum[s] == 0.0) {
      EXPECT_LT(n * d.total[s], 3.0) << mdp.state_name(s);
      continue;
    }
    ++compared;
    EXPECT_NEAR(d.total[s], mean, 4.0 * se + 1e-12) << mdp.state_name(s) << " se " << se;
  }
  EXPECT_GT(compared, 60);  // the test looks at most of the grid
  EXPECT_NEAR(d.total.sum(), sum.sum() / n, 1e-9 + 0.1);
}

// The MaxEnt log-likelihood's gradient is exactly f̃ − E_θ[f] (deterministic moves, every
// demonstration ending in G): central differences with h = 1e-5 agree to 1e-6.
TEST(MaxEntIrl, GradientMatchesFiniteDifferencesOfTheLogLikelihood) {
  const Gridworld& g = gridworld();
  const mdp::FiniteMdp& mdp = g.world.mdp;
  const int horizon = 30;
  auto log_likelihood = [&](const Eigen::VectorXd& theta) {
    return demonstrations_log_likelihood(
        mdp, maxent_backward_pass(mdp, g.world.features * theta, horizon), g.demos);
  };
  for (const Eigen::Vector2d& theta : {Eigen::Vector2d(-0.7, -1.3), Eigen::Vector2d(0.2, -0.5)}) {
    const MaxEntIrlIteration it = maxent_evaluate(mdp, g.world.features, g.demos, theta, horizon);
    EXPECT_NEAR(it.log_likelihood, log_likelihood(theta), 1e-12);
    const double h = 1e-5;
    for (int k = 0; k < 2; ++k) {
      Eigen::VectorXd up = theta, down = theta;
      up[k] += h;
      down[k] -= h;
      const double numeric = (log_likelihood(up) - log_likelihood(down)) / (2 * h);
      EXPECT_NEAR(it.gradient[k], numeric, 1e-6) << "k = " << k;
    }
  }
  // The same on the chain, whose demonstration also ends in the terminal state.
  auto chain_ll = [&](double theta) {
    return demonstrations_log_likelihood(
        chain(), maxent_backward_pass(chain(), Eigen::Vector3d(0.0, theta, 0.0), 5), chain_demo());
  };
  const MaxEntIrlIteration it = maxent_evaluate(chain(), chain_features(), chain_demo(),
                                                Eigen::VectorXd::Constant(1, 0.4), 5);
  EXPECT_NEAR(it.gradient[0], (chain_ll(0.4 + 1e-5) - chain_ll(0.4 - 1e-5)) / 2e-5, 1e-7);
}

// The fraction of non-terminal states where every optimal action for `reward` is optimal for θ*.
double policy_agreement(const Gridworld& g, const Eigen::VectorXd& reward) {
  const ValueIterationResult learned =
      value_iteration(state_reward_mdp(g.world.mdp, reward), {.gamma = 1.0});
  EXPECT_TRUE(learned.converged);
  int agree = 0, states = 0;
  for (State s = 0; s < g.world.mdp.num_states(); ++s) {
    if (g.world.mdp.is_terminal(s)) continue;
    ++states;
    bool all = true;
    for (const Action a : learned.optimal_actions[s])
      all &= g.expert.optimal_actions.contains(s, a);
    agree += all ? 1 : 0;
  }
  return static_cast<double>(agree) / states;
}

// The demonstrations show the trade-off of θ*: from (5,8) the expert walks round the mud (2
// steps more), from (5,6) and (5,7) it wades through (a detour would be 6 or 4 steps more). So
// they reveal 2 < θ_mud/θ_step < 4 (θ* has 3), and any reward with that ratio has the expert's
// optimal policy. MaxEnt IRL, with a reward it never saw, finds one.
TEST(MaxEntIrl, RecoversARewardWhoseOptimalPolicyIsTheExperts) {
  const Gridworld& g = gridworld();
  std::vector<double> gaps;
  const MaxEntIrlResult r =
      maxent_irl(g.world.mdp, g.world.features, g.demos,
                 {.horizon = 30, .learning_rate = 1.0, .iterations = 300},
                 [&](const MaxEntIrlIteration& it) { gaps.push_back(it.gap); });
  ASSERT_EQ(r.history.size(), 300u);
  ASSERT_EQ(gaps.size(), 300u);
  EXPECT_LT(r.history.back().gap, 0.02);
  EXPECT_GT(r.history.front().gap, 1.0);
  EXPECT_GT(r.history.back().log_likelihood, r.history.front().log_likelihood);
  ASSERT_LT(r.theta[0], 0.0);
  const double ratio = r.theta[1] / r.theta[0];
  EXPECT_GT(ratio, 2.0);
  EXPECT_LT(ratio, 4.0);
  EXPECT_GE(policy_agreement(g, r.reward), 0.95);
  EXPECT_EQ(policy_agreement(g, g.world.features * g.world.true_theta), 1.0);
}

// One exponentiated step: θ_k ← θ_k exp(η sign(θ_k) ∇L_k), so the signs never change.
TEST(MaxEntIrl, ExponentiatedStepScalesMagnitudes) {
  const Gridworld& g = gridworld();
  MaxEntIrl irl(g.world.mdp, g.world.features, g.demos,
                {.learning_rate = 0.3, .step = GradientStep::Exponentiated});
  EXPECT_EQ(irl.theta(), Eigen::Vector2d(-1.0, -1.0));  // the documented θ₀
  const MaxEntIrlIteration it = irl.step();
  for (int k = 0; k < 2; ++k) {
    EXPECT_NEAR(irl.theta()[k], -std::exp(-0.3 * it.gradient[k]), 1e-12);
  }
  for (int i = 0; i < 300; ++i) irl.step();
  EXPECT_LT(irl.theta()[0], 0.0);
  EXPECT_LT(irl.theta()[1], 0.0);
  EXPECT_GE(policy_agreement(g, irl.reward()), 0.95);
}

TEST(MaxEntIrl, StopsAtTheTolerance) {
  const Gridworld& g = gridworld();
  const MaxEntIrlResult r =
      maxent_irl(g.world.mdp, g.world.features, g.demos,
                 {.learning_rate = 1.0, .iterations = 1000, .tolerance = 0.5});
  EXPECT_TRUE(r.converged);
  ASSERT_FALSE(r.history.empty());
  EXPECT_LE(r.history.back().gap, 0.5);
  EXPECT_GT(r.history[r.history.size() - 2].gap, 0.5);
  EXPECT_EQ(r.theta, r.history.back().theta);  // no step from the θ that met the tolerance
}

TEST(MaxEntIrl, RejectsBadOptionsAndData) {
  const Gridworld& g = gridworld();
  const mdp::FiniteMdp& mdp = g.world.mdp;
  auto construct = [&](const MaxEntIrlOptions& options) {
    MaxEntIrl irl(mdp, g.world.features, g.demos, options);
  };
  auto message = [](const std::function<void()>& f) {
    try {
      f();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  EXPECT_THROW(construct({.learning_rate = -0.1}), InvalidOption);
  EXPECT_THAT(message([&] { construct({.learning_rate = -0.1}); }),
              AllOf(HasSubstr("MaxEntIrlOptions.learning_rate = -0.1"), HasSubstr("(0, 1000]")));
  EXPECT_THROW(construct({.horizon = 0}), InvalidOption);
  EXPECT_THAT(message([&] { construct({.horizon = 0}); }),
              AllOf(HasSubstr("horizon = 0"), HasSubstr("1 to 100000")));
  EXPECT_THROW(construct({.iterations = 0}), InvalidOption);
  EXPECT_THROW(construct({.tolerance = -1.0}), InvalidOption);
  EXPECT_THROW(construct({.initial_theta = Eigen::Vector3d(1, 2, 3)}), InvalidOption);
  EXPECT_THAT(message([&] {
                construct({.step = GradientStep::Exponentiated,
                           .initial_theta = Eigen::Vector2d(0.0, -1.0)});
              }),
              AllOf(HasSubstr("initial_theta"), HasSubstr("no zero entries")));
  // A demonstration longer than the horizon.
  EXPECT_THAT(message([&] { construct({.horizon = 3}); }),
              AllOf(HasSubstr("visits"), HasSubstr("allowed: 1 to 3")));

  const Eigen::MatrixXd short_features = g.world.features.topRows(99);
  EXPECT_THROW(MaxEntIrl(mdp, short_features, g.demos), InvalidModel);
  EXPECT_THAT(message([&] { MaxEntIrl(mdp, short_features, g.demos); }),
              AllOf(HasSubstr("features is 99 × 2"), HasSubstr("100 rows")));
  Eigen::MatrixXd nan_features = g.world.features;
  nan_features(7, 1) = std::nan("");
  EXPECT_THAT(message([&] { MaxEntIrl(mdp, nan_features, g.demos); }),
              AllOf(HasSubstr("features(7, 1) = nan"), HasSubstr("allowed: finite")));
  EXPECT_THROW(MaxEntIrl(mdp, nan_features, g.demos), InvalidModel);
  EXPECT_THROW(MaxEntIrl(mdp, g.world.features, {}), InvalidOption);
  EXPECT_THAT(message([&] { MaxEntIrl(mdp, g.world.features, {}); }),
              AllOf(HasSubstr("demonstrations = none"), HasSubstr("at least one")));
  EXPECT_THROW(maxent_backward_pass(mdp, Eigen::VectorXd::Zero(5), 10), InvalidModel);
  EXPECT_THROW(maxent_backward_pass(mdp, Eigen::VectorXd::Zero(100), 0), InvalidOption);
}

}  // namespace
}  // namespace rl::tabular
