// An agent written outside the library runs through run_experiment next to the built-in ones.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "bandits/agents.hpp"
#include "bandits/experiment.hpp"
#include "core/errors.hpp"
#include "core/rng.hpp"

namespace rl::bandits {
namespace {

// Always pulls one fixed arm and learns nothing: its curves are known in closed form.
class FixedArm {
 public:
  FixedArm(int arms, int arm) : estimates_(static_cast<std::size_t>(arms), 0.0), arm_(arm) {}
  int select(Rng&) const { return arm_; }
  ArmUpdate update(int arm, double reward) { return {.arm = arm, .reward = reward}; }
  void reset() {}
  std::string name() const { return "always " + std::to_string(arm_); }
  const std::vector<double>& estimates() const { return estimates_; }
  int arms() const { return static_cast<int>(estimates_.size()); }

 private:
  std::vector<double> estimates_;
  int arm_;
};

// A student's ε-greedy that forwards to the built-in one: the same numbers prove that going
// through the type-erased Agent changes nothing.
class Wrapped {
 public:
  explicit Wrapped(EpsilonGreedy inner) : inner_(std::move(inner)) {}
  int select(Rng& rng) { return inner_.select(rng); }
  ArmUpdate update(int arm, double reward) { return inner_.update(arm, reward); }
  void reset() { inner_.reset(); }
  std::string name() const { return "wrapped " + inner_.name(); }
  const std::vector<double>& estimates() const { return inner_.estimates(); }
  int arms() const { return inner_.arms(); }

 private:
  EpsilonGreedy inner_;
};

static_assert(BanditAgent<FixedArm> && BanditAgent<Wrapped> && BanditAgent<Agent>);

TEST(CustomAgent, FixedArmCurvesMatchTheTestbedsDrawnByHand) {
  // Pseudo-regret of "always arm 0" at step t is t (μ* − q*(0)) in each run, and %-optimal is
  // 1[arm 0 is best]. The testbeds are redrawn here from the seeds experiment.hpp documents.
  const int k = 4;
  const int runs = 30;
  const int steps = 20;
  const std::uint64_t seed = 5;
  const ExperimentResult r =
      run_experiment({.arms = k}, {EpsilonGreedy(k, {.epsilon = 0.1}), FixedArm(k, 0)},
                     {.runs = runs, .steps = steps, .seed = seed, .threads = 2});
  double gap = 0.0;
  double best = 0.0;
  for (int run = 0; run < runs; ++run) {
    Rng testbed_rng(derive_seed(derive_seed(seed, static_cast<std::uint64_t>(run)), 0));
    const Testbed bed = make_testbed({.arms = k}, testbed_rng);
    gap += bed.optimal_mean() - bed.mean(0);
    best += bed.is_optimal(0) ? 1.0 : 0.0;
  }
  ASSERT_EQ(r.agents.size(), 2u);
  EXPECT_EQ(r.agents[1].name, "always 0");
  for (int t = 1; t <= steps; ++t) {
    const auto i = static_cast<std::size_t>(t - 1);
    EXPECT_NEAR(r.agents[1].pseudo_regret.mean[i], t * gap / runs, 1e-9) << "step " << t;
    EXPECT_NEAR(r.agents[1].optimal.mean[i], best / runs, 1e-12) << "step " << t;
  }
}

TEST(CustomAgent, AWrappedBuiltInGivesTheBuiltInsNumbersBitForBit) {
  const EpsilonGreedy eps(10, {.epsilon = 0.1});
  const ExperimentOptions options{.runs = 50, .steps = 200, .seed = 3, .threads = 2};
  const ExperimentResult plain = run_experiment({}, {eps}, options);
  const ExperimentResult wrapped = run_experiment({}, {Wrapped(eps)}, options);
  EXPECT_EQ(plain.agents[0].reward.mean, wrapped.agents[0].reward.mean);
  EXPECT_EQ(plain.agents[0].regret.mean, wrapped.agents[0].regret.mean);
  EXPECT_EQ(plain.agents[0].optimal.mean, wrapped.agents[0].optimal.mean);
  EXPECT_EQ(wrapped.agents[0].name, "wrapped eps-greedy 0.1");
}

TEST(CustomAgent, TheAgentValueForwardsAndCopiesDeeply) {
  Agent a = Ucb(3, {.c = 1.0});
  Rng rng = make_rng(1, 0);
  EXPECT_EQ(a.arms(), 3);
  const ArmUpdate u = a.update(2, 1.5);
  EXPECT_EQ(u.arm, 2);
  EXPECT_DOUBLE_EQ(a.estimates()[2], 1.5);  // sample average of one reward
  Agent copy = a;
  copy.update(2, 0.5);
  EXPECT_DOUBLE_EQ(a.estimates()[2], 1.5);  // the original is untouched
  EXPECT_DOUBLE_EQ(copy.estimates()[2], 1.0);
  ASSERT_NE(copy.get_if<Ucb>(), nullptr);
  EXPECT_EQ(copy.get_if<EpsilonGreedy>(), nullptr);
  EXPECT_GE(a.select(rng), 0);
  EXPECT_FALSE(a.needs_unit_rewards());
  EXPECT_TRUE(Agent(BetaThompson(3)).needs_unit_rewards());
}

TEST(CustomAgent, ArmCountIsCheckedForCustomAgentsToo) {
  EXPECT_THROW(run_experiment({.arms = 5}, {FixedArm(4, 0)}, {.runs = 2, .steps = 3}),
               InvalidOption);
}

}  // namespace
}  // namespace rl::bandits
