// `exercise run 06`: the greedy policies of Figure 4.1 and π* of Figure 3.5 with your greedy
// actions, compared state by state with the toolkit's.
#include <algorithm>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "exercises/06-policy-improvement/policy_improvement.hpp"
#include "exercises/06-policy-improvement/student_sets.hpp"
#include "exercises/support/exercise.hpp"
#include "lessons/cli/blocks.hpp"
#include "lessons/cli/lesson_app.hpp"
#include "lessons/lesson_dp.hpp"
#include "lessons/text/style.hpp"
#include "mdp/gridworlds.hpp"
#include "tabular/policy_improvement.hpp"
#include "tabular/value_iteration.hpp"

namespace {

// The states whose greedy actions differ from the toolkit's.
int differing_states(const rl::tabular::ActionSets& yours, const rl::tabular::ActionSets& toolkit) {
  int differ = 0;
  for (rl::State s = 0; s < toolkit.num_states(); ++s) {
    if (s >= yours.num_states() || !std::ranges::equal(yours[s], toolkit[s])) ++differ;
  }
  return differ;
}

}  // namespace

int main(int argc, char** argv) {
  rl::cli::LessonApp app(
      "exercise run 06-policy-improvement",
      "Figure 4.1's greedy policies and Figure 3.5's π* with your greedy actions");
  double tolerance = 1e-9;
  app.add_real("--tolerance", tolerance, "the tie tolerance (the lesson's 1e-9)", 0.0, 1.0);
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;
  rl::cli::Output& out = app.out();
  return rl::exercises::run_section([&] {
    namespace tab = rl::tabular;
    auto t = [&out](const std::string& text) { return rl::text::styled_text(text, out.style()); };

    // Figure 4.1: v_k of the toolkit's sweeps, the greedy policies by your function.
    const rl::mdp::FiniteMdp grid41 = rl::mdp::small_gridworld_4_1();
    out.heading(
        t("Greedy policy improvement with your ties — Sutton & Barto, Figure 4.1"),
        t("4×4 gridworld · v_k by the toolkit's sweeps (θ = 1e-4) · arrows: your greedy actions"));
    out.formula(
        t("π'(s) = argmax_a [ r(s,a) + γ Σ_s' p(s'|s,a) v(s') ]   all ties kept    (eq. 4.9)"));
    rl::lessons::EvaluationFigure fig = rl::lessons::policy_evaluation_figure(
        grid41, {.gamma = 1.0, .theta = 1e-4, .find_first_optimal = false});
    int differ41 = 0;
    for (rl::lessons::EvaluationSnapshot& snap : fig.snapshots) {
      snap.greedy = rl::exercises::to_action_sets(
          rl::exercises::greedy_actions(grid41, snap.values, 1.0, tolerance));
      differ41 += differing_states(
          snap.greedy, tab::improve_policy(grid41, snap.values, 1.0, tolerance).actions);
    }
    rl::lessons::print_evaluation_snapshots(out, grid41, fig.snapshots);
    out.line(
        t(fmt::format("  states where your greedy actions differ from the toolkit's: {} of {} "
                      "({} pictures of {} states)",
                      differ41, fig.snapshots.size() * 16, fig.snapshots.size(), 16)));

    // Figure 3.5: v* by the toolkit's value iteration, π* by your function.
    const rl::mdp::FiniteMdp grid35 = rl::mdp::sutton_barto_gridworld_3_5();
    const rl::mdp::Values v_star =
        tab::value_iteration(grid35, {.gamma = 0.9, .theta = 1e-10}).values;
    const tab::ActionSets yours = rl::exercises::to_action_sets(
        rl::exercises::greedy_actions(grid35, v_star, 0.9, tolerance));
    out.heading(t("π* with your ties — Sutton & Barto, Example 3.5 / Figure 3.5"),
                t("5×5 gridworld · γ = 0.9 · v* by the toolkit's value iteration (θ = 1e-10)"));
    rl::cli::print_blocks(
        out, {rl::lessons::value_grid(grid35, v_star, "v*", 1, out),
              rl::lessons::arrow_grid(grid35, yours, "your π* (all greedy actions)", out)});
    out.line(t(fmt::format(
        "  states where your greedy actions differ from the toolkit's: {} of {}",
        differing_states(yours, tab::improve_policy(grid35, v_star, 0.9, tolerance).actions),
        grid35.num_states())));
    out.line();
    out.notice(
        t("the arrows should be the book's: every action at k = 0, then the moves towards the "
          "corners, and from k = 3 on the optimal policy with two arrows where two moves tie. The "
          "ties are equal only up to rounding (v_∞ after 173 sweeps is −14 … −22 to about 2e-3): "
          "try --tolerance 0 to see arrows disappear."));
    return 0;
  });
}
