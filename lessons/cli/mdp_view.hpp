// Drawing an MDP that has a GridLayout with rl::text: the grid's shape, values per cell, and
// arrows for the actions a policy takes. The bridge between rl::mdp and rl::text, for lessons.
//
//   text::GridShape shape = grid_shape(mdp);
//   out.print(text::render_value_grid(shape, values_on_grid(mdp, v), {.title = "v*"}, style));
//   out.print(text::render_policy_grid(shape, greedy_arrows(mdp, q), "π*", style));
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "lessons/text/grid.hpp"
#include "mdp/finite_mdp.hpp"
#include "mdp/policy.hpp"

namespace rl::cli {

// The cells of mdp's grid: walls, terminal states, the start (d0 > 0 on exactly one state) and
// the layout's labels. Throws rl::InvalidModel when the MDP has no GridLayout.
text::GridShape grid_shape(const mdp::FiniteMdp& mdp);

// One value per cell: v(s) of the state drawn there, NaN for walls and (unless
// show_terminal_values) for terminal states, which the renderer marks instead.
std::vector<double> values_on_grid(const mdp::FiniteMdp& mdp, const mdp::Values& v,
                                   bool show_terminal_values = false);

// The text::Direction bit of a move action name ("up", "down_left", "stay", ...); 0 otherwise.
std::uint16_t direction_of(const std::string& action_name);

// Arrows per cell from the set of chosen actions of each state (ties: several actions).
std::vector<std::uint16_t> arrows_on_grid(const mdp::FiniteMdp& mdp,
                                          const std::vector<std::vector<Action>>& actions);

// Arrows of the actions whose q(s, a) is within `tolerance` of max_a q(s, a) (all ties shown).
std::vector<std::uint16_t> greedy_arrows(const mdp::FiniteMdp& mdp, const mdp::ActionValues& q,
                                         double tolerance = 1e-9);

// The same, except where every legal action of a state has exactly the same value (a state never
// visited, still at Q_0): no arrow there, as in S&B Figure 8.3.
std::vector<std::uint16_t> learned_arrows(const mdp::FiniteMdp& mdp, const mdp::ActionValues& q,
                                          double tolerance = 1e-9);

// V(s) = max_a Q(s, a) over the legal actions (0 for a state without any, a terminal).
mdp::Values state_values(const mdp::FiniteMdp& mdp, const mdp::ActionValues& q);

// Arrows of the actions with π(a|s) > 0.
std::vector<std::uint16_t> policy_arrows(const mdp::FiniteMdp& mdp,
                                         const mdp::TabularPolicy& policy);

}  // namespace rl::cli
