// Backward induction over a finite horizon, and the one-pass solution of acyclic models.
#include "tabular/backward_induction.hpp"

#include <algorithm>
#include <limits>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "tabular/dp_checks.hpp"
#include "tabular/policy_improvement.hpp"

namespace rl::tabular {

BackwardInductionResult backward_induction(const FiniteMdp& mdp, int horizon, double gamma,
                                           double tie_tolerance) {
  detail::check_count("backward_induction", "horizon", horizon, 0, 1'000'000);
  detail::check_gamma("backward_induction", gamma);
  detail::check_tie_tolerance("backward_induction", tie_tolerance);
  BackwardInductionResult result;
  result.horizon = horizon;
  result.values.assign(static_cast<std::size_t>(horizon) + 1, Values::Zero(mdp.num_states()));
  result.optimal_actions.resize(static_cast<std::size_t>(horizon));
  result.policies.assign(static_cast<std::size_t>(horizon),
                         TabularPolicy(mdp.num_states(), mdp.num_actions()));
  for (int t = horizon - 1; t >= 0; --t) {
    // q_t(s,a) = r(s,a) + γ Σ_s' p(s'|s,a) v_{t+1}(s'),   v_t(s) = max_a q_t(s,a)
    const auto stage = static_cast<std::size_t>(t);
    const ActionValues q = action_values(mdp, result.values[stage + 1], gamma);
    Values& v = result.values[stage];
    for (State s = 0; s < mdp.num_states(); ++s) {
      if (!mdp.is_terminal(s)) v[s] = q.row(s).maxCoeff();
    }
    GreedyPolicy greedy = greedy_policy(mdp, q, tie_tolerance);
    result.optimal_actions[stage] = std::move(greedy.actions);
    result.policies[stage] = std::move(greedy.policy);
  }
  return result;
}

AcyclicSolution solve_acyclic(const FiniteMdp& mdp, double gamma, double tie_tolerance) {
  detail::check_gamma("solve_acyclic", gamma);
  detail::check_tie_tolerance("solve_acyclic", tie_tolerance);
  const int num_states = mdp.num_states();
  const auto index = [](State s) { return static_cast<std::size_t>(s); };

  // unsolved[s]: successors of s (over all actions, with repeats) that have no value yet;
  // predecessors in compressed rows, so a solved state can tell the states leading to it.
  std::vector<int> unsolved(index(num_states), 0);
  std::vector<int> pred_begin(index(num_states) + 1, 0);
  for (State s = 0; s < num_states; ++s) {
    for (int k = mdp.pair_begin(s); k < mdp.pair_end(s); ++k) {
      for (const mdp::Outcome& o : mdp.pair_outcomes(k)) {
        ++unsolved[index(s)];
        ++pred_begin[index(o.next) + 1];
      }
    }
  }
  for (std::size_t i = 1; i < pred_begin.size(); ++i) pred_begin[i] += pred_begin[i - 1];
  std::vector<State> preds(index(pred_begin.back()));
  std::vector<int> fill(pred_begin.begin(), pred_begin.end() - 1);
  for (State s = 0; s < num_states; ++s) {
    for (int k = mdp.pair_begin(s); k < mdp.pair_end(s); ++k) {
      for (const mdp::Outcome& o : mdp.pair_outcomes(k)) preds[index(fill[index(o.next)]++)] = s;
    }
  }

  AcyclicSolution solution;
  solution.values = Values::Zero(num_states);
  std::vector<State>& order = solution.order;
  for (State t : mdp.terminal_states()) order.push_back(t);
  for (std::size_t head = 0; head < order.size(); ++head) {
    const State s = order[head];
    if (!mdp.is_terminal(s)) {
      // Every successor is solved: v(s) = max_a Σ_s' p(s'|s,a) [ r + γ v(s') ]   (lecture eq. 1)
      double best = -std::numeric_limits<double>::infinity();
      for (int k = mdp.pair_begin(s); k < mdp.pair_end(s); ++k) {
        double q = mdp.pair_reward(k);
        for (const mdp::Outcome& o : mdp.pair_outcomes(k))
          q += gamma * o.prob * solution.values[o.next];
        best = std::max(best, q);
      }
      solution.values[s] = best;
    }
    for (int i = pred_begin[index(s)]; i < pred_begin[index(s) + 1]; ++i) {
      const State p = preds[index(i)];
      if (--unsolved[index(p)] == 0) order.push_back(p);
    }
  }
  if (static_cast<int>(order.size()) < num_states) {
    State on_cycle = 0;
    while (unsolved[index(on_cycle)] == 0) ++on_cycle;
    throw InvalidModel(fmt::format(
        "solve_acyclic: the model has a cycle: state {} ({}) lies on one or leads into one, so no "
        "order solves every state after its successors; use value iteration",
        on_cycle, mdp.state_name(on_cycle)));
  }
  solution.optimal_actions =
      greedy_policy(mdp, action_values(mdp, solution.values, gamma), tie_tolerance).actions;
  return solution;
}

}  // namespace rl::tabular
