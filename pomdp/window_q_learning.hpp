// Model-free control with a finite memory: tabular Q-learning (Sutton & Barto §6.5, eq. 6.8)
//
//   Q(w,a) ← Q(w,a) + α [ r + γ max_a′ Q(w′,a′) − Q(w,a) ]
//
// whose "state" w is a window on the history: the current observation and the k before it
// (k = memory; k = 0 is a memoryless, reactive agent), optionally with the action that led to
// each (S&B §17.3 on history windows; McCallum 1995 and Bakker 2002 on why a window must be as
// long as the dependency it has to bridge). The learner is tabular::QLearning itself; this file
// only turns the window into a row of its table.
//
// The window is a number in mixed radix, the current entry in the lowest digit:
//   w = x₀ + m x₁ + m² x₂ + … + m^k x_k,   x_i the entry i steps ago,
// an entry x = o (observations) or x = a·(O+1) + o (observations and actions), with o = O and
// a = A for "nothing yet" at the start of an episode; m = O+1 or (A+1)(O+1). A step pushes the
// new entry: w′ = (w · m) mod m^(k+1) + x. The table has m^(k+1) rows.
//
// With actions in the window an agent can carry a bit in its own moves (bump, then walk, then
// bump …), so the length of memory a problem needs is stated for observation windows
// (pomdp/memory_corridor.hpp).
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "core/rng.hpp"
#include "pomdp/finite_pomdp.hpp"
#include "tabular/q_learning.hpp"

namespace rl::pomdp {

enum class WindowContents {
  observations,              // x = o
  observations_and_actions,  // x = (the action that led to o, o)
};

// At most this many table entries (rows × actions), 32 MB of doubles.
inline constexpr std::int64_t kMaxWindowTableEntries = std::int64_t{1} << 22;

struct WindowQLearningOptions {
  int memory = 1;  // k ≥ 0: observations remembered before the current one
  WindowContents contents = WindowContents::observations;
  tabular::StepSize alpha = 0.5;           // (0, 1], or StepSize::inverse_count()
  double gamma = 0.95;                     // [0, 1]
  tabular::EpsilonSchedule epsilon = 0.1;  // exploration of act()
  double initial_q = 0.0;
};

class WindowQLearning {
 public:
  // Throws InvalidOption naming the option and its range (memory: up to the table's limit).
  WindowQLearning(int num_observations, int num_actions, WindowQLearningOptions options = {});

  // Empties the window ("nothing yet" in every entry) at the start of an episode.
  void start_episode() { window_ = empty_window_; }
  // The current window's row in the table; the row of the empty window.
  State window() const { return window_; }
  State empty_window() const { return empty_window_; }
  // The window after pushing (a, o) onto window w: (w · m) mod m^(k+1) + x.
  State push(State w, Action a, Observation o) const;
  // The row of a window given entry by entry, newest first (for tests and lessons).
  State window_of(const std::vector<Observation>& observations,
                  const std::vector<Action>& actions = {}) const;

  // ε-greedy on Q(window, ·), ties at random.
  Action act(Rng& rng) const { return learner_.act(window_, rng); }
  // The greedy action of window w, the lowest-numbered among ties (a deterministic policy).
  Action greedy_action(State w) const;
  // After taking a, receiving r and seeing o: pushes (a, o) and backs up Q(w, a) by eq. 6.8
  // with w′ the new window (terminated: the target is r alone).
  tabular::Update observe(Action a, double reward, Observation o, bool terminated);
  void end_episode() { learner_.end_episode(); }

  const tabular::ActionValues& q() const { return learner_.q(); }
  void set_q(State w, Action a, double value) { learner_.set_q(w, a, value); }
  const tabular::QLearning& learner() const { return learner_; }
  int num_windows() const { return num_windows_; }
  int radix() const { return radix_; }
  int num_observations() const { return num_observations_; }
  int num_actions() const { return num_actions_; }
  const WindowQLearningOptions& options() const { return options_; }

 private:
  WindowQLearningOptions options_;
  int num_observations_;
  int num_actions_;
  int radix_;        // m
  int num_windows_;  // m^(k+1)
  State empty_window_;
  tabular::QLearning learner_;
  State window_ = 0;
};

struct WindowTrainingOptions {
  int episodes = 1000;  // ≥ 1
  int max_steps = 100;  // per episode (then truncated), ≥ 1
};

// What an observer of train_window_q_learning sees after each episode.
struct WindowEpisode {
  int episode = 0;            // 0, 1, ...
  double total_reward = 0.0;  // Σ r_t
  int steps = 0;
  bool terminated = false;  // reached an absorbing zero-reward state (else truncated)
};

// Runs episodes on the POMDP (the hidden state from b₀, then T and Z; the agent sees only the
// observations and rewards), ending an episode when the hidden state becomes absorbing with
// reward 0 (terminated) or after max_steps (truncated). Returns each episode's total reward.
std::vector<double> train_window_q_learning(
    const FinitePomdp& pomdp, WindowQLearning& agent, const WindowTrainingOptions& options,
    Rng& rng, const std::function<void(const WindowEpisode&)>& observer = {});

// The exact expected discounted return Σ_{t<H} γ^t r_t of the greedy window policy
// (greedy_action, ties to the lowest action) from b₀, by propagating the distribution over
// (hidden state, window) pairs H steps forward. Its support grows by at most S·O a step: for
// small problems and horizons (the memory corridor has two pairs at every step).
double window_policy_value(const FinitePomdp& pomdp, const WindowQLearning& agent, int horizon,
                           double gamma);

}  // namespace rl::pomdp
