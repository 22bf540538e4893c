// Jack's car rental (S&B Example 4.2): sizes, legal moves, rows summing to 1, r(s,a) and
// p(s'|s,a) against closed forms and a brute-force sum over requests and returns, the variants,
// and policy iteration reproducing the shape of the optimal policy π4 of Figure 4.2.
#include "mdp/jacks_car_rental.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Dense>

namespace rl::mdp {
namespace {

double poisson(double mean, int k) {
  return std::exp(-mean + k * std::log(mean) - std::lgamma(k + 1.0));
}

// E[min(X, cap)] for X ~ Poisson(mean), summed far into the tail.
double expected_min(double mean, int cap) {
  double e = 0.0;
  for (int k = 0; k < 200; ++k) e += poisson(mean, k) * std::min(k, cap);
  return e;
}

const FiniteMdp& book_model() {
  static const FiniteMdp mdp = jacks_car_rental();
  return mdp;
}

double prob_of(const FiniteMdp& mdp, State s, Action a, State next) {
  for (const Outcome& o : mdp.outcomes(s, a)) {
    if (o.next == next) return o.prob;
  }
  return 0.0;
}

double reward_of(const FiniteMdp& mdp, State s, Action a, State next) {
  for (const Outcome& o : mdp.outcomes(s, a)) {
    if (o.next == next) return o.reward;
  }
  return std::nan("");
}

// The book's model is built once per test process; the checks on it are grouped in few tests
// because ctest runs every test in a process of its own.
TEST(JacksCarRental, BookModelSizesMovesRowsAndHandComputedCases) {
  const FiniteMdp& mdp = book_model();
  EXPECT_EQ(mdp.num_states(), 441);
  EXPECT_EQ(mdp.num_actions(), 11);
  EXPECT_EQ(mdp.action_name(0), "-5");
  EXPECT_EQ(mdp.action_name(5), "0");
  EXPECT_EQ(mdp.action_name(10), "+5");
  EXPECT_EQ(mdp.state_name(jacks_state(7, 12)), "(7, 12)");
  EXPECT_DOUBLE_EQ(mdp.gamma(), 0.9);
  EXPECT_TRUE(mdp.terminal_states().empty());
  EXPECT_EQ(jacks_state(7, 12), 7 * 21 + 12);
  EXPECT_EQ(jacks_counts(jacks_state(7, 12)).cars_1, 7);
  EXPECT_EQ(jacks_counts(jacks_state(7, 12)).cars_2, 12);
  // (2, 3): moves −3..+2, i.e. actions 2..7.
  const auto legal = mdp.legal_actions(jacks_state(2, 3));
  EXPECT_EQ(std::vector<Action>(legal.begin(), legal.end()),
            (std::vector<Action>{2, 3, 4, 5, 6, 7}));
  EXPECT_EQ(mdp.legal_actions(jacks_state(0, 0)).size(), 1u);
  EXPECT_EQ(mdp.legal_actions(jacks_state(20, 20)).size(), 11u);
  // Figure 4.2 draws n1 upwards: (20, 0) is the top-left cell.
  ASSERT_TRUE(mdp.grid().has_value());
  EXPECT_EQ(mdp.grid()->cell_state[0], jacks_state(20, 0));

  // Every row sums to 1, with distinct next states and r(s,a) = Σ p r.
  for (State s = 0; s < mdp.num_states(); ++s) {
    for (Action a : mdp.legal_actions(s)) {
      double total = 0.0;
      double reward = 0.0;
      std::vector<bool> seen(441, false);
      for (const Outcome& o : mdp.outcomes(s, a)) {
        EXPECT_GT(o.prob, 0.0);
        EXPECT_FALSE(seen[static_cast<std::size_t>(o.next)]) << "duplicate next state";
        seen[static_cast<std::size_t>(o.next)] = true;
        total += o.prob;
        reward += o.prob * o.reward;
      }
      ASSERT_NEAR(total, 1.0, 1e-9) << mdp.state_name(s) << " " << mdp.action_name(a);
      ASSERT_NEAR(reward, mdp.expected_reward(s, a), 1e-9);
    }
  }
  EXPECT_LE(mdp.num_outcomes(), 441 * 11 * 441);

  const Action stay = jacks_action(0);
  // No cars: nothing to rent; tomorrow's cars are the returns, Poisson(3) and Poisson(2).
  EXPECT_DOUBLE_EQ(mdp.expected_reward(jacks_state(0, 0), stay), 0.0);
  EXPECT_NEAR(prob_of(mdp, jacks_state(0, 0), stay, jacks_state(0, 0)), std::exp(-5.0), 1e-15);
  EXPECT_NEAR(prob_of(mdp, jacks_state(0, 0), stay, jacks_state(3, 2)),
              poisson(3, 3) * poisson(2, 2), 1e-15);
  // One car at 1: rented unless there is no request, 10·(1 − e^{−3}). Ending at (0, 0) needs the
  // rental and no returns, and its reward is then exactly 10.
  EXPECT_NEAR(mdp.expected_reward(jacks_state(1, 0), stay), 10.0 * (1.0 - std::exp(-3.0)), 1e-12);
  EXPECT_NEAR(prob_of(mdp, jacks_state(1, 0), stay, jacks_state(0, 0)),
              (1.0 - std::exp(-3.0)) * std::exp(-3.0) * std::exp(-2.0), 1e-15);
  EXPECT_NEAR(reward_of(mdp, jacks_state(1, 0), stay, jacks_state(0, 0)), 10.0, 1e-12);
  // Full lots: 10·(E[min(X3, 20)] + E[min(X4, 20)]), just below 70.
  EXPECT_NEAR(mdp.expected_reward(jacks_state(20, 20), stay),
              10.0 * (expected_min(3, 20) + expected_min(4, 20)), 1e-9);
  // Moving 5 from (5, 0) costs $10 and leaves (0, 5).
  EXPECT_NEAR(mdp.expected_reward(jacks_state(5, 0), jacks_action(5)),
              -10.0 + 10.0 * expected_min(4, 5), 1e-9);
  // Moving 5 from (20, 20): location 2 keeps 20, the 5 extra cars vanish (still paid for).
  EXPECT_NEAR(mdp.expected_reward(jacks_state(20, 20), jacks_action(5)),
              -10.0 + 10.0 * (expected_min(3, 15) + expected_min(4, 20)), 1e-9);
}

// A whole row by brute force: every request and return count up to 40 (the rest has mass
// < 1e-20), simulated the way the book tells the story.
TEST(JacksCarRental, RowMatchesBruteForceOverRequestsAndReturns) {
  const FiniteMdp& mdp = book_model();
  const int n1 = 7, n2 = 12, move = -3;
  std::map<State, std::pair<double, double>> expected;  // next -> (prob, prob·reward)
  const int m1 = std::min(n1 - move, 20), m2 = std::min(n2 + move, 20);
  double p3[41], p4[41], p2[41];
  for (int k = 0; k <= 40; ++k) {
    p3[k] = poisson(3, k);
    p4[k] = poisson(4, k);
    p2[k] = poisson(2, k);
  }
  for (int q1 = 0; q1 <= 40; ++q1) {
    for (int q2 = 0; q2 <= 40; ++q2) {
      const double pq = p3[q1] * p4[q2];
      const int rent1 = std::min(q1, m1), rent2 = std::min(q2, m2);
      const double reward = 10.0 * (rent1 + rent2) - 2.0 * 3;
      for (int r1 = 0; r1 <= 40; ++r1) {
        for (int r2 = 0; r2 <= 40; ++r2) {
          const double p = pq * p3[r1] * p2[r2];
          const State next =
              jacks_state(std::min(m1 - rent1 + r1, 20), std::min(m2 - rent2 + r2, 20));
          expected[next].first += p;
          expected[next].second += p * reward;
        }
      }
    }
  }
  const State s = jacks_state(n1, n2);
  const Action a = jacks_action(move);
  EXPECT_EQ(mdp.outcomes(s, a).size(), expected.size());
  double r = 0.0;
  for (const auto& [next, pr] : expected) {
    EXPECT_NEAR(prob_of(mdp, s, a, next), pr.first, 1e-12) << mdp.state_name(next);
    if (pr.first > 1e-10) {
      EXPECT_NEAR(reward_of(mdp, s, a, next), pr.second / pr.first, 1e-6) << mdp.state_name(next);
    }
    r += pr.second;
  }
  EXPECT_NEAR(mdp.expected_reward(s, a), r, 1e-9);
}

TEST(JacksCarRental, ConstantReturnsVariant) {
  const FiniteMdp mdp = jacks_car_rental({.constant_returns = true});
  // From (0, 0): nothing rented, 3 and 2 cars come back for sure.
  const auto o = mdp.outcomes(jacks_state(0, 0), jacks_action(0));
  ASSERT_EQ(o.size(), 1u);
  EXPECT_EQ(o[0].next, jacks_state(3, 2));
  // From (20, 20): 20 − rented + 3 is ≥ 20 whenever at most 3 cars are rented.
  const double p_at_most_3 = poisson(3, 0) + poisson(3, 1) + poisson(3, 2) + poisson(3, 3);
  double p_first_full = 0.0;
  for (const Outcome& x : mdp.outcomes(jacks_state(20, 20), jacks_action(0))) {
    if (jacks_counts(x.next).cars_1 == 20) p_first_full += x.prob;
  }
  EXPECT_NEAR(p_first_full, p_at_most_3, 1e-12);
  // Tomorrow's counts are at least the returns: n1' ≥ 3, n2' ≥ 2, so at most 18·19 outcomes.
  for (int k = 0; k < mdp.num_pairs(); ++k) {
    EXPECT_LE(mdp.pair_outcomes(k).size(), 18u * 19u);
    for (const Outcome& x : mdp.pair_outcomes(k)) {
      EXPECT_GE(jacks_counts(x.next).cars_1, 3);
      EXPECT_GE(jacks_counts(x.next).cars_2, 2);
    }
  }
  EXPECT_THROW(jacks_car_rental({.return_mean_1 = 2.5, .constant_returns = true}), InvalidOption);
}

// Exercise 4.7 on a smaller lot (12 cars: the same rules, a faster build).
TEST(JacksCarRental, Exercise47FreeShuttleAndParking) {
  const int m = 12;
  const FiniteMdp mdp = jacks_car_rental({.max_cars = m, .exercise_4_7 = true});
  // One car 1 → 2 is free; nobody keeps more than 10 cars.
  EXPECT_NEAR(mdp.expected_reward(jacks_state(10, 0, m), jacks_action(1)),
              10.0 * (expected_min(3, 9) + expected_min(4, 1)), 1e-9);
  // Moving 2 the other way costs $4.
  EXPECT_NEAR(mdp.expected_reward(jacks_state(0, 5, m), jacks_action(-2)),
              -4.0 + 10.0 * (expected_min(3, 2) + expected_min(4, 3)), 1e-9);
  // Full lots: $4 parking at each location.
  EXPECT_NEAR(mdp.expected_reward(jacks_state(m, m, m), jacks_action(0)),
              -8.0 + 10.0 * (expected_min(3, m) + expected_min(4, m)), 1e-9);
  // 1 from (12, 0): free, but 11 cars stay at location 1 (parking $4).
  EXPECT_NEAR(mdp.expected_reward(jacks_state(m, 0, m), jacks_action(1)),
              -4.0 + 10.0 * (expected_min(3, 11) + expected_min(4, 1)), 1e-9);
  // 3 from (12, 0): two paid ($4), 9 and 3 cars overnight (no parking).
  EXPECT_NEAR(mdp.expected_reward(jacks_state(m, 0, m), jacks_action(3)),
              -4.0 + 10.0 * (expected_min(3, 9) + expected_min(4, 3)), 1e-9);
}

TEST(JacksCarRental, BadOptionsAreRejected) {
  try {
    jacks_car_rental({.max_cars = 0});
    FAIL() << "expected InvalidOption";
  } catch (const InvalidOption& e) {
    EXPECT_EQ(std::string(e.what()), "jacks_car_rental: max_cars 0 is out of range [1, 30]");
  }
  EXPECT_THROW(jacks_car_rental({.max_cars = 4, .max_move = 5}), InvalidOption);
  EXPECT_THROW(jacks_car_rental({.request_mean_2 = -1.0}), InvalidOption);
  EXPECT_THROW(jacks_car_rental({.move_cost = std::nan("")}), InvalidOption);
  EXPECT_THROW(jacks_state(21, 0), InvalidOption);
}

// Policy iteration from "move 0" (exact evaluation by a dense solve, written here) is stable
// after a handful of improvements, as in the book (π4 is optimal), and its policy has the shape
// of π4 in Figure 4.2: move 5 cars out of a full location 1 into an empty location 2, move cars
// back (a negative move) in the opposite corner, move none when both are empty.
TEST(JacksCarRental, PolicyIterationReproducesFigure42) {
  const FiniteMdp& mdp = book_model();
  const int n = mdp.num_states();
  const double gamma = 0.9;
  std::vector<Action> policy(static_cast<std::size_t>(n), jacks_action(0));
  Eigen::VectorXd v;
  int iterations = 0;
  for (bool stable = false; !stable && iterations < 10; ++iterations) {
    Eigen::MatrixXd a = Eigen::MatrixXd::Identity(n, n);
    Eigen::VectorXd r(n);
    for (State s = 0; s < n; ++s) {
      const Action act = policy[static_cast<std::size_t>(s)];
      r[s] = mdp.expected_reward(s, act);
      for (const Outcome& o : mdp.outcomes(s, act)) a(s, o.next) -= gamma * o.prob;
    }
    v = a.partialPivLu().solve(r);
    stable = true;
    for (State s = 0; s < n; ++s) {
      Action best = policy[static_cast<std::size_t>(s)];
      double best_q = -1e300;
      for (Action act : mdp.legal_actions(s)) {
        double q = mdp.expected_reward(s, act);
        for (const Outcome& o : mdp.outcomes(s, act)) q += gamma * o.prob * v[o.next];
        if (q > best_q + 1e-9) {
          best_q = q;
          best = act;
        }
      }
      if (best != policy[static_cast<std::size_t>(s)]) stable = false;
      policy[static_cast<std::size_t>(s)] = best;
    }
  }
  EXPECT_LE(iterations, 6);
  // Bounds from outside: at most 3 + 4 rentals a day on average, so v* < 70 / (1 − 0.9) = 700;
  // the v4 plot of Figure 4.2 spans roughly 420..612 (this exact model gives 421..637).
  EXPECT_GT(v.minCoeff(), 400.0);
  EXPECT_LT(v.maxCoeff(), 700.0);
  // Cells read off π4 in Figure 4.2: 5 out of a full location 1 into an empty location 2, cars
  // moved back in the opposite corner, none when both are empty.
  EXPECT_EQ(policy[static_cast<std::size_t>(jacks_state(20, 0))], jacks_action(5));
  EXPECT_LT(policy[static_cast<std::size_t>(jacks_state(0, 20))], jacks_action(0));
  EXPECT_EQ(policy[static_cast<std::size_t>(jacks_state(0, 0))], jacks_action(0));

  // The whole 21×21 policy, against value iteration computed here (a different algorithm on the
  // same model), since not every cell of the printed figure can be read with certainty. Value
  // iteration from v = 0 until a sweep changes no value by more than 1e-11: then
  // ‖v − v*‖ ≤ 1e-11·γ/(1 − γ) ≈ 1e-10. Every cell's policy-iteration action must be the greedy
  // action of v*; where two actions are within 1e-6 of each other (a tie up to rounding) it must
  // be one of them.
  Eigen::VectorXd w = Eigen::VectorXd::Zero(n);
  auto q_of = [&](const Eigen::VectorXd& values, State s, Action act) {
    double q = mdp.expected_reward(s, act);
    for (const Outcome& o : mdp.outcomes(s, act)) q += gamma * o.prob * values[o.next];
    return q;
  };
  for (int sweep = 0; sweep < 1000; ++sweep) {
    double delta = 0.0;
    for (State s = 0; s < n; ++s) {
      double best = -1e300;
      for (Action act : mdp.legal_actions(s)) best = std::max(best, q_of(w, s, act));
      delta = std::max(delta, std::abs(best - w[s]));
      w[s] = best;
    }
    if (delta < 1e-11) break;
  }
  EXPECT_LT((w - v).cwiseAbs().maxCoeff(), 1e-8);
  int decided = 0;
  for (int n1 = 0; n1 <= 20; ++n1) {
    for (int n2 = 0; n2 <= 20; ++n2) {
      const State s = jacks_state(n1, n2);
      double best_q = -1e300;
      for (Action act : mdp.legal_actions(s)) best_q = std::max(best_q, q_of(w, s, act));
      int near_best = 0;
      for (Action act : mdp.legal_actions(s)) {
        if (q_of(w, s, act) > best_q - 1e-6) ++near_best;
      }
      const Action chosen = policy[static_cast<std::size_t>(s)];
      EXPECT_GT(q_of(w, s, chosen), best_q - 1e-6) << "n1 " << n1 << " n2 " << n2;
      if (near_best == 1) ++decided;
    }
  }
  // Almost every cell has a unique greedy action, so the check above pins the policy down.
  EXPECT_GE(decided, 430);
}

}  // namespace
}  // namespace rl::mdp
