// Prioritized sweeping for a deterministic environment (Sutton & Barto §8.4, the box). Planning
// works backwards from the pairs whose value would change most, instead of picking pairs at
// random as Dyna-Q does. Each real step S, A → R, S′ does
//
//   (d) Model(S,A) ← R, S′
//   (e) P ← | R + γ max_a Q(S′,a) − Q(S,A) |
//   (f) if P > θ, insert S,A into PQueue with priority P
//   (g) repeat n times, while PQueue is not empty:
//         S,A ← first(PQueue);  R, S′ ← Model(S,A)
//         Q(S,A) ← Q(S,A) + α [ R + γ max_a Q(S′,a) − Q(S,A) ]                        (eq. 6.8)
//         for all S̄,Ā predicted to lead to S:
//           R̄ ← predicted reward for S̄,Ā,S
//           P ← | R̄ + γ max_a Q(S,a) − Q(S̄,Ā) |
//           if P > θ, insert S̄,Ā into PQueue with priority P
//
// As in the book, a pair already in the queue keeps only the higher of its two priorities. The
// real step changes Q only through the queue: update(t) returns the record of (e), with the
// target and the TD error (P = |δ|) but count 0 and new_value = old_value; every backup of (g)
// goes to the planning observer. act() is ε-greedy with respect to Q, ties at random.
#pragma once

#include <functional>
#include <utility>
#include <vector>

#include "mdp/environment.hpp"
#include "tabular/dyna_q.hpp"

namespace rl::tabular {

// A max-priority queue of (s, a) pairs, given by their flat index s·A + a, in which each pair
// appears at most once: pushing a queued pair keeps the higher of the two priorities. A binary
// heap with each pair's position in it, so nothing is allocated after construction. Equal
// priorities come out lowest index first.
class PairQueue {
 public:
  explicit PairQueue(int num_pairs);

  void push(int pair, double priority);  // insert, or raise the priority of a queued pair
  int pop();                             // removes and returns the first pair; must not be empty
  int top() const { return heap_.front(); }
  double top_priority() const { return priority_[static_cast<std::size_t>(heap_.front())]; }
  bool empty() const { return heap_.empty(); }
  int size() const { return static_cast<int>(heap_.size()); }
  bool contains(int pair) const { return position_[static_cast<std::size_t>(pair)] >= 0; }
  double priority(int pair) const { return priority_[static_cast<std::size_t>(pair)]; }
  void clear();

 private:
  bool before(int i, int j) const;  // should heap entry i come out before heap entry j?
  void swap_entries(int i, int j);
  void sift_up(int i);
  void sift_down(int i);

  std::vector<int> heap_;         // pair indices in heap order (capacity: every pair)
  std::vector<int> position_;     // per pair: its index in heap_, −1 when not queued
  std::vector<double> priority_;  // per pair: its priority while queued
};

struct PrioritizedSweepingOptions {
  double alpha = 0.1;             // step size in (0, 1]
  double gamma = 0.95;            // discount in [0, 1]
  EpsilonSchedule epsilon = 0.1;  // exploration of act(), per completed episode
  int planning_steps = 5;         // n ≥ 1: at most n backups from the queue per real step
  double theta = 1e-4;            // θ ≥ 0: pairs with priority P ≤ θ are not queued
  double initial_q = 0.0;         // Q_0(s,a) for every pair
};

class PrioritizedSweeping {
 public:
  using PlanningObserver = std::function<void(const Update&)>;

  PrioritizedSweeping(int num_states, int num_actions, PrioritizedSweepingOptions options = {});
  PrioritizedSweeping(const mdp::Environment& env, PrioritizedSweepingOptions options = {});
  PrioritizedSweeping(LegalActions legal, PrioritizedSweepingOptions options = {});

  // ε-greedy with respect to Q, ties broken at random.
  Action act(State s, Rng& rng) const {
    return epsilon_greedy_action(
        legal_(s), epsilon_, [&](Action a) { return q_(s, a); }, rng);
  }
  // Steps (d)–(g) for one real transition; returns the record of (e) (count 0, see above).
  Update update(const Transition& t);
  // One backup of step (g): the first pair of the queue, then its predecessors are queued.
  // Count 0 when the queue is empty.
  Update plan();

  // Receives every backup plan() makes (also those inside update()); empty: none.
  void set_planning_observer(PlanningObserver observer) { observer_ = std::move(observer); }

  // The pairs S̄,Ā the model predicts to lead to s, calling visit(S̄, Ā) for each.
  template <class Visit>
  void for_each_predecessor(State s, Visit&& visit) const {
    for (int p = predecessor_head_[static_cast<std::size_t>(s)]; p >= 0;
         p = predecessor_next_[static_cast<std::size_t>(p)]) {
      visit(p / legal_.num_actions(), p % legal_.num_actions());
    }
  }

  const ActionValues& q() const { return q_; }
  void set_q(State s, Action a, double value) { q_(s, a) = value; }
  const DeterministicModel& model() const { return model_; }
  const PairQueue& queue() const { return queue_; }
  long long real_steps() const { return real_steps_; }
  long long updates() const { return updates_; }  // Q backups so far (all from the queue)
  double epsilon() const { return epsilon_; }
  long long episodes_done() const { return episodes_done_; }
  const LegalActions& legal_actions() const { return legal_; }
  const PrioritizedSweepingOptions& options() const { return options_; }

 private:
  // The record of a backup of (s, a) from the model, computed without changing Q.
  Update measure(State s, Action a, const DeterministicModel::Prediction& m) const;
  void queue_if_above_threshold(State s, Action a, double priority);
  void record_model(const Transition& t);  // (d), keeping the predecessor lists in step

  PrioritizedSweepingOptions options_;
  LegalActions legal_;
  ActionValues q_;
  DeterministicModel model_;
  PairQueue queue_;
  // Predecessors as singly linked lists through the pairs: the model predicts one next state per
  // pair, so each pair is in exactly one list (that of its next state) and two flat arrays do.
  std::vector<int> predecessor_head_;  // S: the first pair leading to s, −1 if none
  std::vector<int> predecessor_next_;  // S × A: the next pair in the same list, −1 at the end
  PlanningObserver observer_;
  double epsilon_;
  long long episodes_done_ = 0;
  long long real_steps_ = 0;
  long long updates_ = 0;
};

}  // namespace rl::tabular
