// The expected update of one pair and the optimality backup of one state, on a FiniteMdp and on
// the packed SweepModel.
#include "tabular/dp_backup.hpp"

#include <algorithm>
#include <limits>

#include <fmt/format.h>

#include "core/errors.hpp"

namespace rl::tabular {

namespace {

void check_state(const char* function, const FiniteMdp& mdp, const Values& v, State s) {
  if (v.size() != mdp.num_states()) {
    throw InvalidModel(fmt::format("{}: v has {} entries, expected {} (one per state)", function,
                                   v.size(), mdp.num_states()));
  }
  if (s < 0 || s >= mdp.num_states()) {
    throw InvalidModel(
        fmt::format("{}: state {} is out of range [0, {})", function, s, mdp.num_states()));
  }
}

// q(s,a) of pair k = (s,a) of the FiniteMdp.
double pair_value(const FiniteMdp& mdp, const Values& v, double gamma, int k) {
  double expected = 0.0;  // Σ_s' p(s'|s,a) v(s'), with v(terminal) = 0
  for (const mdp::Outcome& o : mdp.pair_outcomes(k)) {
    if (!o.terminal && o.prob != 0.0) expected += o.prob * v[o.next];
  }
  return mdp.pair_reward(k) + gamma * expected;
}

}  // namespace

double expected_update(const FiniteMdp& mdp, const Values& v, double gamma, State s, Action a) {
  check_state("expected_update", mdp, v, s);
  const int k = mdp.pair_index(s, a);
  if (k < 0) {
    throw InvalidModel(fmt::format("expected_update: action {} is not legal in state {}", a, s));
  }
  // q(s,a) = r(s,a) + γ Σ_s' p(s'|s,a) v(s')                      (S&B eq. 4.6)
  return pair_value(mdp, v, gamma, k);
}

double bellman_optimality_backup(const FiniteMdp& mdp, const Values& v, double gamma, State s) {
  check_state("bellman_optimality_backup", mdp, v, s);
  if (mdp.pair_begin(s) == mdp.pair_end(s)) return 0.0;  // terminal
  // v'(s) = max_a [ r(s,a) + γ Σ_s' p(s'|s,a) v(s') ]              (S&B eq. 4.10)
  double best = -std::numeric_limits<double>::infinity();
  for (int k = mdp.pair_begin(s); k < mdp.pair_end(s); ++k) {
    best = std::max(best, pair_value(mdp, v, gamma, k));
  }
  return best;
}

double expected_update(const SweepModel& m, const double* v, double gamma, int pair) {
  const auto k = static_cast<std::size_t>(pair);
  if (m.deterministic) {  // one successor, p = 1
    return m.pair_reward[k] + gamma * v[m.outcome_next[k]];
  }
  double expected = 0.0;  // Σ_s' p(s'|s,a) v(s')
  for (int j = m.pair_outcome_begin[k]; j < m.pair_outcome_begin[k + 1]; ++j) {
    const auto i = static_cast<std::size_t>(j);
    expected += m.outcome_prob[i] * v[m.outcome_next[i]];
  }
  return m.pair_reward[k] + gamma * expected;  // eq. 4.6
}

}  // namespace rl::tabular
