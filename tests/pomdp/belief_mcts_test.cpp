#include "pomdp/belief_mcts.hpp"

#include <cmath>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "pomdp/belief.hpp"
#include "pomdp/evaluation.hpp"
#include "pomdp/gridworld_pomdp.hpp"
#include "pomdp/heaven_hell.hpp"
#include "pomdp/problems.hpp"

namespace rl::pomdp {
namespace {

constexpr Action kListen = 0;

// Frequencies of (s′, o) over n fresh simulators, each stepped once with action a from a root
// belief b: they estimate Σ_s b(s) T(s′|s,a) Z(o|s′,a). Each count is binomial, so its frequency
// has standard error sqrt(p(1 − p)/n); 4.5 of them bound the miss of any one of the ≤ 17·22
// cells below at about 1 in 150000 (and these seeds are fixed, so the test is deterministic).
void expect_frequencies_match(const FinitePomdp& p, const Belief& b, Action a, int n,
                              std::uint64_t seed) {
  const BeliefSimulatorModel model(p);
  const BeliefSampler root = make_belief_sampler(b);
  Eigen::MatrixXd count = Eigen::MatrixXd::Zero(p.num_states(), p.num_observations());
  Rng rng(seed);
  for (int i = 0; i < n; ++i) {
    BeliefSimulator sim(model, root);
    EXPECT_EQ(sim.hidden_state(), -1);
    const mdp::StepResult r = sim.step(a, rng);
    count(sim.hidden_state(), r.next) += 1.0;
  }
  const Eigen::VectorXd predicted = p.transition(a).transpose() * b;  // Σ_s b(s) T(s′|s,a)
  for (State next = 0; next < p.num_states(); ++next) {
    for (Observation o = 0; o < p.num_observations(); ++o) {
      const double expected = predicted(next) * p.observation(a, next, o);
      const double se = std::sqrt(expected * (1.0 - expected) / n);
      EXPECT_NEAR(count(next, o) / n, expected, 4.5 * se + 1e-12)
          << p.name() << ": s' = " << next << ", o = " << o;
    }
  }
}

TEST(BeliefMcts, SimulatorSamplesNextStatesAndObservationsFromTAndZ) {
  const FinitePomdp t = tiger();
  // Root sampling from (0.3, 0.7), then a listen: (s′, o) with 0.3·0.85, 0.3·0.15, 0.7·0.15, ...
  expect_frequencies_match(t, Belief{{0.3, 0.7}}, kListen, 20000, 1);
  // Opening resets the tiger: s′ uniform, o uniform (the observation carries nothing).
  expect_frequencies_match(t, Belief{{1.0, 0.0}}, 1, 20000, 2);
  // The maze with noisy wall sensors from the uniform belief, moving right.
  const GridworldPomdp maze = wall_sensing_maze({.sensor_noise = 0.2});
  expect_frequencies_match(maze.pomdp, maze.pomdp.initial_belief(), 3, 20000, 3);
}

TEST(BeliefMcts, SimulatorStepsFollowTheHiddenStateAndRewards) {
  const FinitePomdp t = tiger();
  const BeliefSimulatorModel model(t);
  const BeliefSampler root = make_belief_sampler(Belief{{0.0, 1.0}});
  BeliefSimulator sim(model, root);
  Rng rng(5);
  for (int k = 0; k < 5; ++k) {
    const mdp::StepResult r = sim.step(kListen, rng);
    EXPECT_EQ(sim.hidden_state(), 1);  // listening leaves the tiger where it is
    EXPECT_EQ(r.reward, -1.0);
    EXPECT_FALSE(r.terminated);
  }
  const mdp::StepResult opened = sim.step(2, rng);  // open-right with the tiger on the right
  EXPECT_EQ(opened.reward, -100.0);
  // Copies continue independently from the same hidden state.
  BeliefSimulator copy = sim;
  EXPECT_EQ(copy.hidden_state(), sim.hidden_state());
  // The maze's goal observation ends the history; a wall pattern does not.
  const GridworldPomdp maze = wall_sensing_maze();
  const BeliefSimulatorModel maze_model(maze.pomdp);
  EXPECT_TRUE(maze_model.ends_history(kTerminalObservation));
  EXPECT_FALSE(maze_model.ends_history(kWallNorth | kWallSouth));
  EXPECT_FALSE(model.ends_history(0));
}

// At b₀ on tiger, listening is optimal (an opening pays ½·10 + ½·(−100) = −45 on average
// against listening's −1). In the search the random rollouts that follow either action have the
// same mean (a random action pays (−1 − 45 − 45)/3 a step whichever door the tiger is behind), so
// even the first level sees listen ahead by the immediate 44, and the tree below listen, which
// learns to open after consistent listens, only adds to it. 2000 iterations with the default
// uct_c = 110 (the range of R) leave the openings with a few percent of the visits.
TEST(BeliefMcts, ListensAtTheTigersInitialBelief) {
  const FinitePomdp t = tiger();
  BeliefMctsController controller(t, {.iterations = 2000, .depth = 20});
  EXPECT_EQ(controller.options().uct_c, 110.0);
  EXPECT_EQ(controller.options().gamma, 0.95);
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    Rng rng(seed);
    const planning::EnvironmentMctsResult r = controller.plan(t.initial_belief(), rng);
    EXPECT_EQ(r.best_action, kListen) << "seed " << seed;
    EXPECT_EQ(r.iterations, 2000);
    ASSERT_EQ(r.actions.size(), 3u);
    int listen_visits = 0;
    for (const auto& a : r.actions) {
      if (a.action == kListen) listen_visits = a.visits;
    }
    EXPECT_GT(listen_visits, 1800) << "seed " << seed;
  }
}

TEST(BeliefMcts, ControllerPlansActsAndUpdatesTheBeliefExactlyAndDeterministically) {
  const FinitePomdp t = tiger();
  const auto run = [&](std::uint64_t seed) {
    BeliefMctsController controller(t, {.iterations = 300, .depth = 10});
    Rng rng(seed);
    std::vector<Action> actions;
    const Observation heard[] = {0, 0, 1, 0};
    for (Observation o : heard) {
      const Belief before = controller.belief();
      const Action a = controller.act(rng);
      actions.push_back(a);
      controller.observe(a, o);
      const Belief expected = update_belief(t, before, a, o).belief;
      EXPECT_TRUE((controller.belief() - expected).isZero(0.0));
    }
    return actions;
  };
  EXPECT_EQ(run(7), run(7));
  BeliefMctsController controller(t);
  controller.observe(kListen, 0);
  controller.reset();
  EXPECT_TRUE((controller.belief() - t.initial_belief()).isZero(0.0));
}

// The policy for the evaluation harness beats always listening (−(1 − γ^H)/(1 − γ) = −8.03 for
// H = 10) on tiger: it listens and opens once the belief is sure enough. A short depth (3: listen,
// listen, open) is the right lookahead here: the random rollouts below a deeper tree pay about
// −30 a step and their noise (a standard deviation of hundreds over 20 steps) swamps the few
// points between opening after one listen and after two, so deeper searches open too early
// (measured over 20 episodes with 1000 iterations: depth 3 +1.0 ± 1.5, depth 10 −26.5 ± 11.8).
// Same numbers on 1 and 2 threads.
TEST(BeliefMcts, PolicyBeatsAlwaysListeningAndIsThreadIndependent) {
  const FinitePomdp t = tiger();
  const BeliefPolicy policy = belief_mcts_policy(t, {.iterations = 1000, .depth = 3});
  const EvaluationOptions options = {.episodes = 16, .horizon = 10, .seed = 21};
  const EvaluationResult one = evaluate_policy(t, policy, options);
  EvaluationOptions two_threads = options;
  two_threads.threads = 2;
  const EvaluationResult two = evaluate_policy(t, policy, two_threads);
  EXPECT_EQ(one.mean, two.mean);
  EXPECT_EQ(one.standard_error, two.standard_error);
  // More than 3 standard errors above always listening.
  EXPECT_GT(one.mean - 3.0 * one.standard_error, -(1.0 - std::pow(0.95, 10)) / 0.05)
      << one.mean << " ± " << one.standard_error;
}

// Heaven and hell: the priest's answer pays only 5 steps after it is given, beyond what random
// rollouts see, so plain POMCP wanders; with QMDP rollouts on the simulated belief, a rollout that
// starts after the answer walks to heaven, and the search asks. 10 episodes of 20 steps at 2000
// simulations a step: every one asks and earns the optimum −0.1γ + γ⁶ = 0.640092 (the search's
// noise at this budget is far below the 0.09 between the best plan and the next-best one, so a
// correct search fails this with negligible probability).
TEST(BeliefMcts, QmdpRolloutsMakeItAskThePriestInHeavenAndHell) {
  const HeavenHell hh = heaven_hell();
  const FinitePomdp& p = hh.pomdp;
  const BeliefPolicy guided =
      belief_mcts_policy(p, {.iterations = 2000, .rollout = BeliefRollout::qmdp});
  for (std::uint64_t episode = 0; episode < 10; ++episode) {
    const EpisodeTrace t = trace_episode(p, guided, {.horizon = 20, .seed = 1}, episode);
    ASSERT_GE(t.steps.size(), 2u);
    EXPECT_EQ(t.steps[0].action, kHeavenHellDown) << "episode " << episode;
    EXPECT_EQ(t.steps[1].action, kHeavenHellSense) << "episode " << episode;
    EXPECT_NEAR(t.summary.discounted_return, -0.1 * 0.95 + std::pow(0.95, 6), 1e-12)
        << "episode " << episode;
  }
}

TEST(BeliefMcts, TrackerFollowsTheExactBeliefUpdate) {
  const FinitePomdp p = tiger();
  BeliefTracker tracker(p, Eigen::MatrixXd::Zero(2, 3));
  tracker.reset(p.initial_belief());
  tracker.update(0, 0);
  tracker.update(0, 0);
  EXPECT_NEAR(tracker.belief()(0), 0.7225 / 0.745, 1e-15);  // 0.85² / (0.85² + 0.15²)
  EXPECT_THROW(BeliefTracker(p, Eigen::MatrixXd::Zero(3, 3)), InvalidModel);
}

TEST(BeliefMcts, BadOptionsThrowNamingTheOptionAndItsRange) {
  using ::testing::HasSubstr;
  const FinitePomdp t = tiger();
  const auto message = [&](const BeliefMctsOptions& o) {
    try {
      BeliefMctsController c(t, o);
    } catch (const InvalidOption& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  EXPECT_THAT(message({.iterations = 0}),
              HasSubstr("BeliefMctsOptions.iterations = 0: allowed: >= 1"));
  EXPECT_THAT(message({.depth = 0}), HasSubstr("BeliefMctsOptions.depth = 0: allowed: >= 1"));
  EXPECT_THAT(message({.gamma = 2.0}), HasSubstr("BeliefMctsOptions.gamma = 2: allowed: [0, 1]"));
  EXPECT_THAT(message({.max_nodes = 1}),
              HasSubstr("BeliefMctsOptions.max_nodes = 1: allowed: >= 2"));
  EXPECT_THAT(message({.uct_c = std::nan("")}), HasSubstr("BeliefMctsOptions.uct_c = nan"));
}

}  // namespace
}  // namespace rl::pomdp
