// `exercise run 03`: Figure 2.5 of lesson-bandits with your gradient bandit agents, beside the
// toolkit's.
#include <string>
#include <vector>

#include <fmt/format.h>

#include "bandits/gradient_bandit.hpp"
#include "exercises/03-gradient-bandit/student_agent.hpp"
#include "exercises/support/exercise.hpp"
#include "lessons/cli/lesson_app.hpp"
#include "lessons/lesson_bandits.hpp"
#include "lessons/text/style.hpp"

int main(int argc, char** argv) {
  rl::cli::LessonApp app("exercise run 03-gradient-bandit",
                         "Figure 2.5 with your soft-max policy and preference update");
  int runs = 2000;
  app.add_count("--runs", runs, "independent testbeds (2000 in the book; 200 with --quick)", 1,
                100'000);
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;
  rl::cli::Output& out = app.out();
  if (out.quick() && runs == 2000) runs = 200;
  // Unicode as is; with --ascii spelled out, as the lesson prints it (R̄ has a combining bar).
  const auto t = [&](std::string text) {
    if (!out.style().unicode) {
      for (std::size_t at; (at = text.find("R̄")) != std::string::npos;) text.replace(at, 3, "Rbar");
    }
    return rl::text::styled_text(text, out.style());
  };
  return rl::exercises::run_section([&] {
    const int k = 10;
    std::vector<rl::bandits::Agent> agents;
    std::vector<std::string> labels;
    for (bool baseline : {true, false}) {
      for (double alpha : {0.1, 0.4}) {
        agents.push_back(rl::exercises::StudentGradientBandit(k, alpha, baseline));
        labels.push_back(fmt::format("α = {:g}, {}", alpha, baseline ? "baseline" : "no baseline"));
      }
    }
    agents.push_back(rl::bandits::GradientBandit(k, {.alpha = 0.1, .baseline = true}));
    labels.push_back("toolkit: α = 0.1, baseline");
    rl::lessons::BanditFigure figure = rl::lessons::agents_figure(
        {.testbed = {.mean_offset = 4.0}, .runs = runs, .steps = 1000, .seed = out.seed()}, agents);
    figure.labels = labels;

    out.heading("Figure 2.5 with your agents",
                t(fmt::format("10-armed testbed shifted by +4 (q*(a) ~ N(4, 1)), {} runs of 1000 "
                              "steps",
                              runs)));
    out.formula(
        t("π_t(a) = e^{H_t(a)} / Σ_b e^{H_t(b)}                                   (eq. 2.11)"));
    out.formula(
        t("H_{t+1}(a) = H_t(a) + α (R_t − R̄_t) (1[a = A_t] − π_t(a))            (eq. 2.12)"));
    rl::lessons::print_optimal_chart(out, figure, "Your agents: % optimal action");
    rl::lessons::print_summary_table(out, figure, "Your agents", "agent");
    out.notice(
        t("the first four curves are yours. Your α = 0.1 curve with the baseline should follow "
          "the toolkit's (the same algorithm on the same testbeds, random numbers of its own), "
          "near 80% optimal by step 1000. "
          "Without the baseline every reward, being near +4, pushes up whatever arm was pulled: "
          "your no-baseline curves should stay far below."));
    return 0;
  });
}
