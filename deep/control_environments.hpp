// The control environments by name, for lessons and tools that take --env.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "deep/control_environment.hpp"

namespace rl::deep {

// Gymnasium's ids: "CartPole-v1", "MountainCar-v0", "Acrobot-v1", "Pendulum-v1" (with the
// default discrete torques {−2, +2} for step(int); step_continuous() takes any torque).
std::vector<std::string> control_environment_ids();

// A new environment with default options. Throws rl::InvalidOption naming the known ids.
std::unique_ptr<ControlEnvironment> make_control_environment(std::string_view id);

}  // namespace rl::deep
