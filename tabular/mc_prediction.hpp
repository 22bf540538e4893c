// Monte Carlo prediction (Sutton & Barto §5.1 and eq. 6.1):
//
//   G_t = R_{t+1} + γ G_{t+1},  G_T = 0                       (eq. 3.9, computed backwards)
//   V(S_t) ← V(S_t) + α [ G_t − V(S_t) ]                      (eq. 6.1, constant α)
//   V(S_t) ← V(S_t) + (1/N(S_t)) [ G_t − V(S_t) ]             (sample average of the returns)
//
// Nothing is learned until the episode ends: then every time step t (every-visit MC), or only
// the first visit of each state in the episode (first-visit MC, §5.1), moves V(S_t) towards the
// complete return G_t. With α = 1/N(s) the estimate is the plain average of the returns seen
// from s, and converges to v_π(s) by the law of large numbers.
//
// The updates are made in time order t = 0, 1, ..., T−1 (with a constant α and every-visit MC
// the order matters when a state recurs; this is the order n-step TD uses, so the two agree
// exactly when n ≥ T). A truncated episode (a time limit, not a terminal state) has no complete
// returns: it is dropped without an update and counted in episodes_dropped().
//
// Two ways to feed it:
//   McPrediction mc(mdp::TabularPolicy::uniform(mdp), {.visits = Visits::First});
//   run_episodes(env, mc, rng, 1000);       // step by step: update(t) learns at the episode end
//   mc.update_episode(episode);             // or a whole mdp::Episode (mdp/trajectory.hpp)
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "mdp/policy.hpp"
#include "mdp/trajectory.hpp"
#include "tabular/prediction_common.hpp"
#include "tabular/td_common.hpp"

namespace rl::tabular {

enum class Visits : std::uint8_t { First, Every };

struct McPredictionOptions {
  Visits visits = Visits::First;
  StepSize alpha = StepSize::inverse_count();  // 1/N(s): sample averages; or a constant in (0, 1]
  double gamma = 1.0;                          // discount in [0, 1]
  double initial_value = 0.0;                  // V_0(s) for every state (finite)
};

class McPrediction {
 public:
  // Evaluates the policy that act() samples.
  McPrediction(mdp::TabularPolicy policy, McPredictionOptions options = {});
  // A Markov reward process such as the random walk: one action, 0, which act() returns.
  McPrediction(int num_states, McPredictionOptions options = {});

  // A_t ~ π(·|s): the policy being evaluated.
  Action act(State s, Rng& rng) const { return policy_.sample(s, rng); }

  // Records one step. At the end of the episode (t.terminated) it makes the episode's updates
  // and returns the first of them with count = their number (all are in last_updates());
  // before that, and for a truncated episode, it returns an Update with count = 0. Throws
  // std::logic_error when t does not continue the episode (t.state differs from the previous
  // t.next), std::invalid_argument for a state out of range.
  Update update(const Transition& t);
  // Learns from a whole episode (S_0, A_0, R_1, ..., S_T); returns the updates made, in time
  // order (none when the episode is truncated). Throws std::invalid_argument for a state out of
  // range or when states and rewards differ in length.
  std::span<const Update> update_episode(const mdp::Episode& episode);
  // Drops a partly recorded episode (the episode loop calls this before each episode).
  void begin_episode();

  std::span<const Update> last_updates() const { return updates_; }
  const Values& v() const { return v_; }
  void set_v(State s, double value) { v_(s) = value; }
  // N(s): the returns averaged into V(s) so far (with α = 1/N; 0 with a constant α).
  int count(State s) const { return alpha_.count(s, 0); }
  long long episodes_learned() const { return episodes_learned_; }
  long long episodes_dropped() const { return episodes_dropped_; }
  int num_states() const { return static_cast<int>(v_.size()); }
  const mdp::TabularPolicy& policy() const { return policy_; }
  const McPredictionOptions& options() const { return options_; }

 private:
  // The updates of the episode held in states_ and rewards_.
  void learn_from_buffer();

  McPredictionOptions options_;
  mdp::TabularPolicy policy_;
  Values v_;
  StepSizes alpha_;
  // The episode being recorded: states_[t] = S_t, rewards_[t] = R_{t+1}.
  std::vector<State> states_;
  std::vector<double> rewards_;
  State next_state_ = -1;         // S_{t+1} of the last recorded step
  std::vector<double> returns_;   // G_t of the episode
  std::vector<int> first_visit_;  // per state: the first t it occurs at in the episode, or −1
  std::vector<Update> updates_;   // the last episode's updates
  long long episodes_learned_ = 0;
  long long episodes_dropped_ = 0;
};

}  // namespace rl::tabular
