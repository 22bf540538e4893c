// Checks of exercise 06, from a two-state MDP by hand to the greedy policies of Figure 4.1 and
// the ties of Figure 3.5.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "exercises/06-policy-improvement/policy_improvement.hpp"
#include "exercises/support/exercise.hpp"
#include "mdp/gridworlds.hpp"
#include "tabular/policy_evaluation.hpp"
#include "tabular/value_iteration.hpp"

namespace rl::exercises {
namespace {

using mdp::FiniteMdp;
using mdp::Values;
using Sets = std::vector<std::vector<Action>>;

// States 0 and 1 and the terminal state 2; three actions, of which state 1 has only 0 and 1.
//   state 0, action 0: to state 1, reward 0
//   state 0, action 1: back to 0 with reward 1 (p = 0.5), or to the end with reward 3 (p = 0.5)
//   state 0, action 2: to the end, reward 4.5
//   state 1, action 0: to the end, reward −1
//   state 1, action 1: to state 0, reward 0
FiniteMdp two_state_mdp() {
  mdp::MdpBuilder b(3, 3);
  b.add_transition(0, 0, 1.0, 1, 0.0);
  b.add_transition(0, 1, 0.5, 0, 1.0);
  b.add_transition(0, 1, 0.5, 2, 3.0);
  b.add_transition(0, 2, 1.0, 2, 4.5);
  b.add_transition(1, 0, 1.0, 2, -1.0);
  b.add_transition(1, 1, 1.0, 0, 0.0);
  b.set_terminal(2);
  return b.build();
}

// One state whose actions end the episode at once with the given rewards: q(0,a) = rewards[a].
FiniteMdp one_step(const std::vector<double>& rewards) {
  mdp::MdpBuilder b(2, static_cast<int>(rewards.size()));
  for (std::size_t a = 0; a < rewards.size(); ++a) {
    b.add_transition(0, static_cast<Action>(a), 1.0, 1, rewards[a]);
  }
  b.set_terminal(1);
  return b.build();
}

// The greedy actions of state 0 of one_step(rewards).
std::vector<Action> greedy_of_one_step(const std::vector<double>& rewards, double tolerance) {
  const Sets sets = greedy_actions(one_step(rewards), Values::Zero(2), 1.0, tolerance);
  if (sets.size() != 2) {
    ADD_FAILURE() << "got " << sets.size() << " sets for 2 states"
                  << hint("return one vector per state, the terminal one included");
    return {};
  }
  std::vector<Action> s0 = sets[0];
  std::sort(s0.begin(), s0.end());
  return s0;
}

// "udlr"-style letters (up, down, left, right) as the action indices of a gridworld, sorted.
std::vector<Action> actions_of(const FiniteMdp& mdp, const std::string& letters) {
  std::vector<Action> actions;
  for (char letter : letters) {
    for (Action a = 0; a < mdp.num_actions(); ++a) {
      if (mdp.action_name(a).front() == letter) actions.push_back(a);
    }
  }
  std::sort(actions.begin(), actions.end());
  return actions;
}

std::string letters_of(const FiniteMdp& mdp, const std::vector<Action>& actions) {
  std::string text;
  for (Action a : actions) text += mdp.action_name(a).front();
  return text.empty() ? "(none)" : text;
}

// Compares the greedy sets with a picture of the book, row by row as letters: u d l r, "" for a
// terminal state. Reports the first state that differs and how many do.
void expect_picture(const FiniteMdp& mdp, const Sets& got, const std::vector<std::string>& book,
                    const std::string& what) {
  ASSERT_EQ(got.size(), book.size()) << hint("return one vector per state");
  int wrong = 0;
  std::string first;
  for (std::size_t s = 0; s < book.size(); ++s) {
    std::vector<Action> g = got[s];
    std::sort(g.begin(), g.end());
    if (g != actions_of(mdp, book[s]) && wrong++ == 0) {
      first = "state " + mdp.state_name(static_cast<State>(s)) + ": got " + letters_of(mdp, g) +
              ", the book has " + letters_of(mdp, actions_of(mdp, book[s]));
    }
  }
  EXPECT_EQ(wrong, 0) << first << " (u d l r = up down left right); " << wrong << " of "
                      << book.size() << " states differ" << hint(what);
}

TEST(GreedyActions, TwoStateMdpByHand) {
  // γ = 0.9, v = (2, 5, 0):
  //   q(0,0) = 0 + 0.9·5 = 4.5
  //   q(0,1) = 0.5·(1 + 0.9·2) + 0.5·3 = 1.4 + 1.5 = 2.9   (the end adds its reward only)
  //   q(0,2) = 4.5                                         a tie with action 0
  //   q(1,0) = −1,   q(1,1) = 0.9·2 = 1.8
  const Sets sets = greedy_actions(two_state_mdp(), Values{{2.0, 5.0, 0.0}}, 0.9, 1e-9);
  ASSERT_EQ(sets.size(), 3u) << hint("one vector per state: states 0, 1 and the terminal 2");
  std::vector<Action> s0 = sets[0];
  std::sort(s0.begin(), s0.end());
  EXPECT_EQ(s0, (std::vector<Action>{0, 2})) << hint(
      "q(0,0) = q(0,2) = 4.5: both are greedy. Keep every action within the tolerance of the "
      "best, not only the first arg-max");
  EXPECT_EQ(sets[1], (std::vector<Action>{1}))
      << hint("in state 1, q(1,1) = 0.9·v(0) = 1.8 beats q(1,0) = −1");
}

TEST(GreedyActions, TerminalStatesAndIllegalActions) {
  // v(2) = 100 must be ignored (the terminal state's value is 0), which leaves the two sets of
  // TwoStateMdpByHand; state 1 has no action 2, whatever the values.
  const Sets sets = greedy_actions(two_state_mdp(), Values{{2.0, 5.0, 100.0}}, 0.9, 1e-9);
  ASSERT_EQ(sets.size(), 3u) << hint("one vector per state");
  EXPECT_TRUE(sets[2].empty()) << hint("a terminal state has no actions: its set is empty");
  std::vector<Action> s0 = sets[0];
  std::sort(s0.begin(), s0.end());
  EXPECT_EQ(s0, (std::vector<Action>{0, 2})) << hint(
      "still the tie q(0,0) = q(0,2) = 4.5: v(s') counts as 0 for a terminal s', so "
      "v(2) = 100 changes nothing");
  EXPECT_EQ(sets[1], (std::vector<Action>{1}))
      << hint("only the legal actions of a state (mdp.legal_actions(s)) can be greedy");
}

TEST(GreedyActions, ToleranceIsAbsoluteBelowOne) {
  // Near q = 0.5 the cutoff is max q − tolerance.
  EXPECT_EQ(greedy_of_one_step({0.5, 0.5 - 1e-10}, 1e-9), (std::vector<Action>{0, 1}))
      << hint("0.5 − 1e-10 is within 1e-9 of 0.5: a tie");
  EXPECT_EQ(greedy_of_one_step({0.5, 0.5 - 1e-8}, 1e-9), (std::vector<Action>{0}))
      << hint("0.5 − 1e-8 is not within 1e-9 of 0.5: not greedy");
  EXPECT_EQ(greedy_of_one_step({0.25, 0.25}, 0.0), (std::vector<Action>{0, 1}))
      << hint("with tolerance 0 exact ties are still kept: q(s,a) ≥ max q");
  EXPECT_EQ(greedy_of_one_step({0.5 - 1e-10, 0.5}, 1e-9), (std::vector<Action>{0, 1}))
      << hint("the best action may come last: the earlier one within the tolerance counts too");
}

TEST(GreedyActions, ToleranceIsRelativeAboveOne) {
  // Near |q| = 1000 the cutoff is max q − 1000 · tolerance = max q − 1e-6 for tolerance 1e-9.
  EXPECT_EQ(greedy_of_one_step({1000.0, 1000.0 - 1e-7}, 1e-9), (std::vector<Action>{0, 1}))
      << hint("the tolerance scales with |max q| above 1: 1e-7 < 1e-9 · 1000");
  EXPECT_EQ(greedy_of_one_step({1000.0, 1000.0 - 1e-5}, 1e-9), (std::vector<Action>{0}))
      << hint("1e-5 is more than 1e-9 · 1000 below the best");
  EXPECT_EQ(greedy_of_one_step({-1000.0 - 1e-7, -1000.0}, 1e-9), (std::vector<Action>{0, 1}))
      << hint(
             "for negative values use |max q|: the cutoff is max q − tolerance · max(1, |max q|)"
             ", always below max q");
}

TEST(GreedyActions, ComparesWithTheBestOfTheState) {
  // Three values 0.6e-9 apart: each is within 1e-9 of its neighbour, but only the last two are
  // within 1e-9 of the best (the cutoff is 0.5 + 0.2e-9).
  EXPECT_EQ(greedy_of_one_step({0.5, 0.5 + 0.6e-9, 0.5 + 1.2e-9}, 1e-9),
            (std::vector<Action>{1, 2}))
      << hint(
             "find max_b q(s,b) first, then keep the actions within the tolerance of it (a "
             "running maximum lets the first action slip in)");
}

TEST(Figure41, GreedyPoliciesOfTheBook) {
  // The right column of Figure 4.1: the greedy policy w.r.t. v_k of the random policy, for
  // k = 0, 1, 2, 3, 10 and ∞ (k ≥ 3 all the same). Rows of the 4×4 grid; the corners are
  // terminal. The v_k come from the toolkit's evaluation (its sweeps are checked in exercise 05).
  const FiniteMdp mdp = mdp::small_gridworld_4_1();
  const mdp::TabularPolicy pi = mdp::TabularPolicy::uniform(mdp);
  auto v_k = [&](int k) {
    return k == 0 ? Values::Zero(16)
                  : tabular::evaluate_policy(mdp, pi, {.theta = 0.0, .max_sweeps = k}).values;
  };
  const std::string all = "udlr";
  expect_picture(mdp, greedy_actions(mdp, v_k(0), 1.0, 1e-9),
                 {"", all, all, all, all, all, all, all, all, all, all, all, all, all, all, ""},
                 "k = 0: v_0 = 0, every action ties in every state");
  expect_picture(mdp, greedy_actions(mdp, v_k(1), 1.0, 1e-9),
                 {"", "l", all, all, "u", all, all, all, all, all, all, "d", all, all, "r", ""},
                 "k = 1: only the moves into a corner stand out");
  expect_picture(mdp, greedy_actions(mdp, v_k(2), 1.0, 1e-9),
                 {"", "l", "l", all, "u", "ul", all, "d", "u", all, "dr", "d", all, "r", "r", ""},
                 "k = 2: e.g. (1,1) ties up and left, both towards −1.7");
  const std::vector<std::string> optimal = {"",  "l",  "l",  "dl", "u",  "ul", "dl", "d",
                                            "u", "ur", "dr", "d",  "ur", "r",  "r",  ""};
  expect_picture(mdp, greedy_actions(mdp, v_k(3), 1.0, 1e-9), optimal,
                 "k = 3: the optimal policy, with two arrows where two moves tie");
  expect_picture(mdp, greedy_actions(mdp, v_k(10), 1.0, 1e-9), optimal, "k = 10");
  expect_picture(mdp, greedy_actions(mdp, tabular::evaluate_policy_exact(mdp, pi, 1.0), 1.0, 1e-9),
                 optimal, "k = ∞ (v_π by the exact solve)");
}

TEST(Figure41, TiesSurviveRoundingInIterativeValues) {
  // v_∞ as the lesson computes it, sweeps until max |Δ| < 1e-4: the values are −14 … −22 only to
  // about 2e-3, and tied moves differ by rounding, so exact equality loses arrows.
  const FiniteMdp mdp = mdp::small_gridworld_4_1();
  const Values v =
      tabular::evaluate_policy(mdp, mdp::TabularPolicy::uniform(mdp), {.theta = 1e-4}).values;
  expect_picture(
      mdp, greedy_actions(mdp, v, 1.0, 1e-9),
      {"", "l", "l", "dl", "u", "ul", "dl", "d", "u", "ur", "dr", "d", "ur", "r", "r", ""},
      "k = ∞ after 173 sweeps: compare with the tolerance, not with ==");
}

TEST(Figure35, OptimalPolicyWithTies) {
  // Figure 3.5 (right): π* of the 5×5 gridworld, γ = 0.9. From A (0,1) and B (0,3) every action
  // jumps, so all four tie; elsewhere up and left (or up and right) often tie. v* from the
  // toolkit's value iteration to max |Δ| < 1e-12.
  const FiniteMdp mdp = mdp::sutton_barto_gridworld_3_5();
  const Values v = tabular::value_iteration(mdp, {.gamma = 0.9, .theta = 1e-12}).values;
  const std::string all = "udlr";
  expect_picture(mdp, greedy_actions(mdp, v, 0.9, 1e-9),
                 {"r",  all,  "l",  all, "l",  "ur", "u",  "ul", "l", "l",  "ur", "u", "ul",
                  "ul", "ul", "ur", "u", "ul", "ul", "ul", "ur", "u", "ul", "ul", "ul"},
                 "Figure 3.5: v* is about 22 here, so the tie tolerance is relative");
}

}  // namespace
}  // namespace rl::exercises
