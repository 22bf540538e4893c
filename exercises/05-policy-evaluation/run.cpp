// `exercise run 05`: Figure 4.1 of lesson-dp with your expected backup and your sweeps, beside
// the toolkit's evaluation and the exact linear solve.
#include <string>
#include <vector>

#include <fmt/format.h>

#include "exercises/05-policy-evaluation/policy_evaluation.hpp"
#include "exercises/support/exercise.hpp"
#include "lessons/cli/lesson_app.hpp"
#include "lessons/lesson_dp.hpp"
#include "lessons/text/style.hpp"
#include "mdp/gridworlds.hpp"
#include "tabular/dp_backup.hpp"
#include "tabular/policy_evaluation.hpp"
#include "tabular/policy_improvement.hpp"

int main(int argc, char** argv) {
  rl::cli::LessonApp app("exercise run 05-policy-evaluation",
                         "Figure 4.1 with your expected backup and iterative policy evaluation");
  double theta = 1e-4;
  app.add_real("--theta", theta, "stop sweeping when max |Δ| < θ (the lesson's 1e-4)", 1e-15, 1.0);
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;
  rl::cli::Output& out = app.out();
  return rl::exercises::run_section([&] {
    namespace tab = rl::tabular;
    using rl::mdp::Values;
    const rl::mdp::FiniteMdp mdp = rl::mdp::small_gridworld_4_1();
    const rl::mdp::TabularPolicy pi = rl::mdp::TabularPolicy::uniform(mdp);
    const int max_sweeps = 100'000;
    auto t = [&out](const std::string& text) { return rl::text::styled_text(text, out.style()); };

    out.heading(t("Iterative policy evaluation with your backup — Sutton & Barto, Figure 4.1"),
                t("4×4 gridworld · terminals at both corners (G) · reward −1 per move · γ = 1 · "
                  "random policy π"));
    out.formula(
        t("v_{k+1}(s) = Σ_a π(a|s) Σ_s' p(s'|s,a) [ r + γ v_k(s') ]                 (eq. 4.5)"));

    // One backup: state (0,1) from v_1, yours beside the toolkit's.
    const Values v1 = rl::exercises::iterative_evaluation(mdp, pi, 1.0, theta, 1).values;
    double toolkit_backup = 0.0;
    for (rl::Action a : mdp.legal_actions(1)) {
      toolkit_backup += pi.prob(1, a) * tab::expected_update(mdp, v1, 1.0, 1, a);
    }
    out.line(t(fmt::format(
        "  one backup: v_2{} = {:.4f} from your v_1   (toolkit: {:.4f}; by hand "
        "(−2 − 2 − 1 − 2)/4)",
        mdp.state_name(1), rl::exercises::expected_backup(mdp, pi, v1, 1.0, 1), toolkit_backup)));
    out.line();

    // The book's two columns, v_k by your sweeps (k = 0, 1, 2, 3, 10, ∞) and the toolkit's greedy
    // policy w.r.t. each.
    auto snapshot = [&](const std::string& k, const std::string& title, const Values& v) {
      return rl::lessons::EvaluationSnapshot{k, title, v,
                                             tab::improve_policy(mdp, v, 1.0, 1e-9).actions};
    };
    std::vector<rl::lessons::EvaluationSnapshot> snapshots;
    snapshots.push_back(snapshot("0", "k = 0", Values::Zero(mdp.num_states())));
    for (int k : {1, 2, 3, 10}) {
      snapshots.push_back(
          snapshot(std::to_string(k), fmt::format("k = {}", k),
                   rl::exercises::iterative_evaluation(mdp, pi, 1.0, theta, k).values));
    }
    const rl::exercises::EvaluationRun yours =
        rl::exercises::iterative_evaluation(mdp, pi, 1.0, theta, max_sweeps);
    snapshots.push_back(snapshot(yours.converged ? "∞" : std::to_string(yours.sweeps),
                                 yours.converged
                                     ? fmt::format("k = ∞ ({} sweeps)", yours.sweeps)
                                     : fmt::format("k = {} (not converged)", yours.sweeps),
                                 yours.values));
    rl::lessons::print_evaluation_snapshots(out, mdp, snapshots);

    const tab::EvaluationResult toolkit =
        tab::evaluate_policy(mdp, pi, {.gamma = 1.0, .theta = theta, .max_sweeps = max_sweeps});
    const Values exact = tab::evaluate_policy_exact(mdp, pi, 1.0);
    out.line(
        t(fmt::format("  sweeps until max |Δ| < {:g}: yours {}{}, the toolkit's {}", theta,
                      yours.sweeps, yours.converged ? "" : " (not converged)", toolkit.sweeps)));
    out.line(t(fmt::format("  after the last sweep, max |v_yours − v_toolkit| = {:.1e}",
                           (yours.values - toolkit.values).lpNorm<Eigen::Infinity>())));
    out.line(t(fmt::format("  exact solve of (I − γP^π) v = r^π: max |v_yours − v_π| = {:.1e}",
                           (yours.values - exact).lpNorm<Eigen::Infinity>())));
    out.line();
    out.notice(
        t("your tables should be the book's: −1 everywhere at k = 1, −1.75 beside a corner at "
          "k = 2, and v_π = −14 … −22 at k = ∞, with the toolkit's sweep count. The greedy policy "
          "stops changing at k = 3, long before the values converge."));
    return 0;
  });
}
