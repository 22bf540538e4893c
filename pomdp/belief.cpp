#include "pomdp/belief.hpp"

#include <cmath>

#include <fmt/format.h>

#include "core/errors.hpp"

namespace rl::pomdp {

namespace {

int sample_index(const double* p, int n, Rng& rng) {
  double u = uniform01(rng);
  for (int i = 0; i < n; ++i) {
    if (u < p[i]) return i;
    u -= p[i];
  }
  // Rounding left u just above the total: the last index with mass.
  for (int i = n - 1; i >= 0; --i) {
    if (p[i] > 0.0) return i;
  }
  return n - 1;
}

}  // namespace

void check_belief(const FinitePomdp& pomdp, const Belief& b, const std::string& what) {
  if (b.size() != pomdp.num_states()) {
    throw InvalidModel(fmt::format("{}: the {} has {} entries, not one per state ({})",
                                   pomdp.name(), what, b.size(), pomdp.num_states()));
  }
  double sum = 0.0;
  for (State s = 0; s < pomdp.num_states(); ++s) {
    if (!std::isfinite(b(s)) || b(s) < 0.0) {
      throw InvalidModel(fmt::format("{}: the {} b(s={}) = {}: allowed: [0, 1]", pomdp.name(), what,
                                     pomdp.state_name(s), b(s)));
    }
    sum += b(s);
  }
  if (std::abs(sum - 1.0) > 1e-9) {
    throw InvalidModel(fmt::format("{}: the {} sums to {}, not 1", pomdp.name(), what, sum));
  }
}

Eigen::VectorXd predict_belief(const FinitePomdp& pomdp, const Belief& b, Action a) {
  check_belief(pomdp, b);
  return pomdp.transition(a).transpose() * b;  // Σ_s T(s′|s,a) b(s)
}

Eigen::VectorXd observation_probabilities(const FinitePomdp& pomdp, const Belief& b, Action a) {
  return pomdp.observation(a).transpose() * predict_belief(pomdp, b, a);
}

BeliefUpdate update_belief(const FinitePomdp& pomdp, const Belief& b, Action a, Observation o) {
  if (o < 0 || o >= pomdp.num_observations()) {
    throw InvalidModel(fmt::format("{}: observation {} out of range [0, {})", pomdp.name(), o,
                                   pomdp.num_observations()));
  }
  const Eigen::VectorXd predicted = predict_belief(pomdp, b, a);
  // b′(s′) ∝ Z(o|s′,a) Σ_s T(s′|s,a) b(s)
  Belief next = pomdp.observation(a).col(o).cwiseProduct(predicted);
  const double probability = next.sum();  // P(o|b,a)
  if (!(probability > 0.0)) {
    throw ImpossibleObservation(
        fmt::format("{}: observation {} cannot follow action {} from this belief: P(o|b,a) = 0",
                    pomdp.name(), pomdp.observation_name(o), pomdp.action_name(a)));
  }
  next /= probability;
  return {std::move(next), probability};
}

State sample_state(const Belief& b, Rng& rng) {
  return sample_index(b.data(), static_cast<int>(b.size()), rng);
}

State sample_next_state(const FinitePomdp& pomdp, State s, Action a, Rng& rng) {
  // The row T(·|s,a) is strided in the column-major matrix: walk it in place.
  const Eigen::MatrixXd& t = pomdp.transition(a);
  double u = uniform01(rng);
  const int n = static_cast<int>(t.cols());
  int last = n - 1;
  for (int next = 0; next < n; ++next) {
    const double p = t(s, next);
    if (p > 0.0) last = next;
    if (u < p) return next;
    u -= p;
  }
  return last;
}

Observation sample_observation(const FinitePomdp& pomdp, Action a, State next, Rng& rng) {
  const Eigen::MatrixXd& z = pomdp.observation(a);
  double u = uniform01(rng);
  const int n = static_cast<int>(z.cols());
  int last = n - 1;
  for (int o = 0; o < n; ++o) {
    const double p = z(next, o);
    if (p > 0.0) last = o;
    if (u < p) return o;
    u -= p;
  }
  return last;
}

}  // namespace rl::pomdp
