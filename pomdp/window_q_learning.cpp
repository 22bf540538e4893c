#include "pomdp/window_q_learning.hpp"

#include <cmath>
#include <map>
#include <string>
#include <utility>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "pomdp/belief.hpp"
#include "pomdp/evaluation.hpp"

namespace rl::pomdp {

namespace {

int radix_of(int num_observations, int num_actions, WindowContents contents) {
  return contents == WindowContents::observations ? num_observations + 1
                                                  : (num_actions + 1) * (num_observations + 1);
}

// The number of windows m^(k+1), or −1 when the table would exceed kMaxWindowTableEntries.
std::int64_t windows_of(int radix, int memory, int num_actions) {
  std::int64_t rows = 1;
  for (int i = 0; i <= memory; ++i) {
    rows *= radix;
    if (rows * num_actions > kMaxWindowTableEntries) return -1;
  }
  return rows;
}

// Checks the options and returns m^(k+1).
int checked_windows(int num_observations, int num_actions, const WindowQLearningOptions& o) {
  if (num_observations < 1 || num_actions < 1) {
    throw InvalidModel(
        fmt::format("WindowQLearning: {} observations and {} actions; each must be "
                    ">= 1",
                    num_observations, num_actions));
  }
  if (o.contents != WindowContents::observations &&
      o.contents != WindowContents::observations_and_actions) {
    throw_invalid_option("WindowQLearningOptions.contents",
                         std::to_string(static_cast<int>(o.contents)),
                         "observations (0) or observations_and_actions (1)");
  }
  const int radix = radix_of(num_observations, num_actions, o.contents);
  int largest = -1;  // the longest memory whose table fits
  while (windows_of(radix, largest + 1, num_actions) > 0 && largest < 64) ++largest;
  const std::int64_t windows = o.memory < 0 ? -1 : windows_of(radix, o.memory, num_actions);
  if (windows < 0) {
    const std::string allowed =
        largest < 0
            ? fmt::format(
                  "none: even one entry of {} values times {} actions exceeds {} "
                  "table entries",
                  radix, num_actions, kMaxWindowTableEntries)
            : fmt::format("0 to {} (a table of {}^(k+1) windows × {} actions <= {} entries)",
                          largest, radix, num_actions, kMaxWindowTableEntries);
    throw_invalid_option("WindowQLearningOptions.memory", std::to_string(o.memory), allowed);
  }
  return static_cast<int>(windows);
}

}  // namespace

WindowQLearning::WindowQLearning(int num_observations, int num_actions,
                                 WindowQLearningOptions options)
    : options_(std::move(options)),
      num_observations_(num_observations),
      num_actions_(num_actions),
      radix_(radix_of(num_observations, num_actions, options_.contents)),
      num_windows_(checked_windows(num_observations, num_actions, options_)),
      empty_window_(0),
      learner_(num_windows_, num_actions,
               {.alpha = options_.alpha,
                .gamma = options_.gamma,
                .epsilon = options_.epsilon,
                .initial_q = options_.initial_q}) {
  // "Nothing yet" in every entry: x = O (or A·(O+1) + O) in each of the k+1 digits.
  const int nothing = options_.contents == WindowContents::observations
                          ? num_observations_
                          : num_actions_ * (num_observations_ + 1) + num_observations_;
  std::int64_t w = 0;
  for (int i = 0; i <= options_.memory; ++i) w = w * radix_ + nothing;
  empty_window_ = static_cast<State>(w);
  window_ = empty_window_;
}

State WindowQLearning::push(State w, Action a, Observation o) const {
  if (o < 0 || o >= num_observations_ || a < 0 || a >= num_actions_) {
    throw InvalidModel(
        fmt::format("WindowQLearning: observation {} or action {} out of range "
                    "[0, {}) × [0, {})",
                    o, a, num_observations_, num_actions_));
  }
  const int x =
      options_.contents == WindowContents::observations ? o : a * (num_observations_ + 1) + o;
  return static_cast<State>((static_cast<std::int64_t>(w) * radix_) % num_windows_ + x);
}

State WindowQLearning::window_of(const std::vector<Observation>& observations,
                                 const std::vector<Action>& actions) const {
  State w = empty_window_;
  for (std::size_t i = observations.size(); i-- > 0;) {  // oldest first
    const Action a = i < actions.size() ? actions[i] : 0;
    w = push(w, a, observations[i]);
  }
  return w;
}

Action WindowQLearning::greedy_action(State w) const {
  Action best = 0;
  for (Action a = 1; a < num_actions_; ++a) {
    if (learner_.q()(w, a) > learner_.q()(w, best)) best = a;
  }
  return best;
}

tabular::Update WindowQLearning::observe(Action a, double reward, Observation o, bool terminated) {
  const State w = window_;
  window_ = push(w, a, o);
  // Q(w,a) ← Q(w,a) + α [ r + γ max_a′ Q(w′,a′) − Q(w,a) ]   (eq. 6.8, on windows)
  return learner_.update({.state = w,
                          .action = a,
                          .reward = reward,
                          .next = window_,
                          .terminated = terminated,
                          .truncated = false});
}

std::vector<double> train_window_q_learning(
    const FinitePomdp& pomdp, WindowQLearning& agent, const WindowTrainingOptions& options,
    Rng& rng, const std::function<void(const WindowEpisode&)>& observer) {
  if (options.episodes < 1) {
    throw_invalid_option("WindowTrainingOptions.episodes", std::to_string(options.episodes),
                         ">= 1");
  }
  if (options.max_steps < 1) {
    throw_invalid_option("WindowTrainingOptions.max_steps", std::to_string(options.max_steps),
                         ">= 1");
  }
  if (agent.num_observations() != pomdp.num_observations() ||
      agent.num_actions() != pomdp.num_actions()) {
    throw InvalidModel(fmt::format(
        "train_window_q_learning: the agent has {} observations and {} actions, '{}' {} and {}",
        agent.num_observations(), agent.num_actions(), pomdp.name(), pomdp.num_observations(),
        pomdp.num_actions()));
  }
  const std::vector<bool> absorbing = absorbing_zero_reward_states(pomdp);
  std::vector<double> returns;
  returns.reserve(static_cast<std::size_t>(options.episodes));
  for (int episode = 0; episode < options.episodes; ++episode) {
    agent.start_episode();
    State s = sample_state(pomdp.initial_belief(), rng);
    WindowEpisode info;
    info.episode = episode;
    while (info.steps < options.max_steps && !absorbing[static_cast<std::size_t>(s)]) {
      const Action a = agent.act(rng);
      const double r = pomdp.reward(s, a);
      s = sample_next_state(pomdp, s, a, rng);
      const Observation o = sample_observation(pomdp, a, s, rng);
      agent.observe(a, r, o, absorbing[static_cast<std::size_t>(s)]);
      info.total_reward += r;
      info.steps += 1;
    }
    info.terminated = absorbing[static_cast<std::size_t>(s)];
    agent.end_episode();
    returns.push_back(info.total_reward);
    if (observer) observer(info);
  }
  return returns;
}

double window_policy_value(const FinitePomdp& pomdp, const WindowQLearning& agent, int horizon,
                           double gamma) {
  if (horizon < 1) {
    throw_invalid_option("window_policy_value: horizon", std::to_string(horizon), ">= 1");
  }
  if (!(gamma >= 0.0 && gamma <= 1.0)) {
    throw_invalid_option("window_policy_value: gamma", fmt::format("{}", gamma), "[0, 1]");
  }
  const std::vector<bool> absorbing = absorbing_zero_reward_states(pomdp);
  // P(s_t = s, w_t = w), ordered so the sums are the same on every run.
  std::map<std::pair<State, State>, double> now;
  std::map<std::pair<State, State>, double> next;
  for (State s = 0; s < pomdp.num_states(); ++s) {
    if (pomdp.initial_belief()(s) > 0.0)
      now[{s, agent.empty_window()}] += pomdp.initial_belief()(s);
  }
  double value = 0.0;
  double discount = 1.0;
  for (int t = 0; t < horizon && !now.empty(); ++t) {
    next.clear();
    for (const auto& [key, p] : now) {
      const auto [s, w] = key;
      if (absorbing[static_cast<std::size_t>(s)]) continue;  // nothing more happens
      const Action a = agent.greedy_action(w);
      value += discount * p * pomdp.reward(s, a);
      for (State s2 = 0; s2 < pomdp.num_states(); ++s2) {
        const double ps = pomdp.transition(a)(s, s2);
        if (ps <= 0.0) continue;
        for (Observation o = 0; o < pomdp.num_observations(); ++o) {
          const double po = pomdp.observation(a)(s2, o);
          if (po > 0.0) next[{s2, agent.push(w, a, o)}] += p * ps * po;
        }
      }
    }
    std::swap(now, next);
    discount *= gamma;
  }
  return value;
}

}  // namespace rl::pomdp
