#include "bandits/experiment.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "core/errors.hpp"

namespace rl::bandits {
namespace {

void expect_same(const ExperimentResult& a, const ExperimentResult& b) {
  ASSERT_EQ(a.agents.size(), b.agents.size());
  EXPECT_EQ(a.steps, b.steps);
  for (std::size_t i = 0; i < a.agents.size(); ++i) {
    const AgentResult& x = a.agents[i];
    const AgentResult& y = b.agents[i];
    // Bit-for-bit equality, not a tolerance: the runner promises the same sums in the same order.
    EXPECT_EQ(x.reward.mean, y.reward.mean) << x.name;
    EXPECT_EQ(x.reward.std_error, y.reward.std_error) << x.name;
    EXPECT_EQ(x.optimal.mean, y.optimal.mean) << x.name;
    EXPECT_EQ(x.regret.mean, y.regret.mean) << x.name;
    EXPECT_EQ(x.regret.std_error, y.regret.std_error) << x.name;
    EXPECT_EQ(x.pseudo_regret.mean, y.pseudo_regret.mean) << x.name;
    EXPECT_EQ(x.average_reward.mean, y.average_reward.mean) << x.name;
    EXPECT_EQ(x.average_reward.std_error, y.average_reward.std_error) << x.name;
  }
}

double window_mean(const Curve& c, int from, int to) {  // steps from..to, 1-based
  double sum = 0.0;
  for (int t = from; t <= to; ++t) sum += c.mean[static_cast<std::size_t>(t - 1)];
  return sum / (to - from + 1);
}

TEST(RunExperiment, SameResultOnOneTwoThreeAndEightThreads) {
  // Every agent type, a non-stationary Gaussian testbed, 40 runs (40 blocks of one run, so the
  // threads really interleave).
  const int k = 5;
  const std::vector<Agent> agents = {EpsilonGreedy(k, {.epsilon = 0.1}),
                                     EpsilonGreedy(k, {.epsilon = 0.1, .alpha = 0.1}),
                                     ExploreFirst(k, {.pulls_per_arm = 3}),
                                     Ucb(k, {.c = 2.0}),
                                     GradientBandit(k, {.alpha = 0.1}),
                                     Softmax(k, {.temperature = 0.2}),
                                     GaussianThompson(k)};
  const TestbedOptions testbed{.arms = k, .walk_sd = 0.05};
  ExperimentOptions options{.runs = 40, .steps = 150, .seed = 99, .threads = 1};
  const ExperimentResult one = run_experiment(testbed, agents, options);
  options.threads = 2;
  const ExperimentResult two = run_experiment(testbed, agents, options);
  options.threads = 3;
  const ExperimentResult three = run_experiment(testbed, agents, options);
  options.threads = 8;
  const ExperimentResult eight = run_experiment(testbed, agents, options);
  expect_same(one, two);
  expect_same(one, three);
  expect_same(one, eight);
  EXPECT_EQ(one.pulls, 40LL * 150 * 7);
}

TEST(RunExperiment, SameResultOnThreadsWithBernoulliAndManyRunsPerBlock) {
  // 300 runs: blocks of 4 runs. Beta Thompson sampling needs Bernoulli arms.
  const std::vector<Agent> agents = {BetaThompson(3), Ucb::ucb1(3)};
  const TestbedOptions testbed{.arms = 3, .kind = ArmKind::Bernoulli};
  ExperimentOptions options{.runs = 300, .steps = 50, .seed = 5, .threads = 1};
  const ExperimentResult one = run_experiment(testbed, agents, options);
  options.threads = 2;
  expect_same(one, run_experiment(testbed, agents, options));
}

TEST(RunExperiment, ProgressCountsFinishedRunsInOrder) {
  // 130 runs make blocks of 2 runs: the observer sees 2, 4, ..., 130 whatever the threads.
  for (int threads : {1, 2}) {
    std::vector<int> seen;
    ExperimentOptions options{.runs = 130, .steps = 5, .seed = 1, .threads = threads};
    options.progress = [&](int done) { seen.push_back(done); };
    run_experiment({}, {EpsilonGreedy(10)}, options);
    ASSERT_EQ(seen.size(), 65U);
    for (std::size_t i = 0; i < seen.size(); ++i) EXPECT_EQ(seen[i], 2 * static_cast<int>(i + 1));
  }
}

TEST(RunExperiment, SeedDecidesTheResult) {
  const std::vector<Agent> agents = {EpsilonGreedy(10, {.epsilon = 0.1})};
  ExperimentOptions options{.runs = 20, .steps = 50, .seed = 1};
  const ExperimentResult a = run_experiment({}, agents, options);
  expect_same(a, run_experiment({}, agents, options));
  options.seed = 2;
  EXPECT_NE(a.agents[0].reward.mean, run_experiment({}, agents, options).agents[0].reward.mean);
}

TEST(RunExperiment, RegretByHandOnADeterministicTestbed) {
  // Noise-free arms with means 0.2, 0.5, 0.9; explore-first with N = 1 pulls 0, 1, 2, then
  // commits to arm 2. By hand, per step: rewards 0.2, 0.5, 0.9, 0.9, ...;
  // regret Σ (0.9 − R): 0.7, 1.1, 1.1, ...; the same pseudo-regret; optimal 0, 0, 1, 1, ...
  const TestbedOptions testbed{.arms = 3, .reward_sd = 0.0, .fixed_means = {0.2, 0.5, 0.9}};
  const ExperimentResult r = run_experiment(testbed, {ExploreFirst(3, {.pulls_per_arm = 1})},
                                            {.runs = 3, .steps = 6, .seed = 1});
  const AgentResult& a = r.agents[0];
  EXPECT_EQ(r.steps, (std::vector<int>{1, 2, 3, 4, 5, 6}));
  const std::vector<double> reward = {0.2, 0.5, 0.9, 0.9, 0.9, 0.9};
  const std::vector<double> regret = {0.7, 1.1, 1.1, 1.1, 1.1, 1.1};
  const std::vector<double> optimal = {0, 0, 1, 1, 1, 1};
  for (int t = 0; t < 6; ++t) {
    EXPECT_NEAR(a.reward.mean[t], reward[t], 1e-12) << "t=" << t + 1;
    EXPECT_NEAR(a.regret.mean[t], regret[t], 1e-12) << "t=" << t + 1;
    EXPECT_NEAR(a.pseudo_regret.mean[t], regret[t], 1e-12) << "t=" << t + 1;
    EXPECT_EQ(a.optimal.mean[t], optimal[t]) << "t=" << t + 1;
    // Every run is the same: SE 0, up to the rounding of Σx² − (Σx)²/n (about 1e-8).
    EXPECT_NEAR(a.regret.std_error[t], 0.0, 1e-6);
  }
  EXPECT_NEAR(a.average_reward.mean, (0.2 + 0.5 + 4 * 0.9) / 6, 1e-12);
}

TEST(RunExperiment, RegretAndPseudoRegretOnAFairCoin) {
  // One Bernoulli arm with p = 1/2: the agent is always optimal, so the pseudo-regret is exactly
  // 0; the regret Σ (1/2 − R_s) is a sum of t independent ±1/2 terms: mean 0, variance t/4.
  // 400 runs: its mean is within 4 SE = 4 sqrt(t/4/400) of 0, and the runner's standard error
  // estimates sqrt(t/4/400) within 15% (the SE of a sample SD from 400 runs is 3.5%).
  const TestbedOptions testbed{.arms = 1, .kind = ArmKind::Bernoulli, .fixed_means = {0.5}};
  const ExperimentResult r =
      run_experiment(testbed, {EpsilonGreedy(1, {.epsilon = 0.0})},
                     {.runs = 400, .steps = 100, .seed = 3, .record_steps = {10, 100}});
  const AgentResult& a = r.agents[0];
  for (std::size_t i = 0; i < 2; ++i) {
    const double t = r.steps[i];
    const double se = std::sqrt(t / 4.0 / 400.0);
    EXPECT_EQ(a.pseudo_regret.mean[i], 0.0);
    EXPECT_EQ(a.optimal.mean[i], 1.0);
    EXPECT_NEAR(a.regret.mean[i], 0.0, 4 * se) << "t=" << t;
    EXPECT_NEAR(a.regret.std_error[i], se, 0.15 * se) << "t=" << t;
  }
}

TEST(RunExperiment, CommonRandomNumbersAcrossAgents) {
  // Two identical deterministic-policy agents (explore-first, no ties on Gaussian arms) produce
  // identical curves only if run r gives both the same testbed and the same reward noise.
  // Two uniform agents differ: each agent has its own random stream for its choices.
  const std::vector<Agent> agents = {
      ExploreFirst(10, {.pulls_per_arm = 2}), ExploreFirst(10, {.pulls_per_arm = 2}),
      EpsilonGreedy(10, {.epsilon = 1.0}), EpsilonGreedy(10, {.epsilon = 1.0})};
  const ExperimentResult r = run_experiment({}, agents, {.runs = 30, .steps = 100, .seed = 4});
  EXPECT_EQ(r.agents[0].reward.mean, r.agents[1].reward.mean);
  EXPECT_EQ(r.agents[0].regret.mean, r.agents[1].regret.mean);
  EXPECT_NE(r.agents[2].reward.mean, r.agents[3].reward.mean);
  // The best mean is the same for every agent in a run, so regret + Σ R is the same for all
  // agents: t · average of μ* over runs.
  EXPECT_NEAR(r.agents[0].regret.mean[99] + 100 * r.agents[0].average_reward.mean,
              r.agents[2].regret.mean[99] + 100 * r.agents[2].average_reward.mean, 1e-9);
}

TEST(RunExperiment, Figure2_2OfSuttonAndBarto) {
  // 1000 runs × 1000 steps on the 10-armed testbed. Book values (Fig 2.2, read off the plot;
  // ±0.03 reading error): at the end, average reward ≈ 1.0 (greedy), ≈ 1.3 (ε = 0.01),
  // ≈ 1.35 (ε = 0.1); % optimal ≈ 36%, ≈ 55–60%, ≈ 80%. Each value is the mean over steps
  // 901–1000, whose standard error is at most the per-step one: ≤ 0.04 for reward and ≤ 0.016
  // for % optimal with 1000 runs. Tolerances: reading error + 3 SE.
  const std::vector<Agent> agents = {EpsilonGreedy(10, {.epsilon = 0.0}),
                                     EpsilonGreedy(10, {.epsilon = 0.01}),
                                     EpsilonGreedy(10, {.epsilon = 0.1})};
  const ExperimentResult r = run_experiment({}, agents, {.runs = 1000, .steps = 1000, .seed = 2});
  const double reward_greedy = window_mean(r.agents[0].reward, 901, 1000);
  const double reward_01 = window_mean(r.agents[1].reward, 901, 1000);
  const double reward_1 = window_mean(r.agents[2].reward, 901, 1000);
  const double optimal_greedy = window_mean(r.agents[0].optimal, 901, 1000);
  const double optimal_01 = window_mean(r.agents[1].optimal, 901, 1000);
  const double optimal_1 = window_mean(r.agents[2].optimal, 901, 1000);
  EXPECT_NEAR(reward_greedy, 1.0, 0.15);
  EXPECT_NEAR(reward_01, 1.25, 0.15);
  EXPECT_NEAR(reward_1, 1.35, 0.15);
  EXPECT_NEAR(optimal_greedy, 0.36, 0.08);
  EXPECT_NEAR(optimal_01, 0.58, 0.08);
  EXPECT_NEAR(optimal_1, 0.80, 0.08);
  EXPECT_GT(optimal_1, optimal_01);
  EXPECT_GT(optimal_01, optimal_greedy);
  // The first step is a uniform pick for all three: 10% optimal (SE 0.0095 with 1000 runs).
  EXPECT_NEAR(r.agents[0].optimal.mean[0], 0.1, 0.04);
  // The reported standard error is the sample SD over sqrt(runs): per step, the reward has SD
  // about sqrt(1 + Var q*(A)) ≈ 1.2, so the SE is near 1.2/sqrt(1000) = 0.038.
  EXPECT_NEAR(r.agents[2].reward.std_error[999], 0.038, 0.01);
}

TEST(RunExperiment, Ucb1RegretIsSublinearUniformIsLinear) {
  // Two Bernoulli arms, 0.4 and 0.6 (gap Δ = 0.2). Uniform exploration: E[pseudo-regret at T]
  // = Δ T / 2 exactly, i.e. 100 at T = 1000 and 400 at T = 4000 (the per-run SD at T is
  // Δ sqrt(T/4), SE over 200 runs ≈ 0.45 at T = 4000; 5 SE). UCB1: Auer, Cesa-Bianchi &
  // Fischer (2002), Theorem 1, bound the expected regret by 8 ln T / Δ + (1 + π²/3) Δ = 332.4 at
  // T = 4000; a log-like curve grows by far less than the factor 4 of a linear one.
  const TestbedOptions testbed{.arms = 2, .kind = ArmKind::Bernoulli, .fixed_means = {0.4, 0.6}};
  const std::vector<Agent> agents = {EpsilonGreedy(2, {.epsilon = 1.0}), Ucb::ucb1(2)};
  const ExperimentResult r = run_experiment(
      testbed, agents, {.runs = 200, .steps = 4000, .seed = 8, .record_steps = {1000, 4000}});
  const Curve& uniform = r.agents[0].pseudo_regret;
  const Curve& ucb = r.agents[1].pseudo_regret;
  EXPECT_NEAR(uniform.mean[0], 100.0, 5 * 0.2 * std::sqrt(1000 / 4.0) / std::sqrt(200.0));
  EXPECT_NEAR(uniform.mean[1], 400.0, 5 * 0.2 * std::sqrt(4000 / 4.0) / std::sqrt(200.0));
  EXPECT_LT(ucb.mean[1], 8 * std::log(4000.0) / 0.2 + (1 + M_PI * M_PI / 3) * 0.2);
  EXPECT_LT(ucb.mean[1] / ucb.mean[0], 2.0);
  EXPECT_LT(ucb.mean[1], 0.25 * uniform.mean[1]);
}

TEST(RunExperiment, ValidatesItsInput) {
  const std::vector<Agent> ten = {EpsilonGreedy(10)};
  EXPECT_THROW(run_experiment({}, {}, {}), InvalidOption);
  EXPECT_THROW(run_experiment({.arms = 5}, ten, {.runs = 2, .steps = 5}), InvalidOption);
  EXPECT_THROW(run_experiment({}, {BetaThompson(10)}, {.runs = 2, .steps = 5}), InvalidOption);
  EXPECT_THROW(run_experiment({}, ten, {.runs = 0}), InvalidOption);
  EXPECT_THROW(run_experiment({}, ten, {.runs = 2, .steps = 5, .threads = 0}), InvalidOption);
  EXPECT_THROW(run_experiment({}, ten, {.runs = 2, .steps = 5, .record_steps = {3, 2}}),
               InvalidOption);
  EXPECT_THROW(run_experiment({}, ten, {.runs = 2, .steps = 5, .record_steps = {6}}),
               InvalidOption);
  // Recording every one of 10^8 steps would need gigabytes: refused before anything runs.
  EXPECT_THROW(run_experiment({}, ten, {.runs = 1, .steps = 100'000'000}), InvalidOption);
  try {
    run_experiment({.arms = 5}, ten, {.runs = 2, .steps = 5});
    FAIL();
  } catch (const InvalidOption& e) {
    EXPECT_STREQ(e.what(), "agent 0 ('eps-greedy 0.1') has 10 arms but the testbed has 5");
  }
}

TEST(LogSpacedSteps, EvenOnALogScale) {
  // 10^(5 i / 4) for i = 0..4, rounded.
  EXPECT_EQ(log_spaced_steps(100000, 5), (std::vector<int>{1, 18, 316, 5623, 100000}));
  EXPECT_EQ(log_spaced_steps(5, 50), (std::vector<int>{1, 2, 3, 4, 5}));
  EXPECT_EQ(log_spaced_steps(1, 10), (std::vector<int>{1}));
}

}  // namespace
}  // namespace rl::bandits
