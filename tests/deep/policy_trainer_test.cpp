#include "deep/policy_trainer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/rng.hpp"

namespace {

using rl::Rng;
using namespace rl::deep;

// A one-step environment whose reward is the action taken plus the parity of the episode (0, 1,
// 0, 1, ...): a learner that always picks action q gets returns q, q + 1, q, q + 1, ..., so the
// test statistics are known by hand.
class ParityEnv final : public ControlEnvironment {
 public:
  std::span<const double> reset(Rng&) override {
    over_ = false;
    elapsed_ = 0;
    return obs_;
  }
  ControlStep step(int action, Rng&) override {
    over_ = true;
    elapsed_ = 1;
    const double r = action + static_cast<double>(episode_++ % 2);
    return {.observation = obs_, .reward = r, .terminated = true, .truncated = false};
  }
  std::span<const double> observation() const override { return obs_; }
  int observation_size() const override { return 1; }
  double observation_low(int) const override { return 0.0; }
  double observation_high(int) const override { return 1.0; }
  int num_actions() const override { return 100; }
  int time_limit() const override { return 1; }
  int elapsed_steps() const override { return elapsed_; }
  bool episode_over() const override { return over_; }
  std::string name() const override { return "Parity"; }
  std::string render(bool) const override { return "parity\n"; }

 private:
  std::vector<double> obs_ = {0.0};
  int episode_ = 0;
  int elapsed_ = 0;
  bool over_ = true;
};

// A learner whose test action after epoch k is qualities[k − 1]; each train() call "ends" two
// episodes with returns k and 2k and reports a policy loss of −k.
class ScriptedLearner final : public PolicyLearner {
 public:
  explicit ScriptedLearner(std::vector<int> qualities) : qualities_(std::move(qualities)) {}
  std::string name() const override { return "scripted"; }
  TrainingChunk train(long long steps, Rng&) override {
    steps_ += steps;
    ++calls_;
    TrainingChunk c;
    c.steps = steps;
    c.episode_returns = {static_cast<double>(calls_), 2.0 * calls_};
    c.episode_ends = {steps_ - 1, steps_};
    c.stats.updates = calls_;
    c.stats.policy_loss = -calls_;
    return c;
  }
  long long steps_done() const override { return steps_; }
  bool continuous_actions() const override { return false; }
  int test_action(std::span<const double>, std::span<double>) override {
    return qualities_[static_cast<size_t>(calls_ - 1)];
  }

 private:
  std::vector<int> qualities_;
  long long steps_ = 0;
  int calls_ = 0;
};

TEST(EvaluatePolicy, MeanStdMinMaxByHand) {
  ScriptedLearner learner({7});
  Rng rng = rl::make_rng(1);
  learner.train(10, rng);
  ParityEnv env;
  // Returns 7, 8, 7, 8: mean 7.5, population std 0.5.
  const PolicyEvaluation e = evaluate_policy(learner, env, 4, rng);
  EXPECT_EQ(e.returns, (std::vector<double>{7, 8, 7, 8}));
  EXPECT_DOUBLE_EQ(e.mean_return, 7.5);
  EXPECT_DOUBLE_EQ(e.std_return, 0.5);
  EXPECT_DOUBLE_EQ(e.min_return, 7.0);
  EXPECT_DOUBLE_EQ(e.max_return, 8.0);
  EXPECT_DOUBLE_EQ(e.mean_length, 1.0);
}

TEST(EvaluatePolicy, RejectsBadInputs) {
  ScriptedLearner learner({1});
  ParityEnv env;
  Rng rng = rl::make_rng(1);
  EXPECT_THROW(evaluate_policy(learner, env, 0, rng), rl::InvalidOption);
}

TEST(TrainPolicy, TracksTheBestEpochAndRecordsEachEpoch) {
  ScriptedLearner learner({3, 9, 5});
  ParityEnv env;
  Rng rng = rl::make_rng(1);
  // One test episode per epoch: the parity of the environment's episode counter is 0 each time
  // (epochs 1, 2, 3 test on episodes 0, 1, 2), so the test means are 3, 10, 5.
  const TrainerResult r =
      train_policy(learner, env, rng, {.epochs = 3, .steps_per_epoch = 100, .test_episodes = 1});
  ASSERT_EQ(r.epochs.size(), 3u);
  EXPECT_DOUBLE_EQ(r.epochs[0].test.mean_return, 3.0);
  EXPECT_DOUBLE_EQ(r.epochs[1].test.mean_return, 10.0);
  EXPECT_DOUBLE_EQ(r.epochs[2].test.mean_return, 5.0);
  EXPECT_EQ(r.best_epoch, 2);
  EXPECT_DOUBLE_EQ(r.best_mean, 10.0);
  EXPECT_DOUBLE_EQ(r.best_std, 0.0);
  EXPECT_EQ(r.epochs[2].steps, 300);
  EXPECT_EQ(r.epochs[1].train_episodes, 2);
  EXPECT_DOUBLE_EQ(r.epochs[1].train_return_mean, 3.0);  // (2 + 4) / 2
  EXPECT_DOUBLE_EQ(r.epochs[2].stats.policy_loss, -3.0);
  EXPECT_EQ(r.episode_returns, (std::vector<double>{1, 2, 2, 4, 3, 6}));
  EXPECT_EQ(r.episode_ends, (std::vector<long long>{99, 100, 199, 200, 299, 300}));
  EXPECT_EQ(r.first_step_reaching(9.5), 200);
  EXPECT_EQ(r.first_step_reaching(11.0), -1);
}

TEST(TrainPolicy, StopsAtTheFirstEpochReachingTheScore) {
  ScriptedLearner learner({3, 9, 5, 20});
  ParityEnv env;
  Rng rng = rl::make_rng(1);
  int seen = 0;
  const TrainerResult r =
      train_policy(learner, env, rng,
                   {.epochs = 4, .steps_per_epoch = 10, .test_episodes = 1, .stop_at_score = 10.0},
                   [&](const EpochRecord& e) { seen = e.epoch; });
  EXPECT_EQ(r.epochs.size(), 2u);
  EXPECT_EQ(seen, 2);
}

TEST(TrainPolicy, WritesOneCsvRowPerEpoch) {
  ScriptedLearner learner({3, 9});
  ParityEnv env;
  Rng rng = rl::make_rng(1);
  const std::string path = ::testing::TempDir() + "policy_trainer_test.csv";
  const TrainerResult r =
      train_policy(learner, env, rng,
                   {.epochs = 2, .steps_per_epoch = 50, .test_episodes = 2, .csv_path = path});
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0], training_csv_header());
  // Epoch 1: 50 steps, training returns 1 and 2, tests 3 and 4 (mean 3.5, std 0.5), a policy
  // loss of −1 from one update; the other losses are NaN, written as empty fields.
  const std::string expected_prefix = "1,50,2,1.5,3.5,0.5,3,4,-1,,,,,,,1,";
  EXPECT_EQ(lines[1].substr(0, expected_prefix.size()), expected_prefix);
  // Epoch 2: training returns 2 and 4; the tests are the environment's episodes 2 and 3, so 9
  // and 10.
  const std::string expected_second = "2,100,2,3,9.5,0.5,9,10,-2,,,,,,,2,";
  EXPECT_EQ(lines[2].substr(0, expected_second.size()), expected_second);
  EXPECT_EQ(r.epochs.size(), 2u);
  std::remove(path.c_str());
}

TEST(TrainPolicy, RejectsBadOptionsAndUnwritableCsv) {
  ScriptedLearner learner({1, 1});
  ParityEnv env;
  Rng rng = rl::make_rng(1);
  EXPECT_THROW(train_policy(learner, env, rng, {.epochs = 0}), rl::InvalidOption);
  EXPECT_THROW(train_policy(learner, env, rng, {.steps_per_epoch = 0}), rl::InvalidOption);
  EXPECT_THROW(train_policy(learner, env, rng, {.test_episodes = 0}), rl::InvalidOption);
  EXPECT_THROW(train_policy(learner, env, rng, {.stop_at_score = std::nan("")}), rl::InvalidOption);
  try {
    train_policy(learner, env, rng, {.csv_path = "/nonexistent-dir/log.csv"});
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/log.csv"), std::string::npos);
  }
}

}  // namespace
