// The shared pieces of the TD learners: greedy and ε-greedy choice, the ε-greedy expectation,
// step sizes, ε schedules, legal actions and option checks.
#include "tabular/td_common.hpp"

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mdp/finite_mdp.hpp"
#include "mdp/maximization_bias.hpp"
#include "mdp/mdp_environment.hpp"

namespace rl::tabular {
namespace {

// Four standard errors of a frequency of n draws with probability p: a fixed-seed test that
// would fail by chance with probability ≈ 6e-5.
double tolerance(double p, int n) {
  return 4.0 * std::sqrt(p * (1.0 - p) / n);
}

TEST(GreedyAction, PicksTheMaximumAndBreaksTiesUniformly) {
  const std::vector<Action> legal = {0, 1, 2, 3};
  const std::array<double, 4> q = {1.0, 3.0, -2.0, 3.0};  // actions 1 and 3 tie for the max
  const auto value = [&](Action a) { return q[static_cast<std::size_t>(a)]; };
  Rng rng = make_rng(11);
  constexpr int kDraws = 20000;
  std::array<int, 4> count{};
  for (int i = 0; i < kDraws; ++i)
    ++count[static_cast<std::size_t>(greedy_action(legal, value, rng))];
  EXPECT_EQ(count[0], 0);
  EXPECT_EQ(count[2], 0);
  EXPECT_NEAR(count[1] / double{kDraws}, 0.5, tolerance(0.5, kDraws));
}

TEST(GreedyAction, AUniqueMaximumDrawsNoRandomNumber) {
  const std::vector<Action> legal = {2, 5};
  const auto value = [](Action a) { return a == 5 ? 1.0 : 0.0; };
  Rng rng = make_rng(3);
  const Rng before = rng;
  EXPECT_EQ(greedy_action(legal, value, rng), 5);
  EXPECT_TRUE(rng == before);
  EXPECT_EQ(greedy_action(std::span<const Action>{}, value, rng), kNoAction);
}

TEST(EpsilonGreedyAction, ChoosesUniformlyWithProbabilityEpsilon) {
  // ε = 0.3 over 3 actions with a unique greedy action 2: P(2) = 0.7 + 0.1, P(0) = P(1) = 0.1.
  const std::vector<Action> legal = {0, 1, 2};
  const auto value = [](Action a) { return static_cast<double>(a); };
  Rng rng = make_rng(7);
  constexpr int kDraws = 40000;
  std::array<int, 3> count{};
  for (int i = 0; i < kDraws; ++i) {
    ++count[static_cast<std::size_t>(epsilon_greedy_action(legal, 0.3, value, rng))];
  }
  EXPECT_NEAR(count[0] / double{kDraws}, 0.1, tolerance(0.1, kDraws));
  EXPECT_NEAR(count[1] / double{kDraws}, 0.1, tolerance(0.1, kDraws));
  EXPECT_NEAR(count[2] / double{kDraws}, 0.8, tolerance(0.8, kDraws));
}

TEST(EpsilonGreedyExpectation, MatchesTheSumOverThePolicyByHand) {
  // Q(s′,·) = (4, 4, 1), ε = 0.3: π = (0.1 + 0.35, 0.1 + 0.35, 0.1) = (0.45, 0.45, 0.1),
  // Σ π Q = 0.45·4 + 0.45·4 + 0.1·1 = 3.7.
  const std::vector<Action> legal = {0, 1, 2};
  const std::array<double, 3> q = {4.0, 4.0, 1.0};
  const auto value = [&](Action a) { return q[static_cast<std::size_t>(a)]; };
  EXPECT_DOUBLE_EQ(epsilon_greedy_expectation(legal, 0.3, value), 3.7);
  EXPECT_DOUBLE_EQ(epsilon_greedy_expectation(legal, 0.0, value), 4.0);
  EXPECT_DOUBLE_EQ(epsilon_greedy_expectation(legal, 1.0, value), 3.0);
  EXPECT_DOUBLE_EQ(epsilon_greedy_expectation(std::span<const Action>{}, 0.3, value), 0.0);
}

TEST(MaxValueAndIsGreedy, OverLegalActionsOnly) {
  const std::vector<Action> legal = {1, 2};
  const std::array<double, 3> q = {9.0, -1.0, -1.0};  // action 0 is not legal
  const auto value = [&](Action a) { return q[static_cast<std::size_t>(a)]; };
  EXPECT_DOUBLE_EQ(max_value(legal, value), -1.0);
  EXPECT_TRUE(is_greedy(legal, 1, value));  // a tie counts as greedy
  EXPECT_TRUE(is_greedy(legal, 2, value));
}

TEST(TableChoices, TheFourActionPathAgreesWithTheGenericOne) {
  // Rows of small integers, so that ties are frequent: the straight-line paths for four actions
  // must compute the same values as the generic loops over the legal actions, and the table
  // choices must choose the same action and draw the same random numbers.
  Rng values_rng = make_rng(21);
  for (const int num_actions : {4, 3}) {
    ActionValues q(50, num_actions);
    for (Eigen::Index i = 0; i < q.size(); ++i) q.data()[i] = uniform_int(values_rng, 3);
    const LegalActions legal(50, num_actions);
    for (State s = 0; s < 50; ++s) {
      const auto value = [&](Action a) { return q(s, a); };
      Rng a = make_rng(100 + s);
      Rng b = a;
      EXPECT_EQ(greedy_action(q, s, legal, a), greedy_action(legal(s), value, b));
      EXPECT_TRUE(a == b);
      EXPECT_EQ(epsilon_greedy_action(q, s, legal, 0.5, a),
                epsilon_greedy_action(legal(s), 0.5, value, b));
      EXPECT_TRUE(a == b);
      EXPECT_EQ(max_value(q, s, legal), max_value(legal(s), value));
      EXPECT_EQ(epsilon_greedy_expectation(q, s, legal, 0.3),
                epsilon_greedy_expectation(legal(s), 0.3, value));
    }
  }
}

// Every state of `num_states` gets a random non-empty subset of the actions (all of them in
// about a third of the states), and the last state none (a terminal).
mdp::FiniteMdp random_legal_actions_mdp(int num_states, int num_actions, Rng& rng) {
  mdp::MdpBuilder b(num_states, num_actions);
  const State terminal = num_states - 1;
  for (State s = 0; s < terminal; ++s) {
    const bool all = uniform_int(rng, 3) == 0;
    bool any = false;
    for (Action a = 0; a < num_actions; ++a) {
      if (all || uniform_int(rng, 2) == 0 || (a == num_actions - 1 && !any)) {
        b.add_transition(s, a, 1.0, terminal, 0.0);
        any = true;
      }
    }
  }
  b.set_terminal(terminal).set_start(0);
  return b.build();
}

TEST(GreedyActionBranchFree, ChoosesAndDrawsExactlyAsTheGreedyAction) {
  // Random rows with values from {0, 1, 2} (ties in most rows) and from a continuous range (no
  // ties), on 2 to 6 actions with random legal subsets, and the same Rng state for both: the
  // same action and the same random numbers drawn, every time.
  Rng model_rng = make_rng(31);
  Rng values_rng = make_rng(32);
  int ties = 0;
  int unique = 0;
  for (int round = 0; round < 40; ++round) {
    const int num_actions = 2 + round % 5;
    const mdp::FiniteMdp mdp = random_legal_actions_mdp(30, num_actions, model_rng);
    const mdp::MdpEnvironment env(mdp);
    const LegalActions legal(env);
    ActionValues q(30, num_actions);
    for (Eigen::Index i = 0; i < q.size(); ++i) {
      q.data()[i] = round % 2 == 0 ? uniform_int(values_rng, 3) : uniform01(values_rng);
    }
    for (State s = 0; s < 30; ++s) {
      for (int draw = 0; draw < 5; ++draw) {
        Rng a = make_rng(1000 * round + 10 * s + draw);
        Rng b = a;
        Rng c = a;
        const Action plain = greedy_action(q, s, legal, a);
        ASSERT_EQ(greedy_action_branch_free(q, s, legal, b), plain)
            << "round " << round << ", state " << s;
        ASSERT_TRUE(a == b) << "round " << round << ", state " << s;
        // The version over a span of actions and a value function (Double Q's Q1 + Q2).
        ASSERT_EQ(greedy_action_branch_free(
                      legal(s), [&](Action x) { return q(s, x); }, c),
                  plain)
            << "round " << round << ", state " << s;
        ASSERT_TRUE(a == c) << "round " << round << ", state " << s;
        if (legal(s).empty()) {
          EXPECT_EQ(plain, kNoAction);
        } else {
          EXPECT_EQ(q(s, plain), max_value(q, s, legal));
          const Rng untouched = make_rng(1000 * round + 10 * s + draw);
          (a == untouched ? unique : ties) += 1;  // a random number is drawn only on a tie
        }
      }
    }
  }
  EXPECT_GT(ties, 500);  // both paths of the choice were exercised many times
  EXPECT_GT(unique, 500);
}

TEST(TdBackup, UpdatesTheEntryTowardRPlusGammaTimesTheBootstrap) {
  // Q(0,1) = 2, α = 0.5, γ = 0.9, R = 1, bootstrap 4 on A′ = 0: target = 1 + 0.9·4 = 4.6,
  // δ = 4.6 − 2 = 2.6, Q(0,1) = 2 + 0.5·2.6 = 3.3.
  ActionValues q = ActionValues::Zero(3, 2);
  q(0, 1) = 2.0;
  StepSizes alpha(0.5, 3, 2);
  const Update u = td_backup(q, alpha, {0, 1, 1.0, 1, false, false}, 0.9, {Target::Sarsa, 4.0, 0});
  EXPECT_EQ(u.state, 0);
  EXPECT_EQ(u.action, 1);
  EXPECT_EQ(u.kind, Target::Sarsa);
  EXPECT_EQ(u.next, 1);
  EXPECT_EQ(u.next_action, 0);
  EXPECT_DOUBLE_EQ(u.reward, 1.0);
  EXPECT_DOUBLE_EQ(u.discount, 0.9);
  EXPECT_DOUBLE_EQ(u.bootstrap, 4.0);
  EXPECT_DOUBLE_EQ(u.old_value, 2.0);
  EXPECT_DOUBLE_EQ(u.target, 4.6);
  EXPECT_DOUBLE_EQ(u.td_error, 2.6);
  EXPECT_DOUBLE_EQ(u.alpha, 0.5);
  EXPECT_DOUBLE_EQ(u.new_value, 3.3);
  EXPECT_DOUBLE_EQ(q(0, 1), 3.3);
  EXPECT_EQ(u.count, 1);
  // A terminal S′: the bootstrap is not used, target = R = −1, Q(1,0) = 0 + 1·(−1) with α = 1/N.
  StepSizes harmonic(StepSize::inverse_count(), 3, 2);
  const Update end =
      td_backup(q, harmonic, {1, 0, -1.0, 2, true, false}, 0.9, {Target::Max, 100.0});
  EXPECT_EQ(end.kind, Target::Terminal);
  EXPECT_EQ(end.next, -1);
  EXPECT_EQ(end.next_action, kNoAction);
  EXPECT_DOUBLE_EQ(end.discount, 0.0);
  EXPECT_DOUBLE_EQ(end.bootstrap, 0.0);
  EXPECT_DOUBLE_EQ(end.target, -1.0);
  EXPECT_DOUBLE_EQ(end.alpha, 1.0);
  EXPECT_DOUBLE_EQ(q(1, 0), -1.0);
  // A truncated transition still bootstraps: target = 0 + 0.9·2 = 1.8, second update of (1,0)
  // with α = 1/2: Q(1,0) = −1 + 0.5·(1.8 + 1) = 0.4.
  const Update cut =
      td_backup(q, harmonic, {1, 0, 0.0, 0, false, true}, 0.9, {Target::Expected, 2.0});
  EXPECT_EQ(cut.kind, Target::Expected);
  EXPECT_DOUBLE_EQ(cut.target, 1.8);
  EXPECT_DOUBLE_EQ(cut.alpha, 0.5);
  EXPECT_DOUBLE_EQ(q(1, 0), 0.4);
}

TEST(StepSizes, ConstantAndInverseCount) {
  StepSizes constant(0.25, 2, 2);
  EXPECT_DOUBLE_EQ(constant.next(0, 1), 0.25);
  EXPECT_DOUBLE_EQ(constant.next(0, 1), 0.25);
  StepSizes harmonic(StepSize::inverse_count(), 2, 2);
  EXPECT_DOUBLE_EQ(harmonic.next(1, 0), 1.0);
  EXPECT_DOUBLE_EQ(harmonic.next(1, 0), 0.5);
  EXPECT_DOUBLE_EQ(harmonic.next(0, 0), 1.0);  // counted per pair
  EXPECT_DOUBLE_EQ(harmonic.next(1, 0), 1.0 / 3.0);
  EXPECT_EQ(harmonic.count(1, 0), 3);
  EXPECT_EQ(StepSize(0.5).describe(), "0.5");
  EXPECT_EQ(StepSize::inverse_count().describe(), "1/N(s,a)");
}

TEST(EpsilonSchedule, ValuesByHand) {
  const EpsilonSchedule constant = 0.1;
  EXPECT_DOUBLE_EQ(constant(0), 0.1);
  EXPECT_DOUBLE_EQ(constant(1000), 0.1);
  const EpsilonSchedule linear = EpsilonSchedule::linear(1.0, 0.2, 4);  // 1, 0.8, 0.6, 0.4, 0.2
  EXPECT_DOUBLE_EQ(linear(0), 1.0);
  EXPECT_DOUBLE_EQ(linear(1), 0.8);
  EXPECT_DOUBLE_EQ(linear(3), 0.4);
  EXPECT_DOUBLE_EQ(linear(4), 0.2);
  EXPECT_DOUBLE_EQ(linear(100), 0.2);
  const EpsilonSchedule exponential = EpsilonSchedule::exponential(0.8, 0.5, 0.15);
  EXPECT_DOUBLE_EQ(exponential(0), 0.8);
  EXPECT_DOUBLE_EQ(exponential(2), 0.2);
  EXPECT_DOUBLE_EQ(exponential(3), 0.15);  // 0.1 is below the floor
  const EpsilonSchedule harmonic = EpsilonSchedule::polynomial(0.6, 10.0);  // 0.6 / (1 + k/10)
  EXPECT_DOUBLE_EQ(harmonic(0), 0.6);
  EXPECT_DOUBLE_EQ(harmonic(10), 0.3);
  EXPECT_DOUBLE_EQ(harmonic(30), 0.15);
}

// The message names the option, the value and the allowed range.
template <class F>
std::string message_of(F f) {
  try {
    f();
  } catch (const InvalidOption& e) {
    return e.what();
  }
  return "(no exception)";
}

TEST(OptionChecks, NameTheOptionTheValueAndTheRange) {
  EXPECT_EQ(message_of([] { require_range("X.gamma", 1.5, 0.0, 1.0); }),
            "X.gamma = 1.5: allowed: [0, 1]");
  EXPECT_EQ(message_of([] { require_step_size("X.alpha", 0.0); }), "X.alpha = 0: allowed: (0, 1]");
  EXPECT_EQ(message_of([] { require_range("X.epsilon", std::nan(""), 0.0, 1.0); }),
            "X.epsilon = nan: allowed: [0, 1]");
  EXPECT_EQ(message_of([] { require_at_least("X.n", 0, 1); }),
            "X.n = 0: allowed: a whole number >= 1");
  EXPECT_NE(message_of([] {
              EpsilonSchedule::linear(1.0, 0.0, 0).validate("X.epsilon");
            }).find("X.epsilon (linear episodes) = 0"),
            std::string::npos);
  EXPECT_NE(
      message_of([] { EpsilonSchedule::exponential(1.0, 1.5).validate("X.epsilon"); }).find("rate"),
      std::string::npos);
  EXPECT_NE(message_of([] { EpsilonSchedule(1.2).validate("X.epsilon"); }).find("1.2"),
            std::string::npos);
  EXPECT_NO_THROW(require_step_size("X.alpha", StepSize::inverse_count()));
}

TEST(LegalActions, FromAnEnvironmentAndForAllActions) {
  const mdp::MaximizationBiasEnv env;
  const LegalActions legal(env);
  ASSERT_EQ(legal.num_states(), 3);
  EXPECT_EQ(legal.num_actions(), 12);
  ASSERT_EQ(legal(0).size(), 2u);
  EXPECT_EQ(legal(0)[1], 1);
  ASSERT_EQ(legal(1).size(), 10u);
  EXPECT_EQ(legal(1)[0], 2);
  EXPECT_TRUE(legal(2).empty());
  const LegalActions all(2, 3);
  ASSERT_EQ(all(1).size(), 3u);
  EXPECT_EQ(all(1)[2], 2);
  EXPECT_THROW(LegalActions(0, 3), InvalidOption);
}

}  // namespace
}  // namespace rl::tabular
