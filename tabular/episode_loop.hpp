// The agent–environment loop (Sutton & Barto Fig 3.1) for any learner on any environment.
//
//   QLearning agent(env, {.alpha = 0.5, .epsilon = 0.1});
//   EpisodeStats one = run_episode(env, agent, rng);                 // no observer: the fast path
//   std::vector<EpisodeStats> all = run_episodes(env, agent, rng, 500);
//   run_episodes(env, agent, rng, 500, {.on_step = [](const StepInfo& i) { ... },
//                                      .on_episode = [](const EpisodeStats& e) { ... }});
//
// The loop is a template on the concrete environment and learner, so with a `final` environment
// (MdpEnvironment, ...) no step makes a virtual call, and without a step observer nothing is paid
// for observing (run_episode_with takes any callable and inlines it; the std::function overloads
// use a no-op when on_step is empty).
//
// THE LEARNER PROTOCOL
//
// A learner has `Action act(State, Rng&) const` (its behaviour policy) and one of three update
// forms. The loop calls, for each episode:
//
//   learner.begin_episode()                      if the learner has it (clears traces, buffers)
//   S = env.reset(rng);  A = learner.act(S, rng)
//   repeat:
//     (R, S′, terminated, truncated) = env.step(A, rng)
//     t = Transition{S, A, R, S′, terminated, truncated}
//     on-policy learner,   update(t, A′):  A′ = act(S′) first (unless terminated), then
//                                          update(t, A′) bootstraps on the very action A′ that
//                                          the loop takes next (SARSA, n-step SARSA, SARSA(λ))
//     off-policy learner,  update(t) or update(t, rng):  update first, then A′ = act(S′) with the
//                                          updated values (Q-learning, Expected SARSA, Watkins
//                                          Q(λ); double Q and Dyna take rng for their coin
//                                          flips and planning)
//     on_step(StepInfo{...})
//     stop when terminated or truncated;  S ← S′, A ← A′
//   learner.end_episode()                        if the learner has it (ε schedule: next episode)
//
// so each learner sees exactly the ordering of its pseudo-code in the book. A truncated episode
// (time limit) is not terminal: learners still bootstrap from S′, and an on-policy learner gets an
// A′ from act(S′) that is never executed. ε schedules advance per completed episode: in
// end_episode() for the learners that have it (SARSA, Q-learning, Expected SARSA), in the update
// of the episode's last transition for the others, which detect the end of an episode from the
// transition's flags (and finish n-step or trace bookkeeping there). Code that drives a learner by
// hand must keep the same order, including the end_episode() call after the last update.
#pragma once

#include <concepts>
#include <functional>
#include <utility>
#include <vector>

#include "mdp/environment.hpp"
#include "tabular/td_common.hpp"

namespace rl::tabular {

// Anything with reset/step in the shape of mdp::Environment (usually a concrete final class).
template <class Env>
concept EpisodicEnvironment = requires(Env& env, Rng& rng, Action a) {
  { env.reset(rng) } -> std::convertible_to<State>;
  { env.step(a, rng) } -> std::convertible_to<StepResult>;
};

// Learners whose update bootstraps on the next action actually taken: update(t, next_action).
template <class L>
concept OnPolicyLearner = requires(L& learner, const Transition& t, Action a) {
  { learner.update(t, a) } -> std::same_as<Update>;
};
// Learners whose update draws random numbers (double Q's coin, Dyna's planning): update(t, rng).
template <class L>
concept RandomizedLearner = requires(L& learner, const Transition& t, Rng& rng) {
  { learner.update(t, rng) } -> std::same_as<Update>;
};
// Learners with a plain update(t).
template <class L>
concept PlainLearner = requires(L& learner, const Transition& t) {
  { learner.update(t) } -> std::same_as<Update>;
};

template <class L>
concept Learner = requires(const L& learner, State s, Rng& rng) {
  { learner.act(s, rng) } -> std::convertible_to<Action>;
}
&&(OnPolicyLearner<L> || RandomizedLearner<L> || PlainLearner<L>);

struct EpisodeOptions {
  // > 0: the episode is stopped after this many steps and its last transition marked truncated
  // (a guard against episodes that never end, e.g. a goal the policy cannot reach). 0: no limit.
  int max_steps = 0;
};

// What one episode did.
struct EpisodeStats {
  int episode = 0;            // index passed to the loop (0, 1, ... in run_episodes)
  int steps = 0;              // number of transitions
  double total_reward = 0.0;  // undiscounted sum of rewards (the y axis of S&B Fig 6.4)
  bool terminated = false;    // reached a terminal state
  bool truncated = false;     // stopped by a time limit (environment's or max_steps)
};

// Passed to a step observer after each update.
struct StepInfo {
  int episode;
  int step;  // 0-based index of the transition within the episode
  const Transition& transition;
  const Update& update;
  Action next_action;  // the action taken next (kNoAction when the episode ends)
};

// A step observer that does nothing (and compiles to nothing).
struct NoStepObserver {
  void operator()(const StepInfo&) const {}
};

using StepObserver = std::function<void(const StepInfo&)>;
using EpisodeObserver = std::function<void(const EpisodeStats&)>;

struct EpisodeObservers {
  StepObserver on_step = {};        // after every update; empty: none
  EpisodeObserver on_episode = {};  // after every episode (run_episodes); empty: none
};

// One episode, calling on_step(const StepInfo&) after each update. The core of every overload.
template <EpisodicEnvironment Env, Learner L, class OnStep>
EpisodeStats run_episode_with(Env& env, L& learner, Rng& rng, OnStep&& on_step,
                              const EpisodeOptions& options = {}, int episode = 0) {
  if constexpr (requires { learner.begin_episode(); }) learner.begin_episode();
  const int max_steps = options.max_steps;  // a local: the loop's stores cannot change it
  EpisodeStats stats;
  stats.episode = episode;
  State s = env.reset(rng);
  Action a = learner.act(s, rng);
  for (;;) {
    const StepResult r = env.step(a, rng);
    ++stats.steps;
    stats.total_reward += r.reward;
    const bool out_of_steps = max_steps > 0 && stats.steps >= max_steps;
    const Transition t{
        s, a, r.reward, r.next, r.terminated, r.truncated || (out_of_steps && !r.terminated)};
    const bool done = t.terminated || t.truncated;
    Action next_action = kNoAction;
    Update u;
    if constexpr (OnPolicyLearner<L>) {
      if (!t.terminated) next_action = learner.act(t.next, rng);  // A′ first ...
      u = learner.update(t, next_action);                         // ... then bootstrap on it
    } else {
      if constexpr (RandomizedLearner<L>) {
        u = learner.update(t, rng);
      } else {
        u = learner.update(t);
      }
      if (!done) next_action = learner.act(t.next, rng);  // chosen with the updated values
    }
    on_step(StepInfo{episode, stats.steps - 1, t, u, done ? kNoAction : next_action});
    if (done) {
      if constexpr (requires { learner.end_episode(); }) learner.end_episode();
      stats.terminated = t.terminated;
      stats.truncated = t.truncated;
      return stats;
    }
    s = t.next;
    a = next_action;
  }
}

// One episode without observers: the fast path.
template <EpisodicEnvironment Env, Learner L>
EpisodeStats run_episode(Env& env, L& learner, Rng& rng, const EpisodeOptions& options = {}) {
  return run_episode_with(env, learner, rng, NoStepObserver{}, options);
}

// One episode with observers (on_episode is called once at the end). Without an on_step
// observer, the no-op path runs.
template <EpisodicEnvironment Env, Learner L>
EpisodeStats run_episode(Env& env, L& learner, Rng& rng, const EpisodeObservers& observers,
                         const EpisodeOptions& options = {}, int episode = 0) {
  const EpisodeStats stats =
      observers.on_step ? run_episode_with(env, learner, rng, observers.on_step, options, episode)
                        : run_episode_with(env, learner, rng, NoStepObserver{}, options, episode);
  if (observers.on_episode) observers.on_episode(stats);
  return stats;
}

// `num_episodes` episodes in a row; returns the statistics of each.
template <EpisodicEnvironment Env, Learner L>
std::vector<EpisodeStats> run_episodes(Env& env, L& learner, Rng& rng, int num_episodes,
                                       const EpisodeObservers& observers = {},
                                       const EpisodeOptions& options = {}) {
  std::vector<EpisodeStats> all;
  all.reserve(num_episodes > 0 ? static_cast<std::size_t>(num_episodes) : 0);
  for (int e = 0; e < num_episodes; ++e) {
    all.push_back(run_episode(env, learner, rng, observers, options, e));
  }
  return all;
}

}  // namespace rl::tabular
