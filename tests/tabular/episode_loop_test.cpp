// The episode loop: the call order of the learner protocol (on-policy learners get A′ before
// their update, off-policy learners choose A′ after it), statistics, truncation by max_steps,
// and observers.
#include "tabular/episode_loop.hpp"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mdp/gridworlds.hpp"
#include "mdp/mdp_environment.hpp"
#include "tabular/q_learning.hpp"

namespace rl::tabular {
namespace {

// A corridor 0 → 1 → 2 → 3 (terminal) with rewards 1, 2, 3: every episode has three steps.
mdp::FiniteMdp corridor() {
  mdp::MdpBuilder b(4, 1);
  b.add_transition(0, 0, 1.0, 1, 1.0).add_transition(1, 0, 1.0, 2, 2.0);
  b.add_transition(2, 0, 1.0, 3, 3.0).set_terminal(3).set_start(0);
  return b.build();
}

// Learners that write down the calls they receive.
struct RecordingOffPolicy {
  std::vector<std::string>* log;
  Action act(State s, Rng&) const {
    log->push_back("act " + std::to_string(s));
    return 0;
  }
  Update update(const Transition& t) {
    log->push_back("update " + std::to_string(t.state));
    return Update{.state = t.state, .count = 1};
  }
  void begin_episode() { log->push_back("begin"); }
};

struct RecordingOnPolicy {
  std::vector<std::string>* log;
  Action act(State s, Rng&) const {
    log->push_back("act " + std::to_string(s));
    return 0;
  }
  Update update(const Transition& t, Action next) {
    log->push_back("update " + std::to_string(t.state) + " next " + std::to_string(next));
    return Update{.state = t.state, .count = 1};
  }
};

struct RecordingRandomized {
  std::vector<std::string>* log;
  Action act(State s, Rng&) const {
    log->push_back("act " + std::to_string(s));
    return 0;
  }
  Update update(const Transition& t, Rng&) {
    log->push_back("update " + std::to_string(t.state));
    return Update{.state = t.state, .count = 1};
  }
};

TEST(EpisodeLoop, OffPolicyLearnersChooseTheNextActionAfterTheUpdate) {
  mdp::MdpEnvironment env(corridor());
  std::vector<std::string> log;
  RecordingOffPolicy learner{&log};
  Rng rng = make_rng(1);
  const EpisodeStats stats = run_episode(env, learner, rng);
  const std::vector<std::string> expected = {"begin",    "act 0", "update 0", "act 1",
                                             "update 1", "act 2", "update 2"};
  EXPECT_EQ(log, expected);
  EXPECT_EQ(stats.steps, 3);
  EXPECT_DOUBLE_EQ(stats.total_reward, 6.0);
  EXPECT_TRUE(stats.terminated);
  EXPECT_FALSE(stats.truncated);
}

TEST(EpisodeLoop, OnPolicyLearnersGetTheNextActionBeforeTheUpdate) {
  mdp::MdpEnvironment env(corridor());
  std::vector<std::string> log;
  RecordingOnPolicy learner{&log};
  Rng rng = make_rng(1);
  run_episode(env, learner, rng);
  // No act after the terminal transition: the update gets kNoAction (−1).
  const std::vector<std::string> expected = {"act 0", "act 1",           "update 0 next 0",
                                             "act 2", "update 1 next 0", "update 2 next -1"};
  EXPECT_EQ(log, expected);
}

TEST(EpisodeLoop, RandomizedLearnersUpdateWithTheRng) {
  mdp::MdpEnvironment env(corridor());
  std::vector<std::string> log;
  RecordingRandomized learner{&log};
  Rng rng = make_rng(1);
  run_episode(env, learner, rng);
  const std::vector<std::string> expected = {"act 0",    "update 0", "act 1",
                                             "update 1", "act 2",    "update 2"};
  EXPECT_EQ(log, expected);
}

TEST(EpisodeLoop, MaxStepsTruncatesAndTheLearnerSeesIt) {
  mdp::MdpEnvironment env(corridor());
  std::vector<std::string> log;
  RecordingOnPolicy learner{&log};
  Rng rng = make_rng(1);
  std::vector<bool> truncated;
  const EpisodeStats stats = run_episode(
      env, learner, rng,
      {.on_step = [&](const StepInfo& i) { truncated.push_back(i.transition.truncated); },
       .on_episode = {}},
      {.max_steps = 2});
  EXPECT_EQ(stats.steps, 2);
  EXPECT_TRUE(stats.truncated);
  EXPECT_FALSE(stats.terminated);
  EXPECT_EQ(truncated, (std::vector<bool>{false, true}));
  // A truncated transition is not terminal: the on-policy learner still gets an A′ for S′ = 2.
  EXPECT_EQ(log.back(), "update 1 next 0");
}

TEST(EpisodeLoop, ObserversSeeEveryStepAndEpisode) {
  mdp::MdpEnvironment env(corridor());
  QLearning agent(env, {.alpha = 1.0, .epsilon = 0.0});
  Rng rng = make_rng(1);
  int steps = 0;
  double sum_of_targets = 0.0;
  std::vector<int> episodes;
  const auto all =
      run_episodes(env, agent, rng, 2,
                   {.on_step =
                        [&](const StepInfo& i) {
                          ++steps;
                          sum_of_targets += i.update.target;
                          EXPECT_EQ(i.next_action, i.transition.terminated ? kNoAction : 0);
                        },
                    .on_episode = [&](const EpisodeStats& e) { episodes.push_back(e.episode); }});
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(steps, 6);
  EXPECT_EQ(episodes, (std::vector<int>{0, 1}));
  // α = 1, γ = 1: episode 1 targets 1 + 0, 2 + 0, 3 (sum 6); episode 2: 1 + Q(1) = 3,
  // 2 + Q(2) = 5, 3 (sum 11). Q(0,0) = 3 = the return from state 0 after two episodes.
  EXPECT_DOUBLE_EQ(sum_of_targets, 6.0 + 11.0);
  EXPECT_DOUBLE_EQ(agent.q()(0, 0), 3.0);
}

TEST(EpisodeLoop, TheSameSeedGivesTheSameEpisodes) {
  mdp::MdpEnvironment env(mdp::windy_gridworld({.stochastic_wind = true}));
  QLearning a(env);
  QLearning b(env);
  Rng rng_a = make_rng(3);
  Rng rng_b = make_rng(3);
  const auto ea = run_episodes(env, a, rng_a, 20);
  const auto eb = run_episodes(env, b, rng_b, 20, {.on_step = [](const StepInfo&) {}});
  for (std::size_t i = 0; i < ea.size(); ++i) EXPECT_EQ(ea[i].steps, eb[i].steps);
  EXPECT_TRUE((a.q().array() == b.q().array()).all());
}

}  // namespace
}  // namespace rl::tabular
