// The episode loop: the call order of the learner protocol (on-policy learners get A′ before
// their update, off-policy learners choose A′ after it), statistics, truncation by max_steps,
// and observers.
#include "tabular/episode_loop.hpp"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mdp/gridworlds.hpp"
#include "mdp/mdp_environment.hpp"
#include "tabular/expected_sarsa.hpp"
#include "tabular/q_learning.hpp"
#include "tabular/sarsa.hpp"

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
  void end_episode() { log->push_back("end"); }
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
                                             "update 1", "act 2", "update 2", "end"};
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

TEST(EpisodeLoop, EndEpisodeComesAfterTheLastUpdateAndItsObserver) {
  // Once, after the last update and its step observer; here the episode is truncated by
  // max_steps, which ends it as a terminal state would.
  mdp::MdpEnvironment env(corridor());
  std::vector<std::string> log;
  RecordingOffPolicy learner{&log};
  Rng rng = make_rng(1);
  run_episode(
      env, learner, rng,
      {.on_step = [&](const StepInfo& i) { log.push_back("step " + std::to_string(i.step)); },
       .on_episode = {}},
      {.max_steps = 2});
  const std::vector<std::string> expected = {"begin",  "act 0",    "update 0", "act 1",
                                             "step 0", "update 1", "step 1",   "end"};
  EXPECT_EQ(log, expected);
}

TEST(EpisodeLoop, EpsilonSchedulesAdvanceOncePerEpisode) {
  // ε_k = 1 − k/4 (linear over 4 episodes): after 3 episodes Q-learning, SARSA and Expected
  // SARSA act with ε_3 = 0.25, and by hand a learner moves on only at end_episode().
  mdp::MdpEnvironment env(corridor());
  const EpsilonSchedule schedule = EpsilonSchedule::linear(1.0, 0.0, 4);
  QLearning q(env, {.epsilon = schedule});
  Sarsa sarsa(env, {.epsilon = schedule});
  ExpectedSarsa expected(env, {.epsilon = schedule});
  Rng rng = make_rng(1);
  run_episodes(env, q, rng, 3);
  run_episodes(env, sarsa, rng, 3);
  run_episodes(env, expected, rng, 3);
  for (const double epsilon : {q.epsilon(), sarsa.epsilon(), expected.epsilon()}) {
    EXPECT_DOUBLE_EQ(epsilon, 0.25);
  }
  EXPECT_EQ(q.episodes_done(), 3);
  QLearning by_hand(env, {.epsilon = schedule});
  by_hand.update({2, 0, 3.0, 3, true, false});
  EXPECT_DOUBLE_EQ(by_hand.epsilon(), 1.0);  // the update alone does not end the episode
  by_hand.end_episode();
  EXPECT_DOUBLE_EQ(by_hand.epsilon(), 0.75);
  EXPECT_EQ(by_hand.episodes_done(), 1);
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
