// What lesson-mdp computes before it prints, for its tests.
#pragma once

#include <string>
#include <vector>

#include "mdp/finite_mdp.hpp"

namespace rl::lessons {

// The states reachable from the start distribution: breadth first from every state with start
// probability > 0, over every legal action's outcomes with probability > 0. Terminal states are
// reached but not left. reachable[s] is true for each.
std::vector<bool> reachable_states(const rl::mdp::FiniteMdp& mdp);
int count_reachable_states(const rl::mdp::FiniteMdp& mdp);

// One line of the catalogue table.
struct CatalogueRow {
  std::string name;
  std::string description;
  bool built = false;  // false: a large model skipped with --quick
  int states = 0;
  int reachable = 0;
  int actions = 0;
  int pairs = 0;
  int outcomes = 0;
  double gamma = 0.0;
};

// Every catalogue problem; large ones are built only when `build_large`.
std::vector<CatalogueRow> catalogue_rows(bool build_large);

}  // namespace rl::lessons
