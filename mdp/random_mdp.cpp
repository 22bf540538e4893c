// Random finite MDPs: distinct successors, Dirichlet(1) probabilities, Gaussian rewards.
#include "mdp/random_mdp.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "core/rng.hpp"

namespace rl::mdp {

namespace {

// Uniform in (0, 1): never 0, so its logarithm is finite.
double open01(Rng& rng) {
  return (static_cast<double>(rng() >> 11) + 0.5) * 0x1.0p-53;
}

// Box–Muller: sqrt(−2 ln U1)·cos(2π U2) ~ N(0, 1).
double standard_normal(Rng& rng) {
  const double u1 = open01(rng);
  const double u2 = uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

void validate(const RandomMdpOptions& o) {
  if (o.states < 1 || o.states > 10000000) {
    throw InvalidOption(fmt::format("random_mdp: states {} is out of range [1, 10^7]", o.states));
  }
  if (o.actions < 1 || o.actions > 1000) {
    throw InvalidOption(fmt::format("random_mdp: actions {} is out of range [1, 1000]", o.actions));
  }
  if (o.branching < 1 || o.branching > o.states) {
    throw InvalidOption(fmt::format("random_mdp: branching {} is out of range [1, {}] (states)",
                                    o.branching, o.states));
  }
  const double outcomes = static_cast<double>(o.states) * o.actions * o.branching;
  if (outcomes > 5e7) {
    throw InvalidOption(
        fmt::format("random_mdp: states·actions·branching = {}·{}·{} exceeds 5·10^7 outcomes",
                    o.states, o.actions, o.branching));
  }
  if (!std::isfinite(o.reward_mean)) {
    throw InvalidOption(fmt::format("random_mdp: reward_mean {} is not finite", o.reward_mean));
  }
  if (!(std::isfinite(o.reward_std) && o.reward_std >= 0.0)) {
    throw InvalidOption(
        fmt::format("random_mdp: reward_std {} is out of range [0, inf)", o.reward_std));
  }
  if (!(o.terminal_fraction >= 0.0 && o.terminal_fraction < 1.0)) {
    throw InvalidOption(fmt::format("random_mdp: terminal_fraction {} is out of range [0, 1)",
                                    o.terminal_fraction));
  }
  if (!(o.gamma >= 0.0 && o.gamma <= 1.0)) {
    throw InvalidOption(fmt::format("random_mdp: gamma {} is out of range [0, 1]", o.gamma));
  }
}

}  // namespace

FiniteMdp random_mdp(RandomMdpOptions options) {
  validate(options);
  const RandomMdpOptions& o = options;
  const int n = o.states;
  Rng rng = make_rng(o.seed);

  MdpBuilder b(n, o.actions);
  b.set_name(fmt::format("random MDP (S={}, A={}, branching {}, seed {})", n, o.actions,
                         o.branching, o.seed));

  // Terminal states: a partial Fisher–Yates shuffle picks round(fraction·S) of them.
  auto num_terminal = static_cast<int>(std::lround(o.terminal_fraction * n));
  num_terminal = std::min(num_terminal, n - 1);
  std::vector<bool> terminal(static_cast<std::size_t>(n), false);
  std::vector<State> pool;  // scratch: all states, for sampling without replacement
  if (num_terminal > 0) {
    pool.resize(static_cast<std::size_t>(n));
    std::iota(pool.begin(), pool.end(), 0);
    for (int k = 0; k < num_terminal; ++k) {
      const int pick = k + uniform_int(rng, n - k);
      std::swap(pool[static_cast<std::size_t>(k)], pool[static_cast<std::size_t>(pick)]);
      terminal[static_cast<std::size_t>(pool[static_cast<std::size_t>(k)])] = true;
      b.set_terminal(pool[static_cast<std::size_t>(k)]);
    }
  }
  // For a large branching factor relative to S, sample successors from a shuffled pool.
  const bool use_pool = 2 * o.branching > n;
  if (use_pool) {
    pool.resize(static_cast<std::size_t>(n));
    std::iota(pool.begin(), pool.end(), 0);
  }

  std::vector<State> next(static_cast<std::size_t>(o.branching));
  std::vector<double> weight(static_cast<std::size_t>(o.branching));
  for (State s = 0; s < n; ++s) {
    if (terminal[static_cast<std::size_t>(s)]) continue;
    for (Action a = 0; a < o.actions; ++a) {
      // Distinct successors: rejection for a small branching factor, else a partial shuffle.
      for (int k = 0; k < o.branching; ++k) {
        if (use_pool) {
          const int pick = k + uniform_int(rng, n - k);
          std::swap(pool[static_cast<std::size_t>(k)], pool[static_cast<std::size_t>(pick)]);
          next[static_cast<std::size_t>(k)] = pool[static_cast<std::size_t>(k)];
          continue;
        }
        State candidate = 0;
        bool fresh = false;
        while (!fresh) {
          candidate = uniform_int(rng, n);
          fresh = true;
          for (int m = 0; m < k; ++m)
            fresh = fresh && next[static_cast<std::size_t>(m)] != candidate;
        }
        next[static_cast<std::size_t>(k)] = candidate;
      }
      // Dirichlet(1, ..., 1): normalised Exp(1) variates.
      double total = 0.0;
      for (double& w : weight) {
        w = -std::log(open01(rng));
        total += w;
      }
      for (int k = 0; k < o.branching; ++k) {
        const double reward = o.reward_mean + o.reward_std * standard_normal(rng);
        b.add_transition(s, a, weight[static_cast<std::size_t>(k)] / total,
                         next[static_cast<std::size_t>(k)], reward);
      }
    }
  }
  b.set_gamma(o.gamma);
  return b.build();
}

}  // namespace rl::mdp
