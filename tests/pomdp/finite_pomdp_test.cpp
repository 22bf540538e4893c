// FinitePomdp, PomdpBuilder, the belief update and the tiger problem, against hand computation.
#include "pomdp/finite_pomdp.hpp"

#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "pomdp/belief.hpp"
#include "pomdp/problems.hpp"

namespace rl::pomdp {
namespace {

TEST(Tiger, MatchesTheDefinition) {
  const FinitePomdp p = tiger();
  ASSERT_EQ(p.num_states(), 2);
  ASSERT_EQ(p.num_actions(), 3);
  ASSERT_EQ(p.num_observations(), 2);
  EXPECT_DOUBLE_EQ(p.gamma(), 0.95);
  const Action listen = *p.find_action("listen");
  const Action open_left = *p.find_action("open-left");
  const Observation hear_left = *p.find_observation("hear-left");
  EXPECT_DOUBLE_EQ(p.reward(0, listen), -1.0);
  EXPECT_DOUBLE_EQ(p.reward(0, open_left), -100.0);  // the tiger is behind the left door
  EXPECT_DOUBLE_EQ(p.reward(1, open_left), 10.0);
  EXPECT_DOUBLE_EQ(p.observation(listen, 0, hear_left), 0.85);
  EXPECT_DOUBLE_EQ(p.observation(listen, 1, hear_left), 0.15);
  EXPECT_DOUBLE_EQ(p.transition(0, open_left, 1), 0.5);  // opening resets
  EXPECT_DOUBLE_EQ(p.transition(0, listen, 0), 1.0);
  EXPECT_DOUBLE_EQ(p.initial_belief()(0), 0.5);
}

TEST(BeliefUpdate, TwoConsistentListensOnTiger) {
  const FinitePomdp p = tiger();
  const Action listen = *p.find_action("listen");
  const Observation hear_left = *p.find_observation("hear-left");
  const BeliefUpdate once = update_belief(p, p.initial_belief(), listen, hear_left);
  // P(hear-left | b0, listen) = ½·0.85 + ½·0.15 = ½; b′(left) = 0.425 / 0.5 = 0.85.
  EXPECT_NEAR(once.probability, 0.5, 1e-15);
  EXPECT_NEAR(once.belief(0), 0.85, 1e-15);
  const BeliefUpdate twice = update_belief(p, once.belief, listen, hear_left);
  // P = 0.85·0.85 + 0.15·0.15 = 0.745; b″(left) = 0.7225 / 0.745 = 0.969799 (0.85² / (0.85² +
  // 0.15²)).
  EXPECT_NEAR(twice.probability, 0.745, 1e-15);
  EXPECT_NEAR(twice.belief(0), 0.7225 / 0.745, 1e-15);
  EXPECT_NEAR(twice.belief(0), 0.9698, 5e-5);
  EXPECT_NEAR(twice.belief.sum(), 1.0, 1e-15);
  // A contradicting listen brings it back to 0.85.
  const Observation hear_right = *p.find_observation("hear-right");
  EXPECT_NEAR(update_belief(p, twice.belief, listen, hear_right).belief(0), 0.85, 1e-12);
  // Opening a door resets to ½ whatever was believed.
  EXPECT_NEAR(update_belief(p, twice.belief, *p.find_action("open-right"), hear_left).belief(0),
              0.5, 1e-15);
}

TEST(BeliefUpdate, ImpossibleObservationIsReportedNotNaN) {
  // A perfect sensor: tiger-left is always heard on the left, so after believing it is left,
  // hearing right is impossible.
  const FinitePomdp p = tiger({.listen_accuracy = 1.0});
  Belief left(2);
  left << 1.0, 0.0;
  try {
    update_belief(p, left, 0, 1);
    FAIL() << "no exception";
  } catch (const ImpossibleObservation& e) {
    EXPECT_NE(std::string(e.what()).find("hear-right"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("listen"), std::string::npos) << e.what();
  }
  EXPECT_THROW(update_belief(p, left, 0, 2), InvalidModel);  // no observation 2
  Belief bad(2);
  bad << 0.7, 0.7;
  EXPECT_THROW(update_belief(p, bad, 0, 0), InvalidModel);
}

TEST(BeliefUpdate, ObservationProbabilitiesSumToOne) {
  const FinitePomdp p = tiger();
  Belief b(2);
  b << 0.3, 0.7;
  const Eigen::VectorXd po = observation_probabilities(p, b, 0);
  EXPECT_NEAR(po(0), 0.3 * 0.85 + 0.7 * 0.15, 1e-15);
  EXPECT_NEAR(po.sum(), 1.0, 1e-15);
}

TEST(BeliefSampling, FrequenciesMatchTheModel) {
  // 20,000 draws of s′ ~ T(·|s,open) and o ~ Z(·|s′,listen): each frequency within 4 standard
  // errors (sd of a frequency p̂ is sqrt(p(1−p)/n) ≤ 0.0036 here), a bound a correct sampler
  // breaks with probability below 1e-4.
  const FinitePomdp p = tiger();
  Rng rng(3);
  const int n = 20000;
  int right = 0;
  int hear_left = 0;
  for (int i = 0; i < n; ++i) {
    right += sample_next_state(p, 0, 1, rng) == 1 ? 1 : 0;
    hear_left += sample_observation(p, 0, 0, rng) == 0 ? 1 : 0;
  }
  EXPECT_NEAR(right / double(n), 0.5, 4 * std::sqrt(0.25 / n));
  EXPECT_NEAR(hear_left / double(n), 0.85, 4 * std::sqrt(0.85 * 0.15 / n));
  Belief b(2);
  b << 0.25, 0.75;
  int ones = 0;
  for (int i = 0; i < n; ++i) ones += sample_state(b, rng);
  EXPECT_NEAR(ones / double(n), 0.75, 4 * std::sqrt(0.75 * 0.25 / n));
}

TEST(PomdpBuilder, ErrorsNameTheEntry) {
  const auto message = [](const PomdpBuilder& b) {
    try {
      b.build();
    } catch (const InvalidModel& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  PomdpBuilder b(2, 1, 1);
  b.set_name("toy").set_state_name(0, "here").set_action_name(0, "go");
  b.set_transition(0, 0, 0, 1.0).set_transition(1, 0, 1, 1.0);
  b.set_observation(0, 0, 0, 1.0).set_observation(0, 1, 0, 1.0);
  EXPECT_EQ(message(b), "no error");
  PomdpBuilder t = b;
  t.set_transition(0, 0, 1, 0.5);
  EXPECT_EQ(message(t), "toy: T(·|s=here, a=go) sums to 1.5, not 1");
  PomdpBuilder z = b;
  z.set_observation(0, 1, 0, -0.5);
  EXPECT_EQ(message(z), "toy: Z(o=o0|s'=s1, a=go) = -0.5: allowed: [0, 1]");
  PomdpBuilder r = b;
  r.set_reward(1, 0, std::nan(""));
  EXPECT_EQ(message(r), "toy: R(s=s1, a=go) = nan: allowed: a finite number");
  PomdpBuilder g = b;
  g.set_gamma(1.5);
  EXPECT_EQ(message(g), "toy: gamma = 1.5: allowed: [0, 1]");
  PomdpBuilder i = b;
  i.set_initial_belief({0.5, 0.6});
  EXPECT_EQ(message(i), "toy: the initial belief sums to 1.1, not 1");
  i.set_initial_belief({1.0});
  EXPECT_EQ(message(i), "toy: the initial belief has 1 entries, not one per state (2)");
  EXPECT_THROW(b.set_transition(2, 0, 0, 1.0), InvalidModel);
  EXPECT_THROW(PomdpBuilder(0, 1, 1), InvalidModel);
  EXPECT_THROW(tiger({.listen_accuracy = 0.4}), InvalidOption);
}

TEST(FinitePomdp, UnderlyingMdpKeepsTAndR) {
  const FinitePomdp p = tiger();
  const mdp::FiniteMdp m = p.underlying_mdp();
  ASSERT_EQ(m.num_states(), 2);
  EXPECT_DOUBLE_EQ(m.gamma(), 0.95);
  EXPECT_DOUBLE_EQ(m.expected_reward(0, 1), -100.0);
  EXPECT_DOUBLE_EQ(m.expected_reward(1, 0), -1.0);
}

}  // namespace
}  // namespace rl::pomdp
