// REINFORCE (Sutton & Barto §13.3–13.4): the linear softmax version's update by hand (eq. 13.8
// and, with a baseline, eq. 13.11), the book's start policy, the short-corridor learning curves
// with and without a baseline (Fig 13.2); the neural version's returns and advantages against
// deep/advantages.hpp, its policy gradient against finite differences, the PolicyLearner
// contract, options validation and determinism.
#include "deep/reinforce.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <optional>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "deep/advantages.hpp"
#include "deep/cartpole.hpp"
#include "deep/gradient_check.hpp"
#include "deep/policy_heads.hpp"
#include "deep/short_corridor.hpp"

namespace rl::deep {
namespace {

constexpr Action R = ShortCorridor::kRight;
constexpr Action L = ShortCorridor::kLeft;

// ---- linear softmax REINFORCE -------------------------------------------------------------

TEST(LinearReinforce, OneUpdateByHandEq13_8) {
  // θ0 = 0, α = 0.1, γ = 0.9; episode (S0=0, A0=right, R1=−1), (S1=1, A1=left, R2=−1):
  //   G0 = −1 + 0.9·(−1) = −1.9, G1 = −1.
  //   t=0: π = (½, ½), ∇ln π(right) = e_R − π = (½, −½); θ += 0.1·1·(−1.9)(½, −½) = (−.095, .095)
  //   t=1: π(right) = 1/(1 + e^{0.19}) = 0.45264238185691075 =: p, ∇ln π(left) = (−p, p);
  //        θ += 0.1·0.9·(−1)(−p, p) = (0.09 p, −0.09 p)
  //   θ = (−0.095 + 0.09 p, 0.095 − 0.09 p) = (−0.05426218563287803, +0.05426218563287803)
  LinearSoftmaxReinforce agent(short_corridor_features(), {.alpha = 0.1, .gamma = 0.9});
  const std::vector<LinearStep> episode = {{.state = 0, .action = R, .reward = -1.0},
                                           {.state = 1, .action = L, .reward = -1.0}};
  agent.learn(episode);
  EXPECT_NEAR(agent.theta()(0), -0.05426218563287803, 1e-15);
  EXPECT_NEAR(agent.theta()(1), 0.05426218563287803, 1e-15);
}

TEST(LinearReinforce, OneUpdateByHandWithBaselineEq13_11) {
  // As above with the baseline v̂ = w, w0 = 0, α^θ = 0.1, α^w = 0.5:
  //   t=0: δ = −1.9 − 0 = −1.9; w = 0.5·(−1.9) = −0.95; θ += 0.1·(−1.9)(½, −½) = (−.095, .095)
  //   t=1: δ = −1 − (−0.95) = −0.05; w = −0.95 + 0.5·(−0.05) = −0.975;
  //        θ += 0.1·0.9·(−0.05)(−p, p) = (0.0045 p, −0.0045 p), p = 0.45264238185691075
  //   θ = (−0.0929631092816439, 0.0929631092816439)
  LinearSoftmaxReinforce agent(short_corridor_features(),
                               {.alpha = 0.1, .baseline = true, .alpha_w = 0.5, .gamma = 0.9});
  const std::vector<LinearStep> episode = {{.state = 0, .action = R, .reward = -1.0},
                                           {.state = 1, .action = L, .reward = -1.0}};
  agent.learn(episode);
  EXPECT_NEAR(agent.w()(0), -0.975, 1e-15);
  EXPECT_NEAR(agent.theta()(0), -0.0929631092816439, 1e-15);
  EXPECT_NEAR(agent.theta()(1), 0.0929631092816439, 1e-15);
}

TEST(LinearReinforce, BookStartPolicyIsEpsilonGreedyLeft) {
  const std::vector<double> theta = short_corridor_initial_theta(0.05);
  EXPECT_NEAR(theta[0], -0.5 * std::log(19.0), 1e-15);
  EXPECT_NEAR(theta[1], 0.5 * std::log(19.0), 1e-15);
  LinearSoftmaxReinforce agent(short_corridor_features(), {.initial_theta = theta});
  for (State s = 0; s < 3; ++s) EXPECT_NEAR(agent.action_probabilities(s)(R), 0.05, 1e-15);
  // Its value is the book's starting level of Figs 13.1/13.2: v0(0.05) = −3.9/0.0475 ≈ −82.1.
  EXPECT_NEAR(short_corridor_start_value(0.05), -3.9 / 0.0475, 1e-9);
}

TEST(LinearReinforce, ProbabilityFloorAsTheReferenceCode) {
  // π(right) = 0.01 < ε = 0.05: the policy becomes (0.05, 0.95); above the floor it is unchanged.
  LinearSoftmaxReinforce floored(
      short_corridor_features(),
      {.initial_theta = short_corridor_initial_theta(0.01), .min_probability = 0.05});
  EXPECT_DOUBLE_EQ(floored.action_probabilities(0)(R), 0.05);
  EXPECT_DOUBLE_EQ(floored.action_probabilities(0)(L), 0.95);
  LinearSoftmaxReinforce free(
      short_corridor_features(),
      {.initial_theta = short_corridor_initial_theta(0.2), .min_probability = 0.05});
  EXPECT_NEAR(free.action_probabilities(2)(R), 0.2, 1e-15);
}

TEST(LinearReinforce, SamplesTheSoftmaxPolicy) {
  // θ = (½ logit 0.3, −½ logit 0.3): π(right) = 0.3. 20,000 draws; binomial standard error
  // √(0.3·0.7/20000) = 0.0032, tolerance 4 of them.
  LinearSoftmaxReinforce agent(short_corridor_features(),
                               {.initial_theta = short_corridor_initial_theta(0.3)});
  Rng rng = make_rng(3);
  int rights = 0;
  for (int k = 0; k < 20000; ++k) rights += agent.act(0, rng) == R ? 1 : 0;
  EXPECT_NEAR(rights / 20000.0, 0.3, 4 * 0.0032);
}

double mean_of(const std::vector<double>& v, size_t begin, size_t end) {
  return std::accumulate(v.begin() + static_cast<long>(begin), v.begin() + static_cast<long>(end),
                         0.0) /
         static_cast<double>(end - begin);
}

TEST(LinearReinforce, BaselineLearnsFasterOnTheCorridorFig13_2) {
  // Fig 13.2's settings, 1000 episodes, 100 runs (as the book). With a baseline (α^θ = 2⁻⁹) the
  // curve is near v0(p*) = −11.66 within a few hundred episodes; without (α = 2⁻¹³) it is still
  // far below after 200 episodes. Thresholds: a run's return has standard deviation ≲ 15 near
  // the optimum (≈ 80 at the start), so a 100-run mean over 100 episodes has a standard error
  // ≲ 0.15 near the optimum and the bands below are several times wider than the noise.
  const std::vector<LearningCurve> curves = short_corridor_figure_13_2(1000, 100, 2024);
  ASSERT_EQ(curves.size(), 2u);
  const std::vector<double>& with = curves[0].mean_return;
  const std::vector<double>& without = curves[1].mean_return;
  ASSERT_EQ(with.size(), 1000u);
  const double v_star = short_corridor_start_value(2.0 - std::sqrt(2.0));
  // Both start near v0(0.05) ≈ −82 (the first 10 episodes, averaged over runs; the baseline
  // version has already improved by then, measured ≈ −54 against ≈ −77).
  EXPECT_LT(mean_of(with, 0, 10), -40.0);
  EXPECT_LT(mean_of(without, 0, 10), -60.0);
  // After episode 900 the baseline version is within 1 of the optimum, and nearer to it.
  const double end_with = mean_of(with, 900, 1000), end_without = mean_of(without, 900, 1000);
  EXPECT_NEAR(end_with, v_star, 1.0);
  EXPECT_LT(std::abs(end_with - v_star), std::abs(end_without - v_star));
  // Episodes 100–300: the baseline version is already much better.
  EXPECT_GT(mean_of(with, 100, 300), mean_of(without, 100, 300) + 5.0);
  // No average can beat the optimum by more than the noise.
  EXPECT_LT(end_with, v_star + 0.5);
}

TEST(LinearReinforce, Fig13_1LargerStepSizesLearnFaster) {
  // 30 runs (not the book's 100, to keep the test fast): the 1000-episode means measured with
  // 100 runs are ≈ −15.5, −18.9, −25.3, gaps far wider than a 30-run mean's noise (< 0.5).
  const std::vector<LearningCurve> curves = short_corridor_figure_13_1(1000, 30, 7);
  ASSERT_EQ(curves.size(), 3u);  // α = 2⁻¹², 2⁻¹³, 2⁻¹⁴
  const double a12 = mean_of(curves[0].mean_return, 0, 1000);
  const double a13 = mean_of(curves[1].mean_return, 0, 1000);
  const double a14 = mean_of(curves[2].mean_return, 0, 1000);
  EXPECT_GT(a12, a13);
  EXPECT_GT(a13, a14);
  EXPECT_GT(mean_of(curves[0].mean_return, 900, 1000), -14.0);  // near −11.66 by the end
}

TEST(LinearReinforce, SameSeedSameCurve) {
  const LinearReinforceOptions o{.alpha = 0x1p-12,
                                 .initial_theta = short_corridor_initial_theta(0.05)};
  EXPECT_EQ(short_corridor_learning_curve(o, 50, 5, 11),
            short_corridor_learning_curve(o, 50, 5, 11));
  EXPECT_NE(short_corridor_learning_curve(o, 50, 5, 11),
            short_corridor_learning_curve(o, 50, 5, 12));
}

void expect_invalid(const std::function<void()>& f, const std::string& name) {
  try {
    f();
    ADD_FAILURE() << "no rl::InvalidOption for " << name;
  } catch (const InvalidOption& e) {
    EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
  }
}

TEST(LinearReinforce, RejectsBadOptions) {
  const auto make = [](LinearReinforceOptions o) {
    return [o] { LinearSoftmaxReinforce agent(short_corridor_features(), o); };
  };
  expect_invalid(make({.alpha = 0.0}), "alpha");
  expect_invalid(make({.alpha = std::nan("")}), "alpha");
  expect_invalid(make({.alpha_w = -1.0}), "alpha_w");
  expect_invalid(make({.gamma = 1.5}), "gamma");
  expect_invalid(make({.initial_theta = {1.0}}), "initial_theta");
  expect_invalid(make({.baseline = true, .initial_w = {1.0, 2.0}}), "initial_w");
  expect_invalid(make({.max_episode_steps = 0}), "max_episode_steps");
  expect_invalid(make({.min_probability = 0.5}), "min_probability");  // 1/A = 0.5
  expect_invalid(make({.min_probability = -0.1}), "min_probability");
  expect_invalid([] { LinearSoftmaxReinforce agent(LinearFeatures{}, {}); }, "features.policy");
  expect_invalid([] { short_corridor_learning_curve({}, 0, 1, 0); }, "episodes");
  expect_invalid([] { short_corridor_learning_curve({}, 1, 0, 0); }, "runs");
  expect_invalid([] { short_corridor_initial_theta(1.0); }, "p_right");
}

// ---- neural REINFORCE ---------------------------------------------------------------------

// The batch as the test sees it, copied before update() empties it.
struct Batch {
  Eigen::MatrixXd observations;
  std::vector<Action> actions;
  Rollout rollout;             // rewards and episode ends
  std::vector<double> values;  // the baseline's V(s_t) before the update (zeros without)
};

Batch copy_batch(Reinforce& learner) {
  Batch b;
  const int n = learner.batch_steps();
  b.observations = learner.batch_observations().leftCols(n);
  b.actions.assign(learner.batch_actions().begin(), learner.batch_actions().begin() + n);
  b.rollout.rewards.assign(learner.batch_rewards().data(), learner.batch_rewards().data() + n);
  b.rollout.terminated.assign(static_cast<size_t>(n), false);
  b.rollout.truncated.assign(static_cast<size_t>(n), false);
  b.rollout.next_values.assign(static_cast<size_t>(n), 0.0);
  b.values.assign(static_cast<size_t>(n), 0.0);
  Mlp* value = learner.value();
  for (int t = 0; t < n && value != nullptr; ++t) {
    b.values[static_cast<size_t>(t)] = value->predict(b.observations.col(t))(0);
  }
  for (int e = 0; e < learner.batch_episodes(); ++e) {
    const auto last = static_cast<size_t>(learner.episode_starts()[static_cast<size_t>(e) + 1] - 1);
    const bool terminated = learner.episode_terminated()[static_cast<size_t>(e)];
    b.rollout.terminated[last] = terminated;
    b.rollout.truncated[last] = !terminated;
    if (!terminated && value != nullptr) {
      b.rollout.next_values[last] = value->predict(learner.final_observations().col(e))(0);
    }
  }
  b.rollout.values = b.values;
  b.rollout.last_value = b.rollout.next_values.back();
  return b;
}

// L(θ) = −(1/N) Σ_t A_t log π(a_t|s_t) and its gradient, from the policy heads.
OutputLoss reinforce_loss(const std::vector<Action>& actions, const std::vector<double>& a) {
  return [actions, a](const Eigen::MatrixXd& logits, Eigen::MatrixXd& gradient) {
    const Eigen::VectorXd log_pi = categorical_log_prob(logits, actions);
    gradient = categorical_log_prob_gradient(logits, actions);
    const double n = static_cast<double>(actions.size());
    double loss = 0.0;
    for (Eigen::Index j = 0; j < logits.cols(); ++j) {
      const double w = a[static_cast<size_t>(j)] / n;
      loss -= w * log_pi(j);
      gradient.col(j) *= -w;
    }
    return loss;
  };
}

void check_policy_gradient(const ReinforceOptions& options, std::uint64_t seed) {
  Rng rng = make_rng(seed);
  Reinforce learner(options, rng);
  for (int e = 0; e < options.episodes_per_update; ++e) learner.run_episode(rng);
  const int n = learner.batch_steps();
  ASSERT_GT(n, Reinforce::kBlockColumns) << "the batch should span several blocks";
  const Batch batch = copy_batch(learner);
  Mlp before = learner.policy();

  // The advantages from deep/advantages.hpp: reward-to-go (bootstrapped from V(s_T) after a
  // time limit when there is a baseline), minus the baseline, normalised.
  std::vector<double> a = reward_to_go(batch.rollout, options.gamma);
  std::vector<double> returns = a;
  if (options.baseline) a = subtract_baseline(a, batch.values);
  normalize_advantages(a);

  const ReinforceUpdate u = learner.update();
  ASSERT_EQ(u.steps, n);
  for (int t = 0; t < n; ++t) {
    EXPECT_NEAR(learner.returns()(t), returns[static_cast<size_t>(t)], 1e-9) << t;
    EXPECT_NEAR(learner.advantages()(t), a[static_cast<size_t>(t)], 1e-9) << t;
  }

  // The loss's analytic gradient against finite differences, on a copy of the policy …
  const OutputLoss loss = reinforce_loss(batch.actions, a);
  const GradientCheckResult check = check_gradients(before, batch.observations, loss);
  EXPECT_LT(check.max_parameter_error, 1e-6);
  // … and the learner's gradient (summed over blocks, padding columns of weight 0) against it.
  Eigen::MatrixXd g;
  const double expected_loss = loss(before.forward(batch.observations), g);
  before.backward(g);
  EXPECT_NEAR(u.policy_loss, expected_loss, 1e-12);
  EXPECT_LT((learner.policy_gradient() - before.gradients()).norm(),
            1e-10 * before.gradients().norm());
  if (options.baseline) {
    double mse = 0.0;
    for (int t = 0; t < n; ++t) {
      const double e = batch.values[static_cast<size_t>(t)] - returns[static_cast<size_t>(t)];
      mse += e * e / n;
    }
    EXPECT_NEAR(u.value_loss, mse, 1e-9 * mse);
  } else {
    EXPECT_TRUE(std::isnan(u.value_loss));
  }
}

TEST(Reinforce, PolicyGradientMatchesFiniteDifferencesCartPole) {
  // Four episodes of a random-ish initial policy on CartPole (all terminated, ~20 steps each).
  check_policy_gradient(
      {.hidden = {3}, .baseline = false, .episodes_per_update = 4, .max_grad_norm = 0.0}, 1);
}

TEST(Reinforce, PolicyGradientWithBaselineAndTimeLimitMountainCar) {
  // MountainCar-v0 with an untrained policy is always cut at 200 steps: every episode's
  // reward-to-go bootstraps from the baseline's value of the state where it was cut.
  check_policy_gradient({.environment = "MountainCar-v0",
                         .hidden = {3},
                         .value_hidden = {4},
                         .baseline = true,
                         .episodes_per_update = 2,
                         .max_grad_norm = 0.0},
                        2);
}

TEST(Reinforce, EpisodeReturnAndDiscountWeightingOptions) {
  // Without normalisation or baseline the weights are exactly: the whole-episode return G_0 of
  // each episode (episode_returns), or γ^t G_t with t counted from each episode's start.
  for (const bool whole_episode : {true, false}) {
    Rng rng = make_rng(4);
    const ReinforceOptions o{.baseline = false,
                             .episodes_per_update = 3,
                             .gamma = 0.9,
                             .weight = whole_episode ? PolicyGradientWeight::episode_return
                                                     : PolicyGradientWeight::reward_to_go,
                             .discount_weighting = !whole_episode,
                             .normalize_advantages = false};
    Reinforce learner(o, rng);
    for (int e = 0; e < 3; ++e) learner.run_episode(rng);
    const Batch batch = copy_batch(learner);
    const std::vector<int> starts = learner.episode_starts();
    std::vector<double> expected =
        whole_episode ? episode_returns(batch.rollout, 0.9) : reward_to_go(batch.rollout, 0.9);
    if (!whole_episode) {
      for (int e = 0; e < 3; ++e) {
        for (int t = starts[static_cast<size_t>(e)]; t < starts[static_cast<size_t>(e) + 1]; ++t) {
          expected[static_cast<size_t>(t)] *= std::pow(0.9, t - starts[static_cast<size_t>(e)]);
        }
      }
    }
    const ReinforceUpdate u = learner.update();
    for (int t = 0; t < u.steps; ++t) {
      EXPECT_NEAR(learner.advantages()(t), expected[static_cast<size_t>(t)], 1e-12) << t;
    }
  }
}

TEST(Reinforce, TrainFinishesTheEpisodeInProgress) {
  Rng rng = make_rng(5);
  Reinforce learner({.episodes_per_update = 2}, rng);
  const TrainingChunk first = learner.train(1, rng);  // one whole episode
  ASSERT_EQ(first.episode_returns.size(), 1u);
  EXPECT_EQ(first.steps, static_cast<long long>(first.episode_returns[0]));  // CartPole: +1 a step
  EXPECT_EQ(first.episode_ends[0], learner.steps_done());
  EXPECT_EQ(first.stats.updates, 0);  // the batch of 2 is not full yet: it carries over
  EXPECT_EQ(learner.batch_episodes(), 1);
  const TrainingChunk second = learner.train(1, rng);
  EXPECT_EQ(second.stats.updates, 1);
  EXPECT_EQ(learner.batch_episodes(), 0);
  EXPECT_FALSE(std::isnan(second.stats.policy_loss));
  EXPECT_FALSE(std::isnan(second.stats.value_loss));
  EXPECT_GT(second.stats.entropy, 0.0);
  EXPECT_LE(second.stats.entropy, std::log(2.0) + 1e-12);
  EXPECT_EQ(learner.name(), "REINFORCE+baseline");
  EXPECT_FALSE(learner.continuous_actions());
  EXPECT_THROW(learner.update(), std::logic_error);  // empty batch
}

TEST(Reinforce, TestActionIsTheMostProbableAction) {
  Rng rng = make_rng(6);
  Reinforce learner({.hidden = {4}, .baseline = false}, rng);
  Mlp& net = learner.policy();
  net.weights(1).setZero();
  const std::vector<double> obs = {0.01, 0.0, -0.02, 0.0};
  std::vector<double> unused(1);
  net.biases(1) << 0.0, 1.0;
  EXPECT_EQ(learner.test_action(obs, unused), 1);
  net.biases(1) << 2.0, 1.0;
  EXPECT_EQ(learner.test_action(obs, unused), 0);
}

TEST(Reinforce, SameSeedSameRun) {
  auto run = [](std::uint64_t seed) {
    Rng rng = make_rng(seed);
    Reinforce learner({.hidden = {16}, .value_hidden = {16}}, rng);
    TrainingChunk c = learner.train(3000, rng);
    return std::make_pair(c.episode_returns, learner.policy().parameters());
  };
  const auto a = run(9), b = run(9), c = run(10);
  EXPECT_EQ(a.first, b.first);
  EXPECT_EQ(a.second, b.second);
  EXPECT_NE(a.first, c.first);
}

TEST(Reinforce, ShortRunOnCartPoleLearns) {
  // The default options (with a baseline), 100 training episodes of seed 0, then 100 greedy test
  // episodes. A uniformly random policy lasts ~22 steps; the greedy policy after these 100
  // updates measured 500 on every test episode of this seed. The bound 300 leaves room for
  // small numerical changes while still failing for a learner that does not learn.
  Rng rng = make_rng(0);
  Reinforce learner({}, rng);
  std::vector<double> returns;
  for (int e = 0; e < 100; ++e) {
    returns.push_back(learner.run_episode(rng));
    learner.update();
  }
  EXPECT_LT(mean_of(returns, 0, 20), 60.0);  // it starts near random
  CartPole test_env;
  Rng test_rng = make_rng(1000, 4);
  const PolicyEvaluation eval = evaluate_policy(learner, test_env, 100, test_rng);
  EXPECT_GT(eval.mean_return, 300.0);
}

TEST(Reinforce, RejectsBadOptions) {
  const auto make = [](ReinforceOptions o) {
    return [o] {
      Rng rng = make_rng(0);
      Reinforce learner(o, rng);
    };
  };
  expect_invalid(make({.environment = "Nope-v0"}), "environment");
  expect_invalid(make({.hidden = {64, 0}}), "hidden");
  expect_invalid(make({.value_hidden = {-1}}), "value_hidden");
  expect_invalid(make({.learning_rate = 0.0}), "learning_rate");
  expect_invalid(make({.learning_rate = INFINITY}), "learning_rate");
  expect_invalid(make({.value_learning_rate = -1.0}), "value_learning_rate");
  expect_invalid(make({.value_updates = 0}), "value_updates");
  expect_invalid(make({.episodes_per_update = 0}), "episodes_per_update");
  expect_invalid(make({.gamma = -0.1}), "gamma");
  expect_invalid(make({.gamma = std::nan("")}), "gamma");
  expect_invalid(make({.max_grad_norm = -1.0}), "max_grad_norm");
  expect_invalid(make({.adam_epsilon = 0.0}), "adam_epsilon");
}

}  // namespace
}  // namespace rl::deep
