#include "bandits/ucb.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "core/rng.hpp"

namespace rl::bandits {
namespace {

TEST(Ucb, PullsEveryArmOnceBeforeUsingTheBound) {
  // Whatever the rewards (a huge one on the first arm), the first 10 selections are a
  // permutation of the 10 arms: an untried arm counts as maximizing.
  Rng rng = make_rng(1);
  for (int trial = 0; trial < 20; ++trial) {
    Ucb agent(10, {.c = 2.0});
    std::vector<int> seen;
    for (int t = 0; t < 10; ++t) {
      const int arm = agent.select(rng);
      seen.push_back(arm);
      agent.update(arm, t == 0 ? 100.0 : -1.0);
    }
    std::sort(seen.begin(), seen.end());
    for (int a = 0; a < 10; ++a) ASSERT_EQ(seen[a], a);
  }
}

TEST(Ucb, FirstArmIsUniformAmongUntried) {
  // The order of the initial pulls is random: the first arm is uniform over 5 arms.
  // 5000 fresh agents; chi-square with 4 degrees of freedom, 18.5 at p = 0.001.
  Rng rng = make_rng(2);
  std::vector<int> count(5, 0);
  for (int i = 0; i < 5000; ++i) ++count[Ucb(5).select(rng)];
  double chi2 = 0.0;
  for (int c : count) chi2 += (c - 1000.0) * (c - 1000.0) / 1000.0;
  EXPECT_LT(chi2, 18.5);
}

TEST(Ucb, BoundIsEquation2_10ByHand) {
  // Rewards: arm 0 → 1; arm 1 → 0 then 1 (Q = 0.5, N = 2); arm 2 → 0.5. Next step t = 5, c = 2:
  //   arm 0: 1   + 2 sqrt(ln 5 / 1) = 3.5372725
  //   arm 1: 0.5 + 2 sqrt(ln 5 / 2) = 2.2941226
  //   arm 2: 0.5 + 2 sqrt(ln 5 / 1) = 3.0372725
  Ucb agent(3, {.c = 2.0});
  agent.update(0, 1.0);
  agent.update(1, 0.0);
  agent.update(2, 0.5);
  agent.update(1, 1.0);
  EXPECT_NEAR(agent.bound(0), 3.5372725, 1e-7);
  EXPECT_NEAR(agent.bound(1), 2.2941226, 1e-7);
  EXPECT_NEAR(agent.bound(2), 3.0372725, 1e-7);
  Rng rng = make_rng(3);
  EXPECT_EQ(agent.select(rng), 0);
  // Equal estimates: the less tried arm has the larger bonus and wins.
  Ucb equal(2, {.c = 1.0});
  equal.update(0, 0.5);
  equal.update(0, 0.5);
  equal.update(1, 0.5);
  EXPECT_EQ(equal.select(rng), 1);
}

TEST(Ucb, SelectsTheArgmaxOfTheSqrtBonusNotOfA1OverNBonus) {
  // Arm 0: four rewards of 1.7 (Q = 1.7, N = 4); arm 1: one reward 0 (Q = 0, N = 1); arm 2: two
  // rewards of 0.5 (Q = 0.5, N = 2). Next step t = 8, c = 2, ln 8 = 2.0794415:
  //   arm 0: 1.7 + 2 sqrt(ln 8 / 4) = 3.1420269   (with 1/N: 1.7 + 2 sqrt(ln 8)/4 = 2.4210134)
  //   arm 1: 0   + 2 sqrt(ln 8 / 1) = 2.8840538   (with 1/N:                        2.8840538)
  //   arm 2: 0.5 + 2 sqrt(ln 8 / 2) = 2.5393340   (with 1/N: 0.5 + 2 sqrt(ln 8)/2 = 1.9420269)
  // Eq. 2.10 picks arm 0; a bonus shrinking like 1/N (or c ln t / N) would pick arm 1.
  Ucb agent(3, {.c = 2.0});
  for (int k = 0; k < 4; ++k) agent.update(0, 1.7);
  agent.update(1, 0.0);
  agent.update(2, 0.5);
  agent.update(2, 0.5);
  ASSERT_EQ(agent.steps(), 7);
  EXPECT_NEAR(agent.bound(0), 3.1420269, 1e-7);
  EXPECT_NEAR(agent.bound(1), 2.8840538, 1e-7);
  EXPECT_NEAR(agent.bound(2), 2.5393340, 1e-7);
  Rng rng = make_rng(4);
  for (int k = 0; k < 5; ++k) EXPECT_EQ(agent.select(rng), 0);  // no ties: never random
}

TEST(Ucb, SelectIsTheArgmaxOfBound) {
  // Random states of a 6-armed agent: rewards 0 or 1 (so that equal estimates and equal bounds
  // occur) after 1 to 40 pulls, c from 0.5 to 3. select() must return an arm of the largest
  // bound(), and among the states there must be many where a bonus c·sqrt(ln t)/N (1/N in
  // place of 1/sqrt N) has a different arg-max, so that select() cannot pass with such a bonus.
  Rng rng = make_rng(5);
  int differs = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    Ucb agent(6, {.c = 0.5 + 2.5 * uniform01(rng)});
    const int pulls = 1 + uniform_int(rng, 40);
    for (int k = 0; k < pulls; ++k) {
      agent.update(uniform_int(rng, 6), uniform_int(rng, 2) == 0 ? 0.0 : 1.0);
    }
    double best = -std::numeric_limits<double>::infinity();
    double best_one_over_n = -std::numeric_limits<double>::infinity();
    int arm_one_over_n = -1;
    for (int a = 0; a < 6; ++a) {
      best = std::max(best, agent.bound(a));
      const int n = agent.counts()[static_cast<std::size_t>(a)];
      const double one_over_n =
          n == 0 ? std::numeric_limits<double>::infinity()
                 : agent.estimates()[static_cast<std::size_t>(a)] +
                       agent.options().c * std::sqrt(std::log(agent.steps() + 1.0)) / n;
      if (one_over_n > best_one_over_n) {
        best_one_over_n = one_over_n;
        arm_one_over_n = a;
      }
    }
    const int chosen = agent.select(rng);
    ASSERT_EQ(agent.bound(chosen), best) << "trial " << trial;
    if (agent.bound(arm_one_over_n) < best) ++differs;
  }
  EXPECT_GT(differs, 50);  // 72 of the 2000 states with this seed
}

TEST(Ucb, Ucb1IsSqrtTwo) {
  Ucb agent = Ucb::ucb1(2);
  EXPECT_EQ(agent.name(), "UCB1");
  agent.update(0, 0.25);
  agent.update(1, 0.75);
  // t = 3: μ̂ + sqrt(2 ln 3 / 1) = 0.25 + 1.4823038
  EXPECT_NEAR(agent.bound(0), 0.25 + 1.4823038, 1e-7);
  Ucb fresh(3);
  EXPECT_EQ(fresh.bound(1), std::numeric_limits<double>::infinity());
  EXPECT_EQ(fresh.name(), "UCB c=2");
  EXPECT_THROW(Ucb(3, {.c = -1.0}), InvalidOption);
}

}  // namespace
}  // namespace rl::bandits
