// lesson-dqn's sections against what they claim: the overestimation of DQN against Double DQN
// (van Hasselt, Guez & Silver 2016), the greedy returns recomputed by rolling the policy out here,
// the checkpoint schedule and the stop rule, the linear ε schedule by hand, and --save / --load.
#include "lessons/lesson_dqn.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/rng.hpp"
#include "deep/cartpole.hpp"

namespace rl::lessons {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A tiny run: 600 steps (about 0.1 s), learning from step 100, the ε schedule spread over the
// first 10% of 4,000 steps so that ε is still falling at the first checkpoint.
CartPoleDqnSettings tiny(std::uint64_t seed, bool dueling = false) {
  deep::DqnOptions agent;
  agent.total_steps = 4000;
  agent.learning_starts = 100;
  agent.dueling = dueling;
  return {.name = {},
          .agent = agent,
          .steps = 600,
          .eval_every = 200,
          .eval_episodes = 3,
          .stop_at = kInf,
          .seed = seed};
}

// Greedy episodes rolled out here, without the toolkit's evaluate_greedy: the mean of
// max_a Q(s0, a) and the mean discounted return Σ_t γ^t r_{t+1} from the same start states.
struct MonteCarlo {
  double start_q = 0.0;
  double discounted_return = 0.0;
  std::vector<double> returns;
};

MonteCarlo roll_out(const deep::Dqn& agent, int episodes, Rng& rng) {
  deep::CartPole env;
  MonteCarlo mc;
  const double gamma = agent.options().gamma;
  for (int k = 0; k < episodes; ++k) {
    std::span<const double> obs = env.reset(rng);
    const Eigen::VectorXd& q0 = agent.q_values(obs);
    mc.start_q += std::max(q0(0), q0(1));
    double total = 0.0;
    double discount = 1.0;
    for (;;) {
      const Eigen::VectorXd& q = agent.q_values(obs);
      const deep::ControlStep s = env.step(q(1) > q(0) ? 1 : 0, rng);
      total += s.reward;
      mc.discounted_return += discount * s.reward;
      discount *= gamma;
      if (s.terminated || s.truncated) break;
      obs = s.observation;
    }
    mc.returns.push_back(total);
  }
  mc.start_q /= episodes;
  mc.discounted_return /= episodes;
  return mc;
}

// ---- overestimation (van Hasselt et al. 2016, Fig. 3) -----------------------------------------

const std::vector<OverestimationLearner>& overestimation() {
  // γ = 0.9 (a horizon of 10 steps) so that Q has time to catch up with the returns in 3,000
  // steps: both learners, with their 6 checkpoints of 5 episodes, take about 1 s.
  static const std::vector<OverestimationLearner> learners = [] {
    deep::DqnOptions agent;
    agent.gamma = 0.9;
    agent.total_steps = 3000;
    agent.learning_starts = 200;
    agent.target_update_interval = 100;
    return overestimation_figure(
        {.agent = agent, .steps = 3000, .eval_every = 500, .eval_episodes = 5, .seed = 1});
  }();
  return learners;
}

TEST(LessonDqnOverestimation, DoubleDqnOverestimatesLessThanDqn) {
  const std::vector<OverestimationLearner>& l = overestimation();
  ASSERT_EQ(l.size(), 2u);
  EXPECT_EQ(l[0].run.name, "DQN");
  EXPECT_EQ(l[1].run.name, "Double DQN");
  // The checkpoints of the last two thirds: steps 1000, 1500, ..., 3000.
  EXPECT_EQ(l[0].checkpoints, 5);
  EXPECT_EQ(l[1].checkpoints, 5);
  // max over noisy estimates is biased upwards, and DQN's target takes it over the values it
  // learns; Double DQN's evaluates the online network's choice with the target network. So the
  // estimate of the start state minus the return actually obtained is lower for Double DQN. With
  // these settings the gap was 0.6 to 0.9 for each of the seeds 1 to 5 (on a scale where the
  // return is at most 10), so 0.3 is a margin no seed came near.
  const double dqn = l[0].mean_start_q - l[0].mean_return;
  const double dbl = l[1].mean_start_q - l[1].mean_return;
  EXPECT_GT(dqn - dbl, 0.3);
}

TEST(LessonDqnOverestimation, TheReturnsObtainedAreTheGreedyPolicysMonteCarloReturns) {
  // The last checkpoint is at step 3000, after the last update: the trained agent rolled out here
  // from the same start states (checkpoint k draws from make_rng(derive_seed(seed, 1000), k)).
  for (const OverestimationLearner& l : overestimation()) {
    const deep::DqnEvaluation& last = l.run.result.evaluations.back();
    ASSERT_EQ(last.step, 3000);
    Rng rng = make_rng(derive_seed(1, 1000), 5);
    const MonteCarlo mc = roll_out(*l.run.agent, 5, rng);
    EXPECT_NEAR(last.mean_discounted_return, mc.discounted_return, 1e-9) << l.run.name;
    EXPECT_NEAR(last.mean_start_q, mc.start_q, 1e-9) << l.run.name;
    EXPECT_EQ(last.returns, mc.returns) << l.run.name;
    // Σ_t 0.9^t over at most 500 rewards of 1 is below 1 / (1 − 0.9) = 10.
    EXPECT_LE(mc.discounted_return, 10.0);
    // The checkpoints' means over the last two thirds, recomputed.
    double q = 0.0, g = 0.0;
    for (const deep::DqnEvaluation& e : l.run.result.evaluations) {
      if (e.step < 1000) continue;
      q += e.mean_start_q;
      g += e.mean_discounted_return;
    }
    EXPECT_NEAR(l.mean_start_q, q / 5, 1e-12);
    EXPECT_NEAR(l.mean_return, g / 5, 1e-12);
  }
}

// ---- training with greedy checkpoints ---------------------------------------------------------

TEST(LessonDqnTraining, ACheckpointEveryNStepsWithTheLinearEpsilon) {
  const CartPoleDqnRun run = cartpole_dqn(tiny(1));
  ASSERT_EQ(run.result.evaluations.size(), 3u);
  EXPECT_EQ(run.result.steps, 600);
  EXPECT_EQ(run.name, "DQN");
  // ε falls from 1 to 0.05 over the first 10% of 4,000 steps: at step 200 it is halfway,
  // 1 − 0.95 · 200/400 = 0.525, and from step 400 on it stays at 0.05.
  const double epsilon[] = {0.525, 0.05, 0.05};
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(run.result.evaluations[k].step, 200 * static_cast<long long>(k + 1));
    EXPECT_NEAR(run.epsilons[k], epsilon[k], 1e-12);
    EXPECT_EQ(run.result.evaluations[k].returns.size(), 3u);
  }
  // The training episodes end at increasing steps, none after the last.
  EXPECT_TRUE(std::is_sorted(run.result.episode_ends.begin(), run.result.episode_ends.end()));
  EXPECT_LE(run.result.episode_ends.back(), 600);
  EXPECT_EQ(run.result.episode_returns.size(), run.result.episode_ends.size());
  // A tiny run does not solve CartPole.
  EXPECT_EQ(run.first_solved, -1);
}

TEST(LessonDqnTraining, StopsAtTheFirstCheckpointReachingTheBar) {
  // Without a bar the run's checkpoints; then the bar set to the best of them, so that training
  // must stop at the first checkpoint reaching it, with the same checkpoints up to there.
  const CartPoleDqnRun all = cartpole_dqn(tiny(2));
  double bar = 0.0;
  for (const deep::DqnEvaluation& e : all.result.evaluations) bar = std::max(bar, e.mean_return);
  std::size_t first = 0;
  while (all.result.evaluations[first].mean_return < bar) ++first;
  CartPoleDqnSettings stopping = tiny(2);
  stopping.stop_at = bar;
  const CartPoleDqnRun stopped = cartpole_dqn(stopping);
  ASSERT_EQ(stopped.result.evaluations.size(), first + 1);
  EXPECT_EQ(stopped.result.steps, all.result.evaluations[first].step);
  for (std::size_t k = 0; k <= first; ++k)
    EXPECT_EQ(stopped.result.evaluations[k].returns, all.result.evaluations[k].returns);
}

TEST(LessonDqnTraining, TheSameSeedGivesTheSameRun) {
  const CartPoleDqnRun a = cartpole_dqn(tiny(3));
  const CartPoleDqnRun b = cartpole_dqn(tiny(3));
  const CartPoleDqnRun c = cartpole_dqn(tiny(4));
  EXPECT_EQ(a.result.episode_returns, b.result.episode_returns);
  EXPECT_EQ(a.result.episode_ends, b.result.episode_ends);
  EXPECT_EQ(a.epsilons, b.epsilons);
  ASSERT_EQ(a.result.evaluations.size(), b.result.evaluations.size());
  for (std::size_t k = 0; k < a.result.evaluations.size(); ++k) {
    EXPECT_EQ(a.result.evaluations[k].returns, b.result.evaluations[k].returns);
    EXPECT_EQ(a.result.evaluations[k].mean_start_q, b.result.evaluations[k].mean_start_q);
  }
  EXPECT_EQ(a.agent->online().parameters(), b.agent->online().parameters());
  EXPECT_NE(a.result.episode_returns, c.result.episode_returns);  // the seed matters
}

// ---- --save / --load ---------------------------------------------------------------------------

TEST(LessonDqnSaveLoad, TheLoadedNetworkActsAndValuesAsTheSavedOne) {
  for (const bool dueling : {false, true}) {
    const CartPoleDqnRun run = cartpole_dqn(tiny(5, dueling));
    const std::string path =
        (std::filesystem::path(testing::TempDir()) / (dueling ? "dueling.net" : "dqn.net"))
            .string();
    run.agent->save(path);
    // From the default options: the file alone gives the architecture.
    const deep::DqnOptions options = with_saved_network({}, path);
    EXPECT_EQ(options.dueling, dueling);
    EXPECT_EQ(options.layer_sizes, (std::vector<int>{4, 64, 64, 2}));
    Rng rng = make_rng(99, 0);
    deep::Dqn loaded(options, rng);
    loaded.load(path);
    deep::CartPole env;
    Rng starts = make_rng(7, 0);
    for (int k = 0; k < 20; ++k) {
      const std::span<const double> obs = env.reset(starts);
      const Eigen::VectorXd saved_q = run.agent->q_values(obs);
      const Eigen::VectorXd loaded_q = loaded.q_values(obs);
      EXPECT_EQ(saved_q, loaded_q);
      EXPECT_EQ(run.agent->greedy(obs), loaded.greedy(obs));
    }
    std::filesystem::remove(path);
  }
}

// ---- the final evaluation and --render -------------------------------------------------------

TEST(LessonDqnEvaluation, TheFinalEvaluationIsTheGreedyPolicyRolledOut) {
  const CartPoleDqnRun run = cartpole_dqn(tiny(6));
  const CartPoleEvaluation e = cartpole_final_evaluation(*run.agent, 5, 6);
  Rng rng = make_rng(6, 2000);
  const MonteCarlo mc = roll_out(*run.agent, 5, rng);
  EXPECT_EQ(e.evaluation.returns, mc.returns);
  const auto full =
      std::count_if(mc.returns.begin(), mc.returns.end(), [](double g) { return g >= 500.0; });
  EXPECT_EQ(e.full_episodes, full);
}

TEST(LessonDqnRender, TheFramesFollowTheGreedyPolicyUntilThePoleFalls) {
  const CartPoleDqnRun run = cartpole_dqn(tiny(7));
  const CartPoleGreedySteps g = cartpole_greedy_steps(*run.agent, 500, 7, true);
  // After 600 steps of training the pole falls long before the time limit: one frame per state
  // before the end, each with the greedy action of its Q values (the first of equal ones).
  ASSERT_TRUE(g.ended);
  EXPECT_TRUE(g.terminated);
  ASSERT_EQ(static_cast<int>(g.frames.size()), g.length);
  // Replayed here from the same start, the actions end the episode at the same step.
  deep::CartPole env;
  Rng rng = make_rng(7, 3000);
  env.reset(rng);
  for (std::size_t t = 0; t < g.frames.size(); ++t) {
    const CartPoleFrame& f = g.frames[t];
    EXPECT_EQ(f.action, f.q_right > f.q_left ? 1 : 0);
    EXPECT_EQ(f.action_name, f.action == 1 ? "right" : "left");
    EXPECT_FALSE(f.picture.empty());
    const deep::ControlStep s = env.step(f.action, rng);
    EXPECT_EQ(s.terminated, t + 1 == g.frames.size());
  }
}

// ---- --compare ---------------------------------------------------------------------------------

TEST(LessonDqnCompare, EachVariantAtEqualSteps) {
  const std::vector<DqnVariant> variants = dqn_variants(tiny(8).agent);
  ASSERT_EQ(variants.size(), 4u);
  EXPECT_EQ(variants[0].name, "DQN");
  EXPECT_TRUE(variants[1].agent.double_dqn && !variants[1].agent.dueling);
  EXPECT_TRUE(variants[2].agent.dueling && !variants[2].agent.prioritized);
  EXPECT_TRUE(variants[3].agent.prioritized && !variants[3].agent.double_dqn);
  const std::vector<DqnComparisonRow> rows = dqn_comparison({.variants = {variants[0], variants[3]},
                                                             .steps = 400,
                                                             .eval_every = 200,
                                                             .eval_episodes = 2,
                                                             .final_episodes = 3,
                                                             .seed = 8});
  ASSERT_EQ(rows.size(), 2u);
  for (const DqnComparisonRow& r : rows) {
    ASSERT_EQ(r.run.result.evaluations.size(), 2u);
    EXPECT_EQ(r.run.result.steps, 400);
    const double a = r.run.result.evaluations[0].mean_return;
    const double b = r.run.result.evaluations[1].mean_return;
    EXPECT_EQ(r.best, std::max(a, b));
    EXPECT_EQ(r.last, b);
    Rng rng = make_rng(8, 2000);
    const MonteCarlo mc = roll_out(*r.run.agent, 3, rng);
    double mean = 0.0;
    for (const double g : mc.returns) mean += g / 3.0;
    EXPECT_NEAR(r.final_return, mean, 1e-9);
  }
  EXPECT_EQ(rows[1].run.name, "DQN + PER");
}

}  // namespace
}  // namespace rl::lessons
