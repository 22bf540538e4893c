#include "tabular/learner_registry.hpp"

namespace rl::tabular {

std::vector<LearnerEntry> registered_learners() {
  return Registry<LearnerEntry>::entries();
}

std::vector<std::string> learner_names() {
  return Registry<LearnerEntry>::names();
}

LearnerEntry find_learner(std::string_view name, std::string_view what) {
  return Registry<LearnerEntry>::find(name, what);
}

}  // namespace rl::tabular
