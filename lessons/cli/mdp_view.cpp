#include "lessons/cli/mdp_view.hpp"

#include <cmath>
#include <limits>

namespace rl::cli {

namespace {
const mdp::GridLayout& layout_of(const mdp::FiniteMdp& mdp) {
  if (!mdp.grid()) {
    throw InvalidModel("the MDP '" + mdp.name() + "' has no grid layout to draw");
  }
  return *mdp.grid();
}
}  // namespace

text::GridShape grid_shape(const mdp::FiniteMdp& mdp) {
  const mdp::GridLayout& grid = layout_of(mdp);
  const int cells = grid.rows * grid.cols;
  text::GridShape shape{.rows = grid.rows,
                        .cols = grid.cols,
                        .kinds = std::vector<text::CellKind>(cells, text::CellKind::Free),
                        .labels = std::vector<std::string>(cells)};
  int starts = 0;
  for (State s = 0; s < mdp.num_states(); ++s) starts += mdp.start_distribution()(s) > 0 ? 1 : 0;
  for (int cell = 0; cell < cells; ++cell) {
    if (!grid.cell_label.empty()) shape.labels[cell] = grid.cell_label[cell];
    const State s = grid.cell_state.empty() ? -1 : grid.cell_state[cell];
    if ((!grid.wall.empty() && grid.wall[cell]) || s < 0) {
      shape.kinds[cell] = text::CellKind::Wall;
    } else if (mdp.is_terminal(s)) {
      shape.kinds[cell] = text::CellKind::Terminal;
    } else if (starts == 1 && mdp.start_distribution()(s) > 0) {
      shape.kinds[cell] = text::CellKind::Start;
    }
  }
  return shape;
}

std::vector<double> values_on_grid(const mdp::FiniteMdp& mdp, const mdp::Values& v,
                                   bool show_terminal_values) {
  const mdp::GridLayout& grid = layout_of(mdp);
  std::vector<double> cells(static_cast<std::size_t>(grid.rows * grid.cols),
                            std::numeric_limits<double>::quiet_NaN());
  for (std::size_t cell = 0; cell < cells.size(); ++cell) {
    const State s = grid.cell_state[cell];
    if (s < 0 || (!grid.wall.empty() && grid.wall[cell])) continue;
    if (mdp.is_terminal(s) && !show_terminal_values) continue;
    cells[cell] = v(s);
  }
  return cells;
}

std::uint16_t direction_of(const std::string& name) {
  if (name == "up") return text::kUp;
  if (name == "down") return text::kDown;
  if (name == "left") return text::kLeft;
  if (name == "right") return text::kRight;
  if (name == "up_left") return text::kUpLeft;
  if (name == "up_right") return text::kUpRight;
  if (name == "down_left") return text::kDownLeft;
  if (name == "down_right") return text::kDownRight;
  if (name == "stay") return text::kStay;
  return 0;
}

std::vector<std::uint16_t> arrows_on_grid(const mdp::FiniteMdp& mdp,
                                          const std::vector<std::vector<Action>>& actions) {
  const mdp::GridLayout& grid = layout_of(mdp);
  std::vector<std::uint16_t> arrows(static_cast<std::size_t>(grid.rows * grid.cols), 0);
  for (std::size_t cell = 0; cell < arrows.size(); ++cell) {
    const State s = grid.cell_state[cell];
    if (s < 0 || static_cast<std::size_t>(s) >= actions.size()) continue;
    for (Action a : actions[s]) arrows[cell] |= direction_of(mdp.action_name(a));
  }
  return arrows;
}

std::vector<std::uint16_t> greedy_arrows(const mdp::FiniteMdp& mdp, const mdp::ActionValues& q,
                                         double tolerance) {
  std::vector<std::vector<Action>> best(static_cast<std::size_t>(mdp.num_states()));
  for (State s = 0; s < mdp.num_states(); ++s) {
    double max_q = -std::numeric_limits<double>::infinity();
    for (Action a : mdp.legal_actions(s)) max_q = std::max(max_q, q(s, a));
    for (Action a : mdp.legal_actions(s)) {
      if (q(s, a) >= max_q - tolerance) best[s].push_back(a);
    }
  }
  return arrows_on_grid(mdp, best);
}

std::vector<std::uint16_t> learned_arrows(const mdp::FiniteMdp& mdp, const mdp::ActionValues& q,
                                          double tolerance) {
  std::vector<std::uint16_t> arrows = greedy_arrows(mdp, q, tolerance);
  for (State s = 0; s < mdp.num_states(); ++s) {
    const auto legal = mdp.legal_actions(s);
    const int cell = mdp.grid()->state_cell[static_cast<std::size_t>(s)];
    if (legal.size() < 2 || cell < 0) continue;
    bool all_tie = true;
    for (const Action a : legal) all_tie = all_tie && q(s, a) == q(s, legal.front());
    if (all_tie) arrows[static_cast<std::size_t>(cell)] = 0;
  }
  return arrows;
}

mdp::Values state_values(const mdp::FiniteMdp& mdp, const mdp::ActionValues& q) {
  mdp::Values v = mdp::Values::Zero(mdp.num_states());
  for (State s = 0; s < mdp.num_states(); ++s) {
    const auto legal = mdp.legal_actions(s);
    if (legal.empty()) continue;
    double best = q(s, legal.front());
    for (const Action a : legal) best = std::max(best, q(s, a));
    v(s) = best;
  }
  return v;
}

std::vector<std::uint16_t> policy_arrows(const mdp::FiniteMdp& mdp,
                                         const mdp::TabularPolicy& policy) {
  std::vector<std::vector<Action>> chosen(static_cast<std::size_t>(mdp.num_states()));
  for (State s = 0; s < mdp.num_states(); ++s) {
    for (Action a : mdp.legal_actions(s)) {
      if (policy.prob(s, a) > 0) chosen[s].push_back(a);
    }
  }
  return arrows_on_grid(mdp, chosen);
}

}  // namespace rl::cli
