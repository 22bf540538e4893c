// Checks of exercise 19, from the gradient of log-softmax by hand to REINFORCE learning the
// short corridor's best stochastic policy (S&B Example 13.1).
#include <gtest/gtest.h>

#include <cmath>
#include <span>
#include <vector>

#include "core/rng.hpp"
#include "deep/reinforce.hpp"
#include "deep/short_corridor.hpp"
#include "exercises/19-reinforce/reinforce.hpp"
#include "exercises/19-reinforce/student_corridor.hpp"
#include "exercises/support/exercise.hpp"

namespace rl::exercises {
namespace {

TEST(SoftmaxLogGradient, ThreeActionsByHand) {
  // h = (0, ln 2, ln 3): π = (1, 2, 3)/6. For a = 1: 1[b = 1] − π(b) = (−1/6, 1 − 2/6, −3/6).
  const std::vector<double> g = softmax_log_gradient({0.0, std::log(2.0), std::log(3.0)}, 1);
  ASSERT_EQ(g.size(), 3u) << hint("one entry per action");
  EXPECT_NEAR(g[0], -1.0 / 6.0, 1e-12) << hint("for b ≠ a the entry is −π(b)");
  EXPECT_NEAR(g[1], 2.0 / 3.0, 1e-12) << hint("for b = a the entry is 1 − π(a)");
  EXPECT_NEAR(g[2], -0.5, 1e-12) << hint("π(2) = 3/6: exp h_b / Σ_c exp h_c");
}

TEST(SoftmaxLogGradient, MatchesAFiniteDifference) {
  // ln π(a) = h_a − ln Σ_c exp h_c, differentiated by central differences with h = 1e-6 (error
  // O(h²), and rounding about 1e-16/1e-6 = 1e-10: the tolerance 1e-7 is far above both).
  Rng rng = make_rng(19);
  for (int k = 0; k < 100; ++k) {
    std::vector<double> h = {6.0 * uniform01(rng) - 3.0, 6.0 * uniform01(rng) - 3.0,
                             6.0 * uniform01(rng) - 3.0};
    const int a = uniform_int(rng, 3);
    auto log_pi = [&](const std::vector<double>& x) {
      return x[static_cast<std::size_t>(a)] -
             std::log(std::exp(x[0]) + std::exp(x[1]) + std::exp(x[2]));
    };
    const std::vector<double> g = softmax_log_gradient(h, a);
    ASSERT_EQ(g.size(), 3u) << hint("one entry per action");
    for (std::size_t b = 0; b < 3; ++b) {
      std::vector<double> up = h, down = h;
      up[b] += 1e-6;
      down[b] -= 1e-6;
      ASSERT_NEAR(g[b], (log_pi(up) - log_pi(down)) / 2e-6, 1e-7)
          << "h = (" << h[0] << ", " << h[1] << ", " << h[2] << "), a = " << a << ", b = " << b
          << hint("∂ ln π(a)/∂h_b = 1[b = a] − π(b), with π the softmax of h");
    }
  }
}

TEST(Returns, OfAnEpisodeByHand) {
  // R_1, R_2, R_3 = 1, 0, 2 with γ = 0.5: G_2 = 2, G_1 = 0 + 0.5·2 = 1, G_0 = 1 + 0.5·1 = 1.5.
  const std::vector<double> g = reinforce_returns({1.0, 0.0, 2.0}, 0.5);
  ASSERT_EQ(g.size(), 3u) << hint("one return per step of the episode");
  EXPECT_NEAR(g[2], 2.0, 1e-12) << hint("the last step's return is its reward R_T alone");
  EXPECT_NEAR(g[1], 1.0, 1e-12) << hint("G_1 = R_2 + γ G_2 = 0 + 0.5·2");
  EXPECT_NEAR(g[0], 1.5, 1e-12) << hint("G_0 = R_1 + γ G_1 = 1 + 0.5·1: G_t starts at R_{t+1}");
  // The corridor: −1 a step and γ = 1, so G_t = −(T − t), the steps still to go.
  const std::vector<double> corridor = reinforce_returns(std::vector<double>(5, -1.0), 1.0);
  ASSERT_EQ(corridor.size(), 5u) << hint("one return per step of the episode");
  for (int t = 0; t < 5; ++t) {
    EXPECT_NEAR(corridor[static_cast<std::size_t>(t)], -(5.0 - t), 1e-12)
        << "t = " << t << hint("with γ = 1, G_t sums the rewards from step t to the end");
  }
}

TEST(ReinforceUpdate, TwoStepsByHand) {
  // θ = (0, 0), A_0 = 0 (right), A_1 = 1 (left), R_1 = R_2 = −1, α = 0.1, γ = 0.5:
  // G_0 = −1 + 0.5·(−1) = −1.5, G_1 = −1.
  //   t = 0: π = (½, ½), ∇ ln π(0) = (½, −½); θ += 0.1·1·(−1.5)·(½, −½) = (−0.075, 0.075)
  //   t = 1: π(0) = 1/(1 + e^0.15) with the new θ, ∇ ln π(1) = (−π(0), π(0));
  //          θ += 0.1·0.5·(−1)·(−π(0), π(0)) = (0.05 π(0), −0.05 π(0))       (γ^1 = 0.5)
  std::vector<double> theta = {0.0, 0.0};
  reinforce_corridor_update(theta, {0, 1}, {-1.0, -1.0}, 0.1, 0.5);
  const double pi0 = 1.0 / (1.0 + std::exp(0.15));
  ASSERT_EQ(theta.size(), 2u) << hint("θ keeps one entry per action");
  EXPECT_NEAR(theta[0], -0.075 + 0.05 * pi0, 1e-12) << hint(
      "θ ← θ + α γ^t G_t ∇ ln π(A_t|θ) for t = 0, 1: step 1 uses γ^1 = 0.5, G_1 = −1 and the "
      "probabilities of the θ after step 0");
  EXPECT_NEAR(theta[1], 0.075 - 0.05 * pi0, 1e-12)
      << hint("the two entries move in opposite directions: ∇ ln π sums to 0 over the actions");
}

TEST(ReinforceUpdate, EqualsTheToolkitOnRandomEpisodes) {
  // The toolkit's LinearSoftmaxReinforce::learn with the corridor's features (x(s, b) = e_b in
  // every state, so h = θ) and no probability floor, on random episodes from random θ.
  Rng rng = make_rng(20);
  for (int k = 0; k < 50; ++k) {
    const int steps = 1 + uniform_int(rng, 30);
    std::vector<int> actions;
    std::vector<double> rewards;
    std::vector<deep::LinearStep> episode;
    for (int t = 0; t < steps; ++t) {
      actions.push_back(uniform_int(rng, 2));
      rewards.push_back(4.0 * uniform01(rng) - 3.0);
      episode.push_back(
          {.state = uniform_int(rng, 3), .action = actions.back(), .reward = rewards.back()});
    }
    std::vector<double> theta = {4.0 * uniform01(rng) - 2.0, 4.0 * uniform01(rng) - 2.0};
    deep::LinearSoftmaxReinforce toolkit(deep::short_corridor_features(),
                                         {.alpha = 0.05, .gamma = 0.9, .initial_theta = theta});
    toolkit.learn(episode);
    reinforce_corridor_update(theta, actions, rewards, 0.05, 0.9);
    ASSERT_EQ(theta.size(), 2u) << hint("θ keeps one entry per action");
    for (int b = 0; b < 2; ++b) {
      ASSERT_NEAR(theta[static_cast<std::size_t>(b)], toolkit.theta()(b), 1e-12)
          << "episode " << k << " (" << steps << " steps), θ_" << b
          << hint(
                 "for t = 0 … T − 1 in order: θ += α γ^t G_t ∇ ln π(A_t|θ), with π and the "
                 "gradient recomputed from the θ of that step");
    }
  }
}

TEST(ShortCorridor, LearnsTheBestStochasticPolicy) {
  // Example 13.1: the best policy takes right with p* = 2 − √2 ≈ 0.59, v* = −11.66. REINFORCE
  // with α = 2⁻¹² (γ = 1) from π(right) = 0.1 (v = −42), 100 runs of 1000 episodes, each run
  // from make_rng(19, r). The toolkit's REINFORCE on the same runs ends with a mean π(right) of
  // 0.565 (the spread between runs is 0.045, so the mean's standard error is 0.0045) and a mean
  // v(π(right)) of −11.78 (v is flat near p*: v(0.5) = −12). The bands, ±0.05 around p* and 0.3
  // below v*, hold the book's optimum and exclude a policy still climbing (v(0.4) = −13.3).
  const double p_star = 2.0 - std::sqrt(2.0);
  const double v_star = deep::short_corridor_start_value(p_star);
  double sum_p = 0.0, sum_v = 0.0;
  for (int r = 0; r < 100; ++r) {
    StudentCorridorReinforce agent(0x1p-12, 0.1);
    deep::ShortCorridor env;
    Rng rng = make_rng(19, static_cast<std::uint64_t>(r));
    for (int e = 0; e < 1000; ++e) {
      const CorridorEpisode episode = agent.run_episode(env, rng);
      ASSERT_FALSE(episode.truncated)
          << "run " << r << ", episode " << e << ": 1000 steps without reaching the goal, "
          << "π(right) = " << agent.p_right()
          << hint(
                 "the policy became nearly deterministic: check the sign of the update "
                 "(G_t is negative here, so the actions of long episodes must lose "
                 "probability)");
    }
    const double p = agent.p_right();
    sum_p += p;
    sum_v += p > 0.0 && p < 1.0 ? deep::short_corridor_start_value(p) : -1e9;
  }
  EXPECT_NEAR(sum_p / 100.0, p_star, 0.05)
      << hint("after 1000 episodes π(right) should be near the book's optimum 0.59");
  EXPECT_NEAR(sum_v / 100.0, v_star, 0.3)
      << hint("the learned policies should be worth about −11.6 from the start state");
}

}  // namespace
}  // namespace rl::exercises
