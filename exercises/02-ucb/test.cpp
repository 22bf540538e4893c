// Checks of exercise 02, from one bound by hand to Figure 2.4.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include "bandits/epsilon_greedy.hpp"
#include "bandits/experiment.hpp"
#include "bandits/sampling.hpp"
#include "bandits/ucb.hpp"
#include "exercises/02-ucb/student_agent.hpp"
#include "exercises/02-ucb/ucb.hpp"
#include "exercises/support/exercise.hpp"

namespace rl::exercises {
namespace {

// ---------------------------------------------------------------------------------------------
// ucb_bound

TEST(UcbBound, IsEquation2_10ByHand) {
  // Q = 1, N = 4, t = 10, c = 2: 1 + 2 sqrt(ln 10 / 4) = 1 + sqrt(ln 10) = 1 + sqrt(2.302585)
  // = 2.517427.
  EXPECT_NEAR(ucb_bound(1.0, 4, 10, 2.0), 2.5174271293851467, 1e-12)
      << hint("Q_t(a) + c sqrt(ln t / N_t(a)): here 1 + 2 sqrt(ln 10 / 4)");
}

TEST(UcbBound, TheBonusIsTheSquareRootOfLnTOverN) {
  // Q = 0, N = 25, t = 100, c = 1: sqrt(ln 100 / 25) = sqrt(4.605170 / 25) = sqrt(0.184207)
  // = 0.429193. The usual slips give sqrt(ln(100/25)) = 1.177, sqrt(ln 100) / 25 = 0.086 and
  // ln 100 / 25 = 0.184.
  EXPECT_NEAR(ucb_bound(0.0, 25, 100, 1.0), 0.42919320525786947, 1e-12) << hint(
      "the square root is over the whole ratio ln t / N_t(a): sqrt(std::log(t) / n); "
      "not ln(t / n), not sqrt(ln t) / n. Mind the integer division: t and n are ints");
}

TEST(UcbBound, WithCZeroItIsTheEstimate) {
  EXPECT_DOUBLE_EQ(ucb_bound(0.7, 3, 50, 0.0), 0.7)
      << hint("with c = 0 there is no exploration bonus: the bound is Q_t(a) itself");
  EXPECT_DOUBLE_EQ(ucb_bound(-1.25, 1, 1, 2.0), -1.25)
      << hint("at t = 1, ln t = 0: the bonus of a tried arm is 0 (and t is not shifted by one)");
}

TEST(UcbBound, AnUntriedArmIsMaximizing) {
  for (int t : {1, 2, 10, 1000}) {
    const double b = ucb_bound(-3.0, 0, t, 2.0);
    EXPECT_TRUE(std::isinf(b) && b > 0.0)
        << "ucb_bound(q = -3, n = 0, t = " << t << ", c = 2) = " << b
        << hint(
               "S&B §2.7: an arm with N_t(a) = 0 is considered maximizing; return "
               "std::numeric_limits<double>::infinity() before dividing by n");
  }
}

// The toolkit's rl::bandits::Ucb on a fixed sequence of pulls and rewards: at every step, the
// bound of every arm must equal Ucb::bound (the same formula, computed as c sqrt(ln t) / sqrt N).
TEST(UcbBound, EqualsTheToolkitsBoundAtEveryStep) {
  const int k = 4;
  const double c = 1.5;
  bandits::Ucb ucb(k, {.c = c});
  std::vector<double> q(k, 0.0);
  std::vector<int> n(k, 0);
  for (int step = 0; step < 60; ++step) {
    const int t = ucb.steps() + 1;
    for (int a = 0; a < k; ++a) {
      const auto i = static_cast<std::size_t>(a);
      const double mine = ucb_bound(ucb.estimates()[i], ucb.counts()[i], t, c);
      const double toolkit = ucb.bound(a);
      if (std::isinf(toolkit)) {
        ASSERT_TRUE(std::isinf(mine) && mine > 0.0)
            << "arm " << a << " at t = " << t << " is untried"
            << hint("an untried arm's bound is +infinity");
      } else {
        ASSERT_NEAR(mine, toolkit, 1e-12 * std::max(1.0, std::abs(toolkit)))
            << "arm " << a << " at t = " << t << ": Q = " << ucb.estimates()[i]
            << ", N = " << ucb.counts()[i]
            << hint("the toolkit's Ucb::bound disagrees: Q + c sqrt(ln t / N)");
      }
    }
    // A fixed, arbitrary schedule of arms (arm 3 rarely) and rewards.
    const int arm = step % 7 == 0 ? 3 : step % 3;
    ucb.update(arm, std::sin(step) + 0.25 * arm);
  }
}

// ---------------------------------------------------------------------------------------------
// ucb_select

TEST(UcbSelect, TakesAnUntriedArmFirst) {
  Rng rng = make_rng(3);
  const std::vector<double> q = {5.0, 0.0, 0.0};
  const std::vector<int> n = {3, 0, 2};
  for (int i = 0; i < 100; ++i) {
    ASSERT_EQ(ucb_select(q, n, 6, 2.0, rng), 1) << hint(
        "arm 1 was never pulled: its bound is +infinity, larger than arm 0's "
        "5 + 2 sqrt(ln 6 / 3) = 6.55");
  }
}

// Frequencies of the arms over `draws` selections.
std::vector<double> frequencies(const std::vector<double>& q, const std::vector<int>& n, int t,
                                double c, int draws) {
  Rng rng = make_rng(11);
  std::vector<double> f(q.size(), 0.0);
  for (int i = 0; i < draws; ++i) {
    const int a = ucb_select(q, n, t, c, rng);
    if (a < 0 || a >= static_cast<int>(q.size())) {
      ADD_FAILURE() << "ucb_select returned arm " << a << " of " << q.size()
                    << hint("arms are numbered 0 .. k − 1");
      return f;
    }
    f[static_cast<std::size_t>(a)] += 1.0 / draws;
  }
  return f;
}

TEST(UcbSelect, TriesTheUntriedArmsInRandomOrder) {
  // Arms 0, 2 and 3 are untried (all +infinity): each should be picked a third of the time.
  // 30,000 draws: standard deviation sqrt((1/3)(2/3) / 30000) = 0.0027; the tolerance 0.015 is
  // more than five of them.
  const std::vector<double> f = frequencies({0.0, 0.0, 0.0, 0.0}, {0, 2, 0, 0}, 3, 2.0, 30'000);
  for (std::size_t a : {0u, 2u, 3u}) {
    EXPECT_NEAR(f[a], 1.0 / 3.0, 0.015)
        << "arm " << a
        << hint(
               "several untried arms tie at +infinity: break the tie uniformly at random "
               "(rl::bandits::ArgmaxTies or rl::bandits::argmax_random_tie), or the first "
               "steps always pull the arms in the same order");
  }
  EXPECT_EQ(f[1], 0.0) << hint("arm 1 has been tried; the untried arms come first");
}

TEST(UcbSelect, FollowsTheBoundNotTheEstimate) {
  Rng rng = make_rng(5);
  // t = 101, Q = (1.0, 0.8), N = (100, 1). With c = 2 the bounds are
  //   1 + 2 sqrt(ln 101 / 100) = 1.4297   and   0.8 + 2 sqrt(ln 101 / 1) = 5.0966,
  // so the rarely tried arm 1 wins; with c = 0.1 they are 1.0215 and 1.0148, and arm 0 wins.
  EXPECT_EQ(ucb_select({1.0, 0.8}, {100, 1}, 101, 2.0, rng), 1) << hint(
      "arm 1 has a lower Q but was tried only once: its bonus 2 sqrt(ln 101) = 4.30 "
      "makes its bound the largest. Take the arg-max of ucb_bound, not of Q");
  EXPECT_EQ(ucb_select({1.0, 0.8}, {100, 1}, 101, 0.1, rng), 0) << hint(
      "with c = 0.1 the bounds are 1.0215 and 1.0148: the small bonus leaves arm 0 "
      "ahead");
}

TEST(UcbSelect, BreaksTiesAtRandom) {
  // Arms 0 and 1 have the same Q and N, so the same bound; arm 2 is lower. 30,000 draws:
  // standard deviation sqrt(0.25 / 30000) = 0.0029; the tolerance 0.015 is five of them.
  const std::vector<double> f = frequencies({0.5, 0.5, 0.2}, {4, 4, 4}, 13, 1.0, 30'000);
  EXPECT_NEAR(f[0], 0.5, 0.015) << hint("arms 0 and 1 tie: each should be picked half the time");
  EXPECT_NEAR(f[1], 0.5, 0.015) << hint("the second of the tied arms must be picked too");
  EXPECT_EQ(f[2], 0.0) << hint("arm 2's bound is lower than the others'");
}

// Your selection next to the toolkit's bounds: along 300 steps of a run (your arms, shared
// rewards), the arm you pick must have the largest of the toolkit's Ucb::bound.
TEST(UcbSelect, PicksAnArmWithTheToolkitsLargestBound) {
  const int k = 5;
  const double c = 2.0;
  bandits::Ucb ucb(k, {.c = c});
  StudentUcb yours(k, c);
  Rng rng = make_rng(21);
  Rng rewards = make_rng(22);
  const std::vector<double> means = {0.2, -0.5, 1.0, 0.9, 0.0};
  for (int step = 1; step <= 300; ++step) {
    const int arm = yours.select(rng);
    ASSERT_TRUE(arm >= 0 && arm < k) << "arm " << arm << hint("arms are numbered 0 .. k − 1");
    double best = -std::numeric_limits<double>::infinity();
    for (int a = 0; a < k; ++a) best = std::max(best, ucb.bound(a));
    const double chosen = ucb.bound(arm);
    ASSERT_TRUE(chosen == best || std::abs(chosen - best) <= 1e-12 * std::abs(best))
        << "at t = " << step << " you picked arm " << arm << " with bound " << chosen
        << ", the largest is " << best
        << hint(
               "select the arm whose Q + c sqrt(ln t / N) is largest, t being the step about "
               "to be taken (1 for the first)");
    const double r = means[static_cast<std::size_t>(arm)] + bandits::standard_normal(rewards);
    ucb.update(arm, r);
    yours.update(arm, r);
  }
}

// ---------------------------------------------------------------------------------------------
// Figure 2.4

TEST(Figure2_4, UcbBeatsEpsilonGreedyAndSpikesAtStep11) {
  // S&B Figure 2.4 on 2000 testbeds of 1000 steps: UCB with c = 2 is above ε-greedy (ε = 0.1)
  // after the first steps and ends near 1.5 against about 1.4. Paired on the same testbeds the
  // gap over steps 101–1000 is about 0.1, many times its standard error (< 0.01).
  const bandits::ExperimentResult r = bandits::run_experiment(
      {}, {StudentUcb(10, 2.0), bandits::EpsilonGreedy(10, {.epsilon = 0.1})},
      {.runs = 2000, .steps = 1000, .seed = 1});
  const std::vector<double>& ucb = r.agents[0].reward.mean;
  const std::vector<double>& eps = r.agents[1].reward.mean;
  auto mean_of = [](const std::vector<double>& v, int from, int to) {  // steps from..to, 1-based
    return std::accumulate(v.begin() + (from - 1), v.begin() + to, 0.0) / (to - from + 1);
  };
  // Steps 1–10 pull every arm once (each is untried, §2.7): the mean reward is E[q*] = 0, with a
  // standard error of sqrt(0.2 / 2000) = 0.01 (a run's 10 rewards average 10 q* and 10 noises).
  EXPECT_NEAR(mean_of(ucb, 1, 10), 0.0, 0.05)
      << hint("in steps 1–10 each arm should be pulled once: an untried arm's bound is +inf");
  // Step 11: every arm has N = 1, so every bonus is 2 sqrt(ln 11) and UCB takes the arm with the
  // best single reward R = q* + noise ~ N(0, 2). E[q* | R] = R / 2, so the expected reward is
  // E[max of 10 N(0, 2)] / 2 = 1.5388 sqrt(2) / 2 = 1.088 (1.5388: the tabulated mean of the
  // largest of 10 standard normals). One step over 2000 runs: standard error about 0.03.
  EXPECT_NEAR(ucb[10], 1.088, 0.12) << hint(
      "at step 11 all counts are 1: the bounds differ only by Q, so the best first "
      "reward is chosen. Check that t is the step being taken (11 here)");
  EXPECT_GT(ucb[10], ucb[9] + 0.5) << hint("the spike of Figure 2.4 at step 11 is missing");
  EXPECT_GT(ucb[10], ucb[11]) << hint("after the spike, the reward drops at step 12");
  EXPECT_GT(mean_of(ucb, 101, 1000), mean_of(eps, 101, 1000) + 0.05)
      << hint("UCB should beat ε-greedy after the first steps (Figure 2.4)");
  EXPECT_NEAR(mean_of(ucb, 901, 1000), 1.5, 0.1)
      << hint("Figure 2.4: UCB with c = 2 reaches an average reward near 1.5 by step 1000");
}

}  // namespace
}  // namespace rl::exercises
