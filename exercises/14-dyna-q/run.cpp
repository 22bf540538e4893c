// `exercise run 14`: Figure 8.2 of lesson-dyna with your planning step: Dyna-Q on the Dyna maze,
// steps per episode for n = 0, 5 and 50 planning steps.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/rng.hpp"
#include "exercises/14-dyna-q/student_dyna.hpp"
#include "exercises/support/exercise.hpp"
#include "lessons/cli/lesson_app.hpp"
#include "lessons/cli/runs.hpp"
#include "lessons/lesson_dyna.hpp"
#include "lessons/text/style.hpp"
#include "mdp/gridworlds.hpp"
#include "mdp/mdp_environment.hpp"
#include "tabular/episode_loop.hpp"

int main(int argc, char** argv) {
  rl::cli::LessonApp app("exercise run 14-dyna-q",
                         "Figure 8.2 (the Dyna maze) with your Dyna-Q planning step");
  int runs = 30;
  int episodes = 50;
  app.add_count("--runs", runs, "runs averaged (30 in the book; 5 with --quick)", 1, 100'000);
  app.add_count("--episodes", episodes, "episodes per run (50; 20 with --quick)", 1, 100'000);
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;
  rl::cli::Output& out = app.out();
  if (out.quick()) {
    runs = std::min(runs, 5);
    episodes = std::min(episodes, 20);
  }
  const auto say = [&](const std::string& s) { return rl::text::styled_text(s, out.style()); };
  return rl::exercises::run_section([&] {
    const rl::mdp::FiniteMdp maze = rl::mdp::dyna_maze();
    // The lesson's settings and streams: the curve of n, run r draws from
    // derive_seed(derive_seed(seed, 100 + n), r).
    const rl::lessons::DynaStepsSettings settings{
        .gamma = maze.gamma(), .runs = runs, .episodes = episodes, .seed = out.seed()};
    std::vector<rl::lessons::DynaStepsCurve> yours;
    for (const int n : settings.planning_steps) {
      const std::uint64_t stream =
          rl::derive_seed(settings.seed, 100 + static_cast<std::uint64_t>(n));
      rl::lessons::DynaStepsCurve c{.planning_steps = n, .mean_steps = {}, .truncated = 0};
      std::vector<int> truncated(static_cast<std::size_t>(runs), 0);
      c.mean_steps = rl::cli::mean_of_runs(
          runs, episodes, settings.threads, [&](int r, std::vector<double>& steps) {
            rl::mdp::MdpEnvironment env(maze);
            rl::Rng rng(rl::derive_seed(stream, static_cast<std::uint64_t>(r)));
            rl::exercises::StudentDynaQ agent(env, {.alpha = settings.alpha,
                                                    .gamma = settings.gamma,
                                                    .epsilon = settings.epsilon,
                                                    .planning_steps = n});
            for (int e = 0; e < episodes; ++e) {
              const rl::tabular::EpisodeStats stats =
                  rl::tabular::run_episode(env, agent, rng, {.max_steps = settings.max_steps});
              steps[static_cast<std::size_t>(e)] = stats.steps;
              if (stats.truncated) ++truncated[static_cast<std::size_t>(r)];
            }
          });
      for (const int t : truncated) c.truncated += t;
      yours.push_back(std::move(c));
    }

    out.heading("Figure 8.2 with your planning step: Dyna-Q on the Dyna maze");
    out.line(fmt::format("  {}: from S to G, +1 on reaching G and 0 otherwise.", maze.name()));
    out.line("  Q starts at 0 and ties are broken at random.");
    out.line(
        say(fmt::format("  γ = {}, α = {}, ε = {}; {} episodes, mean of {} runs; n = 0, 5, "
                        "50 planning steps.",
                        settings.gamma, settings.alpha, settings.epsilon, episodes, runs)));
    out.line();
    out.formula(
        say("planning (yours), n times:  S ← a random observed state, A ← an action "
            "taken in S,\n"
            "    R, S′ ← Model(S,A),  Q(S,A) ← Q(S,A) + α [ R + γ max_a Q(S′,a) − "
            "Q(S,A) ]"));
    rl::lessons::print_steps_chart(out, yours, episodes, runs);
    int truncated = 0;
    for (const rl::lessons::DynaStepsCurve& c : yours) truncated += c.truncated;
    if (truncated > 0) {
      out.line(fmt::format("  {} episodes were cut at the {}-step limit.", truncated,
                           settings.max_steps));
    }

    // The toolkit's DynaQ on the same random numbers.
    const std::vector<rl::lessons::DynaStepsCurve> toolkit =
        rl::lessons::dyna_steps_figure(maze, settings);
    double gap = 0.0;
    for (std::size_t c = 0; c < yours.size(); ++c) {
      for (std::size_t e = 0; e < yours[c].mean_steps.size(); ++e) {
        gap = std::max(gap, std::abs(yours[c].mean_steps[e] - toolkit[c].mean_steps[e]));
      }
    }
    out.line(
        fmt::format("  The toolkit's tabular::DynaQ from the same random numbers: the mean "
                    "steps differ by at most {:g}.",
                    gap));
    out.line();
    out.notice(
        "episode 1 takes hundreds of steps for every n: until G is first reached every reward is "
        "0 and planning has nothing to spread. From episode 2 on, n = 50 follows a path close to "
        "the shortest (14 steps, a little more with epsilon = 0.1) within a few episodes, while "
        "n = 0 takes far longer. With the state and the action drawn as the toolkit draws them, "
        "your curves are the toolkit's exactly.");
    return 0;
  });
}
