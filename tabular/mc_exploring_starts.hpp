// Monte Carlo control with exploring starts, "Monte Carlo ES" (Sutton & Barto §5.3):
//
//   generate an episode S_0, A_0, R_1, ..., S_{T−1}, A_{T−1}, R_T from a random pair (S_0, A_0),
//   then following π;  G ← 0;  for t = T−1, T−2, ..., 0:
//     G ← γ G + R_{t+1}
//     unless (S_t, A_t) also occurs earlier in the episode (first visit):
//       N(S_t,A_t) ← N(S_t,A_t) + 1
//       Q(S_t,A_t) ← Q(S_t,A_t) + (G − Q(S_t,A_t)) / N(S_t,A_t)    (the average of the returns)
//       π(S_t)     ← argmax_a Q(S_t, a)                              (policy improvement)
//
// "Exploring starts": every pair (s, a) can begin an episode, so every pair keeps being tried even
// though π is greedy. The learner explores the action: its first act() of an episode returns a
// uniformly random legal action, later ones π(s). The environment explores the state: wrap the
// model with exploring_starts_model() below (d0 uniform over the non-terminal states).
//
//   MdpEnvironment env(exploring_starts_model(mdp::blackjack_model()));   // Example 5.3
//   MonteCarloES agent(env);
//   run_episodes(env, agent, rng, 500'000);                   // tabular/episode_loop.hpp
//   Action a = agent.policy(mdp::blackjack::encode(13, 2, true));
//
// Blackjack: the Blackjack environment deals from the casino's distribution and cannot be put
// into a chosen hand, so Example 5.3 runs on the exact model blackjack_model() instead. That is
// the same game: with an infinite deck, what follows a decision depends only on the decision state
// (player sum, dealer's card, usable ace), and the model holds exactly those probabilities.
//
// The learner follows the protocol of tabular/episode_loop.hpp: act(), then update(t) after every
// step, which records the step; the backward pass runs when the episode ends. A truncated episode
// (time limit) is averaged like a finished one, so its returns miss what would have followed: use a
// time limit only as a guard against a greedy π that never reaches a terminal state.
#pragma once

#include <span>
#include <vector>

#include "mdp/environment.hpp"
#include "mdp/finite_mdp.hpp"
#include "tabular/mc_prediction.hpp"  // Visits
#include "tabular/td_common.hpp"

namespace rl::tabular {

// ---------------------------------------------------------------------------------------------
// Start states for Monte Carlo experiments: the same MDP with another start distribution.

// d0 uniform over the non-terminal states: the exploring start of the states (§5.3).
mdp::FiniteMdp exploring_starts_model(const mdp::FiniteMdp& mdp);
// Every episode starts in state s (Example 5.4 starts every game at one blackjack hand). Throws
// InvalidOption when s is out of range or terminal.
mdp::FiniteMdp with_start_state(const mdp::FiniteMdp& mdp, State s);
// Start distribution d0 (one entry per state; validated by MdpBuilder: InvalidModel).
mdp::FiniteMdp with_start_distribution(const mdp::FiniteMdp& mdp, std::vector<double> d0);

// ---------------------------------------------------------------------------------------------

struct MonteCarloESOptions {
  double gamma = 1.0;             // discount in [0, 1]
  double initial_q = 0.0;         // Q_0(s,a) for every pair, finite
  Visits visits = Visits::First;  // Every: each occurrence of a pair in an episode is averaged
};

class MonteCarloES {
 public:
  MonteCarloES(int num_states, int num_actions, MonteCarloESOptions options = {});
  MonteCarloES(const mdp::Environment& env, MonteCarloESOptions options = {});
  MonteCarloES(LegalActions legal, MonteCarloESOptions options = {});

  // Forgets a half-recorded episode (the episode loop calls it before each episode).
  void begin_episode();
  // A_0 of an episode (nothing recorded yet): uniformly random, the exploring start. Later: π(s).
  Action act(State s, Rng& rng) const {
    const std::span<const Action> legal = legal_(s);
    if (episode_.empty() && !legal.empty()) {
      return legal[static_cast<std::size_t>(uniform_int(rng, static_cast<int>(legal.size())))];
    }
    return policy_[static_cast<std::size_t>(s)];
  }
  // Records the step. When t ends the episode (terminated or truncated), runs the backward pass
  // and returns its last update, that of (S_0, A_0), with count = the number of entries updated;
  // before that it returns a record with count 0 (nothing updated yet).
  Update update(const Transition& t);

  // Every update of the last finished episode, in the order made: t = T−1 first. kind is
  // Target::Return, reward and target are G_t, alpha is 1/N(s,a).
  std::span<const Update> last_updates() const { return updates_; }

  const ActionValues& q() const { return q_; }
  // π(s): greedy w.r.t. Q; ties keep the current action. kNoAction in a terminal state.
  Action policy(State s) const { return policy_[static_cast<std::size_t>(s)]; }
  // π_0(s) (by default the first legal action). Throws InvalidOption unless a is legal in s.
  void set_policy(State s, Action a);
  // N(s,a): how many returns Q(s,a) averages.
  int visits(State s, Action a) const { return counts_[index(s, a)]; }
  long long episodes_done() const { return episodes_done_; }
  const LegalActions& legal_actions() const { return legal_; }
  const MonteCarloESOptions& options() const { return options_; }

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

  MonteCarloESOptions options_;
  LegalActions legal_;
  ActionValues q_;
  std::vector<Action> policy_;
  std::vector<int> counts_;      // N(s,a), S × A row-major
  std::vector<int> in_episode_;  // occurrences of (s,a) in the recorded steps not yet processed
  std::vector<Step> episode_;
  std::vector<Update> updates_;
  long long episodes_done_ = 0;
};

}  // namespace rl::tabular
