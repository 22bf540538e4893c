// `exercise run 20`: your GAE on a CartPole-like rollout, beside the toolkit's
// (deep/advantages.hpp), and the largest difference over many random rollouts.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/rng.hpp"
#include "deep/advantages.hpp"
#include "exercises/20-gae/gae.hpp"
#include "exercises/support/exercise.hpp"
#include "lessons/cli/lesson_app.hpp"
#include "lessons/text/table.hpp"

namespace {

rl::deep::Rollout toolkit_rollout(const std::vector<double>& rewards,
                                  const std::vector<double>& values, const std::vector<bool>& dones,
                                  double last_value) {
  return {.rewards = rewards,
          .values = values,
          .terminated = dones,
          .truncated = std::vector<bool>(rewards.size(), false),
          .last_value = last_value,
          .next_values = {}};
}

}  // namespace

int main(int argc, char** argv) {
  rl::cli::LessonApp app("exercise run 20-gae",
                         "Generalized advantage estimation with your functions");
  int rollouts = 2000;
  app.add_count("--rollouts", rollouts,
                "random rollouts compared with the toolkit (200 with --quick)", 1, 1'000'000);
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;
  rl::cli::Output& out = app.out();
  if (out.quick() && rollouts == 2000) rollouts = 200;
  return rl::exercises::run_section([&] {
    const double gamma = 0.99;
    const double lambda = 0.95;
    // Reward +1 a step (as CartPole); the first episode falls after 5 steps (done at t = 4), the
    // second is still going when the rollout ends, and the critic says V(s_T) = 8.
    const std::vector<double> rewards(10, 1.0);
    const std::vector<double> values = {4.2, 3.9, 3.1, 2.0, 1.2, 6.5, 6.8, 7.4, 7.9, 8.1};
    std::vector<bool> dones(10, false);
    dones[4] = true;
    const double last_value = 8.0;

    const std::vector<double> delta =
        rl::exercises::gae_td_residuals(rewards, values, dones, last_value, gamma);
    const std::vector<double> a0 =
        rl::exercises::gae_advantages(rewards, values, dones, last_value, gamma, 0.0);
    const std::vector<double> a =
        rl::exercises::gae_advantages(rewards, values, dones, last_value, gamma, lambda);
    const std::vector<double> a1 =
        rl::exercises::gae_advantages(rewards, values, dones, last_value, gamma, 1.0);
    const rl::deep::Rollout rollout = toolkit_rollout(rewards, values, dones, last_value);
    const std::vector<double> toolkit = rl::deep::gae(rollout, gamma, lambda).advantages;
    const std::vector<double> g = rl::deep::reward_to_go(rollout, gamma);

    out.heading("Generalized advantage estimation - Schulman et al. 2016, eq. 16",
                fmt::format("a rollout of 10 steps: an episode ends at a terminal state after "
                            "step 4, the next one is cut\nby the end of the rollout and "
                            "bootstraps from V(s_T) = {}; gamma = {}, lambda = {}",
                            last_value, gamma, lambda));
    out.formula("delta_t = r_t + gamma (1 - done_t) V(s_t+1) - V(s_t)");
    out.formula("A_t = delta_t + gamma lambda (1 - done_t) A_t+1,   A_T = 0");

    rl::text::Table t;
    t.title = "Your advantages, and the toolkit's for lambda = 0.95";
    t.columns = {"t",          "r_t",           "V(s_t)",     "done",         "delta_t",
                 "A lambda=0", "A lambda=0.95", "A lambda=1", "G_t - V(s_t)", "toolkit 0.95"};
    t.precision = {0, 0, 2, 0, 3, 3, 3, 3, 3, 3};
    for (std::size_t i = 0; i < rewards.size(); ++i) {
      t.add_row({static_cast<double>(i), rewards[i], values[i], dones[i] ? 1.0 : 0.0, delta[i],
                 a0[i], a[i], a1[i], g[i] - values[i], toolkit[i]});
    }
    out.table(t);

    // Random rollouts: episodes ending with probability 0.2 a step, random rewards and values.
    rl::Rng rng = rl::make_rng(out.seed(), 20);
    double largest = 0.0;
    for (int k = 0; k < rollouts; ++k) {
      const int steps = 1 + rl::uniform_int(rng, 40);
      std::vector<double> r(static_cast<std::size_t>(steps)), v(static_cast<std::size_t>(steps));
      std::vector<bool> d(static_cast<std::size_t>(steps));
      for (int i = 0; i < steps; ++i) {
        const auto j = static_cast<std::size_t>(i);
        r[j] = 4.0 * rl::uniform01(rng) - 2.0;
        v[j] = 10.0 * rl::uniform01(rng) - 5.0;
        d[j] = rl::uniform01(rng) < 0.2;
      }
      const double last = 10.0 * rl::uniform01(rng) - 5.0;
      const double gam = rl::uniform01(rng);
      const double lam = rl::uniform01(rng);
      const std::vector<double> yours = rl::exercises::gae_advantages(r, v, d, last, gam, lam);
      const std::vector<double> theirs =
          rl::deep::gae(toolkit_rollout(r, v, d, last), gam, lam).advantages;
      if (yours.size() != theirs.size()) {
        largest = std::numeric_limits<double>::infinity();
        break;
      }
      for (std::size_t i = 0; i < yours.size(); ++i) {
        largest = std::max(largest, std::abs(yours[i] - theirs[i]));
      }
    }
    out.line(
        fmt::format("  {} random rollouts of 1 to 40 steps (random gamma, lambda and episode "
                    "ends):\n  the largest |your A_t - the toolkit's| is {:.3g}",
                    rollouts, largest));
    out.line();
    out.notice(
        "lambda = 0 gives the one-step TD error (low variance, biased by V); lambda = 1 gives the "
        "Monte Carlo return minus V (G_t - V(s_t), unbiased, noisy); GAE's lambda = 0.95 sits "
        "between. At t = 4 the episode ends: delta_4 = r_4 - V(s_4) has no bootstrap, and A_4 "
        "does not reach into the next episode. The last steps bootstrap from V(s_T), since that "
        "episode goes on after the rollout.");
    return 0;
  });
}
