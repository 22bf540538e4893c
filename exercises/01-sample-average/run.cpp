// `exercise run 01`: Figure 2.2 of lesson-bandits with your ε-greedy agents, beside the
// toolkit's ε = 0.1 agent.
#include <vector>

#include <fmt/format.h>

#include "bandits/epsilon_greedy.hpp"
#include "exercises/01-sample-average/student_agent.hpp"
#include "exercises/support/exercise.hpp"
#include "lessons/cli/lesson_app.hpp"
#include "lessons/lesson_bandits.hpp"

int main(int argc, char** argv) {
  rl::cli::LessonApp app("exercise run 01-sample-average",
                         "Figure 2.2 with your sample averages and ε-greedy selection");
  int runs = 2000;
  app.add_count("--runs", runs, "independent testbeds (2000 in the book; 200 with --quick)", 1,
                100'000);
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;
  rl::cli::Output& out = app.out();
  if (out.quick() && runs == 2000) runs = 200;
  return rl::exercises::run_section([&] {
    const int k = 10;
    std::vector<rl::bandits::Agent> agents = {rl::exercises::StudentEpsilonGreedy(k, 0.0),
                                              rl::exercises::StudentEpsilonGreedy(k, 0.01),
                                              rl::exercises::StudentEpsilonGreedy(k, 0.1),
                                              rl::bandits::EpsilonGreedy(k, {.epsilon = 0.1})};
    rl::lessons::BanditFigure figure =
        rl::lessons::agents_figure({.runs = runs, .steps = 1000, .seed = out.seed()}, agents);
    figure.labels.back() = "toolkit, eps = 0.1";

    out.heading("Figure 2.2 with your agent",
                fmt::format("10-armed testbed, {} runs of 1000 steps", runs));
    out.formula("Q(A) ← Q(A) + (1/N(A)) [R − Q(A)]   (2.3)");
    rl::lessons::print_reward_chart(out, figure, "Your agents: average reward");
    rl::lessons::print_optimal_chart(out, figure, "Your agents: % optimal action");
    out.notice(
        "your ε = 0.1 curve should follow the toolkit's: the same algorithm on the same testbeds, "
        "with random numbers of its own (over --quick's 200 runs the two differ by a few %). "
        "Greedy levels off near 1; ε = 0.01 keeps climbing past step 1000.");
    return 0;
  });
}
