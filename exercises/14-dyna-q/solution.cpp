// Exercise 14, solved the way the toolkit does it: rl::tabular::DynaQ::plan
// (tabular/dyna_q.cpp), with the backup rl::tabular::dyna_q_backup.
#include "exercises/14-dyna-q/dyna_q.hpp"

namespace rl::exercises {

void dyna_q_planning(tabular::ActionValues& q, const tabular::DeterministicModel& model,
                     const tabular::LegalActions& legal, int n, double alpha, double gamma,
                     Rng& rng) {
  for (int i = 0; i < n; ++i) {
    const State s = model.random_observed_state(rng);
    const Action a = model.random_tried_action(s, rng);
    const tabular::DeterministicModel::Prediction m = model.predict(s, a);  // R, S′ ← Model(S,A)
    tabular::dyna_q_backup(q, legal, s, a, m.reward, m.next, m.terminal, alpha, gamma);
  }
}

}  // namespace rl::exercises
