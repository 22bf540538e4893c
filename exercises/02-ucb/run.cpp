// `exercise run 02`: Figure 2.4 of lesson-bandits with your UCB agent, beside the toolkit's UCB
// and ε-greedy.
#include <vector>

#include <fmt/format.h>

#include "bandits/epsilon_greedy.hpp"
#include "bandits/ucb.hpp"
#include "exercises/02-ucb/student_agent.hpp"
#include "exercises/support/exercise.hpp"
#include "lessons/cli/lesson_app.hpp"
#include "lessons/lesson_bandits.hpp"
#include "lessons/text/style.hpp"

int main(int argc, char** argv) {
  rl::cli::LessonApp app("exercise run 02-ucb",
                         "Figure 2.4 with your upper-confidence-bound action selection");
  int runs = 2000;
  double c = 2.0;
  app.add_count("--runs", runs, "independent testbeds (2000 in the book; 200 with --quick)", 1,
                100'000);
  app.add_real("--c", c, "the exploration weight c of your agent (2 in the book)", 0.0, 100.0);
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;
  rl::cli::Output& out = app.out();
  if (out.quick() && runs == 2000) runs = 200;
  // Unicode as is; with --ascii spelled out, as the lesson prints it.
  const auto t = [&](const std::string& text) { return rl::text::styled_text(text, out.style()); };
  return rl::exercises::run_section([&] {
    const int k = 10;
    std::vector<rl::bandits::Agent> agents = {rl::exercises::StudentUcb(k, c),
                                              rl::bandits::Ucb(k, {.c = 2.0}),
                                              rl::bandits::EpsilonGreedy(k, {.epsilon = 0.1})};
    rl::lessons::BanditFigure figure =
        rl::lessons::agents_figure({.runs = runs, .steps = 1000, .seed = out.seed()}, agents);
    figure.labels = {fmt::format("yours, UCB c = {:g}", c), "toolkit, UCB c = 2",
                     "ε-greedy ε = 0.1"};

    out.heading("Figure 2.4 with your agent",
                fmt::format("10-armed testbed, {} runs of 1000 steps, sample averages", runs));
    out.formula(
        t("A_t = argmax_a [ Q_t(a) + c √( ln t / N_t(a) ) ]                       (eq. 2.10)"));
    rl::lessons::print_reward_chart(out, figure, "Your agent: average reward");
    rl::lessons::print_summary_table(out, figure, "Your agent", "agent");
    const std::vector<double>& yours = figure.result.agents[0].reward.mean;
    out.line(
        fmt::format("  your agent's average reward at steps 10, 11, 12: {:.3f}, {:.3f}, {:.3f}",
                    yours[9], yours[10], yours[11]));
    out.line("  (step 11 is the spike: about 1.09 on average over many runs)");
    out.notice(t(
        "your curve should follow the toolkit's UCB: the same algorithm on the same testbeds, with "
        "random numbers of its own for the ties. Both stay above ε-greedy after the first hundred "
        "steps. Steps 1–10 try each arm once (average reward near 0); at step 11 every bonus is "
        "the same, c √(ln 11), so the arm with the best single reward is taken: the spike."));
    return 0;
  });
}
