#include "lessons/cli/grid_csv.hpp"

#include "lessons/cli/mdp_view.hpp"

namespace rl::cli {

text::GridCsv grid_cells(const mdp::FiniteMdp& mdp) {
  if (!mdp.grid()) {
    throw InvalidModel("the MDP '" + mdp.name() + "' has no grid layout to draw");
  }
  const mdp::GridLayout& layout = *mdp.grid();
  text::GridCsv grid{.rows = layout.rows,
                     .cols = layout.cols,
                     .states = {},
                     .values = {},
                     .actions = {},
                     .probabilities = {},
                     .arrows = {}};
  const std::size_t cells = static_cast<std::size_t>(layout.rows * layout.cols);
  for (std::size_t cell = 0; cell < cells; ++cell) {
    const State s = cell < layout.cell_state.size() ? layout.cell_state[cell] : -1;
    const bool wall = !layout.wall.empty() && layout.wall[cell];
    grid.states.push_back(wall || s >= mdp.num_states() ? -1 : s);
  }
  return grid;
}

text::GridCsv value_cells(const mdp::FiniteMdp& mdp, const mdp::Values& v) {
  text::GridCsv grid = grid_cells(mdp);
  for (const int s : grid.states) grid.values.push_back(s >= 0 && s < v.size() ? v(s) : 0.0);
  return grid;
}

namespace {

// The action names, π(a|s) from `prob` for the states drawn, and the arrows' direction names.
template <typename Prob>
void add_policy(text::GridCsv& grid, const mdp::FiniteMdp& mdp,
                const std::vector<std::uint16_t>& arrows, Prob prob) {
  for (Action a = 0; a < mdp.num_actions(); ++a) grid.actions.push_back(mdp.action_name(a));
  grid.probabilities.assign(grid.states.size(), {});
  grid.arrows.assign(grid.states.size(), "");
  for (std::size_t cell = 0; cell < grid.states.size(); ++cell) {
    const std::uint16_t drawn = cell < arrows.size() ? arrows[cell] : 0;
    grid.arrows[cell] = text::direction_names(drawn);
    const State s = grid.states[cell];
    if (s < 0) continue;
    std::vector<double> p(static_cast<std::size_t>(mdp.num_actions()), 0.0);
    if (prob(s, drawn, p)) grid.probabilities[cell] = std::move(p);
  }
}

}  // namespace

text::GridCsv policy_cells(const mdp::FiniteMdp& mdp, const std::vector<std::uint16_t>& arrows) {
  text::GridCsv grid = grid_cells(mdp);
  add_policy(grid, mdp, arrows, [&](State s, std::uint16_t drawn, std::vector<double>& p) {
    std::vector<Action> shown;
    for (const Action a : mdp.legal_actions(s)) {
      const std::uint16_t d = direction_of(mdp.action_name(a));
      if (d != 0 && (drawn & d) != 0) shown.push_back(a);
    }
    for (const Action a : shown) {
      p[static_cast<std::size_t>(a)] = 1.0 / static_cast<double>(shown.size());
    }
    return !shown.empty();
  });
  return grid;
}

text::GridCsv policy_cells(const mdp::FiniteMdp& mdp, const mdp::TabularPolicy& policy,
                           const std::vector<std::uint16_t>& arrows) {
  text::GridCsv grid = grid_cells(mdp);
  add_policy(grid, mdp, arrows, [&](State s, std::uint16_t, std::vector<double>& p) {
    if (s >= policy.num_states() || mdp.legal_actions(s).empty()) return false;
    for (Action a = 0; a < mdp.num_actions() && a < policy.num_actions(); ++a) {
      p[static_cast<std::size_t>(a)] = policy.prob(s, a);
    }
    return true;
  });
  return grid;
}

text::GridCsv value_policy_cells(const mdp::FiniteMdp& mdp, const mdp::Values& v,
                                 const std::vector<std::uint16_t>& arrows) {
  text::GridCsv grid = policy_cells(mdp, arrows);
  grid.values = value_cells(mdp, v).values;
  return grid;
}

}  // namespace rl::cli
