// `exercise run 13`: Figure 7.2 of lesson-td with your n-step returns: n-step TD on the 19-state
// random walk, the RMS error over the first 10 episodes against α, for n = 1, 2, 4, ..., 512.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/rng.hpp"
#include "exercises/13-n-step-td/student_n_step.hpp"
#include "exercises/support/exercise.hpp"
#include "lessons/cli/blocks.hpp"
#include "lessons/cli/lesson_app.hpp"
#include "lessons/cli/runs.hpp"
#include "lessons/lesson_td.hpp"
#include "mdp/mdp_environment.hpp"
#include "mdp/policy.hpp"
#include "mdp/random_walk.hpp"
#include "tabular/episode_loop.hpp"
#include "tabular/policy_evaluation.hpp"

int main(int argc, char** argv) {
  rl::cli::LessonApp app("exercise run 13-n-step-td",
                         "Figure 7.2 (the 19-state random walk) with your n-step returns");
  int runs = 100;
  app.add_count("--runs", runs, "runs averaged at each alpha (100 in the book; 10 with --quick)", 1,
                100'000);
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;
  rl::cli::Output& out = app.out();
  if (out.quick() && runs == 100) runs = 10;
  return rl::exercises::run_section([&] {
    // The lesson's settings and streams: n = ns[i] at α = alphas[a], run r draws from
    // derive_seed(derive_seed(seed, 1000 + i), a), r.
    const rl::lessons::NStepSettings settings{
        .alphas = rl::lessons::alpha_grid(out.quick() ? 10 : 20), .runs = runs, .seed = out.seed()};
    const rl::mdp::FiniteMdp walk = rl::mdp::random_walk_19();
    const rl::mdp::Values truth = rl::tabular::evaluate_policy_exact(
        walk, rl::mdp::TabularPolicy::uniform(walk), settings.gamma);
    const int num_alphas = static_cast<int>(settings.alphas.size());

    rl::lessons::AlphaSweep yours{.names = {}, .alphas = settings.alphas, .rms = {}};
    for (std::size_t i = 0; i < settings.ns.size(); ++i) {
      const int n = settings.ns[i];
      const std::uint64_t stream = rl::derive_seed(settings.seed, 1000 + i);
      yours.rms.push_back(rl::cli::mean_of_runs(
          runs, num_alphas, settings.threads, [&](int r, std::vector<double>& res) {
            rl::mdp::MdpEnvironment env(walk);
            for (int a = 0; a < num_alphas; ++a) {
              rl::Rng rng = rl::make_rng(rl::derive_seed(stream, static_cast<std::uint64_t>(a)),
                                         static_cast<std::uint64_t>(r));
              rl::exercises::StudentNStepTd td(walk.num_states(), n,
                                               settings.alphas[static_cast<std::size_t>(a)],
                                               settings.gamma);
              double sum = 0.0;
              for (int e = 0; e < settings.episodes; ++e) {
                rl::tabular::run_episode(env, td, rng);
                sum += rl::lessons::rms_error(walk, td.v(), truth);
              }
              res[static_cast<std::size_t>(a)] = sum / settings.episodes;
            }
          }));
      yours.names.push_back(fmt::format("n={}", n));
    }

    out.heading("Figure 7.2 with your n-step returns: the 19-state random walk",
                fmt::format("19 states, start in the middle, -1 for leaving on the left, +1 on the "
                            "right: v(i) = i/10 - 1.\nV_0 = 0. RMS over the states after each of "
                            "the first {} episodes, averaged over them and {} runs.",
                            settings.episodes, runs));
    out.formula(
        "G_{t:t+n} = R_{t+1} + gamma R_{t+2} + ... + gamma^{n-1} R_{t+n} + gamma^n V(S_{t+n})   "
        "(7.1)\n    V(S_t) <- V(S_t) + alpha [ G_{t:t+n} - V(S_t) ]   (7.2)");
    rl::lessons::print_parameter_chart(
        out, yours, "Your n-step TD: average RMS error over the first 10 episodes (S&B Figure 7.2)",
        "Your n-step TD: mean RMS, first 10 episodes");

    // The toolkit's NStepTd on the same walks.
    const rl::lessons::AlphaSweep toolkit = rl::lessons::n_step_figure(settings);
    double gap = 0.0;
    for (std::size_t c = 0; c < yours.rms.size(); ++c) {
      for (std::size_t a = 0; a < yours.alphas.size(); ++a) {
        gap = std::max(gap, std::abs(yours.rms[c][a] - toolkit.rms[c][a]));
      }
    }
    std::string best;
    for (std::size_t c = 0; c < yours.names.size(); ++c) {
      const auto [alpha, rms] = yours.best(c);
      if (c == 0 || c == 2 || c + 1 == yours.names.size()) {
        best += fmt::format("{}{}: {:.3f} at alpha {}", best.empty() ? "" : ", ", yours.names[c],
                            rms, rl::cli::number(alpha));
      }
    }
    out.line(fmt::format("  Best: {}.", best));
    out.line(
        fmt::format("  The toolkit's tabular::NStepTd on the same walks differs from yours by "
                    "at most {:.2g}.",
                    gap));
    out.line();
    out.notice(
        "an intermediate n is best: n = 1 (TD(0)) moves the final reward back one state per "
        "episode, while n = 512 almost never bootstraps (an episode rarely lasts 512 steps, and n "
        "beyond the end is the Monte Carlo return) and its noisy returns only tolerate small step "
        "sizes. Your table should match the toolkit's to rounding; n = 4 with alpha near 0.4 "
        "should be about the lowest.");
    return 0;
  });
}
