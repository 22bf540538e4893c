// Eligibility traces e(s,a) for tabular control with λ (Sutton & Barto §12.7, §12.10).
//
//   accumulating:  e(S,A) ← e(S,A) + 1        replacing:  e(S,A) ← 1          (§12.1, §12.7)
//   every step:    e ← γλ e                    (Watkins' Q(λ): e ← 0 after an exploratory action)
//   every pair:    Q(s,a) ← Q(s,a) + α δ e(s,a)
//
// The book sweeps "for all s, a". Here the traces also keep the list of pairs visited since they
// were last cleared (only those can be nonzero), and decay/apply loop over that list: the same
// numbers, in time proportional to the pairs visited in the episode instead of S × A.
#pragma once

#include <cstdint>
#include <vector>

#include "tabular/td_common.hpp"

namespace rl::tabular {

enum class TraceKind : std::uint8_t { Accumulating, Replacing };

// Throws rl::InvalidOption saying that the values of `learner` diverged at update u (a TD error
// that is no longer finite): with accumulating traces a pair visited again and again gets a trace
// above 1/α, and each update then overshoots. A smaller α or replacing traces fix it.
[[noreturn]] void throw_diverged(const char* learner, const Update& u);

class EligibilityTraces {
 public:
  EligibilityTraces(int num_states, int num_actions);

  double operator()(State s, Action a) const { return e_(s, a); }
  const ActionValues& values() const { return e_; }
  int active_pairs() const { return static_cast<int>(active_.size()); }

  // e ← factor · e
  void decay(double factor) {
    double* e = e_.data();
    for (const Eigen::Index i : active_) e[i] *= factor;
  }
  // e ← 0
  void clear() {
    double* e = e_.data();
    for (const Eigen::Index i : active_) {
      e[i] = 0.0;
      listed_[static_cast<std::size_t>(i)] = 0;
    }
    active_.clear();
  }
  // The visit of (s, a): e(s,a) + 1 (accumulating) or 1 (replacing).
  void visit(State s, Action a, TraceKind kind) {
    const Eigen::Index i = index(s, a);
    if (listed_[static_cast<std::size_t>(i)] == 0) {
      listed_[static_cast<std::size_t>(i)] = 1;
      active_.push_back(i);
    }
    double& e = e_.data()[i];
    e = kind == TraceKind::Accumulating ? e + 1.0 : 1.0;
  }
  // Q(s,a) ← Q(s,a) + step · e(s,a) for every pair (step = α δ).
  void apply(ActionValues& q, double step) const {
    double* values = q.data();
    const double* e = e_.data();
    for (const Eigen::Index i : active_) values[i] += step * e[i];
  }

 private:
  Eigen::Index index(State s, Action a) const { return s + e_.rows() * a; }  // column-major

  ActionValues e_;
  std::vector<Eigen::Index> active_;  // pairs visited since the last clear(), reserved S × A
  std::vector<std::uint8_t> listed_;  // 1 when the pair is in active_
};

}  // namespace rl::tabular
