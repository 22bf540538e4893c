#include "deep/semi_gradient_sarsa.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/errors.hpp"
#include "core/rng.hpp"

namespace rl::deep {

namespace {

void check_epsilon(double epsilon) {
  if (!(epsilon >= 0.0 && epsilon <= 1.0)) {
    throw InvalidOption("SemiGradientSarsaOptions.epsilon = " + std::to_string(epsilon) +
                        ": must be in [0, 1]");
  }
}

}  // namespace

SemiGradientSarsa::SemiGradientSarsa(TileCoder coder, int num_actions,
                                     SemiGradientSarsaOptions options)
    : coder_(std::move(coder)), options_(options) {
  if (num_actions < 1) {
    throw InvalidOption("SemiGradientSarsa: num_actions = " + std::to_string(num_actions) +
                        ": must be >= 1");
  }
  if (!(options_.alpha > 0.0 && options_.alpha <= 1.0)) {
    throw InvalidOption("SemiGradientSarsaOptions.alpha = " + std::to_string(options_.alpha) +
                        ": must be in (0, 1] (the step per weight is alpha / num_tilings)");
  }
  if (!(options_.gamma >= 0.0 && options_.gamma <= 1.0)) {
    throw InvalidOption("SemiGradientSarsaOptions.gamma = " + std::to_string(options_.gamma) +
                        ": must be in [0, 1]");
  }
  check_epsilon(options_.epsilon);
  if (!std::isfinite(options_.initial_value)) {
    throw InvalidOption("SemiGradientSarsaOptions.initial_value must be finite");
  }
  w_ = Eigen::MatrixXd::Constant(coder_.num_features(), num_actions,
                                 options_.initial_value / coder_.num_tilings());
}

void SemiGradientSarsa::set_epsilon(double epsilon) {
  check_epsilon(epsilon);
  options_.epsilon = epsilon;
}

void SemiGradientSarsa::tiles_of(std::span<const double> s, Tiles& tiles) const {
  coder_.active_tiles(s,
                      std::span<int>(tiles.data(), static_cast<std::size_t>(coder_.num_tilings())));
}

double SemiGradientSarsa::value_of(const Tiles& tiles, int a) const {
  double q = 0.0;  // q̂ = wᵀx: the sum of the active tiles' weights
  for (int t = 0; t < coder_.num_tilings(); ++t) q += w_(tiles[t], a);
  return q;
}

double SemiGradientSarsa::value(std::span<const double> s, int a) const {
  if (a < 0 || a >= num_actions()) {
    throw std::out_of_range("SemiGradientSarsa::value: action " + std::to_string(a) +
                            " is not in [0, " + std::to_string(num_actions()) + ")");
  }
  Tiles tiles;
  tiles_of(s, tiles);
  return value_of(tiles, a);
}

double SemiGradientSarsa::max_value(std::span<const double> s) const {
  Tiles tiles;
  tiles_of(s, tiles);
  double best = value_of(tiles, 0);
  for (int a = 1; a < num_actions(); ++a) best = std::max(best, value_of(tiles, a));
  return best;
}

int SemiGradientSarsa::greedy_action(std::span<const double> s, Rng& rng) const {
  Tiles tiles;
  tiles_of(s, tiles);
  // Ties broken uniformly at random by reservoir sampling over the maximisers.
  double best = value_of(tiles, 0);
  int choice = 0;
  int ties = 1;
  for (int a = 1; a < num_actions(); ++a) {
    const double q = value_of(tiles, a);
    if (q > best) {
      best = q;
      choice = a;
      ties = 1;
    } else if (q == best) {
      ++ties;
      if (uniform_int(rng, ties) == 0) choice = a;
    }
  }
  return choice;
}

int SemiGradientSarsa::act(std::span<const double> s, Rng& rng) const {
  if (options_.epsilon > 0.0 && uniform01(rng) < options_.epsilon) {
    return uniform_int(rng, num_actions());
  }
  return greedy_action(s, rng);
}

SemiGradientUpdate SemiGradientSarsa::update(std::span<const double> s, int a, double reward,
                                             std::span<const double> next, int next_action,
                                             bool terminated) {
  if (a < 0 || a >= num_actions() ||
      (!terminated && (next_action < 0 || next_action >= num_actions()))) {
    throw std::out_of_range("SemiGradientSarsa::update: action " + std::to_string(a) +
                            " or next action " + std::to_string(next_action) + " is not in [0, " +
                            std::to_string(num_actions()) + ")");
  }
  Tiles tiles;
  tiles_of(s, tiles);
  SemiGradientUpdate u;
  u.action = a;
  u.reward = reward;
  u.old_value = value_of(tiles, a);
  u.terminal = terminated;
  if (!terminated) {
    Tiles next_tiles;
    tiles_of(next, next_tiles);
    u.next_action = next_action;
    u.discount = options_.gamma;
    u.bootstrap = value_of(next_tiles, next_action);
  }
  u.target = u.reward + u.discount * u.bootstrap;  // R + γ q̂(S′,A′,w)
  u.td_error = u.target - u.old_value;
  u.step = options_.alpha / coder_.num_tilings();
  // eq. 10.1: ∇q̂(S,A,w) = x(S,A), 1 on the active tiles of action A.
  for (int t = 0; t < coder_.num_tilings(); ++t) w_(tiles[t], a) += u.step * u.td_error;
  u.new_value = value_of(tiles, a);
  return u;
}

SarsaEpisode run_sarsa_episode(ControlEnvironment& env, SemiGradientSarsa& agent, Rng& rng,
                               const std::function<void(const SemiGradientUpdate&)>& observer) {
  SarsaEpisode episode;
  std::span<const double> obs = env.reset(rng);
  std::vector<double> s(obs.begin(), obs.end());  // S, kept while the env overwrites its buffer
  int a = agent.act(s, rng);
  for (;;) {
    const ControlStep step = env.step(a, rng);
    ++episode.steps;
    episode.total_reward += step.reward;
    const int next_a = step.terminated ? -1 : agent.act(step.observation, rng);
    const SemiGradientUpdate u =
        agent.update(s, a, step.reward, step.observation, next_a, step.terminated);
    if (observer) observer(u);
    if (step.terminated || step.truncated) {
      episode.terminated = step.terminated;
      return episode;
    }
    std::copy(step.observation.begin(), step.observation.end(), s.begin());
    a = next_a;
  }
}

}  // namespace rl::deep
