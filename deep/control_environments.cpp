#include "deep/control_environments.hpp"

#include "deep/acrobot.hpp"
#include "deep/cartpole.hpp"
#include "deep/mountain_car.hpp"
#include "deep/pendulum.hpp"
#include "mdp/errors.hpp"

namespace rl::deep {

std::vector<std::string> control_environment_ids() {
  return {"CartPole-v1", "MountainCar-v0", "Acrobot-v1", "Pendulum-v1"};
}

std::unique_ptr<ControlEnvironment> make_control_environment(std::string_view id) {
  if (id == "CartPole-v1") return std::make_unique<CartPole>();
  if (id == "MountainCar-v0") return std::make_unique<MountainCar>();
  if (id == "Acrobot-v1") return std::make_unique<Acrobot>();
  if (id == "Pendulum-v1") return std::make_unique<Pendulum>();
  std::string known;
  for (const std::string& name : control_environment_ids()) {
    known += (known.empty() ? "" : ", ") + name;
  }
  throw InvalidOption("unknown control environment '" + std::string(id) + "'; known: " + known);
}

}  // namespace rl::deep
