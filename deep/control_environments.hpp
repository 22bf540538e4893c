// The control environments by name, for lessons and tools that take --env. Each environment
// registers itself in the file that defines it:
//
//   const rl::deep::ControlEnvironmentRegistrar registrar{
//       {.name = "MyCart-v0", .make = [] { return std::unique_ptr<ControlEnvironment>(...); }}};
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/registry.hpp"
#include "deep/control_environment.hpp"

namespace rl::deep {

struct ControlEnvironmentEntry {
  std::string name;                                         // Gymnasium's id: "CartPole-v1"
  std::unique_ptr<ControlEnvironment> (*make)() = nullptr;  // with default options
  int order = 100;                                          // position in listings; ties by name
};

using ControlEnvironmentRegistrar = Registrar<ControlEnvironmentEntry>;

// Gymnasium's ids: "CartPole-v1", "MountainCar-v0", "Acrobot-v1", "Pendulum-v1" (with the
// default discrete torques {−2, +2} for step(int); step_continuous() takes any torque), and any
// other registered environment.
std::vector<std::string> control_environment_ids();

// A new environment with default options. Throws rl::InvalidOption naming the known ids.
std::unique_ptr<ControlEnvironment> make_control_environment(std::string_view id);

}  // namespace rl::deep
