// On-policy first-visit Monte Carlo control for ε-soft policies (Sutton & Barto §5.4):
//
//   generate an episode S_0, A_0, R_1, ..., S_{T−1}, A_{T−1}, R_T following π (ε-greedy w.r.t. Q)
//   G ← 0;  for t = T−1, T−2, ..., 0:
//     G ← γ G + R_{t+1}
//     unless (S_t, A_t) also occurs earlier in the episode (first visit):
//       N(S_t,A_t) ← N(S_t,A_t) + 1
//       Q(S_t,A_t) ← Q(S_t,A_t) + (G − Q(S_t,A_t)) / N(S_t,A_t)    (the average of the returns)
//       A* ← argmax_a Q(S_t,a);  π(a|S_t) = 1 − ε + ε/|A(S_t)| for a = A*, ε/|A(S_t)| otherwise
//
// No exploring starts are needed: the ε-soft policy keeps trying every action, and the method
// finds the best ε-soft policy (not the best policy). The improvement step is implicit: act() is
// ε-greedy with respect to the current Q (ties broken at random), which is exactly π above.
//
//   OnPolicyMcControl agent(env, {.epsilon = 0.1});
//   run_episodes(env, agent, rng, 100'000);                  // tabular/episode_loop.hpp
//   mdp::TabularPolicy pi = agent.policy();                   // the ε-soft policy, for DP
//
// Protocol (tabular/episode_loop.hpp): update(t) records each step, the backward pass runs when
// the episode ends, ε advances per finished episode (GLIE with a decaying EpsilonSchedule).
// A truncated episode (time limit) is averaged like a finished one: its returns miss what would
// have followed, so use a time limit only as a guard against episodes that never end.
#pragma once

#include <span>
#include <vector>

#include "mdp/environment.hpp"
#include "mdp/policy.hpp"
#include "tabular/mc_prediction.hpp"  // Visits
#include "tabular/td_common.hpp"

namespace rl::tabular {

struct OnPolicyMcControlOptions {
  double gamma = 1.0;             // discount in [0, 1]
  EpsilonSchedule epsilon = 0.1;  // ε of the ε-soft policy, per completed episode, in [0, 1]
  double initial_q = 0.0;         // Q_0(s,a) for every pair, finite
  Visits visits = Visits::First;  // Every: each occurrence of a pair in an episode is averaged
};

class OnPolicyMcControl {
 public:
  OnPolicyMcControl(int num_states, int num_actions, OnPolicyMcControlOptions options = {});
  OnPolicyMcControl(const mdp::Environment& env, OnPolicyMcControlOptions options = {});
  OnPolicyMcControl(LegalActions legal, OnPolicyMcControlOptions options = {});

  // Forgets a half-recorded episode (the episode loop calls it before each episode).
  void begin_episode();
  // ε-greedy with respect to Q, ties broken at random: a sample of the ε-soft policy π.
  Action act(State s, Rng& rng) const {
    return epsilon_greedy_action(
        legal_(s), epsilon_, [&](Action a) { return q_(s, a); }, rng);
  }
  // Records the step. When t ends the episode (terminated or truncated), runs the backward pass
  // and returns its last update, that of (S_0, A_0), with count = the number of entries updated;
  // before that it returns a record with count 0 (nothing updated yet).
  Update update(const Transition& t);

  // Every update of the last finished episode, in the order made: t = T−1 first. kind is
  // Target::Return, reward and target are G_t, alpha is 1/N(s,a).
  std::span<const Update> last_updates() const { return updates_; }

  const ActionValues& q() const { return q_; }
  void set_q(State s, Action a, double value) { q_(s, a) = value; }
  // The ε-soft policy act() samples, as probabilities: ε/|A(s)| each, plus (1 − ε) shared by the
  // greedy actions (ties share it equally). Rows of terminal states are zero.
  mdp::TabularPolicy policy() const;
  // The greedy policy w.r.t. Q (ties share the probability equally).
  mdp::TabularPolicy greedy_policy() const;
  // N(s,a): how many returns Q(s,a) averages.
  int visits(State s, Action a) const { return counts_[index(s, a)]; }
  double epsilon() const { return epsilon_; }  // the ε act() uses now
  long long episodes_done() const { return episodes_done_; }
  const LegalActions& legal_actions() const { return legal_; }
  const OnPolicyMcControlOptions& options() const { return options_; }

 private:
  struct Step {
    State state;
    Action action;
    double reward;  // R_{t+1}
  };
  std::size_t index(State s, Action a) const {
    return static_cast<std::size_t>(s) * static_cast<std::size_t>(legal_.num_actions()) +
           static_cast<std::size_t>(a);
  }
  Update learn_from_episode();
  mdp::TabularPolicy soft_policy(double epsilon) const;

  OnPolicyMcControlOptions options_;
  LegalActions legal_;
  ActionValues q_;
  std::vector<int> counts_;      // N(s,a), S × A row-major
  std::vector<int> in_episode_;  // occurrences of (s,a) in the recorded steps not yet processed
  std::vector<Step> episode_;
  std::vector<Update> updates_;
  double epsilon_;
  long long episodes_done_ = 0;
};

}  // namespace rl::tabular
