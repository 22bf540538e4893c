// lesson-mpc's sections against what they claim: the true-model episodes are those of a planner
// run here by hand from the stated start states; the CEM table is the planner's own record at
// that state; the model-based score is the mean of the last five planned episodes (recomputed
// from the iterations), and the steps to -300 its first crossing; SAC's numbers are its trainer's.
#include "lessons/lesson_mpc.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "deep/pendulum_model.hpp"
#include "deep/random_shooting.hpp"

namespace rl::lessons {
namespace {

TEST(LessonMpcTrueModel, EpisodesAreThePlannersOwnFromTheStatedStarts) {
  const TrueModelSettings s{.planner = "cem",
                            .horizon = 5,
                            .population = 10,
                            .iterations = 2,
                            .episodes = 2,
                            .episode_steps = 20,
                            .seed = 3};
  const TrueModelEpisodes r = true_model_episodes(s);
  ASSERT_EQ(r.returns.size(), 2u);
  EXPECT_EQ(r.control_steps, 40);
  // By hand: one CemPlanner and one stream for the planner, start e from make_rng(seed, 100 + e).
  deep::PendulumModel model;
  deep::CemPlanner cem({.horizon = 5, .population = 10, .iterations = 2}, model.action_box());
  Rng rng = make_rng(3, 10);
  std::vector<double> returns;
  for (int e = 0; e < 2; ++e) {
    deep::Pendulum env({.time_limit = 20});
    Rng start = make_rng(3, 100 + static_cast<std::uint64_t>(e));
    env.reset(start);
    EXPECT_EQ(env.state(), r.starts[static_cast<std::size_t>(e)]);
    cem.reset();
    double total = 0.0;
    for (int t = 0; t < 20; ++t)
      total +=
          env.step_torque(cem.act(model, Eigen::Vector2d(env.state()[0], env.state()[1]), rng)[0])
              .reward;
    returns.push_back(total);
  }
  EXPECT_EQ(r.returns, returns);
  EXPECT_DOUBLE_EQ(r.mean, (returns[0] + returns[1]) / 2.0);
  EXPECT_DOUBLE_EQ(r.stddev, std::abs(returns[0] - returns[1]) / 2.0);
  EXPECT_EQ(r.min, std::min(returns[0], returns[1]));
  // Random shooting sees the same start states.
  TrueModelSettings rs = s;
  rs.planner = "random";
  const TrueModelEpisodes random = true_model_episodes(rs);
  EXPECT_EQ(random.starts, r.starts);
  EXPECT_NE(random.returns, r.returns);
  rs.planner = "no-such-planner";
  EXPECT_THROW(true_model_episodes(rs), InvalidOption);
}

TEST(LessonMpcShrinking, IsThePlannersRecordAndTheSpreadShrinks) {
  const deep::CemOptions o{.horizon = 10, .population = 50, .iterations = 6};
  const CemShrinking c = cem_shrinking(o, {2.0, 1.5}, 4);
  ASSERT_EQ(c.first_std.size(), 6u);
  deep::PendulumModel model;
  deep::CemPlanner cem(o, model.action_box());
  Rng rng = make_rng(4, 10);
  const deep::CemPlan& plan = cem.plan(model, Eigen::Vector2d(2.0, 1.5), rng);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(c.first_mean[i], plan.iterations[i].elite_first_mean(0));
    EXPECT_EQ(c.first_std[i], plan.iterations[i].elite_first_std(0));
    EXPECT_EQ(c.elite_return[i], plan.iterations[i].elite_mean_return);
  }
  EXPECT_EQ(c.action, plan.action(0));
  EXPECT_LT(c.first_std.back(), 0.5 * c.first_std.front());
}

TEST(LessonMpcModelBased, TheScoreIsTheMeanOfTheLastFivePlannedEpisodes) {
  ModelBasedSettings s{.budget = 1000, .options = {}, .seed = 5, .seed_number = 1};
  s.options.ensemble = {.members = 2, .hidden = {16}};
  s.options.cem = {.horizon = 4, .population = 12, .iterations = 2};
  s.options.random_steps = 200;
  s.options.first_gradient_steps = 50;
  s.options.gradient_steps = 20;
  s.options.error_horizon = 4;
  const ModelBasedRun r = model_based_run(s);
  ASSERT_EQ(r.iterations.size(), 5u);  // the random episode, then four planned ones
  ASSERT_EQ(r.returns.size(), 5u);
  EXPECT_EQ(r.ends, (std::vector<long long>{200, 400, 600, 800, 1000}));
  ASSERT_EQ(r.score.size(), 4u);
  std::vector<double> planned;
  for (std::size_t i = 1; i < r.iterations.size(); ++i)
    planned.push_back(r.iterations[i].episode_returns.at(0));
  for (std::size_t i = 0; i < planned.size(); ++i) {
    const double mean = std::accumulate(planned.begin(), planned.begin() + i + 1, 0.0) / (i + 1);
    EXPECT_DOUBLE_EQ(r.score[i], mean);  // fewer than five so far: all of them
    EXPECT_EQ(r.score_at[i], r.ends[i + 1]);
  }
  long long first = -1;
  for (std::size_t i = 0; i < r.score.size() && first < 0; ++i)
    if (r.score[i] >= kModelBasedThreshold) first = r.score_at[i];
  EXPECT_EQ(r.steps_to_threshold, first);
  EXPECT_EQ(r.final_score, r.score.back());
  EXPECT_EQ(model_based_run(s).returns, r.returns);  // a seed gives one run
}

TEST(LessonMpcSac, NumbersAreTheTrainersOwn) {
  const SacRun r = sac_run({.budget = 400, .eval_every = 200, .eval_episodes = 2, .warmup = 200});
  ASSERT_EQ(r.run.result.epochs.size(), 2u);
  EXPECT_EQ(r.final_score, r.run.result.epochs.back().test.mean_return);
  EXPECT_EQ(r.steps_to_threshold, r.run.result.first_step_reaching(kModelBasedThreshold));
}

}  // namespace
}  // namespace rl::lessons
