// The numbers behind an MDP's value and policy grids, for the CSV files of --csv DIR: the state
// drawn in each cell, v(s), and π(a|s) with one column per action.
//
//   out.value_grid(shape, values_on_grid(mdp, v), {.title = "v*"}, value_cells(mdp, v));
//   out.policy_grid(shape, arrows, "π*", policy_cells(mdp, arrows));
#pragma once

#include <cstdint>
#include <vector>

#include "lessons/text/csv.hpp"
#include "mdp/finite_mdp.hpp"
#include "mdp/policy.hpp"

namespace rl::cli {

// The cells of mdp's grid with the state drawn in each (-1 for walls). Throws rl::InvalidModel
// when the MDP has no GridLayout.
text::GridCsv grid_cells(const mdp::FiniteMdp& mdp);

// ... and v(s) of each state drawn, terminal states included (the picture leaves them blank).
text::GridCsv value_cells(const mdp::FiniteMdp& mdp, const mdp::Values& v);

// ... and the policy the arrows draw: π(a|s) uniform over the actions whose arrow a cell shows
// (a greedy policy with ties broken at random), 0 for the others; a cell without arrows gets
// no probabilities. The arrows column names the directions ("up|right").
text::GridCsv policy_cells(const mdp::FiniteMdp& mdp, const std::vector<std::uint16_t>& arrows);

// ... with π(a|s) of a given policy instead.
text::GridCsv policy_cells(const mdp::FiniteMdp& mdp, const mdp::TabularPolicy& policy,
                           const std::vector<std::uint16_t>& arrows);

// Both: v(s), then the policy the arrows draw (for text::render_value_policy_grid).
text::GridCsv value_policy_cells(const mdp::FiniteMdp& mdp, const mdp::Values& v,
                                 const std::vector<std::uint16_t>& arrows);

}  // namespace rl::cli
