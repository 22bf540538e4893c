#include "deep/advantages.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstddef>

#include "core/errors.hpp"

namespace rl::deep {

namespace {

void check_unit(const char* fn, const char* name, double v) {
  if (!(v >= 0.0 && v <= 1.0)) {
    throw InvalidOption(fmt::format("{}: {} must be in [0, 1], got {}", fn, name, v));
  }
}

void check_finite(const char* fn, const char* name, const std::vector<double>& v) {
  for (std::size_t t = 0; t < v.size(); ++t) {
    if (!std::isfinite(v[t])) {
      throw InvalidOption(fmt::format("{}: {}[{}] is {}, must be finite", fn, name, t, v[t]));
    }
  }
}

void check_rollout(const char* fn, const Rollout& r) {
  const std::size_t n = r.rewards.size();
  if (n < 1) throw InvalidOption(fmt::format("{}: the rollout has no steps", fn));
  auto check_size = [&](const char* name, std::size_t size) {
    if (size != n) {
      throw InvalidOption(fmt::format("{}: {} has {} entries, rewards {}", fn, name, size, n));
    }
  };
  check_size("values", r.values.size());
  check_size("terminated", r.terminated.size());
  check_size("truncated", r.truncated.size());
  if (!r.next_values.empty()) check_size("next_values", r.next_values.size());
  check_finite(fn, "rewards", r.rewards);
  check_finite(fn, "values", r.values);
  check_finite(fn, "next_values", r.next_values);
  if (!std::isfinite(r.last_value)) {
    throw InvalidOption(fmt::format("{}: last_value is {}, must be finite", fn, r.last_value));
  }
  if (r.next_values.empty()) {
    for (std::size_t t = 0; t + 1 < n; ++t) {
      if (r.truncated[t] && !r.terminated[t]) {
        throw InvalidOption(fmt::format(
            "{}: step {} is truncated before the end of the rollout; give next_values so that "
            "it can bootstrap from its episode's final state",
            fn, t));
      }
    }
  }
}

int size(const Rollout& r) {
  return static_cast<int>(r.rewards.size());
}

// Step t ends its episode or the rollout: the recursion must not look at step t + 1.
bool ends(const Rollout& r, int t) {
  const auto i = static_cast<std::size_t>(t);
  return r.terminated[i] || r.truncated[i] || t == size(r) - 1;
}

// V(s′_t), the value of the state step t led to (see the header).
double next_value(const Rollout& r, int t) {
  const auto i = static_cast<std::size_t>(t);
  if (r.terminated[i]) return 0.0;  // a terminal state is worth nothing
  if (!r.next_values.empty()) return r.next_values[i];
  if (t == size(r) - 1) return r.last_value;  // continuing or truncated at the rollout's end
  return r.values[i + 1];                     // inside an episode: s′_t = s_{t+1}
}

}  // namespace

std::vector<double> reward_to_go(const Rollout& rollout, double gamma) {
  check_rollout("reward_to_go", rollout);
  check_unit("reward_to_go", "gamma", gamma);
  const int n = size(rollout);
  std::vector<double> g(static_cast<std::size_t>(n));
  for (int t = n - 1; t >= 0; --t) {
    const auto i = static_cast<std::size_t>(t);
    // G_t = r_t + γ V(s′_t) at an end (V = 0 if terminated), r_t + γ G_{t+1} otherwise
    const double future = ends(rollout, t) ? next_value(rollout, t) : g[i + 1];
    g[i] = rollout.rewards[i] + gamma * future;
  }
  return g;
}

std::vector<double> episode_returns(const Rollout& rollout, double gamma) {
  std::vector<double> g = reward_to_go(rollout, gamma);  // validates
  const int n = size(rollout);
  double episode_return = g[0];  // G_{t0} of the current episode
  for (int t = 0; t < n; ++t) {
    const auto i = static_cast<std::size_t>(t);
    if (t > 0 && ends(rollout, t - 1)) episode_return = g[i];  // a new episode starts at t
    g[i] = episode_return;
  }
  return g;
}

std::vector<double> n_step_returns(const Rollout& rollout, double gamma, int n) {
  check_rollout("n_step_returns", rollout);
  check_unit("n_step_returns", "gamma", gamma);
  if (n < 1) throw InvalidOption(fmt::format("n_step_returns: n must be >= 1, got {}", n));
  const int steps = size(rollout);
  std::vector<double> g(static_cast<std::size_t>(steps));
  for (int t = 0; t < steps; ++t) {
    double sum = 0.0;
    double discount = 1.0;  // γ^l
    for (int l = 0; l < n; ++l) {
      const int k = t + l;
      sum += discount * rollout.rewards[static_cast<std::size_t>(k)];  // γ^l r_{t+l}
      discount *= gamma;
      // After the last of the (at most n) steps: + γ^{l+1} V(s′_{t+l})
      if (l == n - 1 || ends(rollout, k)) {
        sum += discount * next_value(rollout, k);
        break;
      }
    }
    g[static_cast<std::size_t>(t)] = sum;
  }
  return g;
}

std::vector<double> td_errors(const Rollout& rollout, double gamma) {
  check_rollout("td_errors", rollout);
  check_unit("td_errors", "gamma", gamma);
  const int n = size(rollout);
  std::vector<double> delta(static_cast<std::size_t>(n));
  for (int t = 0; t < n; ++t) {
    const auto i = static_cast<std::size_t>(t);
    // δ_t = r_t + γ V(s′_t) − V(s_t)
    delta[i] = rollout.rewards[i] + gamma * next_value(rollout, t) - rollout.values[i];
  }
  return delta;
}

void gae(const Rollout& rollout, double gamma, double lambda, GaeResult& out) {
  check_rollout("gae", rollout);
  check_unit("gae", "gamma", gamma);
  check_unit("gae", "lambda", lambda);
  const int n = size(rollout);
  out.advantages.resize(static_cast<std::size_t>(n));
  out.returns.resize(static_cast<std::size_t>(n));
  for (int t = n - 1; t >= 0; --t) {
    const auto i = static_cast<std::size_t>(t);
    // δ_t = r_t + γ V(s′_t) − V(s_t)
    const double delta = rollout.rewards[i] + gamma * next_value(rollout, t) - rollout.values[i];
    // A_t = δ_t + γλ A_{t+1}, the sum reset at an episode end (and at the rollout's end, where
    // V(s_T) already bootstraps δ_{T−1})
    const double next = ends(rollout, t) ? 0.0 : out.advantages[i + 1];
    out.advantages[i] = delta + gamma * lambda * next;
    out.returns[i] = out.advantages[i] + rollout.values[i];
  }
}

GaeResult gae(const Rollout& rollout, double gamma, double lambda) {
  GaeResult out;
  gae(rollout, gamma, lambda, out);
  return out;
}

std::vector<double> subtract_baseline(const std::vector<double>& returns,
                                      const std::vector<double>& values) {
  if (returns.size() != values.size()) {
    throw InvalidOption(
        fmt::format("subtract_baseline: {} returns and {} values", returns.size(), values.size()));
  }
  std::vector<double> a(returns.size());
  for (std::size_t t = 0; t < returns.size(); ++t) a[t] = returns[t] - values[t];
  return a;
}

void normalize_advantages(std::vector<double>& advantages, double epsilon) {
  if (advantages.empty()) throw InvalidOption("normalize_advantages: no advantages");
  if (!(epsilon > 0.0) || !std::isfinite(epsilon)) {
    throw InvalidOption(
        fmt::format("normalize_advantages: epsilon must be finite and > 0, got {}", epsilon));
  }
  check_finite("normalize_advantages", "advantages", advantages);
  const double count = static_cast<double>(advantages.size());
  double mean = 0.0;
  for (const double a : advantages) mean += a;
  mean /= count;
  double variance = 0.0;  // population variance (1/T) Σ (A − mean)²
  for (const double a : advantages) variance += (a - mean) * (a - mean);
  variance /= count;
  const double scale = 1.0 / (std::sqrt(variance) + epsilon);
  for (double& a : advantages) a = (a - mean) * scale;  // (A − mean) / (std + ε)
}

}  // namespace rl::deep
