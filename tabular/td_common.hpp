// What every tabular learner shares: the Update record, legal-action sets, ε-greedy choice with
// random tie-breaking, step-size and ε schedules, the one-step TD backup, and option checks.
//
// A learner in rl::tabular has this shape (see tabular/episode_loop.hpp for who calls what, when):
//
//   struct QLearningOptions {
//     StepSize alpha = 0.5;  double gamma = 1.0;  EpsilonSchedule epsilon = 0.1;
//     double initial_q = 0.0;
//   };
//   class QLearning {
//    public:
//     QLearning(int num_states, int num_actions, QLearningOptions options = {});  // validates
//     QLearning(const mdp::Environment& env, QLearningOptions options = {});  // + legal actions
//     Action act(State s, Rng& rng) const;  // ε-greedy with respect to q(), ties at random
//     Update update(const Transition& t);   // one backup; returns what it did
//     void end_episode();                   // after the last update of an episode: next ε
//     const ActionValues& q() const;
//   };
//
// Step sizes and ε are small value types that convert from a number, so options read
// `{.alpha = 0.5, .epsilon = 0.1}` or `{.alpha = StepSize::inverse_count(),
// .epsilon = EpsilonSchedule::linear(1.0, 0.0, 500)}`.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "core/types.hpp"
#include "mdp/environment.hpp"
#include "mdp/policy.hpp"

namespace rl::tabular {

using mdp::ActionValues;
using mdp::StepResult;
using mdp::Transition;
using mdp::Values;

// "No action": the next action after a terminal state, or a state-value update.
inline constexpr Action kNoAction = -1;

// ---------------------------------------------------------------------------------------------
// The Update record: what one call of update() did, for tests, --trace and debuggers.

// Which target was used, so a trace line can show it in the book's notation.
enum class Target : std::uint8_t {
  None,        // nothing was updated in this call (count == 0)
  Terminal,    // R: the next state is terminal, nothing to bootstrap from
  Sarsa,       // R + γ Q(S′,A′)                            (eq. 6.7)
  Expected,    // R + γ Σ_a π(a|S′) Q(S′,a)                  (eq. 6.9)
  Max,         // R + γ max_a Q(S′,a)                        (eq. 6.8)
  DoubleQ1,    // R + γ Q2(S′, argmax_a Q1(S′,a)), Q1 updated (§6.7)
  DoubleQ2,    // R + γ Q1(S′, argmax_a Q2(S′,a)), Q2 updated (§6.7)
  NStep,       // G = R_{τ+1} + … + γ^{n−1} R_{τ+n} + γ^n Q(S_{τ+n},A_{τ+n})   (eq. 7.4)
  StateValue,  // R + γ V(S′)                                (eq. 6.2, prediction)
  Return,      // G_t, a complete (Monte Carlo) return       (eq. 5.1 / 6.1)
};

// One backup of one table entry: entry ← old + α (target − old).
// The target is always `reward + discount · bootstrap`, so a trace line can print its parts.
struct Update {
  State state = -1;           // the entry updated: Q(state, action), or V(state)
  Action action = kNoAction;  // kNoAction for a state-value update
  double old_value = 0.0;     // the entry before the update
  double target = 0.0;        // the backed-up value (U_t in the book)
  double td_error = 0.0;      // target − old_value: the TD error δ
  double new_value = 0.0;     // the entry after the update
  double alpha = 0.0;         // the step size used for the entry
  double reward = 0.0;        // R_{t+1}; for an n-step return Σ_k γ^k R_{τ+k+1}
  double discount = 0.0;      // γ (γ^n for n-step); 0 when nothing is bootstrapped
  double bootstrap = 0.0;     // the estimate of what follows: Q(S′,A′), max Q(S′,·), …
  State next = -1;            // the state bootstrapped from (S′ or S_{τ+n}); -1 if none
  Action next_action = kNoAction;  // the action bootstrapped on (A′, argmax), if one
  Target kind = Target::None;
  int table = 0;  // double Q: 1 or 2, the table updated; 0 otherwise
  int count = 0;  // entries changed by the call: 0 = none, 1 = this one, more with traces/flushes

  bool updated() const { return count > 0; }
};

// ---------------------------------------------------------------------------------------------
// Legal actions

// The legal actions of every state in one contiguous array (compressed rows), copied once from an
// environment so a learner can choose without asking it. Each state's actions are increasing (so
// a state with all num_actions() actions has exactly 0, 1, ..., A−1). A state with no legal
// actions is terminal: its value is 0 and nothing is chosen there.
class LegalActions {
 public:
  LegalActions(int num_states, int num_actions);  // every action legal in every state
  explicit LegalActions(const mdp::Environment& env);

  std::span<const Action> operator()(State s) const {
    return {actions_.data() + begin_[static_cast<std::size_t>(s)],
            actions_.data() + begin_[static_cast<std::size_t>(s) + 1]};
  }
  int num_states() const { return static_cast<int>(begin_.size()) - 1; }
  int num_actions() const { return num_actions_; }

 private:
  std::vector<int> begin_;  // S+1
  std::vector<Action> actions_;
  int num_actions_ = 0;
};

// ---------------------------------------------------------------------------------------------
// Greedy and ε-greedy choice over the legal actions of one state

// The largest value among `legal`, by value(a); 0 when there are no legal actions (a terminal).
template <class ValueOf>
double max_value(std::span<const Action> legal, const ValueOf& value) {
  if (legal.empty()) return 0.0;
  double best = -std::numeric_limits<double>::infinity();
  for (const Action a : legal) best = std::max(best, value(a));
  return best;
}

// A greedy action, argmax_a value(a), with ties broken uniformly at random: count the actions
// that share the largest value, draw which of them to take (only when there are several), and
// return that one. kNoAction when `legal` is empty. (Values are assumed not to be NaN.)
template <class ValueOf>
Action greedy_action(std::span<const Action> legal, const ValueOf& value, Rng& rng) {
  const double best = max_value(legal, value);
  int ties = 0;
  for (const Action a : legal) {
    if (value(a) == best) ++ties;
  }
  if (ties == 0) return kNoAction;                 // no legal action
  int k = ties == 1 ? 0 : uniform_int(rng, ties);  // the k-th of the tied actions
  for (const Action a : legal) {
    if (value(a) == best && k-- == 0) return a;
  }
  return kNoAction;  // not reached
}

// greedy_action(legal, value, rng) without data-dependent branches when the maximum is unique:
// the same action, and the same random numbers drawn (td_common_test holds them equal). One pass
// finds the best value, a second counts the tied actions and keeps one of them with conditional
// moves; a branch on which action is greedy would often be mispredicted. Ties go to greedy_action.
template <class ValueOf>
Action greedy_action_branch_free(std::span<const Action> legal, const ValueOf& value, Rng& rng) {
  const double best = max_value(legal, value);
  Action chosen = kNoAction;
  int ties = 0;
  for (const Action a : legal) {
    const bool tied = value(a) == best;
    chosen = tied ? a : chosen;
    ties += static_cast<int>(tied);
  }
  if (ties <= 1) return chosen;
  return greedy_action(legal, value, rng);
}

// ε-greedy: with probability ε a uniformly random legal action, otherwise a greedy one (ties at
// random), chosen by greedy_action_branch_free, which returns what greedy_action returns.
template <class ValueOf>
Action epsilon_greedy_action(std::span<const Action> legal, double epsilon, const ValueOf& value,
                             Rng& rng) {
  if (epsilon > 0.0 && uniform01(rng) < epsilon && !legal.empty()) {
    return legal[static_cast<std::size_t>(uniform_int(rng, static_cast<int>(legal.size())))];
  }
  return greedy_action_branch_free(legal, value, rng);
}

// Is `a` greedy in this state (its value equals the maximum)? Ties count as greedy.
template <class ValueOf>
bool is_greedy(std::span<const Action> legal, Action a, const ValueOf& value) {
  return value(a) == max_value(legal, value);
}

// Σ_a π(a|s) Q(s,a) for the ε-greedy policy π with respect to the same values (eq. 6.9):
// every action gets ε/|A(s)|, the greedy actions share 1 − ε, so the sum is
// ε · mean_a Q(s,a) + (1 − ε) · max_a Q(s,a). 0 for a state without legal actions.
template <class ValueOf>
double epsilon_greedy_expectation(std::span<const Action> legal, double epsilon,
                                  const ValueOf& value) {
  if (legal.empty()) return 0.0;
  double best = -std::numeric_limits<double>::infinity();
  double sum = 0.0;
  for (const Action a : legal) {
    const double v = value(a);
    best = std::max(best, v);
    sum += v;
  }
  const double mean = sum / static_cast<double>(legal.size());
  return epsilon * mean + (1.0 - epsilon) * best;
}

// The same choices on one row of an S × A table, restricted to the legal actions of s. These are
// what the learners call. max_value and epsilon_greedy_expectation take a straight-line path for
// a state with all of four actions (every up/down/left/right gridworld), which gives the same
// values as the loops over the legal actions.

inline double max_value(const ActionValues& q, State s, const LegalActions& legal) {
  const std::span<const Action> actions = legal(s);
  if (actions.size() == 4 && legal.num_actions() == 4) {  // actions 0, 1, 2, 3
    return std::max(std::max(q(s, 0), q(s, 1)), std::max(q(s, 2), q(s, 3)));
  }
  return max_value(actions, [&](Action a) { return q(s, a); });
}

inline Action greedy_action(const ActionValues& q, State s, const LegalActions& legal, Rng& rng) {
  return greedy_action(
      legal(s), [&](Action a) { return q(s, a); }, rng);
}

// greedy_action(q, s, legal, rng) without data-dependent branches when the maximum is unique: the
// same action, and the same random numbers drawn, as greedy_action (td_common_test holds them
// equal on random rows with many ties). With all of four actions the comparisons are a straight
// line and the unique greedy action is read off as 0·t0 + 1·t1 + 2·t2 + 3·t3 from the 0/1
// indicators t_a = [Q(s,a) = max]; otherwise the span version above counts the tied actions and
// keeps one with conditional moves. A branch on which action is greedy is mispredicted often, and
// the episode loop waits on this choice at every step. Ties go to greedy_action.
inline Action greedy_action_branch_free(const ActionValues& q, State s, const LegalActions& legal,
                                        Rng& rng) {
  const std::span<const Action> actions = legal(s);
  if (actions.size() == 4 && legal.num_actions() == 4) {  // actions 0, 1, 2, 3
    const double v0 = q(s, 0), v1 = q(s, 1), v2 = q(s, 2), v3 = q(s, 3);
    const double best = std::max(std::max(v0, v1), std::max(v2, v3));
    const int t0 = v0 == best, t1 = v1 == best, t2 = v2 == best, t3 = v3 == best;
    if (t0 + t1 + t2 + t3 == 1) return t1 + 2 * t2 + 3 * t3;
    return greedy_action(q, s, legal, rng);
  }
  return greedy_action_branch_free(
      actions, [&](Action a) { return q(s, a); }, rng);
}

// ε-greedy with respect to Q(s,·): with probability ε a uniformly random legal action, otherwise
// a greedy one (ties at random). The greedy choice is greedy_action_branch_free, which returns the
// same action as greedy_action and draws the same random numbers (td_common_test holds them
// equal), in about two thirds of the time on a gridworld (benchmarks/control_bench.cpp).
inline Action epsilon_greedy_action(const ActionValues& q, State s, const LegalActions& legal,
                                    double epsilon, Rng& rng) {
  if (epsilon > 0.0 && uniform01(rng) < epsilon) {
    const std::span<const Action> actions = legal(s);
    if (!actions.empty()) {
      return actions[static_cast<std::size_t>(uniform_int(rng, static_cast<int>(actions.size())))];
    }
  }
  return greedy_action_branch_free(q, s, legal, rng);
}

inline double epsilon_greedy_expectation(const ActionValues& q, State s, const LegalActions& legal,
                                         double epsilon) {
  const std::span<const Action> actions = legal(s);
  if (actions.size() == 4 && legal.num_actions() == 4) {
    const double v0 = q(s, 0), v1 = q(s, 1), v2 = q(s, 2), v3 = q(s, 3);
    const double best = std::max(std::max(v0, v1), std::max(v2, v3));
    return epsilon * ((v0 + v1 + v2 + v3) / 4.0) + (1.0 - epsilon) * best;
  }
  return epsilon_greedy_expectation(actions, epsilon, [&](Action a) { return q(s, a); });
}

// ---------------------------------------------------------------------------------------------
// Step sizes

// The step size α of an update: a constant, or 1/N(s,a) where N(s,a) counts the updates of the
// entry including this one (the sample average of its targets, eq. 2.3; with it the stochastic
// approximation conditions 2.7 hold and Q-learning converges to q*).
class StepSize {
 public:
  enum class Kind : std::uint8_t { Constant, InverseCount };

  constexpr StepSize(double alpha) : kind_(Kind::Constant), alpha_(alpha) {}  // NOLINT: implicit
  static constexpr StepSize inverse_count() { return StepSize(Kind::InverseCount, 1.0); }

  Kind kind() const { return kind_; }
  bool is_constant() const { return kind_ == Kind::Constant; }
  double constant() const { return alpha_; }  // the constant α (1 for 1/N)

  // α for the n-th update of an entry (n ≥ 1).
  double operator()(int n) const {
    return kind_ == Kind::Constant ? alpha_ : 1.0 / static_cast<double>(n);
  }
  std::string describe() const;  // "0.5" or "1/N(s,a)"

 private:
  constexpr StepSize(Kind kind, double alpha) : kind_(kind), alpha_(alpha) {}
  Kind kind_;
  double alpha_;
};

// The step sizes of one table: the rule, and the update counts N(s,a) that 1/N needs.
class StepSizes {
 public:
  StepSizes(StepSize rule, int num_states, int num_actions);

  // α for the update of (s, a) that is about to happen (counts it).
  double next(State s, Action a) {
    if (rule_.is_constant()) return rule_.constant();
    return rule_(++counts_[index(s, a)]);
  }
  int count(State s, Action a) const { return counts_.empty() ? 0 : counts_[index(s, a)]; }
  const StepSize& rule() const { return rule_; }

 private:
  std::size_t index(State s, Action a) const {
    return static_cast<std::size_t>(s) * static_cast<std::size_t>(num_actions_) +
           static_cast<std::size_t>(a);
  }
  StepSize rule_;
  int num_actions_;
  std::vector<int> counts_;  // S × A row-major; empty for a constant α
};

// ---------------------------------------------------------------------------------------------
// Exploration schedules

// ε as a function of k, the number of episodes completed so far (k = 0 in the first episode).
//   constant:     ε_k = ε
//   linear:       from `start` to `end` over `episodes` episodes, then `end`
//   exponential:  ε_k = max(end, start · rate^k)
//   polynomial:   ε_k = start / (1 + k/τ)^p with 0 < p ≤ 1: Σ_k ε_k = ∞, so every pair is still
//                 tried infinitely often while ε → 0 (GLIE, §5.4), which SARSA needs to converge
//                 to q*. p = 1 is the harmonic 1/k decay; p = 1/2 explores for longer, and with
//                 1/N step sizes the targets of the exploring early episodes fade much faster.
class EpsilonSchedule {
 public:
  enum class Kind : std::uint8_t { Constant, Linear, Exponential, Polynomial };

  constexpr EpsilonSchedule(double epsilon)  // NOLINT: implicit, a constant ε
      : kind_(Kind::Constant), start_(epsilon), end_(epsilon), param_(0.0), power_(0.0) {}
  static EpsilonSchedule linear(double start, double end, int episodes);
  static EpsilonSchedule exponential(double start, double rate, double end = 0.0);
  static EpsilonSchedule polynomial(double start, double tau, double power = 1.0);

  Kind kind() const { return kind_; }
  double start() const { return start_; }
  double operator()(long long episodes_done) const;
  std::string describe() const;  // "0.1", "1 → 0 over 500 episodes", ...

  // Throws InvalidOption naming `option` unless every ε_k lies in [0, 1] and the parameters are
  // valid (episodes ≥ 1, 0 < rate ≤ 1, τ > 0, 0 < p ≤ 1).
  void validate(std::string_view option) const;

 private:
  EpsilonSchedule(Kind kind, double start, double end, double param, double power = 0.0)
      : kind_(kind), start_(start), end_(end), param_(param), power_(power) {}
  Kind kind_;
  double start_;
  double end_;
  double param_;  // linear: episodes; exponential: rate; polynomial: τ
  double power_;  // polynomial: p
};

// ---------------------------------------------------------------------------------------------
// The one-step TD backup of SARSA, Q-learning and Expected SARSA

// What a one-step TD control method bootstraps on: its estimate of the value of S′.
struct Bootstrap {
  Target kind;                // Target::Sarsa (eq. 6.7), Target::Max (6.8), Target::Expected (6.9)
  double value;               // the estimate; not read when S′ is terminal
  Action action = kNoAction;  // the action it is the value of (A′ for SARSA), if one
};

// One backup of Q(S,A) for the transition t = (S, A, R, S′):
//
//   Q(S,A) ← Q(S,A) + α [ R + γ·next − Q(S,A) ]          (eqs. 6.7, 6.8, 6.9)
//
// where `next` is the method's estimate of the value of S′; after a terminal S′ there is nothing
// to bootstrap from, and the target is R. α comes from `alpha` (a constant or 1/N(S,A)).
// Returns what was done.
inline Update td_backup(ActionValues& q, StepSizes& alpha, const Transition& t, double gamma,
                        const Bootstrap& next) {
  Update u;
  u.state = t.state;
  u.action = t.action;
  u.old_value = q(t.state, t.action);
  u.reward = t.reward;
  if (t.terminated) {
    u.kind = Target::Terminal;  // no future after a terminal state: the target is R
  } else {
    u.kind = next.kind;
    u.next = t.next;
    u.next_action = next.action;
    u.discount = gamma;
    u.bootstrap = next.value;
  }
  u.target = u.reward + u.discount * u.bootstrap;  // R + γ·next
  u.td_error = u.target - u.old_value;             // δ
  u.alpha = alpha.next(t.state, t.action);
  u.new_value = u.old_value + u.alpha * u.td_error;
  q(t.state, t.action) = u.new_value;
  u.count = 1;
  return u;
}

// ---------------------------------------------------------------------------------------------
// Option checks: each throws rl::InvalidOption naming the option, the value and the allowed range.

// lo ≤ value ≤ hi (finite).
void require_range(std::string_view option, double value, double lo, double hi);
// lo < value ≤ hi (finite).
void require_range_open_low(std::string_view option, double value, double lo, double hi);
void require_finite(std::string_view option, double value);
void require_at_least(std::string_view option, int value, int lo);
// A constant α in (0, 1], or 1/N.
void require_step_size(std::string_view option, const StepSize& alpha);
// The table sizes: num_states ≥ 1, num_actions ≥ 1.
void require_sizes(std::string_view learner, int num_states, int num_actions);

// Options every TD control learner has, checked together: alpha, gamma ∈ [0, 1], epsilon,
// initial_q finite. `prefix` is the options struct's name ("QLearningOptions").
void validate_td_options(std::string_view prefix, const StepSize& alpha, double gamma,
                         const EpsilonSchedule& epsilon, double initial_q);

}  // namespace rl::tabular
