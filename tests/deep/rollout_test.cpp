// RolloutCollector: the storage layout (entry t·K + k), episode ends (termination, truncation by
// the time limit with the final state's value, resets), GAE over an episode end and a truncation
// against a hand computation, carry-over between collect() calls and rollouts, consistency of the
// stored log-probs with StochasticPolicy::evaluate, clip_joint_gradient_norm by hand, and
// validation.
#include "deep/rollout.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/rng.hpp"

namespace rl::deep {
namespace {

// A scripted environment: the observation is the step count c within the episode (0 at reset),
// the reward of a step from c is 1 + c, and the episode terminates when c reaches terminate_at
// (if > 0) or is truncated at time_limit. Actions are ignored.
class Counter final : public ControlEnvironment {
 public:
  Counter(int terminate_at, int time_limit) : terminate_at_(terminate_at), limit_(time_limit) {}
  std::span<const double> reset(Rng&) override {
    count_ = 0;
    obs_ = 0.0;
    over_ = false;
    return observation();
  }
  ControlStep step(int, Rng&) override {
    const double reward = 1.0 + count_;
    ++count_;
    obs_ = count_;
    ControlStep s{.observation = observation(), .reward = reward};
    s.terminated = terminate_at_ > 0 && count_ == terminate_at_;
    s.truncated = count_ == limit_;
    over_ = s.terminated || s.truncated;
    return s;
  }
  std::span<const double> observation() const override { return {&obs_, 1}; }
  int observation_size() const override { return 1; }
  double observation_low(int) const override { return 0.0; }
  double observation_high(int) const override { return 1e9; }
  int num_actions() const override { return 2; }
  int time_limit() const override { return limit_; }
  int elapsed_steps() const override { return count_; }
  bool episode_over() const override { return over_; }
  std::string name() const override { return "Counter"; }
  std::string render(bool) const override { return "counter\n"; }

 private:
  int terminate_at_, limit_;
  int count_ = 0;
  double obs_ = 0.0;
  bool over_ = true;
};

// Environment 0 terminates after 2 steps; environment 1 is truncated after 3.
EnvironmentFactory counters() {
  auto made = std::make_shared<int>(0);
  return [made]() -> std::unique_ptr<ControlEnvironment> {
    return (*made)++ == 0 ? std::make_unique<Counter>(2, 100) : std::make_unique<Counter>(0, 3);
  };
}

// V(s) = 0.5 s + 1: a single identity layer {1, 1}.
Mlp linear_value(Rng& rng) {
  Mlp v({.layer_sizes = {1, 1}, .output = Activation::identity}, rng);
  v.weights(0) << 0.5;
  v.biases(0) << 1.0;
  return v;
}

TEST(RolloutCollector, GaeAcrossATerminationAndATruncationMatchesAHandComputation) {
  Rng rng = make_rng(1);
  StochasticPolicy policy({.layer_sizes = {1, 2}}, rng);
  const Mlp value = linear_value(rng);
  RolloutCollector c(counters(), 2, 4, false);
  EXPECT_EQ(c.collect(policy, value, rng, 100), 4);
  ASSERT_TRUE(c.full());

  // Entry j = t·K + k. Observations: env 0: 0, 1, (terminal, reset) 0, 1; env 1: 0, 1, 2,
  // (truncated with final state 3, reset) 0.
  const std::vector<double> obs{0, 0, 1, 1, 0, 2, 1, 0};
  const std::vector<double> rewards{1, 1, 2, 2, 1, 3, 2, 1};
  const std::vector<bool> terminated{false, false, true, false, false, false, true, false};
  const std::vector<bool> truncated{false, false, false, false, false, true, false, false};
  for (int j = 0; j < 8; ++j) {
    EXPECT_EQ(c.batch().obs(0, j), obs[static_cast<std::size_t>(j)]) << j;
    EXPECT_EQ(c.rewards()(j), rewards[static_cast<std::size_t>(j)]) << j;
    EXPECT_EQ(c.values()(j), 0.5 * obs[static_cast<std::size_t>(j)] + 1.0) << j;
    EXPECT_EQ(c.terminated()[static_cast<std::size_t>(j)], terminated[static_cast<std::size_t>(j)]);
    EXPECT_EQ(c.truncated()[static_cast<std::size_t>(j)], truncated[static_cast<std::size_t>(j)]);
  }
  EXPECT_EQ(c.truncation_values()(5), 2.5);  // V(final state 3)
  EXPECT_EQ(c.last_values()(0), 1.0);        // env 0 was reset: V(0)
  EXPECT_EQ(c.last_values()(1), 1.5);        // env 1 is at 1: V(1)
  // Episodes: env 0 ended at synchronous steps 2 and 4 with return 1 + 2, env 1 at 3 with 6.
  EXPECT_EQ(c.finished_returns(), (std::vector<double>{3, 6, 3}));
  EXPECT_EQ(c.finished_steps(), (std::vector<long long>{2, 3, 4}));

  // GAE with γ = 0.9, λ = 0.8 (γλ = 0.72), δ_t = r_t + γ V(s′_t) − V(s_t):
  //   env 0, each episode (0 → 1 → terminal):
  //     t1: δ = 2 + 0 − 1.5 = 0.5,               A = 0.5
  //     t0: δ = 1 + 0.9·1.5 − 1 = 1.35,          A = 1.35 + 0.72·0.5 = 1.71
  //   env 1 (0 → 1 → 2 → truncated at 3, then 0 → 1 cut by the rollout's end):
  //     t2: δ = 3 + 0.9·V(3) − V(2) = 3 + 2.25 − 2 = 3.25,   A = 3.25
  //     t1: δ = 2 + 0.9·2 − 1.5 = 2.3,                        A = 2.3 + 0.72·3.25 = 4.64
  //     t0: δ = 1 + 0.9·1.5 − 1 = 1.35,                       A = 1.35 + 0.72·4.64 = 4.6908
  //     t3: δ = 1 + 0.9·V(1) − V(0) = 1.35 (bootstrap from V(s_4)),  A = 1.35
  c.compute_advantages(0.9, 0.8);
  const std::vector<double> advantages{1.71, 4.6908, 0.5, 4.64, 1.71, 3.25, 0.5, 1.35};
  for (int j = 0; j < 8; ++j) {
    const auto i = static_cast<std::size_t>(j);
    EXPECT_NEAR(c.batch().advantages(j), advantages[i], 1e-12) << j;
    EXPECT_NEAR(c.batch().returns(j), advantages[i] + 0.5 * obs[i] + 1.0, 1e-12) << j;
  }
}

TEST(RolloutCollector, StateCarriesOverBetweenCallsAndRollouts) {
  Rng rng_a = make_rng(2), rng_b = make_rng(2);
  StochasticPolicy policy_a({.layer_sizes = {1, 2}}, rng_a);
  StochasticPolicy policy_b({.layer_sizes = {1, 2}}, rng_b);
  const Mlp value_a = linear_value(rng_a), value_b = linear_value(rng_b);
  RolloutCollector one(counters(), 2, 4, false), two(counters(), 2, 4, false);
  // One call of 4 synchronous steps against calls of 1 and 3: the same rollout, same actions.
  EXPECT_EQ(one.collect(policy_a, value_a, rng_a, 4), 4);
  EXPECT_EQ(two.collect(policy_b, value_b, rng_b, 1), 1);
  EXPECT_FALSE(two.full());
  EXPECT_EQ(two.collect(policy_b, value_b, rng_b, 3), 3);
  EXPECT_EQ(one.batch().actions, two.batch().actions);
  EXPECT_EQ(one.batch().log_probs, two.batch().log_probs);
  EXPECT_EQ(one.rewards(), two.rewards());

  // The next rollout continues every episode: env 1 was at count 1, so its first observations
  // are 1, 2, (truncated) 0, 1 and its first episode returns 1 + 2 + 3 = 6 after 2 more steps.
  EXPECT_EQ(one.collect(policy_a, value_a, rng_a, 10), 4);  // stops when full
  EXPECT_EQ(one.batch().obs(0, 1), 1.0);
  EXPECT_EQ(one.batch().obs(0, 3), 2.0);
  EXPECT_EQ(one.batch().obs(0, 5), 0.0);
  EXPECT_EQ(one.finished_returns(), (std::vector<double>{3, 6, 3}));
  EXPECT_EQ(one.finished_steps(), (std::vector<long long>{6, 6, 8}));
  EXPECT_EQ(one.sync_steps_done(), 8);
}

TEST(RolloutCollector, StoredLogProbsAreThoseOfThePolicy) {
  // The sampling path (act, one observation) and the training path (evaluate, a batch) agree,
  // for discrete actions on CartPole and continuous ones on Pendulum (whose stored actions are
  // the unclipped Gaussian samples).
  for (const bool continuous : {false, true}) {
    Rng rng = make_rng(3);
    const std::string id = continuous ? "Pendulum-v1" : "CartPole-v1";
    RolloutCollector c(id, 3, 50, continuous);
    StochasticPolicy policy({.layer_sizes = {continuous ? 3 : 4, 8, continuous ? 1 : 2},
                             .continuous = continuous,
                             .initial_log_std = 0.5,
                             .output_scale = 1.0},
                            rng);
    const Mlp value({.layer_sizes = {continuous ? 3 : 4, 8, 1}}, rng);
    c.collect(policy, value, rng, 50);
    const Eigen::VectorXd lp = policy.evaluate(c.batch().obs, c.batch().actions);
    EXPECT_LT((lp - c.batch().log_probs).cwiseAbs().maxCoeff(), 1e-10) << id;
    if (continuous) {
      EXPECT_GT(c.batch().actions.cwiseAbs().maxCoeff(), 2.0);  // σ = e^0.5: some unclipped
    }
  }
}

TEST(RolloutCollector, EnvironmentRolloutFillsNextValues) {
  Rng rng = make_rng(4);
  StochasticPolicy policy({.layer_sizes = {1, 2}}, rng);
  const Mlp value = linear_value(rng);
  RolloutCollector c(counters(), 2, 4, false);
  c.collect(policy, value, rng, 4);
  const Rollout r = c.environment_rollout(1);
  EXPECT_EQ(r.next_values, (std::vector<double>{1.5, 2.0, 2.5, 1.5}));  // V(1), V(2), V(3), V(s_4)
  EXPECT_EQ(c.environment_rollout(0).next_values, (std::vector<double>{1.5, 0.0, 1.5, 0.0}));
  EXPECT_THROW(c.environment_rollout(2), InvalidOption);
}

TEST(ClipJointGradientNorm, ScalesAllVectorsTogether) {
  Eigen::VectorXd a(2), b(1), empty;
  a << 3.0, 0.0;
  b << 4.0;  // ‖(3, 0, 4)‖ = 5
  EXPECT_DOUBLE_EQ(clip_joint_gradient_norm({&a, &b, &empty}, 1.0), 5.0);
  EXPECT_DOUBLE_EQ(a(0), 0.6);
  EXPECT_DOUBLE_EQ(b(0), 0.8);
  EXPECT_DOUBLE_EQ(clip_joint_gradient_norm({&a, &b}, 10.0), 1.0);  // below: unchanged
  EXPECT_DOUBLE_EQ(b(0), 0.8);
  EXPECT_THROW(clip_joint_gradient_norm({&a}, 0.0), InvalidOption);
}

TEST(RolloutCollector, RejectsBadOptions) {
  auto expect_invalid = [](auto make, const std::string& name) {
    try {
      make();
      ADD_FAILURE() << "no exception for " << name;
    } catch (const InvalidOption& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  };
  expect_invalid([] { RolloutCollector c("CartPole-v1", 0, 5, false); }, "num_envs");
  expect_invalid([] { RolloutCollector c("CartPole-v1", 2, 0, false); }, "num_steps");
  expect_invalid([] { RolloutCollector c("CartPole-v1", 2, 5, true); }, "continuous");
  expect_invalid([] { RolloutCollector c("NoSuchEnv-v0", 2, 5, false); }, "CartPole-v1");
  Rng rng = make_rng(5);
  RolloutCollector c("CartPole-v1", 2, 5, false);
  StochasticPolicy wrong({.layer_sizes = {3, 2}}, rng);
  const Mlp value({.layer_sizes = {4, 1}}, rng);
  EXPECT_THROW(c.collect(wrong, value, rng, 1), InvalidOption);
  EXPECT_THROW(c.compute_advantages(0.99, 0.95), InvalidOption);  // not full
}

}  // namespace
}  // namespace rl::deep
