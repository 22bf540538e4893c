// The maximization-bias MDP (Sutton & Barto Example 6.7).
#include "mdp/maximization_bias.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "mdp/catalogue.hpp"

namespace rl::mdp {

using namespace maximization_bias;

namespace {

void validate(const MaximizationBiasOptions& o) {
  if (o.b_actions < 1 || o.b_actions > 10000) {
    throw InvalidOption(
        fmt::format("maximization bias: b_actions {} is out of range [1, 10000]", o.b_actions));
  }
  if (!std::isfinite(o.b_mean)) {
    throw InvalidOption(fmt::format("maximization bias: b_mean {} is not finite", o.b_mean));
  }
  if (!(std::isfinite(o.b_std) && o.b_std >= 0.0)) {
    throw InvalidOption(
        fmt::format("maximization bias: b_std {} is out of range [0, inf)", o.b_std));
  }
}

std::string state_label(State s) {
  switch (s) {
    case kA:
      return "A";
    case kB:
      return "B";
    case kEnd:
      return "end";
    default:
      return "s" + std::to_string(s);
  }
}

std::string action_label(Action a) {
  if (a == kLeft) return "left";
  if (a == kRight) return "right";
  return "b" + std::to_string(a - kFirstB + 1);
}

}  // namespace

double standard_normal(Rng& rng) {
  // Box–Muller: for U1 in (0, 1] and U2 in [0, 1), sqrt(−2 ln U1)·cos(2π U2) ~ N(0, 1).
  const double u1 = 1.0 - uniform01(rng);
  const double u2 = uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

MaximizationBiasEnv::MaximizationBiasEnv(MaximizationBiasOptions options) : options_(options) {
  validate(options_);
  a_actions_ = {kLeft, kRight};
  for (int i = 0; i < options_.b_actions; ++i) b_actions_.push_back(kFirstB + i);
}

State MaximizationBiasEnv::reset(Rng& /*rng*/) {
  state_ = kA;
  return state_;
}

StepResult MaximizationBiasEnv::step(Action action, Rng& rng) {
  if (state_ < 0) throw std::logic_error("MaximizationBiasEnv::step: called before reset()");
  if (state_ == kEnd) {
    throw std::logic_error("MaximizationBiasEnv::step: the episode has ended; call reset()");
  }
  if (state_ == kA && (action == kLeft || action == kRight)) {
    state_ = action == kLeft ? kB : kEnd;
    return StepResult{state_, 0.0, state_ == kEnd, false};
  }
  if (state_ == kB && action >= kFirstB && action < kFirstB + options_.b_actions) {
    state_ = kEnd;
    // R ~ N(b_mean, b_std²), the same for every B action.
    return StepResult{kEnd, options_.b_mean + options_.b_std * standard_normal(rng), true, false};
  }
  throw InvalidModel(fmt::format(
      "MaximizationBiasEnv::step: action {} is not legal in state {} ({}); legal actions: {}",
      action, state_, state_label(state_),
      state_ == kA ? std::string("0 (left), 1 (right)")
                   : fmt::format("{} .. {} (b1 .. b{})", kFirstB, kFirstB + options_.b_actions - 1,
                                 options_.b_actions)));
}

std::span<const Action> MaximizationBiasEnv::legal_actions(State s) const {
  if (s == kA) return a_actions_;
  if (s == kB) return b_actions_;
  return {};
}

std::string MaximizationBiasEnv::state_name(State s) const {
  return state_label(s);
}

std::string MaximizationBiasEnv::action_name(Action a) const {
  return action_label(a);
}

FiniteMdp maximization_bias_model(MaximizationBiasOptions options) {
  validate(options);
  MdpBuilder b(3, options.b_actions + 2);
  b.set_name("maximization bias (Example 6.7, expected rewards)");
  for (State s = 0; s < 3; ++s) b.set_state_name(s, state_label(s));
  for (Action a = 0; a < options.b_actions + 2; ++a) b.set_action_name(a, action_label(a));
  b.set_terminal(kEnd);
  b.add_transition(kA, kLeft, 1.0, kB, 0.0);
  b.add_transition(kA, kRight, 1.0, kEnd, 0.0);
  for (int i = 0; i < options.b_actions; ++i) {
    b.add_transition(kB, kFirstB + i, 1.0, kEnd, options.b_mean);  // E[N(b_mean, b_std²)]
  }
  b.set_start(kA);
  b.set_gamma(1.0);
  return b.build();
}

// In the catalogue (catalogue.hpp), in course order.
namespace {
const ProblemRegistrar registrar{{.name = "max-bias",
                                  .description = "S&B Ex. 6.7: A/B, mean rewards",
                                  .build = [] { return maximization_bias_model(); },
                                  .large = false,
                                  .order = 110}};
}  // namespace

}  // namespace rl::mdp
