#include "pomdp/finite_pomdp.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "core/errors.hpp"

namespace rl::pomdp {

namespace {

constexpr double kSumTolerance = 1e-9;

std::vector<std::string> default_names(const char* prefix, int n) {
  std::vector<std::string> names;
  names.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) names.push_back(fmt::format("{}{}", prefix, i));
  return names;
}

const std::string& name_at(const std::vector<std::string>& names, int i, const char* what) {
  if (i < 0 || i >= static_cast<int>(names.size())) {
    throw std::out_of_range(fmt::format("{} {} out of range [0, {})", what, i, names.size()));
  }
  return names[static_cast<std::size_t>(i)];
}

std::optional<int> find_name(const std::vector<std::string>& names, const std::string& name) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<int>(i);
  }
  return std::nullopt;
}

}  // namespace

const std::string& FinitePomdp::state_name(State s) const {
  return name_at(state_names_, s, "state");
}
const std::string& FinitePomdp::action_name(Action a) const {
  return name_at(action_names_, a, "action");
}
const std::string& FinitePomdp::observation_name(Observation o) const {
  return name_at(observation_names_, o, "observation");
}
std::optional<Action> FinitePomdp::find_action(const std::string& name) const {
  return find_name(action_names_, name);
}
std::optional<Observation> FinitePomdp::find_observation(const std::string& name) const {
  return find_name(observation_names_, name);
}

int FinitePomdp::check_action(Action a) const {
  if (a < 0 || a >= num_actions()) {
    throw std::out_of_range(fmt::format("action {} out of range [0, {})", a, num_actions()));
  }
  return a;
}

mdp::FiniteMdp FinitePomdp::underlying_mdp() const {
  const int n = num_states();
  mdp::MdpBuilder b(n, num_actions());
  b.set_name(name_ + " (fully observed)").set_gamma(gamma_);
  for (State s = 0; s < n; ++s) b.set_state_name(s, state_names_[static_cast<std::size_t>(s)]);
  for (Action a = 0; a < num_actions(); ++a) {
    b.set_action_name(a, action_names_[static_cast<std::size_t>(a)]);
  }
  for (State s = 0; s < n; ++s) {
    for (Action a = 0; a < num_actions(); ++a) {
      // R(s,a) is the expected reward of the pair; every outcome carries it.
      for (State next = 0; next < n; ++next) {
        const double p = transitions_[static_cast<std::size_t>(a)](s, next);
        if (p > 0.0) b.add_transition(s, a, p, next, rewards_(s, a));
      }
    }
  }
  b.set_start_distribution(
      std::vector<double>(initial_belief_.data(), initial_belief_.data() + initial_belief_.size()));
  return std::move(b).build();
}

PomdpBuilder::PomdpBuilder(int num_states, int num_actions, int num_observations)
    : num_observations_(num_observations) {
  if (num_states < 1 || num_actions < 1 || num_observations < 1) {
    throw InvalidModel(fmt::format(
        "a POMDP needs at least one state, action and observation (got {} states, {} actions, {} "
        "observations)",
        num_states, num_actions, num_observations));
  }
  transitions_.assign(static_cast<std::size_t>(num_actions),
                      Eigen::MatrixXd::Zero(num_states, num_states));
  observations_.assign(static_cast<std::size_t>(num_actions),
                       Eigen::MatrixXd::Zero(num_states, num_observations));
  rewards_ = Eigen::MatrixXd::Zero(num_states, num_actions);
  initial_belief_.assign(static_cast<std::size_t>(num_states), 1.0 / num_states);
  state_names_ = default_names("s", num_states);
  action_names_ = default_names("a", num_actions);
  observation_names_ = default_names("o", num_observations);
}

void PomdpBuilder::check_state(State s, const char* what) const {
  if (s < 0 || s >= num_states()) {
    throw InvalidModel(fmt::format("{}: {} {} out of range [0, {})", name_, what, s, num_states()));
  }
}
void PomdpBuilder::check_action(Action a) const {
  if (a < 0 || a >= num_actions()) {
    throw InvalidModel(fmt::format("{}: action {} out of range [0, {})", name_, a, num_actions()));
  }
}
void PomdpBuilder::check_observation(Observation o) const {
  if (o < 0 || o >= num_observations_) {
    throw InvalidModel(
        fmt::format("{}: observation {} out of range [0, {})", name_, o, num_observations_));
  }
}

PomdpBuilder& PomdpBuilder::set_name(std::string name) {
  name_ = std::move(name);
  return *this;
}
PomdpBuilder& PomdpBuilder::set_gamma(double gamma) {
  gamma_ = gamma;  // checked in build()
  return *this;
}
PomdpBuilder& PomdpBuilder::set_transition(State s, Action a, State next, double probability) {
  check_state(s, "state");
  check_action(a);
  check_state(next, "next state");
  transitions_[static_cast<std::size_t>(a)](s, next) = probability;
  return *this;
}
PomdpBuilder& PomdpBuilder::add_transition(State s, Action a, State next, double probability) {
  check_state(s, "state");
  check_action(a);
  check_state(next, "next state");
  transitions_[static_cast<std::size_t>(a)](s, next) += probability;
  return *this;
}
PomdpBuilder& PomdpBuilder::set_observation(Action a, State next, Observation o,
                                            double probability) {
  check_action(a);
  check_state(next, "next state");
  check_observation(o);
  observations_[static_cast<std::size_t>(a)](next, o) = probability;
  return *this;
}
PomdpBuilder& PomdpBuilder::set_reward(State s, Action a, double reward) {
  check_state(s, "state");
  check_action(a);
  rewards_(s, a) = reward;
  return *this;
}
PomdpBuilder& PomdpBuilder::add_reward(State s, Action a, double reward) {
  check_state(s, "state");
  check_action(a);
  rewards_(s, a) += reward;
  return *this;
}
PomdpBuilder& PomdpBuilder::set_initial_belief(std::vector<double> belief) {
  initial_belief_ = std::move(belief);  // checked in build()
  return *this;
}
PomdpBuilder& PomdpBuilder::set_state_name(State s, std::string name) {
  check_state(s, "state");
  state_names_[static_cast<std::size_t>(s)] = std::move(name);
  return *this;
}
PomdpBuilder& PomdpBuilder::set_action_name(Action a, std::string name) {
  check_action(a);
  action_names_[static_cast<std::size_t>(a)] = std::move(name);
  return *this;
}
PomdpBuilder& PomdpBuilder::set_observation_name(Observation o, std::string name) {
  check_observation(o);
  observation_names_[static_cast<std::size_t>(o)] = std::move(name);
  return *this;
}

FinitePomdp PomdpBuilder::build() const {
  const int n = num_states();
  const auto sname = [&](State s) { return state_names_[static_cast<std::size_t>(s)]; };
  const auto aname = [&](Action a) { return action_names_[static_cast<std::size_t>(a)]; };
  const auto oname = [&](Observation o) { return observation_names_[static_cast<std::size_t>(o)]; };
  if (!(gamma_ >= 0.0 && gamma_ <= 1.0)) {
    throw InvalidModel(fmt::format("{}: gamma = {}: allowed: [0, 1]", name_, gamma_));
  }
  for (Action a = 0; a < num_actions(); ++a) {
    const Eigen::MatrixXd& t = transitions_[static_cast<std::size_t>(a)];
    const Eigen::MatrixXd& z = observations_[static_cast<std::size_t>(a)];
    for (State s = 0; s < n; ++s) {
      double sum = 0.0;
      for (State next = 0; next < n; ++next) {
        const double p = t(s, next);
        if (!std::isfinite(p) || p < 0.0) {
          throw InvalidModel(fmt::format("{}: T(s'={}|s={}, a={}) = {}: allowed: [0, 1]", name_,
                                         sname(next), sname(s), aname(a), p));
        }
        sum += p;
      }
      if (std::abs(sum - 1.0) > kSumTolerance) {
        throw InvalidModel(
            fmt::format("{}: T(·|s={}, a={}) sums to {}, not 1", name_, sname(s), aname(a), sum));
      }
      double zsum = 0.0;
      for (Observation o = 0; o < num_observations_; ++o) {
        const double p = z(s, o);
        if (!std::isfinite(p) || p < 0.0) {
          throw InvalidModel(fmt::format("{}: Z(o={}|s'={}, a={}) = {}: allowed: [0, 1]", name_,
                                         oname(o), sname(s), aname(a), p));
        }
        zsum += p;
      }
      if (std::abs(zsum - 1.0) > kSumTolerance) {
        throw InvalidModel(
            fmt::format("{}: Z(·|s'={}, a={}) sums to {}, not 1", name_, sname(s), aname(a), zsum));
      }
      if (!std::isfinite(rewards_(s, a))) {
        throw InvalidModel(fmt::format("{}: R(s={}, a={}) = {}: allowed: a finite number", name_,
                                       sname(s), aname(a), rewards_(s, a)));
      }
    }
  }
  if (static_cast<int>(initial_belief_.size()) != n) {
    throw InvalidModel(fmt::format("{}: the initial belief has {} entries, not one per state ({})",
                                   name_, initial_belief_.size(), n));
  }
  double bsum = 0.0;
  for (State s = 0; s < n; ++s) {
    const double p = initial_belief_[static_cast<std::size_t>(s)];
    if (!std::isfinite(p) || p < 0.0) {
      throw InvalidModel(
          fmt::format("{}: initial belief b0(s={}) = {}: allowed: [0, 1]", name_, sname(s), p));
    }
    bsum += p;
  }
  if (std::abs(bsum - 1.0) > kSumTolerance) {
    throw InvalidModel(fmt::format("{}: the initial belief sums to {}, not 1", name_, bsum));
  }

  FinitePomdp p;
  p.name_ = name_;
  p.num_observations_ = num_observations_;
  p.gamma_ = gamma_;
  p.transitions_ = transitions_;
  p.observations_ = observations_;
  p.rewards_ = rewards_;
  p.initial_belief_ = Eigen::Map<const Eigen::VectorXd>(initial_belief_.data(), n);
  p.state_names_ = state_names_;
  p.action_names_ = action_names_;
  p.observation_names_ = observation_names_;
  return p;
}

}  // namespace rl::pomdp
