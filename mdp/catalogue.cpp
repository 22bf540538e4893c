#include "mdp/catalogue.hpp"

namespace rl::mdp {

std::vector<ProblemEntry> catalogue() {
  return Registry<ProblemEntry>::entries();
}

std::vector<std::string> problem_names() {
  return Registry<ProblemEntry>::names();
}

FiniteMdp build_problem(std::string_view name) {
  return Registry<ProblemEntry>::find(name, "problem").build();
}

}  // namespace rl::mdp
