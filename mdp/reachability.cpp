#include "mdp/reachability.hpp"

#include <cstddef>

namespace rl::mdp {

std::vector<int> steps_to_terminal(const FiniteMdp& mdp) {
  const int n = mdp.num_states();
  // Predecessor lists: p is a predecessor of s when some action of p reaches s.
  std::vector<std::vector<State>> predecessors(static_cast<std::size_t>(n));
  for (State s = 0; s < n; ++s) {
    for (const Action a : mdp.legal_actions(s)) {
      for (const Outcome& o : mdp.outcomes(s, a)) {
        if (o.prob > 0.0) predecessors[static_cast<std::size_t>(o.next)].push_back(s);
      }
    }
  }
  std::vector<int> dist(static_cast<std::size_t>(n), -1);
  std::vector<State> frontier;  // states at distance d, then d + 1, ...
  for (State s = 0; s < n; ++s) {
    if (mdp.is_terminal(s)) {
      dist[static_cast<std::size_t>(s)] = 0;
      frontier.push_back(s);
    }
  }
  for (std::size_t head = 0; head < frontier.size(); ++head) {  // a queue in one vector
    const State s = frontier[head];
    for (const State p : predecessors[static_cast<std::size_t>(s)]) {
      if (dist[static_cast<std::size_t>(p)] >= 0) continue;
      dist[static_cast<std::size_t>(p)] = dist[static_cast<std::size_t>(s)] + 1;
      frontier.push_back(p);
    }
  }
  return dist;
}

}  // namespace rl::mdp
