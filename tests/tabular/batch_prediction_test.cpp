// Batch TD(0) and batch MC (S&B §6.3): Example 6.4's eight episodes, sweeps by hand, and the
// limits: batch TD the certainty-equivalence estimate (an exact solve of the maximum-likelihood
// model, computed here independently), batch MC the sample means of the returns.
#include "tabular/batch_prediction.hpp"

#include <map>
#include <stdexcept>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "mdp/gridworlds.hpp"
#include "mdp/random_walk.hpp"
#include "prediction_test_util.hpp"

namespace rl::tabular {
namespace {

mdp::Episode episode(std::vector<State> states, std::vector<double> rewards, State final_state) {
  mdp::Episode ep;
  ep.actions.assign(states.size(), 0);
  ep.states = std::move(states);
  ep.rewards = std::move(rewards);
  ep.terminated = true;
  ep.final_state = final_state;
  return ep;
}

// Example 6.4 ("You are the predictor"): A = 0, B = 1, terminal 2. A,0,B,0 once; B,1 six
// times; B,0 once.
void add_example_6_4(BatchPrediction& batch) {
  batch.add_episode(episode({0, 1}, {0.0, 0.0}, 2));
  for (int i = 0; i < 6; ++i) batch.add_episode(episode({1}, {1.0}, 2));
  batch.add_episode(episode({1}, {0.0}, 2));
}

TEST(BatchPrediction, Example64TdAndMcDisagreeOnA) {
  // The book: both give V(B) = 3/4; batch MC gives V(A) = 0 (its one return), batch TD
  // V(A) = 3/4 (A always went to B with reward 0).
  BatchPrediction td(3, {.method = BatchMethod::Td, .alpha = 0.01, .theta = 1e-13});
  BatchPrediction mc(3, {.method = BatchMethod::MonteCarlo, .alpha = 0.01, .theta = 1e-13});
  add_example_6_4(td);
  add_example_6_4(mc);
  EXPECT_EQ(td.num_episodes(), 8);
  EXPECT_EQ(td.num_steps(), 9);
  EXPECT_EQ(td.num_distinct_steps(), 3);  // (A,0,B), (B,0,end) ×2, (B,1,end) ×6
  ASSERT_TRUE(td.solve().converged);
  ASSERT_TRUE(mc.solve().converged);
  EXPECT_NEAR(td.v()(1), 0.75, 1e-9);
  EXPECT_NEAR(td.v()(0), 0.75, 1e-9);
  EXPECT_NEAR(mc.v()(1), 0.75, 1e-9);
  EXPECT_NEAR(mc.v()(0), 0.0, 1e-9);
}

TEST(BatchPrediction, SweepsByHand) {
  // From V = 0 with α = 0.1, TD: ΔV(A) = 0.1·(0 + V(B) − V(A)) = 0, ΔV(B) = 0.1·(6·1 − 8·0) = 0.6;
  // then ΔV(A) = 0.1·0.6 = 0.06, ΔV(B) = 0.1·(6 − 8·0.6) = 0.12.
  BatchPrediction td(3, {.method = BatchMethod::Td, .alpha = 0.1});
  add_example_6_4(td);
  EXPECT_DOUBLE_EQ(td.sweep(), 0.6);
  EXPECT_DOUBLE_EQ(td.v()(0), 0.0);
  EXPECT_DOUBLE_EQ(td.v()(1), 0.6);
  EXPECT_DOUBLE_EQ(td.sweep(), 0.12);
  EXPECT_DOUBLE_EQ(td.v()(0), 0.06);
  EXPECT_DOUBLE_EQ(td.v()(1), 0.72);
  // MC from V = 0.5: ΔV(A) = 0.1·(0 − 0.5) = −0.05, ΔV(B) = 0.1·(6 − 8·0.5) = 0.2.
  BatchPrediction mc(3, {.method = BatchMethod::MonteCarlo, .alpha = 0.1, .initial_value = 0.5});
  add_example_6_4(mc);
  EXPECT_DOUBLE_EQ(mc.sweep(), 0.2);
  EXPECT_DOUBLE_EQ(mc.v()(0), 0.45);
  EXPECT_DOUBLE_EQ(mc.v()(1), 0.7);
}

// The certainty-equivalence estimate, from scratch: the maximum-likelihood model of the
// episodes (transition frequencies p̂(s′|s) and mean rewards r̂(s)), solved exactly on the
// visited states by a dense LU.
Values certainty_equivalence(const std::vector<mdp::Episode>& episodes, int num_states,
                             double gamma) {
  Eigen::MatrixXd counts = Eigen::MatrixXd::Zero(num_states, num_states);  // to non-terminals
  Eigen::VectorXd visits = Eigen::VectorXd::Zero(num_states);
  Eigen::VectorXd reward_sum = Eigen::VectorXd::Zero(num_states);
  for (const mdp::Episode& ep : episodes) {
    for (int t = 0; t < ep.length(); ++t) {
      const State s = ep.states[static_cast<std::size_t>(t)];
      visits(s) += 1.0;
      reward_sum(s) += ep.rewards[static_cast<std::size_t>(t)];
      if (t + 1 < ep.length()) counts(s, ep.states[static_cast<std::size_t>(t) + 1]) += 1.0;
    }
  }
  std::vector<int> seen;
  for (State s = 0; s < num_states; ++s) {
    if (visits(s) > 0) seen.push_back(s);
  }
  const int n = static_cast<int>(seen.size());
  Eigen::MatrixXd a = Eigen::MatrixXd::Identity(n, n);
  Eigen::VectorXd b(n);
  for (int i = 0; i < n; ++i) {
    b(i) = reward_sum(seen[i]) / visits(seen[i]);
    for (int j = 0; j < n; ++j) a(i, j) -= gamma * counts(seen[i], seen[j]) / visits(seen[i]);
  }
  const Eigen::VectorXd x = a.partialPivLu().solve(b);
  Values v = Values::Constant(num_states, std::numeric_limits<double>::quiet_NaN());
  for (int i = 0; i < n; ++i) v(seen[i]) = x(i);
  return v;
}

// The mean of the returns G_t over every visit of each state.
Values sample_means(const std::vector<mdp::Episode>& episodes, int num_states, double gamma) {
  Values sum = Values::Zero(num_states);
  Values visits = Values::Zero(num_states);
  for (const mdp::Episode& ep : episodes) {
    for (int t = 0; t < ep.length(); ++t) {
      double g = 0.0;
      double discount = 1.0;
      for (int k = t; k < ep.length(); ++k) {
        g += discount * ep.rewards[static_cast<std::size_t>(k)];
        discount *= gamma;
      }
      sum(ep.states[static_cast<std::size_t>(t)]) += g;
      visits(ep.states[static_cast<std::size_t>(t)]) += 1.0;
    }
  }
  return sum.cwiseQuotient(visits);  // NaN where not visited
}

struct Case {
  bool grid;
  double gamma;
  double alpha;  // below 1 / (visits of the most visited state)
};

TEST(BatchPrediction, ConvergesToCertaintyEquivalenceAndSampleMeans) {
  for (const Case c : {Case{false, 1.0, 0.002}, Case{true, 0.9, 0.002}}) {
    const mdp::FiniteMdp mdp = c.grid ? mdp::small_gridworld_4_1() : mdp::random_walk();
    const std::vector<mdp::Episode> episodes = testing::random_policy_episodes(mdp, 20, 21);
    BatchPrediction td(mdp.num_states(), {.method = BatchMethod::Td,
                                          .alpha = c.alpha,
                                          .gamma = c.gamma,
                                          .theta = 1e-13,
                                          .initial_value = 0.5});
    BatchPrediction mc(mdp.num_states(), {.method = BatchMethod::MonteCarlo,
                                          .alpha = c.alpha,
                                          .gamma = c.gamma,
                                          .theta = 1e-13,
                                          .initial_value = 0.5});
    for (const mdp::Episode& ep : episodes) {
      td.add_episode(ep);
      mc.add_episode(ep);
    }
    ASSERT_TRUE(td.solve().converged);
    ASSERT_TRUE(mc.solve().converged);
    const Values ce = certainty_equivalence(episodes, mdp.num_states(), c.gamma);
    const Values means = sample_means(episodes, mdp.num_states(), c.gamma);
    int compared = 0;
    for (State s = 0; s < mdp.num_states(); ++s) {
      if (std::isnan(ce(s))) continue;  // not visited (terminal states): stays at 0.5
      ++compared;
      // θ = 1e-13 per sweep leaves an error of θ / (1 − contraction) ≲ 1e-8.
      EXPECT_NEAR(td.v()(s), ce(s), 1e-7) << "grid " << c.grid << " state " << s;
      EXPECT_NEAR(mc.v()(s), means(s), 1e-7) << "grid " << c.grid << " state " << s;
    }
    EXPECT_GE(compared, c.grid ? 14 : 5);
    // The two limits differ (the point of §6.3).
    EXPECT_GT((td.v() - mc.v()).cwiseAbs().maxCoeff(), 1e-3);
  }
}

TEST(BatchPrediction, StopsWhenTheStepSizeIsTooLarge) {
  // α = 1 with 8 visits of B: V(B) ← 6 − 7 V(B), which oscillates and grows; solve() stops
  // (at infinity or max_sweeps) and says it did not converge.
  BatchPrediction mc(3, {.method = BatchMethod::MonteCarlo, .alpha = 1.0, .max_sweeps = 100000});
  add_example_6_4(mc);
  const BatchResult r = mc.solve();
  EXPECT_FALSE(r.converged);
  EXPECT_LT(r.sweeps, 100000);
}

TEST(BatchPrediction, KeepsTruncatedEpisodesForTdOnly) {
  mdp::Episode cut = episode({0, 1}, {1.0, 2.0}, 1);
  cut.terminated = false;
  cut.truncated = true;
  BatchPrediction td(3, {.method = BatchMethod::Td});
  BatchPrediction mc(3, {.method = BatchMethod::MonteCarlo});
  td.add_episode(cut);
  mc.add_episode(cut);
  EXPECT_EQ(td.num_steps(), 2);
  ASSERT_EQ(td.entries().size(), 2u);
  EXPECT_EQ(td.entries()[1].next, 1);  // the last step bootstraps from S_T = 1
  EXPECT_EQ(mc.num_steps(), 0);
}

TEST(BatchPrediction, RejectsBadOptionsAndEpisodes) {
  EXPECT_THROW(BatchPrediction(3, {.alpha = 0.0}), InvalidOption);
  EXPECT_THROW(BatchPrediction(3, {.gamma = 1.5}), InvalidOption);
  EXPECT_THROW(BatchPrediction(3, {.theta = 0.0}), InvalidOption);
  EXPECT_THROW(BatchPrediction(3, {.max_sweeps = 0}), InvalidOption);
  EXPECT_THROW(BatchPrediction(0), InvalidOption);
  BatchPrediction batch(3);
  EXPECT_THROW(batch.add_episode(episode({0, 5}, {0.0, 0.0}, 2)), std::invalid_argument);
  EXPECT_THROW(batch.add_episode(episode({0}, {0.0, 0.0}, 2)), std::invalid_argument);
}

}  // namespace
}  // namespace rl::tabular
