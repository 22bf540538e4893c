// Tie breaking is uniform: the arg-max helper every agent uses.
#include "bandits/agent.hpp"

#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "core/rng.hpp"

namespace rl::bandits {
namespace {

// Pearson's chi-square statistic of `count` against equal expected counts.
double chi_square_uniform(const std::vector<int>& count) {
  double total = 0.0;
  for (int c : count) total += c;
  const double expected = total / static_cast<double>(count.size());
  double chi2 = 0.0;
  for (int c : count) chi2 += (c - expected) * (c - expected) / expected;
  return chi2;
}

TEST(ArgmaxTies, UniqueMaximumNeedsNoRandomNumber) {
  Rng rng = make_rng(1);
  const Rng before = rng;
  EXPECT_EQ(argmax_random_tie({0.1, 0.7, 0.3}, rng), 1);
  EXPECT_EQ(rng, before);  // no random number was drawn
}

TEST(ArgmaxTies, TiesAreBrokenUniformly) {
  // Values {1, 3, 3, 0, 3}: arms 1, 2 and 4 tie. 30 000 draws; for a uniform choice the
  // chi-square statistic (2 degrees of freedom) exceeds 13.8 with probability 0.001. Always
  // taking the first or last tied arm gives 60 000; the naive "replace on >=" gives a bias
  // towards the last arm that is just as visible.
  Rng rng = make_rng(2);
  std::vector<int> count(5, 0);
  for (int i = 0; i < 30000; ++i) ++count[argmax_random_tie({1, 3, 3, 0, 3}, rng)];
  EXPECT_EQ(count[0], 0);
  EXPECT_EQ(count[3], 0);
  EXPECT_LT(chi_square_uniform({count[1], count[2], count[4]}), 13.8);
}

TEST(ArgmaxTies, AllEqualTenArms) {
  // Ten tied arms, 50 000 draws: chi-square with 9 degrees of freedom, 27.9 at p = 0.001.
  Rng rng = make_rng(3);
  std::vector<int> count(10, 0);
  const std::vector<double> zeros(10, 0.0);
  for (int i = 0; i < 50000; ++i) ++count[argmax_random_tie(zeros, rng)];
  EXPECT_LT(chi_square_uniform(count), 27.9);
}

TEST(ArgmaxTies, InfinityTiesToo) {
  Rng rng = make_rng(4);
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<int> count(3, 0);
  for (int i = 0; i < 3000; ++i) ++count[argmax_random_tie({inf, 5.0, inf}, rng)];
  EXPECT_EQ(count[1], 0);
  EXPECT_GT(count[0], 1300);  // 1500 expected, SD 27
  EXPECT_GT(count[2], 1300);
}

}  // namespace
}  // namespace rl::bandits
