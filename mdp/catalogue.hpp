// The catalogue of classic finite MDPs by name, for lessons' `--problem NAME` and for tests that
// run an algorithm on every problem. Each problem registers itself in the file that defines it:
//
//   const rl::mdp::ProblemRegistrar registrar{{.name = "my-maze",
//                                              .description = "my 5x5 maze, -1 a step",
//                                              .build = [] { return my_maze(); },
//                                              .order = 500}};
//
//   for (const ProblemEntry& p : catalogue()) { FiniteMdp mdp = p.build(); ... }
//   FiniteMdp mdp = build_problem("gridworld-4.1");   // InvalidOption lists the names if unknown
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/registry.hpp"
#include "mdp/finite_mdp.hpp"

namespace rl::mdp {

struct ProblemEntry {
  std::string name;                // "gridworld-4.1", "gambler", "jacks-car-rental", ...
  std::string description;         // one line with its source: "4x4 gridworld, S&B Example 4.1"
  FiniteMdp (*build)() = nullptr;  // with its textbook defaults
  bool large = false;              // slow to build or to solve exactly (Jack's car rental)
  int order = 100;                 // position in listings (course order); ties by name
};

using ProblemRegistrar = Registrar<ProblemEntry>;

// Every registered problem, in course order.
std::vector<ProblemEntry> catalogue();

// The problem called `name`. Throws rl::InvalidOption "problem = NAME: allowed: ..." if unknown.
FiniteMdp build_problem(std::string_view name);

// The names, in catalogue order (for --problem's allowed values).
std::vector<std::string> problem_names();

}  // namespace rl::mdp
