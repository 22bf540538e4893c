// `exercise run 07`: Figure 4.3 of lesson-dp (the gambler's problem) with your value iteration,
// beside the toolkit's.
#include <string>
#include <vector>

#include <fmt/format.h>

#include "exercises/07-value-iteration/value_iteration.hpp"
#include "exercises/support/exercise.hpp"
#include "lessons/cli/lesson_app.hpp"
#include "lessons/lesson_dp.hpp"
#include "lessons/text/style.hpp"
#include "mdp/gambler.hpp"
#include "tabular/policy_improvement.hpp"
#include "tabular/value_iteration.hpp"

int main(int argc, char** argv) {
  rl::cli::LessonApp app("exercise run 07-value-iteration",
                         "Figure 4.3, the gambler's problem, with your value iteration");
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;
  rl::cli::Output& out = app.out();
  return rl::exercises::run_section([&] {
    namespace tab = rl::tabular;
    auto t = [&out](const std::string& text) { return rl::text::styled_text(text, out.style()); };
    const double theta = 1e-10;
    const double p_heads = 0.4;  // the book's (and the lesson's print helper assumes it)
    const rl::mdp::FiniteMdp mdp = rl::mdp::gamblers_problem({.p_heads = p_heads, .goal = 100});
    out.heading(t("Value iteration with your backup — Sutton & Barto, Example 4.3 / Figure 4.3"),
                t(fmt::format("capital 1..99 · stake 1..min(s, 100 − s) · heads (p_h = {:g}) wins "
                              "the stake · +1 at 100 · γ = 1",
                              p_heads)));
    out.formula(
        t("v_{k+1}(s) = max_stake [ p_h v_k(s + stake) + (1 − p_h) v_k(s − stake) ]      (eq. "
          "4.10)"));

    // The figure's numbers from your sweeps: v_k after sweeps 1, 2, 3, 32 (θ = 0 runs exactly k
    // sweeps), then to max |Δ| < θ; the optimal stakes are the toolkit's greedy sets w.r.t. your v.
    rl::lessons::GamblerFigure fig;
    auto capital_values = [](const rl::mdp::Values& v) {
      std::vector<double> y;
      for (int s = 1; s < 100; ++s) y.push_back(v[s]);
      return y;
    };
    const rl::exercises::ValueIterationRun yours =
        rl::exercises::value_iteration_sweeps(mdp, 1.0, theta, 100'000);
    for (int k : {1, 2, 3, 32}) {
      if (k >= yours.sweeps) break;
      fig.sweeps.push_back({.sweep = k,
                            .values = capital_values(
                                rl::exercises::value_iteration_sweeps(mdp, 1.0, 0.0, k).values)});
    }
    fig.sweeps.push_back({.sweep = yours.sweeps, .values = capital_values(yours.values)});
    fig.values = yours.values;
    fig.stakes = tab::improve_policy(mdp, yours.values, 1.0, 1e-9).actions;
    fig.smallest_stake.assign(101, 0);
    for (int s = 1; s < 100; ++s) {
      if (fig.stakes[s].size() > 1) ++fig.several;
      fig.smallest_stake[static_cast<std::size_t>(s)] = fig.stakes[s].front();
    }
    rl::lessons::print_gambler_figure(out, mdp, fig);

    const tab::ValueIterationResult toolkit =
        tab::value_iteration(mdp, {.gamma = 1.0, .theta = theta});
    out.line(
        t(fmt::format("  sweeps until max |Δ| < {:g}: yours {}{}, the toolkit's {}", theta,
                      yours.sweeps, yours.converged ? "" : " (not converged)", toolkit.sweeps)));
    out.line(t(fmt::format("  max |v_yours − v_toolkit| = {:.1e}",
                           (yours.values - toolkit.values).lpNorm<Eigen::Infinity>())));
    out.line();
    out.notice(
        t("your curves should be the book's: after sweep 1 only a capital of 50 or more has "
          "value (0.4), after sweep 2 there are steps at 25, 50 and 75, and the final v* rises to "
          "1 with v*(50) = p_h. The smallest optimal stake is not unique; bold play (stake "
          "min(s, 100 − s)) is always among the optimal ones when p_h < 1/2."));
    return 0;
  });
}
