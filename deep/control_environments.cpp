#include "deep/control_environments.hpp"

namespace rl::deep {

std::vector<std::string> control_environment_ids() {
  return Registry<ControlEnvironmentEntry>::names();
}

std::unique_ptr<ControlEnvironment> make_control_environment(std::string_view id) {
  return Registry<ControlEnvironmentEntry>::find(id, "environment").make();
}

}  // namespace rl::deep
