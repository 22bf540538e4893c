// Sum tree: prefix-sum search by hand, updates, and proportional sampling (chi-square).
#include "deep/sum_tree.hpp"

#include <gtest/gtest.h>

#include <array>
#include <stdexcept>
#include <vector>

#include "core/errors.hpp"
#include "core/rng.hpp"

namespace rl::deep {
namespace {

TEST(SumTree, FindsThePrefixSumByHand) {
  // p = (1, 2, 3, 4): cumulative ranges [0,1) [1,3) [3,6) [6,10).
  SumTree tree(4);
  for (int i = 0; i < 4; ++i) tree.update(i, i + 1.0);
  EXPECT_DOUBLE_EQ(tree.total(), 10.0);
  EXPECT_EQ(tree.find(0.0), 0);
  EXPECT_EQ(tree.find(0.999), 0);
  EXPECT_EQ(tree.find(1.0), 1);
  EXPECT_EQ(tree.find(2.999), 1);
  EXPECT_EQ(tree.find(3.0), 2);
  EXPECT_EQ(tree.find(5.999), 2);
  EXPECT_EQ(tree.find(6.0), 3);
  EXPECT_EQ(tree.find(9.999), 3);
  // Out of range: clamped to the first and the last leaf.
  EXPECT_EQ(tree.find(-1.0), 0);
  EXPECT_EQ(tree.find(10.0), 3);
  EXPECT_EQ(tree.find(1e9), 3);
}

TEST(SumTree, NonPowerOfTwoCapacityAndEmptyLeavesAreSkipped) {
  // Capacity 5 (8 leaves inside): p = (0, 2, 0, 1, 0). Ranges: slot 1 [0,2), slot 3 [2,3).
  SumTree tree(5);
  EXPECT_EQ(tree.capacity(), 5);
  tree.update(1, 2.0);
  tree.update(3, 1.0);
  EXPECT_DOUBLE_EQ(tree.total(), 3.0);
  EXPECT_EQ(tree.find(0.0), 1);  // slot 0 has priority 0: never found, even at u = 0
  EXPECT_EQ(tree.find(1.5), 1);
  EXPECT_EQ(tree.find(2.0), 3);
  EXPECT_EQ(tree.find(2.999), 3);
  EXPECT_EQ(tree.find(3.0), 3);  // u = total (rounding): the last non-empty slot, not slot 4
  EXPECT_EQ(tree.find(100.0), 3);
}

TEST(SumTree, UpdatesReplaceAndTheSumsDoNotDrift) {
  SumTree tree(3);
  tree.update(0, 0.1);
  tree.update(1, 0.2);
  tree.update(2, 0.3);
  EXPECT_NEAR(tree.total(), 0.6, 1e-15);
  tree.update(1, 5.0);
  EXPECT_DOUBLE_EQ(tree.priority(1), 5.0);
  EXPECT_NEAR(tree.total(), 5.4, 1e-15);
  // A million alternating updates: the root is recomputed from its children, so it equals the
  // sum of the final leaves exactly (a running "+= new − old" would accumulate rounding error).
  Rng rng = make_rng(3);
  for (int k = 0; k < 1000000; ++k) tree.update(k % 3, uniform01(rng) * 1e3);
  EXPECT_EQ(tree.total(), (tree.priority(0) + tree.priority(1)) + tree.priority(2));
}

TEST(SumTree, RejectsBadArguments) {
  EXPECT_THROW(SumTree(0), InvalidOption);
  SumTree tree(2);
  EXPECT_THROW(tree.update(2, 1.0), std::out_of_range);
  EXPECT_THROW(tree.update(-1, 1.0), std::out_of_range);
  EXPECT_THROW(tree.update(0, -1.0), std::invalid_argument);
  EXPECT_THROW(tree.update(0, std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  EXPECT_THROW(tree.update(0, std::numeric_limits<double>::infinity()), std::invalid_argument);
}

// Pearson's chi-square statistic of counts against probabilities.
double chi_square(const std::vector<int>& counts, const std::vector<double>& probabilities,
                  int draws) {
  double chi2 = 0.0;
  for (std::size_t i = 0; i < counts.size(); ++i) {
    if (probabilities[i] == 0.0) continue;
    const double expected = draws * probabilities[i];
    chi2 += (counts[i] - expected) * (counts[i] - expected) / expected;
  }
  return chi2;
}

TEST(SumTree, SamplesProportionallyToThePriorities) {
  // Ten slots with p = (1, 2, …, 10) except slot 4, which is 0 and must never be drawn; so nine
  // categories and 8 degrees of freedom. u ~ U[0, total), i = find(u), 200,000 draws at seed 11.
  // The 99.9% quantile of χ²(8) is 26.12: a correct sampler exceeds it with probability 0.001
  // (at this fixed seed the test is deterministic; the threshold says how surprising a failure
  // would be). A wrong mapping moves whole units of probability between slots: shifting slot
  // boundaries by one slot gives χ² in the tens of thousands, as the uniform check below shows.
  constexpr int kSlots = 10;
  constexpr int kDraws = 200000;
  SumTree tree(kSlots);
  std::vector<double> probability(kSlots);
  for (int i = 0; i < kSlots; ++i) {
    const double p = i == 4 ? 0.0 : i + 1.0;
    tree.update(i, p);
    probability[static_cast<std::size_t>(i)] = p / 50.0;  // Σ = 55 − 5 = 50
  }
  ASSERT_DOUBLE_EQ(tree.total(), 50.0);
  Rng rng = make_rng(11);
  std::vector<int> counts(kSlots, 0);
  for (int k = 0; k < kDraws; ++k)
    ++counts[static_cast<std::size_t>(tree.find(uniform01(rng) * tree.total()))];
  EXPECT_EQ(counts[4], 0);
  EXPECT_LT(chi_square(counts, probability, kDraws), 26.12);
  // The same counts are far from uniform over the nine non-empty slots: the test can fail.
  std::vector<double> uniform(kSlots, 1.0 / 9.0);
  uniform[4] = 0.0;
  EXPECT_GT(chi_square(counts, uniform, kDraws), 1000.0);
}

}  // namespace
}  // namespace rl::deep
