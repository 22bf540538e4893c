// lesson-actor-critic's sections against what they claim: the value grid is Q(s, μ(s)) of the
// trained learner at the cells' centres (recomputed here from the learner and the axes' bounds),
// the comparison's steps to −200 are the first test checkpoint at or above −200, and a seed gives
// one result.
#include "lessons/lesson_actor_critic.hpp"

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "deep/ddpg.hpp"
#include "deep/sac.hpp"
#include "deep/td3.hpp"

namespace rl::lessons {
namespace {

// 400 steps of each learner after a warm-up of 200 (200 updates of batch 64, a fraction of a
// second each), tested every 200 steps on 2 episodes: far from −200, but enough to move the
// networks away from their initial values.
OffPolicySettings tiny(std::vector<std::string> learners, std::uint64_t seed, int seeds = 1) {
  return {.learners = std::move(learners),
          .steps = 400,
          .eval_every = 200,
          .eval_episodes = 2,
          .gamma = 0.99,
          .tau = 0.005,
          .batch = 64,
          .warmup = 200,
          .seed = seed,
          .seeds = seeds};
}

const std::vector<OffPolicyLearner>& all_three() {
  static const std::vector<OffPolicyLearner> learners =
      off_policy_runs(tiny({"ddpg", "td3", "sac"}, 1)).front();
  return learners;
}

// μ(s) and Q(s, μ(s)) straight from the learner's own class.
template <class Learner>
std::pair<double, double> torque_and_value(const OffPolicyLearner& l, const double (&obs)[3]) {
  const auto& learner = dynamic_cast<const Learner&>(*l.learner);
  double torque[1] = {0.0};
  learner.mean_action(obs, torque);
  return {torque[0], learner.q_value(obs, torque)};
}

TEST(LessonActorCriticGrid, TheValueIsQOfTheMeanActionAtTheCellCentres) {
  ASSERT_EQ(all_three().size(), 3u);
  EXPECT_EQ(all_three()[0].run.name, "DDPG");
  EXPECT_EQ(all_three()[1].run.name, "TD3");
  EXPECT_EQ(all_three()[2].run.name, "SAC");
  // The axes: θ̇ in [−8, 8] cut into 9 cells, the top row the largest; θ in [−π, π] cut into
  // 13 cells, so that column 6 is upright (θ = 0) and row 4 is θ̇ = 0.
  const auto omega = [](int row) { return 8.0 - 16.0 / 9.0 * (row + 0.5); };
  const auto theta = [](int col) {
    return -std::numbers::pi + 2 * std::numbers::pi / 13 * (col + 0.5);
  };
  const int cells[][2] = {{0, 0}, {4, 6}, {8, 12}, {2, 9}, {6, 3}};
  for (std::size_t i = 0; i < 3; ++i) {
    const OffPolicyLearner& l = all_three()[i];
    const PendulumGrid g = pendulum_grid(l);
    ASSERT_EQ(g.omegas.size(), 9u);
    ASSERT_EQ(g.thetas.size(), 13u);
    ASSERT_EQ(g.values.size(), 9u * 13u);
    EXPECT_NEAR(g.thetas[6], 0.0, 1e-12);
    EXPECT_NEAR(g.omegas[4], 0.0, 1e-12);
    for (const auto& [row, col] : cells) {
      EXPECT_NEAR(g.omegas[static_cast<std::size_t>(row)], omega(row), 1e-12);
      EXPECT_NEAR(g.thetas[static_cast<std::size_t>(col)], theta(col), 1e-12);
      const double obs[3] = {std::cos(theta(col)), std::sin(theta(col)), omega(row)};
      const auto [torque, value] = i == 0   ? torque_and_value<deep::Ddpg>(l, obs)
                                   : i == 1 ? torque_and_value<deep::Td3>(l, obs)
                                            : torque_and_value<deep::Sac>(l, obs);
      const std::size_t k = static_cast<std::size_t>(row * 13 + col);
      EXPECT_NEAR(g.torques[k], torque, 1e-12) << l.run.name;
      EXPECT_NEAR(g.values[k], value, 1e-12) << l.run.name;
      // Pendulum's motor gives at most 2 N m either way.
      EXPECT_LE(std::abs(g.torques[k]), 2.0);
    }
  }
}

TEST(LessonActorCriticComparison, StepsToMinus200AreTheFirstCheckpointReachingIt) {
  // A synthetic curve: the test means after each epoch of 1,000 steps.
  cli::PolicyRun synthetic{
      .name = "synthetic", .task = "Pendulum-v1", .on_policy = true, .result = {}};
  const double means[] = {-1200.0, -600.0, -201.0, -150.0, -400.0, -120.0};
  for (int e = 0; e < 6; ++e) {
    deep::EpochRecord r;
    r.epoch = e + 1;
    r.steps = 1000LL * (e + 1);
    r.test.mean_return = means[e];
    synthetic.result.epochs.push_back(r);
  }
  const PendulumComparison c = pendulum_comparison(all_three(), synthetic);
  ASSERT_EQ(c.runs.size(), 4u);
  EXPECT_EQ(c.runs.back().name, "synthetic");
  EXPECT_EQ(c.steps_to_200.back(), 4000);  // −201 is below the bar, −150 the first above it
  // The tiny runs, recomputed from their test curves.
  for (std::size_t i = 0; i < 3; ++i) {
    long long first = -1;
    for (const deep::EpochRecord& e : c.runs[i].result.epochs)
      if (first < 0 && e.test.mean_return >= -200.0) first = e.steps;
    EXPECT_EQ(c.steps_to_200[i], first) << c.runs[i].name;
    ASSERT_EQ(c.runs[i].result.epochs.size(), 2u);
    EXPECT_EQ(c.runs[i].result.epochs.back().steps, 400);
    EXPECT_FALSE(c.runs[i].on_policy);
  }
  EXPECT_EQ(pendulum_comparison(all_three(), std::nullopt).runs.size(), 3u);
}

TEST(LessonActorCriticRuns, TheSameSeedGivesTheSameRuns) {
  const auto a = off_policy_runs(tiny({"td3"}, 5, 2));
  const auto b = off_policy_runs(tiny({"td3"}, 5, 2));
  ASSERT_EQ(a.size(), 2u);
  ASSERT_EQ(b.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const deep::TrainerResult& x = a[k][0].run.result;
    const deep::TrainerResult& y = b[k][0].run.result;
    EXPECT_EQ(x.episode_returns, y.episode_returns);
    ASSERT_EQ(x.epochs.size(), y.epochs.size());
    for (std::size_t e = 0; e < x.epochs.size(); ++e)
      EXPECT_EQ(x.epochs[e].test.returns, y.epochs[e].test.returns);
  }
  // Seed number 2 trains from another seed.
  EXPECT_NE(a[0][0].run.result.episode_returns, a[1][0].run.result.episode_returns);
}

TEST(LessonActorCriticRuns, AnUnknownLearnerIsNamed) {
  try {
    off_policy_runs(tiny({"sac", "ppo"}, 1));
    FAIL();
  } catch (const InvalidOption& e) {
    EXPECT_NE(std::string(e.what()).find("ppo"), std::string::npos);
  }
}

TEST(LessonActorCriticPpo, OnPolicyOnTheSameTaskAndSeed) {
  // 512 steps in rollouts of 4 × 64, tested every 256 steps: a few milliseconds of updates.
  const PpoPendulumSettings settings{
      .steps = 512, .eval_every = 256, .eval_episodes = 2, .rollout = 64, .seed = 3};
  const cli::PolicyRun a = ppo_pendulum(settings);
  const cli::PolicyRun b = ppo_pendulum(settings);
  EXPECT_TRUE(a.on_policy);
  ASSERT_EQ(a.result.epochs.size(), 2u);
  EXPECT_EQ(a.result.epochs.back().steps, 512);
  EXPECT_EQ(a.result.epochs.back().test.returns, b.result.epochs.back().test.returns);
  EXPECT_EQ(a.result.episode_returns, b.result.episode_returns);
  // A test episode is 200 steps of −(θ² + 0.1 θ̇² + 0.001 u²) with |θ| ≤ π, |θ̇| ≤ 8, |u| ≤ 2:
  // its return lies in [−200 (π² + 6.4 + 0.004), 0].
  const double worst = -200.0 * (std::numbers::pi * std::numbers::pi + 6.4 + 0.004);
  for (const double g : a.result.epochs.back().test.returns) {
    EXPECT_LE(g, 0.0);
    EXPECT_GE(g, worst);
  }
}

}  // namespace
}  // namespace rl::lessons
