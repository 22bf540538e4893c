// `exercise run 04`: your map of the 4×3 world, drawn and solved as lesson-mdp and lesson-dp
// show a map: its layout, the transitions of the start, and v* and π* by value iteration, beside
// the utilities Russell & Norvig publish.
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "exercises/04-map-file/aima_4x3.hpp"
#include "exercises/04-map-file/map_file.hpp"
#include "exercises/support/exercise.hpp"
#include "lessons/cli/blocks.hpp"
#include "lessons/cli/lesson_app.hpp"
#include "lessons/cli/mdp_view.hpp"
#include "lessons/lesson_mdp.hpp"
#include "lessons/text/style.hpp"
#include "lessons/text/table.hpp"
#include "mdp/gridworld_map.hpp"
#include "tabular/value_iteration.hpp"

int main(int argc, char** argv) {
  rl::cli::LessonApp app("exercise run 04-map-file",
                         "Your map of the 4x3 world (Russell & Norvig), drawn and solved");
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;
  rl::cli::Output& out = app.out();
  const auto t = [&](const std::string& text) { return rl::text::styled_text(text, out.style()); };
  return rl::exercises::run_section([&] {
    namespace aima = rl::exercises::aima_4x3;
    const std::string text = rl::exercises::russell_norvig_4x3_map();
    out.heading("Your map file",
                t("the 4×3 world of Russell & Norvig, AIMA (3rd ed.), Figure 17.1"));
    for (const std::string& line : rl::text::split_lines(text)) out.line("    " + line);
    out.line();
    // A ParseError ("russell_norvig_4x3_map:line:column: ...") ends the run here, with its
    // message on stderr.
    const rl::mdp::GridworldMap map = rl::mdp::parse_gridworld_map(text, "russell_norvig_4x3_map");
    for (const std::string& warning : rl::mdp::validate_gridworld(map))
      out.line("warning: " + warning);
    const rl::mdp::FiniteMdp mdp = rl::mdp::build_gridworld(map);
    out.line(fmt::format("{}: {} states ({} reachable from the start), {} actions, gamma = {}",
                         mdp.name(), mdp.num_states(), rl::lessons::count_reachable_states(mdp),
                         mdp.num_actions(), mdp.gamma()));
    out.line(fmt::format("  {} (s,a) pairs, {} outcomes", mdp.num_pairs(), mdp.num_outcomes()));
    rl::lessons::print_layouts(out, {&mdp});
    out.heading("Transitions");
    rl::State start = 0;
    for (rl::State s = 0; s < mdp.num_states(); ++s) {
      if (mdp.start_distribution()[s] > 0.0) start = s;
    }
    rl::lessons::print_transitions(out, mdp, start);

    out.heading("v* and π* by value iteration",
                t("the Bellman optimality backup until max |Δ| < 1e-12"));
    out.formula(
        t("v_{k+1}(s) = max_a Σ_{s',r} p(s', r | s, a) [ r + γ v_k(s') ]        (eq. 4.10)"));
    const rl::tabular::ValueIterationResult vi =
        rl::tabular::value_iteration(mdp, {.gamma = mdp.gamma(), .theta = 1e-12});
    out.line(fmt::format("  value iteration: {} sweeps{}", vi.sweeps,
                         vi.converged ? "" : " (did not converge)"));
    const rl::text::GridShape shape = rl::cli::grid_shape(mdp);
    std::vector<std::vector<rl::Action>> actions(static_cast<std::size_t>(mdp.num_states()));
    if (vi.optimal_actions.num_states() == mdp.num_states()) {
      for (rl::State s = 0; s < mdp.num_states(); ++s) {
        for (const rl::Action a : vi.optimal_actions[s])
          actions[static_cast<std::size_t>(s)].push_back(a);
      }
    }
    rl::cli::print_blocks(out,
                          {out.value_grid_block(shape, rl::cli::values_on_grid(mdp, vi.values),
                                                {.title = "v*", .precision = 3, .heat = true}),
                           out.policy_grid_block(shape, rl::cli::arrows_on_grid(mdp, actions),
                                                 t("π* (all optimal actions)"))},
                          {.blank_after = true});

    rl::text::Table table;
    table.title = "v* of your map against the utilities of AIMA Figure 17.3";
    table.row_label_header = "cell";
    table.columns = {"v*", "v* − 0.04", "AIMA U(s)", "optimal", "AIMA π*"};
    table.precision = {4, 4, 3, 0, 0};
    const std::optional<rl::mdp::GridLayout>& grid = mdp.grid();
    for (int r = 0; r < aima::kRows; ++r) {
      for (int c = 0; c < aima::kCols; ++c) {
        const double u = aima::kUtilities[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
        if (std::isnan(u) || !grid || r >= grid->rows || c >= grid->cols) continue;
        const rl::State s = grid->cell_state[static_cast<std::size_t>(grid->cell(r, c))];
        if (s < 0) continue;
        std::string chosen;
        for (const rl::Action a : actions[static_cast<std::size_t>(s)])
          chosen += (chosen.empty() ? "" : " ") + mdp.action_name(a);
        table.add_row(
            fmt::format("({},{})", r, c),
            {vi.values[s], vi.values[s] + aima::kStepReward, u, chosen,
             std::string(aima::kPolicy[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)])});
      }
    }
    out.table(table);
    out.notice(
        t("the book pays R(s) = −0.04 in the state being left, the map on the move that leaves it, "
          "so on every non-terminal cell v* = U(s) − R(s): the column v* − 0.04 should match the "
          "book's to three decimals. From (2,2) the agent goes left, the long way round: at −0.04 "
          "a move the detour is cheaper than passing (1,2), where a slip leads into the −1."));
    return 0;
  });
}
