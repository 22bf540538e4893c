// Off-policy Monte Carlo with importance sampling (Sutton & Barto §5.5–5.7): learning about a
// target policy π from episodes of a behaviour policy b, weighting each return by how much more
// (or less) likely π makes the rest of its episode:
//
//   ρ_{t:T−1} = Π_{k=t}^{T−1} π(A_k|S_k) / b(A_k|S_k)                                 (eq. 5.3)
//
// OffPolicyMcPrediction estimates v_π from the visits t ∈ T(s) of each state:
//   ordinary IS   V(s) = Σ_{t∈T(s)} ρ_{t:T−1} G_t / |T(s)|                            (eq. 5.5)
//   weighted IS   V(s) = Σ_{t∈T(s)} ρ_{t:T−1} G_t / Σ_{t∈T(s)} ρ_{t:T−1}              (eq. 5.6)
// both computed incrementally, one return at a time, in a backward pass over the episode:
//   G ← γ G + R_{t+1};  W ← W · π(A_t|S_t) / b(A_t|S_t)           (W = ρ_{t:T−1})
//   ordinary:  N(S_t) ← N(S_t) + 1;  V(S_t) ← V(S_t) + (W G − V(S_t)) / N(S_t)
//   weighted:  C(S_t) ← C(S_t) + W;  V(S_t) ← V(S_t) + (W / C(S_t)) (G − V(S_t))   (eqs. 5.7, 5.8)
// Ordinary IS is unbiased but its variance can be huge (even infinite, Example 5.5); weighted IS
// is biased (the bias falls to zero) and its variance is much smaller: the first return from s
// with a nonzero ratio is taken at face value, whatever the size of the ratio (Fig 5.3).
//
// OffPolicyMcControl (§5.7) learns π ≈ π* with weighted IS while b is ε-greedy w.r.t. π:
//   G ← γ G + R_{t+1}
//   C(S_t,A_t) ← C(S_t,A_t) + W
//   Q(S_t,A_t) ← Q(S_t,A_t) + (W / C(S_t,A_t)) (G − Q(S_t,A_t))
//   π(S_t) ← argmax_a Q(S_t,a);  if A_t ≠ π(S_t) stop the pass;  W ← W / b(A_t|S_t)
// (π is greedy, so π(A_t|S_t) = 1 as long as the pass goes on). It learns only from the tails of
// episodes after the last non-greedy action, which makes it slow when ε is large.
//
//   OffPolicyMcPrediction ordinary(target, behaviour, {.sampling = ImportanceSampling::Ordinary});
//   run_episodes(env, ordinary, rng, 10'000);   // act() samples b (tabular/episode_loop.hpp)
//
// Both follow the protocol of tabular/episode_loop.hpp: update(t) records each step, the backward
// pass runs when the episode ends. Prediction drops a truncated episode (it has no complete
// return), as McPrediction does; control averages it like a finished one (a time limit there is
// only a guard against a greedy π that never ends an episode).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "mdp/environment.hpp"
#include "mdp/policy.hpp"
#include "tabular/mc_prediction.hpp"  // Visits
#include "tabular/td_common.hpp"

namespace rl::tabular {

enum class ImportanceSampling : std::uint8_t { Ordinary, Weighted };

// One importance-sampled update: the entry's Update and the weights behind it.
// update.kind is Target::Return and update.target = update.reward is the sample the entry moved
// towards: W·G_t (ordinary IS) or G_t (weighted IS, control); update.alpha is 1/N (ordinary) or
// W/C (weighted).
struct ImportanceSampledUpdate {
  Update update;
  int time = 0;             // t of the visit
  double g = 0.0;           // G_t, the return before weighting
  double ratio = 0.0;       // W: ρ_{t:T−1} (prediction) or ρ_{t+1:T−1} (control)
  double weight_sum = 0.0;  // after the update: N(s) (ordinary) or C (weighted)
};

// ---------------------------------------------------------------------------------------------

struct OffPolicyMcPredictionOptions {
  ImportanceSampling sampling = ImportanceSampling::Weighted;
  double gamma = 1.0;             // discount in [0, 1]
  Visits visits = Visits::First;  // Every: each visit of a state is one more return
  double initial_value = 0.0;     // V_0(s) (the estimate before any return; finite)
};

class OffPolicyMcPrediction {
 public:
  // Estimates v_π of `target` from episodes of `behaviour` (same sizes, S × A). Throws
  // InvalidOption when a row is not a distribution (or all zero, for a terminal state), or when b
  // does not cover π (π(a|s) > 0 but b(a|s) = 0: eq. 5.3 would divide by zero).
  OffPolicyMcPrediction(mdp::TabularPolicy target, mdp::TabularPolicy behaviour,
                        OffPolicyMcPredictionOptions options = {});

  // A_t ~ b(·|s): the behaviour policy.
  Action act(State s, Rng& rng) const { return behaviour_.sample(s, rng); }
  // Forgets a half-recorded episode (the episode loop calls it before each episode).
  void begin_episode();
  // Records the step. When t ends the episode (terminated), runs the backward pass and returns
  // its last update, that of S_0, with count = the number of entries updated; before that, and
  // for a truncated episode (dropped), a record with count 0. Throws std::invalid_argument for a
  // state or action out of range.
  Update update(const Transition& t);

  // The updates of the last episode learned from, in the order made: t = T−1 first.
  std::span<const ImportanceSampledUpdate> last_updates() const { return updates_; }

  const Values& v() const { return v_; }
  // N(s) (ordinary: returns averaged) or C(s) (weighted: sum of their ratios).
  double weight_sum(State s) const { return weight_sum_(s); }
  // π(a|s) / b(a|s): one factor of eq. 5.3.
  double ratio(State s, Action a) const { return target_.prob(s, a) / behaviour_.prob(s, a); }
  long long episodes_learned() const { return episodes_learned_; }
  long long episodes_dropped() const { return episodes_dropped_; }
  const mdp::TabularPolicy& target_policy() const { return target_; }
  const mdp::TabularPolicy& behaviour_policy() const { return behaviour_; }
  const OffPolicyMcPredictionOptions& options() const { return options_; }

 private:
  struct Step {
    State state;
    Action action;
    double reward;  // R_{t+1}
  };
  Update learn_from_episode();

  OffPolicyMcPredictionOptions options_;
  mdp::TabularPolicy target_;
  mdp::TabularPolicy behaviour_;
  Values v_;
  Values weight_sum_;            // N(s) or C(s)
  std::vector<int> in_episode_;  // occurrences of s in the recorded steps not yet processed
  std::vector<Step> episode_;
  std::vector<ImportanceSampledUpdate> updates_;
  long long episodes_learned_ = 0;
  long long episodes_dropped_ = 0;
};

// ---------------------------------------------------------------------------------------------

struct OffPolicyMcControlOptions {
  double gamma = 1.0;  // discount in [0, 1]
  // ε of the behaviour policy b, ε-greedy w.r.t. π, per completed episode, in [0, 1]. b covers π
  // for any ε (π's action always has b ≥ 1 − ε + ε/|A|, and 1 when ε = 0).
  EpsilonSchedule epsilon = 0.1;
  double initial_q = 0.0;  // Q_0(s,a) for every pair, finite
};

class OffPolicyMcControl {
 public:
  OffPolicyMcControl(int num_states, int num_actions, OffPolicyMcControlOptions options = {});
  OffPolicyMcControl(const mdp::Environment& env, OffPolicyMcControlOptions options = {});
  OffPolicyMcControl(LegalActions legal, OffPolicyMcControlOptions options = {});

  // A_t ~ b: with probability ε a uniformly random legal action, otherwise π(s).
  Action act(State s, Rng& rng) const {
    const std::span<const Action> legal = legal_(s);
    if (epsilon_ > 0.0 && !legal.empty() && uniform01(rng) < epsilon_) {
      return legal[static_cast<std::size_t>(uniform_int(rng, static_cast<int>(legal.size())))];
    }
    return policy_[static_cast<std::size_t>(s)];
  }
  // b(a|s) = ε/|A(s)| + (1 − ε)·[a = π(s)].
  double behaviour_probability(State s, Action a) const;
  // Forgets a half-recorded episode (the episode loop calls it before each episode).
  void begin_episode() { episode_.clear(); }
  // Records the step (with b(A_t|S_t)). When t ends the episode (terminated or truncated), runs
  // the backward pass and returns its last update with count = the number of entries updated;
  // before that a record with count 0.
  Update update(const Transition& t);

  // The updates of the last episode, in the order made: t = T−1 first, until the pass stopped.
  std::span<const ImportanceSampledUpdate> last_updates() const { return updates_; }

  const ActionValues& q() const { return q_; }
  // The target policy π(s): greedy w.r.t. Q, a tie keeps the current action. kNoAction in a
  // terminal state.
  Action policy(State s) const { return policy_[static_cast<std::size_t>(s)]; }
  // π_0(s) (by default the first legal action). Throws InvalidOption unless a is legal in s.
  void set_policy(State s, Action a);
  // C(s,a): the sum of the weights of the returns in Q(s,a).
  double weight_sum(State s, Action a) const { return c_(s, a); }
  double epsilon() const { return epsilon_; }
  long long episodes_done() const { return episodes_done_; }
  const LegalActions& legal_actions() const { return legal_; }
  const OffPolicyMcControlOptions& options() const { return options_; }

 private:
  struct Step {
    State state;
    Action action;
    double reward;     // R_{t+1}
    double behaviour;  // b(A_t|S_t) when the action was taken
  };
  Update learn_from_episode();

  OffPolicyMcControlOptions options_;
  LegalActions legal_;
  ActionValues q_;
  ActionValues c_;  // C(s,a)
  std::vector<Action> policy_;
  std::vector<Step> episode_;
  std::vector<ImportanceSampledUpdate> updates_;
  double epsilon_;
  long long episodes_done_ = 0;
};

}  // namespace rl::tabular
