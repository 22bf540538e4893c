// `exercise run 19`: REINFORCE on the short corridor (lesson-pg's section 1, S&B Example 13.1)
// with your update, beside the toolkit's LinearSoftmaxReinforce on the same random streams.
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/rng.hpp"
#include "deep/reinforce.hpp"
#include "deep/short_corridor.hpp"
#include "exercises/19-reinforce/student_corridor.hpp"
#include "exercises/support/exercise.hpp"
#include "lessons/cli/lesson_app.hpp"
#include "lessons/cli/policy_training.hpp"
#include "lessons/text/table.hpp"

int main(int argc, char** argv) {
  rl::cli::LessonApp app("exercise run 19-reinforce",
                         "REINFORCE on the short corridor with your update, beside the toolkit's");
  int runs = 100;
  int episodes = 1000;
  app.add_count("--runs", runs, "independent runs (100; 20 with --quick)", 1, 100'000);
  app.add_count("--episodes", episodes, "episodes per run", 1, 100'000);
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;
  rl::cli::Output& out = app.out();
  if (out.quick() && runs == 100) runs = 20;
  return rl::exercises::run_section([&] {
    const double alpha = 0x1p-12;
    const double p0 = 0.1;
    const int max_steps = 1000;
    const auto n = static_cast<std::size_t>(episodes);
    std::vector<double> yours(n, 0.0), toolkit(n, 0.0);
    double yours_p = 0.0, toolkit_p = 0.0;
    for (int r = 0; r < runs; ++r) {
      rl::deep::ShortCorridor env;
      rl::exercises::StudentCorridorReinforce agent(alpha, p0, max_steps);
      rl::Rng rng = rl::make_rng(out.seed(), static_cast<std::uint64_t>(r));
      for (std::size_t e = 0; e < n; ++e)
        yours[e] += agent.run_episode(env, rng).total_reward / runs;
      yours_p += agent.p_right() / runs;

      rl::deep::LinearSoftmaxReinforce reference(
          rl::deep::short_corridor_features(),
          {.alpha = alpha,
           .initial_theta = rl::deep::short_corridor_initial_theta(p0),
           .max_episode_steps = max_steps});
      rl::Rng reference_rng = rl::make_rng(out.seed(), static_cast<std::uint64_t>(r));
      for (std::size_t e = 0; e < n; ++e) {
        toolkit[e] += reference.run_episode(env, reference_rng).total_reward / runs;
      }
      toolkit_p += reference.action_probabilities(rl::deep::ShortCorridor::kStart)(0) / runs;
    }
    const double p_star = rl::deep::short_corridor_optimal_probability();
    const double v_star = rl::deep::short_corridor_start_value(p_star);
    auto value = [](double p) {
      return p > 0.0 && p < 1.0 ? rl::deep::short_corridor_start_value(p)
                                : -std::numeric_limits<double>::infinity();
    };

    out.heading("REINFORCE on the short corridor with your update - Sutton & Barto, Example 13.1",
                fmt::format("total reward per episode, mean of {} runs of {} episodes, alpha = "
                            "2^-12, gamma = 1,\nstarting from pi(right) = {}",
                            runs, episodes, p0));
    out.formula("theta <- theta + alpha gamma^t G_t grad ln pi(A_t | S_t, theta)      (13.8)");
    out.formula("grad ln pi(a) = x(s, a) - sum_b pi(b) x(s, b) = e_a - pi      (13.9)");
    out.chart({{.name = "your REINFORCE", .y = rl::cli::moving_average(yours, 10), .x = {}},
               {.name = "the toolkit's", .y = rl::cli::moving_average(toolkit, 10), .x = {}},
               {.name = "v* = -11.66", .y = std::vector<double>(n, v_star), .x = {}}},
              {.title = "Total reward per episode (moving average of 10)",
               .x_label = "episode",
               .y_label = "G0",
               .width = 96,
               .height = 14,
               .y_min = -50.0,
               .y_max = 0.0});
    rl::text::Table t;
    t.title = fmt::format("The policies after {} episodes (mean over the runs)", episodes);
    t.row_label_header = "learner";
    t.columns = {"pi(right)", "v(start) of that pi(right)"};
    t.precision = {4, 2};
    t.add_row("your REINFORCE", {yours_p, value(yours_p)});
    t.add_row("the toolkit's", {toolkit_p, value(toolkit_p)});
    t.add_row("optimal stochastic, p* = 2 - sqrt 2", {p_star, v_star});
    out.table(t);
    out.notice(
        "both learners draw the same random numbers, so the two curves start out identical and "
        "part only where rounding differs. From pi(right) = 0.1 (v = -42) REINFORCE climbs "
        "towards the best stochastic policy, p* = 0.59 with v* = -11.66; near the top v is flat "
        "(v(0.5) = -12), so the last episodes fluctuate around -12 while p keeps creeping up. "
        "lesson-pg draws Figures 13.1 and 13.2 from pi(right) = 0.05 with the book's reference "
        "code's floor of 0.05 on the action probabilities.");
    return 0;
  });
}
