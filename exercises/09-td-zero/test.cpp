// Checks of exercise 09, from one update by hand to Example 6.2.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "core/rng.hpp"
#include "exercises/09-td-zero/student_td.hpp"
#include "exercises/09-td-zero/td_zero.hpp"
#include "exercises/support/exercise.hpp"
#include "mdp/mdp_environment.hpp"
#include "mdp/random_walk.hpp"
#include "tabular/episode_loop.hpp"
#include "tabular/mc_prediction.hpp"
#include "tabular/td_zero.hpp"

namespace rl::exercises {
namespace {

// The 5-state walk: 0 and 6 are the terminals, 1..5 are A..E.
constexpr State kLeftEnd = 0, kC = 3, kD = 4, kE = 5, kRightEnd = 6;

TEST(TdZero, ATerminalTransitionHasNoBootstrapTerm) {
  // E → right end with R = 1, α = 0.1, V(E) = 0.5: target = 1 (V(terminal) counts 0),
  // δ = 1 − 0.5 = 0.5, V(E) = 0.5 + 0.1·0.5 = 0.55. The table holds 0.8 for the terminal to
  // show whether it is read: bootstrapping on it would give 1.8 and 0.63.
  std::vector<double> v = {0.0, 0.5, 0.5, 0.5, 0.5, 0.5, 0.8};
  const double delta = td_zero_update(v, kE, 1.0, kRightEnd, true, 0.1, 1.0);
  EXPECT_NEAR(v[kE], 0.55, 1e-12) << hint(
      "the target of a terminal transition has no bootstrap term: R alone, whatever v[next] "
      "holds");
  EXPECT_NEAR(delta, 0.5, 1e-12) << hint("return δ = target − V(s), with V(s) before the update");
}

TEST(TdZero, OneStepByHand) {
  // C → D with R = −1, γ = 0.9, α = 0.5, V(C) = 0.2, V(D) = 0.6:
  //   target = −1 + 0.9·0.6 = −0.46,  δ = −0.46 − 0.2 = −0.66,  V(C) = 0.2 + 0.5·(−0.66) = −0.13.
  std::vector<double> v = {0.0, 0.0, 0.0, 0.2, 0.6, 0.0, 0.0};
  const double delta = td_zero_update(v, kC, -1.0, kD, false, 0.5, 0.9);
  EXPECT_NEAR(delta, -0.66, 1e-12) << hint("δ = R + γ V(next) − V(s) = −1 + 0.9·0.6 − 0.2");
  EXPECT_NEAR(v[kC], -0.13, 1e-12) << hint("V(s) ← V(s) + α δ: the step is α times the TD error");
}

TEST(TdZero, ChangesOnlyTheStateLeft) {
  // The same step as above: only V(C) moves; V(D), the state bootstrapped from, does not.
  std::vector<double> v = {0.0, 0.1, 0.2, 0.2, 0.6, 0.7, 0.0};
  const std::vector<double> before = v;
  td_zero_update(v, kC, -1.0, kD, false, 0.5, 0.9);
  EXPECT_NE(v[kC], before[kC]) << hint("V(s) of the state left must change (δ is −0.66 here)");
  for (State x : {0, 1, 2, 4, 5, 6}) {
    EXPECT_EQ(v[static_cast<std::size_t>(x)], before[static_cast<std::size_t>(x)])
        << "state " << x << hint("eq. 6.2 changes V(S_t) only, not V(S_{t+1}) or any other entry");
  }
}

TEST(TdZero, TheFirstEpisodeOfExample6_2MovesOneValue) {
  // From V = 0.5 everywhere (terminals too), every TD error is 0 until the last step: 0 + 0.5 −
  // 0.5 inside the walk. The last step leaves A with target 0 or E with target 1, so that state
  // alone moves by α·(∓0.5) = ∓0.05 (S&B Example 6.2: "only V(A) changed").
  const mdp::FiniteMdp walk = mdp::random_walk();
  mdp::MdpEnvironment env(walk);
  Rng rng = make_rng(3);
  StudentTdZero td(walk.num_states(), 0.1, 1.0, 0.5);
  const tabular::EpisodeStats stats = tabular::run_episode(env, td, rng);
  ASSERT_TRUE(stats.terminated);
  int moved = 0;
  for (State x = 1; x <= 5; ++x) {
    const double v = td.table()[static_cast<std::size_t>(x)];
    if (std::abs(v - 0.5) > 1e-12) {
      ++moved;
      EXPECT_NEAR(std::abs(v - 0.5), 0.05, 1e-12)
          << walk.state_name(x) << hint("the exit step moves its state by α·0.5 = 0.05");
    }
  }
  EXPECT_EQ(moved, 1) << hint(
      "inside the walk R + V(S') − V(S) = 0 + 0.5 − 0.5 = 0; only the exit step changes a value "
      "(and only if the terminal's 0.5 is not bootstrapped on)");
}

TEST(TdZero, EqualsTheToolkitOnTheRandomWalk) {
  // 100 episodes of Example 6.2 (α = 0.1, V_0 = 0.5), yours and tabular::TdZero from the same
  // random numbers: the same values up to rounding.
  const mdp::FiniteMdp walk = mdp::random_walk();
  mdp::MdpEnvironment env_yours(walk), env_toolkit(walk);
  Rng rng_yours = make_rng(11), rng_toolkit = make_rng(11);
  StudentTdZero yours(walk.num_states(), 0.1, 1.0, 0.5);
  tabular::TdZero toolkit(walk.num_states(), {.alpha = 0.1, .gamma = 1.0, .initial_value = 0.5});
  for (int e = 0; e < 100; ++e) {
    tabular::run_episode(env_yours, yours, rng_yours);
    tabular::run_episode(env_toolkit, toolkit, rng_toolkit);
  }
  for (State x = 1; x <= 5; ++x) {
    EXPECT_NEAR(yours.table()[static_cast<std::size_t>(x)], toolkit.v()(x), 1e-12)
        << walk.state_name(x) << hint("the same episodes should give tabular::TdZero's values");
  }
}

// RMS over A..E against the true values 1/6 ... 5/6 (S&B's "averaged over states").
double rms(const mdp::Values& v) {
  double sum = 0.0;
  for (State x = 1; x <= 5; ++x) sum += (v(x) - x / 6.0) * (v(x) - x / 6.0);
  return std::sqrt(sum / 5.0);
}

TEST(Example6_2, AfterAHundredEpisodesTheValuesAreNearTheTrueOnes) {
  // Example 6.2 (left), averaged over 100 runs: after 100 episodes with α = 0.1 the mean of V(s)
  // lies near s/6. One run's V(s) has a standard deviation of about 0.1 (a constant α keeps it
  // fluctuating), so the mean of 100 has about 0.01; what is left of V_0 = 0.5 adds a little
  // for A and E, which are visited least. The toolkit's TdZero is within 0.03 here; 0.05 leaves
  // room. The mean RMS is about 0.056 (the lesson's table); 0.08 is the bound.
  const mdp::FiniteMdp walk = mdp::random_walk();
  mdp::MdpEnvironment env(walk);
  std::vector<double> mean(7, 0.0);
  double mean_rms = 0.0;
  for (int r = 0; r < 100; ++r) {
    Rng rng = make_rng(21, static_cast<std::uint64_t>(r));
    StudentTdZero td(walk.num_states(), 0.1, 1.0, 0.5);
    for (int e = 0; e < 100; ++e) tabular::run_episode(env, td, rng);
    for (State x = 1; x <= 5; ++x) mean[static_cast<std::size_t>(x)] += td.v()(x) / 100.0;
    mean_rms += rms(td.v()) / 100.0;
  }
  for (State x = 1; x <= 5; ++x) {
    EXPECT_NEAR(mean[static_cast<std::size_t>(x)], x / 6.0, 0.05)
        << walk.state_name(x) << hint("after 100 episodes TD(0) is close to v(s) = s/6");
  }
  EXPECT_LT(mean_rms, 0.08) << hint(
      "Example 6.2 (right): TD with α = 0.1 is near 0.06 by episode 100");
}

// The mean over 100 runs of the RMS error after each of 100 episodes, V_0 = 0.5 (Example 6.2,
// right); TD(0) is yours, constant-α every-visit MC is tabular::McPrediction.
std::vector<double> rms_curve(bool td, double alpha, std::uint64_t seed) {
  const mdp::FiniteMdp walk = mdp::random_walk();
  mdp::MdpEnvironment env(walk);
  std::vector<double> curve(101, 0.0);
  for (int r = 0; r < 100; ++r) {
    Rng rng = make_rng(seed, static_cast<std::uint64_t>(r));
    StudentTdZero yours(walk.num_states(), alpha, 1.0, 0.5);
    tabular::McPrediction mc(
        walk.num_states(),
        {.visits = tabular::Visits::Every, .alpha = alpha, .gamma = 1.0, .initial_value = 0.5});
    curve[0] += rms(td ? yours.v() : mc.v()) / 100.0;
    for (std::size_t e = 1; e <= 100; ++e) {
      if (td) {
        tabular::run_episode(env, yours, rng);
      } else {
        tabular::run_episode(env, mc, rng);
      }
      curve[e] += rms(td ? yours.v() : mc.v()) / 100.0;
    }
  }
  return curve;
}

TEST(Example6_2, TdIsBelowMcAndLargerAlphaLearnsFasterFirst) {
  // The book's right figure, 100 runs per curve. By episode 100 the TD curves are at about
  // 0.04, 0.06 and 0.07 (α = 0.05, 0.1, 0.15), every MC curve (α = 0.01 ... 0.04) at 0.09 or
  // above; at episode 10 the larger α is lower (0.10, 0.13, 0.18). The gaps are 0.02 and more,
  // the standard error of each mean about 0.003.
  const std::vector<double> td05 = rms_curve(true, 0.05, 101);
  const std::vector<double> td10 = rms_curve(true, 0.1, 102);
  const std::vector<double> td15 = rms_curve(true, 0.15, 103);
  double best_mc = 1.0;
  for (const double alpha : {0.01, 0.02, 0.03, 0.04}) {
    best_mc = std::min(best_mc, rms_curve(false, alpha, 104)[100]);
  }
  for (const auto* curve : {&td05, &td10, &td15}) {
    EXPECT_LT((*curve)[100], best_mc)
        << hint("by episode 100 each TD(0) curve is below every constant-α MC curve");
  }
  EXPECT_LT(td15[10], td10[10]) << hint("at episode 10 the larger step size has learned more");
  EXPECT_LT(td10[10], td05[10]) << hint("at episode 10 the larger step size has learned more");
  EXPECT_LT(td05[100], td15[100]) << hint(
      "by episode 100 the small step size is the most accurate (less noise)");
}

}  // namespace
}  // namespace rl::exercises
