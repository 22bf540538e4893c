#include "pomdp/evaluation.hpp"

#include <cmath>
#include <utility>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "mdp/worker_team.hpp"
#include "pomdp/belief.hpp"

namespace rl::pomdp {

void validate(const EvaluationOptions& options) {
  if (options.episodes < 1) {
    throw_invalid_option("EvaluationOptions.episodes", std::to_string(options.episodes), ">= 1");
  }
  if (options.horizon < 1) {
    throw_invalid_option("EvaluationOptions.horizon", std::to_string(options.horizon), ">= 1");
  }
  if (!(options.gamma <= 1.0) || std::isnan(options.gamma)) {
    throw_invalid_option("EvaluationOptions.gamma", fmt::format("{}", options.gamma),
                         "[0, 1], or negative for the POMDP's gamma");
  }
  if (options.threads < 1 || options.threads > 256) {
    throw_invalid_option("EvaluationOptions.threads", std::to_string(options.threads), "1 to 256");
  }
}

std::vector<bool> absorbing_zero_reward_states(const FinitePomdp& pomdp) {
  std::vector<bool> absorbing(static_cast<std::size_t>(pomdp.num_states()), true);
  for (State s = 0; s < pomdp.num_states(); ++s) {
    for (Action a = 0; a < pomdp.num_actions(); ++a) {
      if (pomdp.transition(a)(s, s) != 1.0 || pomdp.reward(s, a) != 0.0) {
        absorbing[static_cast<std::size_t>(s)] = false;
        break;
      }
    }
  }
  return absorbing;
}

namespace {

// One episode; `trace` (may be null) receives every step.
EpisodeSummary run_episode(const FinitePomdp& pomdp, const BeliefPolicy& policy,
                           const EvaluationOptions& options, double gamma,
                           const std::vector<bool>& absorbing, std::uint64_t episode,
                           std::vector<TraceStep>* trace) {
  const std::uint64_t episode_seed = derive_seed(options.seed, episode);
  Rng world = make_rng(episode_seed, 0);
  Rng agent = make_rng(episode_seed, 1);
  EpisodeSummary summary;
  Belief b = pomdp.initial_belief();
  State s = sample_state(b, world);
  double discount = 1.0;
  for (int t = 0; t < options.horizon; ++t) {
    if (options.stop_when_absorbed && absorbing[static_cast<std::size_t>(s)]) {
      summary.absorbed = true;
      break;
    }
    const Action a = policy(b, agent);
    if (a < 0 || a >= pomdp.num_actions()) {
      throw InvalidModel(fmt::format("evaluate_policy: the policy chose action {}, outside [0, {})",
                                     a, pomdp.num_actions()));
    }
    const double r = pomdp.reward(s, a);
    const State next = sample_next_state(pomdp, s, a, world);
    const Observation o = sample_observation(pomdp, a, next, world);
    BeliefUpdate u = update_belief(pomdp, b, a, o);
    summary.discounted_return += discount * r;
    summary.total_reward += r;
    summary.steps += 1;
    discount *= gamma;
    if (trace) {
      trace->push_back({.t = t,
                        .belief = b,
                        .state = s,
                        .action = a,
                        .reward = r,
                        .next_state = next,
                        .observation = o,
                        .observation_probability = u.probability,
                        .next_belief = u.belief});
    }
    b = std::move(u.belief);
    s = next;
  }
  if (!summary.absorbed && options.stop_when_absorbed && absorbing[static_cast<std::size_t>(s)])
    summary.absorbed = true;
  return summary;
}

double gamma_of(const FinitePomdp& pomdp, const EvaluationOptions& options) {
  return options.gamma < 0.0 ? pomdp.gamma() : options.gamma;
}

}  // namespace

EvaluationResult evaluate_policy(const FinitePomdp& pomdp, const BeliefPolicy& policy,
                                 const EvaluationOptions& options) {
  validate(options);
  const double gamma = gamma_of(pomdp, options);
  const std::vector<bool> absorbing = absorbing_zero_reward_states(pomdp);
  std::vector<EpisodeSummary> episodes(static_cast<std::size_t>(options.episodes));
  const auto run_part = [&](int part, int parts) {
    for (int i = part; i < options.episodes; i += parts) {
      episodes[static_cast<std::size_t>(i)] = run_episode(pomdp, policy, options, gamma, absorbing,
                                                          static_cast<std::uint64_t>(i), nullptr);
    }
  };
  if (options.threads == 1) {
    run_part(0, 1);
  } else {
    WorkerTeam team(options.threads);
    team.run([&](int part) { run_part(part, team.size()); });
  }
  // Sums in episode order, so the result is the same on any number of threads.
  EvaluationResult result;
  result.episodes = options.episodes;
  double sum = 0.0;
  double total = 0.0;
  for (const EpisodeSummary& e : episodes) {
    sum += e.discounted_return;
    total += e.total_reward;
  }
  const double n = options.episodes;
  result.mean = sum / n;
  result.mean_total_reward = total / n;
  if (options.episodes > 1) {
    double squares = 0.0;
    for (const EpisodeSummary& e : episodes) {
      squares += (e.discounted_return - result.mean) * (e.discounted_return - result.mean);
    }
    result.standard_error = std::sqrt(squares / (n - 1.0) / n);
  }
  if (options.keep_episodes) result.per_episode = std::move(episodes);
  return result;
}

EpisodeTrace trace_episode(const FinitePomdp& pomdp, const BeliefPolicy& policy,
                           const EvaluationOptions& options, std::uint64_t episode) {
  EvaluationOptions checked = options;
  checked.episodes = 1;
  checked.threads = 1;
  validate(checked);
  EpisodeTrace trace;
  trace.summary = run_episode(pomdp, policy, options, gamma_of(pomdp, options),
                              absorbing_zero_reward_states(pomdp), episode, &trace.steps);
  return trace;
}

BeliefPolicy constant_policy(const FinitePomdp& pomdp, Action a) {
  if (a < 0 || a >= pomdp.num_actions()) {
    throw InvalidModel(
        fmt::format("constant_policy: action {} is outside [0, {})", a, pomdp.num_actions()));
  }
  return [a](const Belief&, Rng&) { return a; };
}

BeliefPolicy uniform_random_policy(const FinitePomdp& pomdp) {
  const int n = pomdp.num_actions();
  return [n](const Belief&, Rng& rng) { return uniform_int(rng, n); };
}

}  // namespace rl::pomdp
