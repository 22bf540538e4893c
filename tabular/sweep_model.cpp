// Packing a FiniteMdp (or the chain of a policy) into flat arrays for sweeps; sweep orders.
#include "tabular/sweep_model.hpp"

#include <algorithm>
#include <cstddef>
#include <span>

namespace rl::tabular {

SweepModel::SweepModel(const FiniteMdp& mdp) {
  const int num_states = mdp.num_states();
  const auto num_pairs = static_cast<std::size_t>(mdp.num_pairs());
  deterministic = true;
  for (int k = 0; k < mdp.num_pairs() && deterministic; ++k) {
    const std::span<const mdp::Outcome> outcomes = mdp.pair_outcomes(k);
    deterministic = outcomes.size() == 1 && outcomes.front().prob == 1.0;
  }
  state_pair_begin.reserve(static_cast<std::size_t>(num_states) + 1);
  pair_action.reserve(num_pairs);
  pair_reward.reserve(num_pairs);
  outcome_next.reserve(deterministic ? num_pairs : static_cast<std::size_t>(mdp.num_outcomes()));
  if (!deterministic) {
    pair_outcome_begin.reserve(num_pairs + 1);
    outcome_prob.reserve(static_cast<std::size_t>(mdp.num_outcomes()));
    pair_outcome_begin.push_back(0);
  }
  for (State s = 0; s < num_states; ++s) {
    state_pair_begin.push_back(mdp.pair_begin(s));
    for (int k = mdp.pair_begin(s); k < mdp.pair_end(s); ++k) {
      pair_action.push_back(mdp.pair_action(k));
      pair_reward.push_back(mdp.pair_reward(k));
      for (const mdp::Outcome& o : mdp.pair_outcomes(k)) {
        if (deterministic) {
          outcome_next.push_back(o.next);           // a terminal s' is kept: v(s') stays 0
        } else if (!o.terminal && o.prob != 0.0) {  // terminal s' adds nothing to Σ p v(s')
          outcome_prob.push_back(o.prob);
          outcome_next.push_back(o.next);
        }
      }
      if (!deterministic) pair_outcome_begin.push_back(static_cast<int>(outcome_prob.size()));
    }
  }
  state_pair_begin.push_back(mdp.num_pairs());
}

PolicyChain::PolicyChain(const FiniteMdp& mdp, const TabularPolicy& policy) {
  policy.validate(mdp);
  const int num_states = mdp.num_states();
  state_begin.reserve(static_cast<std::size_t>(num_states) + 1);
  reward.assign(static_cast<std::size_t>(num_states), 0.0);
  prob.reserve(static_cast<std::size_t>(mdp.num_outcomes()));
  next.reserve(static_cast<std::size_t>(mdp.num_outcomes()));
  for (State s = 0; s < num_states; ++s) {
    state_begin.push_back(static_cast<int>(prob.size()));
    for (int k = mdp.pair_begin(s); k < mdp.pair_end(s); ++k) {
      const double pi = policy.prob(s, mdp.pair_action(k));
      if (pi == 0.0) continue;
      ++num_backups;
      reward[static_cast<std::size_t>(s)] += pi * mdp.pair_reward(k);
      for (const mdp::Outcome& o : mdp.pair_outcomes(k)) {
        if (o.terminal || o.prob == 0.0) continue;
        prob.push_back(pi * o.prob);
        next.push_back(o.next);
      }
    }
  }
  state_begin.push_back(static_cast<int>(prob.size()));
}

OrderedChain::OrderedChain(const PolicyChain& chain, const std::vector<State>& order)
    : state(order) {
  const auto n = order.size();
  std::vector<int> position(n);
  for (std::size_t i = 0; i < n; ++i) {
    position[static_cast<std::size_t>(order[i])] = static_cast<int>(i);
  }
  row_begin.reserve(n + 1);
  reward.reserve(n);
  prob.reserve(chain.prob.size());
  next.reserve(chain.next.size());
  for (const State s : order) {
    row_begin.push_back(static_cast<int>(prob.size()));
    reward.push_back(chain.reward[static_cast<std::size_t>(s)]);
    for (int j = chain.state_begin[static_cast<std::size_t>(s)];
         j < chain.state_begin[static_cast<std::size_t>(s) + 1]; ++j) {
      prob.push_back(chain.prob[static_cast<std::size_t>(j)]);
      next.push_back(position[static_cast<std::size_t>(chain.next[static_cast<std::size_t>(j)])]);
    }
  }
  row_begin.push_back(static_cast<int>(prob.size()));
}

std::vector<State> sweep_order(const FiniteMdp& mdp, StateOrder order) {
  const int num_states = mdp.num_states();
  std::vector<State> states;
  states.reserve(static_cast<std::size_t>(num_states));
  if (order == StateOrder::Index) {
    for (State s = 0; s < num_states; ++s) states.push_back(s);
    return states;
  }

  // Predecessor lists (compressed rows): s is a predecessor of s' when some action of s reaches
  // s' with positive probability.
  std::vector<int> pred_begin(static_cast<std::size_t>(num_states) + 1, 0);
  for (int k = 0; k < mdp.num_pairs(); ++k) {
    for (const mdp::Outcome& o : mdp.pair_outcomes(k)) {
      if (o.prob > 0.0) ++pred_begin[static_cast<std::size_t>(o.next) + 1];
    }
  }
  for (State s = 0; s < num_states; ++s) {
    pred_begin[static_cast<std::size_t>(s) + 1] += pred_begin[static_cast<std::size_t>(s)];
  }
  std::vector<State> preds(static_cast<std::size_t>(pred_begin.back()));
  std::vector<int> fill(pred_begin.begin(), pred_begin.end() - 1);
  for (State s = 0; s < num_states; ++s) {
    for (int k = mdp.pair_begin(s); k < mdp.pair_end(s); ++k) {
      for (const mdp::Outcome& o : mdp.pair_outcomes(k)) {
        if (o.prob > 0.0)
          preds[static_cast<std::size_t>(fill[static_cast<std::size_t>(o.next)]++)] = s;
      }
    }
  }

  // Breadth-first search backwards from all terminal states at once.
  std::vector<char> seen(static_cast<std::size_t>(num_states), 0);
  for (State t : mdp.terminal_states()) {
    seen[static_cast<std::size_t>(t)] = 1;
    states.push_back(t);
  }
  for (std::size_t head = 0; head < states.size(); ++head) {
    const State s = states[head];
    for (int i = pred_begin[static_cast<std::size_t>(s)];
         i < pred_begin[static_cast<std::size_t>(s) + 1]; ++i) {
      const State p = preds[static_cast<std::size_t>(i)];
      if (!seen[static_cast<std::size_t>(p)]) {
        seen[static_cast<std::size_t>(p)] = 1;
        states.push_back(p);
      }
    }
  }
  for (State s = 0; s < num_states; ++s) {
    if (!seen[static_cast<std::size_t>(s)]) states.push_back(s);
  }
  return states;
}

std::vector<int> split_rows(const std::vector<int>& row_begin, int parts) {
  const int rows = static_cast<int>(row_begin.size()) - 1;
  std::vector<int> bounds(static_cast<std::size_t>(parts) + 1, rows);
  bounds[0] = 0;
  // Work of row r: its entries plus one (so that rows without entries still count a little).
  const double total = static_cast<double>(row_begin.back() - row_begin.front() + rows);
  int r = 0;
  for (int part = 1; part < parts; ++part) {
    const double target = total * part / parts;
    while (r < rows && static_cast<double>(row_begin[static_cast<std::size_t>(r)] -
                                           row_begin.front() + r) < target) {
      ++r;
    }
    bounds[static_cast<std::size_t>(part)] = r;
  }
  return bounds;
}

}  // namespace rl::tabular
