#include "tabular/prioritized_sweeping.hpp"

#include <cmath>
#include <utility>

#include <fmt/core.h>

namespace rl::tabular {

// ---------------------------------------------------------------------------------------------
// PairQueue: a binary max-heap over pair indices with a position per pair.

PairQueue::PairQueue(int num_pairs) {
  require_at_least("PairQueue::num_pairs", num_pairs, 1);
  heap_.reserve(static_cast<std::size_t>(num_pairs));
  position_.assign(static_cast<std::size_t>(num_pairs), -1);
  priority_.assign(static_cast<std::size_t>(num_pairs), 0.0);
}

bool PairQueue::before(int i, int j) const {
  const int a = heap_[static_cast<std::size_t>(i)];
  const int b = heap_[static_cast<std::size_t>(j)];
  const double pa = priority_[static_cast<std::size_t>(a)];
  const double pb = priority_[static_cast<std::size_t>(b)];
  return pa > pb || (pa == pb && a < b);
}

void PairQueue::swap_entries(int i, int j) {
  std::swap(heap_[static_cast<std::size_t>(i)], heap_[static_cast<std::size_t>(j)]);
  position_[static_cast<std::size_t>(heap_[static_cast<std::size_t>(i)])] = i;
  position_[static_cast<std::size_t>(heap_[static_cast<std::size_t>(j)])] = j;
}

void PairQueue::sift_up(int i) {
  while (i > 0) {
    const int parent = (i - 1) / 2;
    if (!before(i, parent)) return;
    swap_entries(i, parent);
    i = parent;
  }
}

void PairQueue::sift_down(int i) {
  const int n = size();
  for (;;) {
    const int left = 2 * i + 1;
    const int right = left + 1;
    int first = i;
    if (left < n && before(left, first)) first = left;
    if (right < n && before(right, first)) first = right;
    if (first == i) return;
    swap_entries(i, first);
    i = first;
  }
}

void PairQueue::push(int pair, double priority) {
  if (pair < 0 || static_cast<std::size_t>(pair) >= position_.size()) {
    throw InvalidOption(
        fmt::format("PairQueue::push: pair {} is outside [0, {})", pair, position_.size()));
  }
  const std::size_t p = static_cast<std::size_t>(pair);
  if (position_[p] >= 0) {  // already queued: keep the higher priority
    if (priority <= priority_[p]) return;
    priority_[p] = priority;
    sift_up(position_[p]);
    return;
  }
  priority_[p] = priority;
  position_[p] = size();
  heap_.push_back(pair);  // capacity is every pair: no allocation
  sift_up(position_[p]);
}

int PairQueue::pop() {
  const int first = heap_.front();
  swap_entries(0, size() - 1);
  heap_.pop_back();
  position_[static_cast<std::size_t>(first)] = -1;
  if (!heap_.empty()) sift_down(0);
  return first;
}

void PairQueue::clear() {
  for (const int pair : heap_) position_[static_cast<std::size_t>(pair)] = -1;
  heap_.clear();
}

// ---------------------------------------------------------------------------------------------
// PrioritizedSweeping

namespace {
const PrioritizedSweepingOptions& checked(const PrioritizedSweepingOptions& o) {
  validate_dyna_options("PrioritizedSweepingOptions", o.alpha, o.gamma, o.epsilon, o.planning_steps,
                        o.initial_q);
  if (o.planning_steps < 1) {
    throw InvalidOption(fmt::format(
        "PrioritizedSweepingOptions.planning_steps = {}: prioritized sweeping changes Q only in "
        "planning, so at least 1 is needed; allowed: >= 1",
        o.planning_steps));
  }
  require_range("PrioritizedSweepingOptions.theta", o.theta, 0.0, 1e300);
  return o;
}
}  // namespace

PrioritizedSweeping::PrioritizedSweeping(int num_states, int num_actions,
                                         PrioritizedSweepingOptions options)
    : PrioritizedSweeping(LegalActions(num_states, num_actions), std::move(options)) {}

PrioritizedSweeping::PrioritizedSweeping(const mdp::Environment& env,
                                         PrioritizedSweepingOptions options)
    : PrioritizedSweeping(LegalActions(env), std::move(options)) {}

PrioritizedSweeping::PrioritizedSweeping(LegalActions legal, PrioritizedSweepingOptions options)
    : options_(checked(options)),
      legal_(std::move(legal)),
      q_(ActionValues::Constant(legal_.num_states(), legal_.num_actions(), options_.initial_q)),
      model_(legal_.num_states(), legal_.num_actions()),
      queue_(legal_.num_states() * legal_.num_actions()),
      predecessor_head_(static_cast<std::size_t>(legal_.num_states()), -1),
      predecessor_next_(static_cast<std::size_t>(legal_.num_states()) *
                            static_cast<std::size_t>(legal_.num_actions()),
                        -1),
      epsilon_(options_.epsilon(0)) {}

Update PrioritizedSweeping::measure(State s, Action a,
                                    const DeterministicModel::Prediction& m) const {
  Update u;
  u.state = s;
  u.action = a;
  u.old_value = q_(s, a);
  u.reward = m.reward;
  if (m.terminal) {
    u.kind = Target::Terminal;
  } else {
    u.kind = Target::Max;
    u.next = m.next;
    u.discount = options_.gamma;
    u.bootstrap = max_value(legal_(m.next), [&](Action b) { return q_(m.next, b); });
  }
  u.target = u.reward + u.discount * u.bootstrap;  // R + γ max_a Q(S′,a)
  u.td_error = u.target - u.old_value;             // the priority is |δ|
  u.new_value = u.old_value;                       // nothing changed (count 0)
  return u;
}

void PrioritizedSweeping::queue_if_above_threshold(State s, Action a, double priority) {
  if (priority > options_.theta) queue_.push(static_cast<int>(model_.index(s, a)), priority);
}

void PrioritizedSweeping::record_model(const Transition& t) {
  const int pair = static_cast<int>(model_.index(t.state, t.action));
  const State old_next =
      model_.tried(t.state, t.action) ? model_.predict(t.state, t.action).next : -1;
  model_.record(t);
  if (old_next == t.next) return;  // already in the right predecessor list
  if (old_next >= 0) {             // the world changed: unlink the pair from old_next's list
    int* link = &predecessor_head_[static_cast<std::size_t>(old_next)];
    while (*link != pair) link = &predecessor_next_[static_cast<std::size_t>(*link)];
    *link = predecessor_next_[static_cast<std::size_t>(pair)];
  }
  predecessor_next_[static_cast<std::size_t>(pair)] =
      predecessor_head_[static_cast<std::size_t>(t.next)];
  predecessor_head_[static_cast<std::size_t>(t.next)] = pair;
}

Update PrioritizedSweeping::update(const Transition& t) {
  ++real_steps_;
  record_model(t);  // (d)
  const Update real = measure(t.state, t.action, model_.predict(t.state, t.action));
  queue_if_above_threshold(t.state, t.action, std::abs(real.td_error));         // (e), (f)
  for (int i = 0; i < options_.planning_steps && !queue_.empty(); ++i) plan();  // (g)
  if (t.terminated || t.truncated) epsilon_ = options_.epsilon(++episodes_done_);
  return real;
}

Update PrioritizedSweeping::plan() {
  if (queue_.empty()) return {};
  const int pair = queue_.pop();  // S,A ← first(PQueue)
  const State s = pair / legal_.num_actions();
  const Action a = pair % legal_.num_actions();
  const DeterministicModel::Prediction m = model_.predict(s, a);  // R, S′ ← Model(S,A)
  const Update u =
      dyna_q_backup(q_, legal_, s, a, m.reward, m.next, m.terminal, options_.alpha, options_.gamma);
  ++updates_;
  // Q(S,·) changed, so the pairs leading to S may now be wrong: queue those that are.
  for_each_predecessor(s, [&](State sp, Action ap) {
    const Update pred = measure(sp, ap, model_.predict(sp, ap));
    queue_if_above_threshold(sp, ap, std::abs(pred.td_error));
  });
  if (observer_) observer_(u);
  return u;
}

}  // namespace rl::tabular
