#include "deep/control_environment.hpp"

#include <stdexcept>

namespace rl::deep {

ControlStep ControlEnvironment::step_continuous(std::span<const double> /*action*/, Rng& /*rng*/) {
  throw std::logic_error(name() +
                         ": step_continuous(): this environment has discrete actions "
                         "only (action_size() == 0); use step(int)");
}

std::string ControlEnvironment::action_name(int a) const {
  return "a" + std::to_string(a);
}

double ControlEnvironment::action_low(int i) const {
  throw std::out_of_range(name() + ": action_low(" + std::to_string(i) +
                          "): no continuous action component " + std::to_string(i));
}

double ControlEnvironment::action_high(int i) const {
  throw std::out_of_range(name() + ": action_high(" + std::to_string(i) +
                          "): no continuous action component " + std::to_string(i));
}

}  // namespace rl::deep
