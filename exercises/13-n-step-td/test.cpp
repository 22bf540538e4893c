// Checks of exercise 13, from returns worked by hand to a part of Figure 7.2.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/rng.hpp"
#include "exercises/13-n-step-td/n_step_td.hpp"
#include "exercises/13-n-step-td/student_n_step.hpp"
#include "exercises/support/exercise.hpp"
#include "mdp/mdp_environment.hpp"
#include "mdp/random_walk.hpp"
#include "mdp/trajectory.hpp"
#include "tabular/episode_loop.hpp"
#include "tabular/n_step_td.hpp"

namespace rl::exercises {
namespace {

// One episode by hand: S_0 = 1, S_1 = 2, S_2 = 3, then the terminal S_3 = 4; R_1 = 0.5,
// R_2 = −1, R_3 = 2; T = 3. V(1..3) = 0.1, 0.2, 0.3, and the terminal's entry holds 0.9 to show
// whether it is read (its value is 0). γ = 0.5.
const std::vector<State> kStates = {1, 2, 3, 4};
const std::vector<double> kRewards = {0.5, -1.0, 2.0};
const std::vector<double> kV = {0.0, 0.1, 0.2, 0.3, 0.9};
constexpr int kT = 3;

TEST(NStepReturn, OneStepIsTheTdZeroTarget) {
  // G_{0:1} = R_1 + γ V(S_1) = 0.5 + 0.5·0.2 = 0.6.
  EXPECT_NEAR(n_step_return(kStates, kRewards, kV, 0, 1, kT, 0.5), 0.6, 1e-12)
      << hint("n = 1: R_{τ+1} + γ V(S_{τ+1}), the TD(0) target; rewards[τ] is R_{τ+1}");
}

TEST(NStepReturn, TwoStepsByHand) {
  // G_{0:2} = R_1 + γ R_2 + γ² V(S_2) = 0.5 − 0.5 + 0.25·0.3 = 0.075.
  EXPECT_NEAR(n_step_return(kStates, kRewards, kV, 0, 2, kT, 0.5), 0.075, 1e-12)
      << hint("n = 2: R_{τ+1} + γ R_{τ+2} + γ² V(S_{τ+2}); the bootstrap is discounted by γ^n");
  // The same while the episode is still running (T = ∞): only R_1, R_2 and S_2 are known.
  EXPECT_NEAR(n_step_return({1, 2, 3}, {0.5, -1.0}, kV, 0, 2, kEpisodeRunning, 0.5), 0.075, 1e-12)
      << hint("with T = kEpisodeRunning, bootstrap from V(S_{τ+n}) as usual");
}

TEST(NStepReturn, NothingIsBootstrappedAtOrPastTheEnd) {
  // τ + n = T: G_{0:3} = R_1 + γ R_2 + γ² R_3 = 0.5 − 0.5 + 0.25·2 = 0.5 (not + γ³·0.9).
  EXPECT_NEAR(n_step_return(kStates, kRewards, kV, 0, 3, kT, 0.5), 0.5, 1e-12) << hint(
      "τ + n = T: S_T is terminal, so there is no γ^n V(S_{τ+n}) term (0.6125 reads the "
      "terminal's entry)");
  // τ = T − 1, n = 1: G = R_T = 2.
  EXPECT_NEAR(n_step_return(kStates, kRewards, kV, 2, 1, kT, 0.5), 2.0, 1e-12)
      << hint("the last step's return is its reward alone: no bootstrap past T");
  // τ = 1, n = 2: R_2 + γ R_3 = −1 + 1 = 0.
  EXPECT_NEAR(n_step_return(kStates, kRewards, kV, 1, 2, kT, 0.5), 0.0, 1e-12)
      << hint("τ = 1, n = 2 reaches T: R_2 + γ R_3 (rewards[1], rewards[2]) and no bootstrap");
}

TEST(NStepReturn, BeyondTheEndIsTheMonteCarloReturn) {
  // n = 10 > T: the sum stops at R_T: the same 0.5 as n = 3.
  EXPECT_NEAR(n_step_return(kStates, kRewards, kV, 0, 10, kT, 0.5), 0.5, 1e-12)
      << hint("n beyond the end: stop the sum at R_T (reading rewards past T is out of range)");
  // On an episode of the 19-state walk, n = 1000 gives every G_τ of mdp::discounted_returns.
  const mdp::FiniteMdp walk = mdp::random_walk_19();
  mdp::MdpEnvironment env(walk);
  Rng rng = make_rng(4);
  const mdp::Episode ep = mdp::run_episode(
      env, [](State, Rng&) { return Action{0}; }, rng, 100'000);
  ASSERT_LT(ep.length(), 1000);
  std::vector<State> states = ep.states;
  states.push_back(ep.final_state);
  const std::vector<double> v(static_cast<std::size_t>(walk.num_states()), 0.25);
  const std::vector<double> g = mdp::discounted_returns(ep.rewards, 0.9);
  for (int tau = 0; tau < ep.length(); ++tau) {
    ASSERT_NEAR(n_step_return(states, ep.rewards, v, tau, 1000, ep.length(), 0.9),
                g[static_cast<std::size_t>(tau)], 1e-9)
        << "tau = " << tau << hint("with n ≥ T − τ the n-step return is the complete return G_τ");
  }
}

TEST(NStepTd, EqualsTheToolkitOnThe19StateWalk) {
  // 20 episodes of the 19-state walk from the same random numbers, your returns in the n-step TD
  // loop of student_n_step.hpp and tabular::NStepTd: the same values up to rounding.
  const mdp::FiniteMdp walk = mdp::random_walk_19();
  for (const int n : {1, 3, 30}) {
    mdp::MdpEnvironment env_yours(walk), env_toolkit(walk);
    Rng rng_yours = make_rng(9), rng_toolkit = make_rng(9);
    StudentNStepTd yours(walk.num_states(), n, 0.4, 1.0);
    tabular::NStepTd toolkit(walk.num_states(), {.n = n, .alpha = 0.4, .gamma = 1.0});
    for (int e = 0; e < 20; ++e) {
      tabular::run_episode(env_yours, yours, rng_yours);
      tabular::run_episode(env_toolkit, toolkit, rng_toolkit);
    }
    for (State x = 1; x <= 19; ++x) {
      ASSERT_NEAR(yours.table()[static_cast<std::size_t>(x)], toolkit.v()(x), 1e-9)
          << "n = " << n << ", state " << x
          << hint("the same episodes should give tabular::NStepTd's values");
    }
  }
}

// Figure 7.2's measure: the RMS over the 19 states (true v(i) = i/10 − 1) after each of the
// first 10 episodes, averaged over them and over 100 runs, V_0 = 0.
double mean_rms(int n, double alpha) {
  const mdp::FiniteMdp walk = mdp::random_walk_19();
  mdp::MdpEnvironment env(walk);
  double total = 0.0;
  for (int r = 0; r < 100; ++r) {
    Rng rng = make_rng(72, static_cast<std::uint64_t>(r));
    StudentNStepTd td(walk.num_states(), n, alpha, 1.0);
    for (int e = 0; e < 10; ++e) {
      tabular::run_episode(env, td, rng);
      double sum = 0.0;
      for (State x = 1; x <= 19; ++x) {
        const double d = td.table()[static_cast<std::size_t>(x)] - (x / 10.0 - 1.0);
        sum += d * d;
      }
      total += std::sqrt(sum / 19.0);
    }
  }
  return total / 1000.0;
}

// The lowest mean RMS of n over α = 0.05, 0.10, ..., 1, and its α.
std::pair<double, double> best_alpha(int n) {
  std::pair<double, double> best = {0.0, 1e9};
  for (int k = 1; k <= 20; ++k) {
    const double rms = mean_rms(n, k / 20.0);
    if (rms < best.second) best = {k / 20.0, rms};
  }
  return best;
}

TEST(Figure7_2, FourStepsBeatOneAndFiveHundredTwelve) {
  // S&B Figure 7.2 at the best α of each curve: n = 4 reaches about 0.27 near α = 0.4, n = 1
  // about 0.35 at a large α, n = 512 (Monte Carlo: an episode is rarely 512 steps long)
  // about 0.5 at a small α. Over 100 runs each mean has a standard error below 0.01.
  const auto [alpha1, rms1] = best_alpha(1);
  const auto [alpha4, rms4] = best_alpha(4);
  const auto [alpha512, rms512] = best_alpha(512);
  EXPECT_LT(rms4, rms1 - 0.03) << hint(
      "n = 4 at its best α is well below n = 1 (TD(0)) at its best");
  EXPECT_LT(rms4, rms512 - 0.1) << hint("n = 4 at its best α is far below n = 512 (Monte Carlo)");
  EXPECT_NEAR(rms4, 0.27, 0.04) << hint("Figure 7.2: n = 4 gets down to about 0.27");
  EXPECT_GE(alpha4, 0.2) << hint("n = 4 does best at an intermediate α, around 0.4");
  EXPECT_LE(alpha4, 0.6) << hint("n = 4 does best at an intermediate α, around 0.4");
  EXPECT_GT(alpha1, alpha512) << hint("TD(0) tolerates larger step sizes than Monte Carlo returns");
}

}  // namespace
}  // namespace rl::exercises
