// Policy evaluation: exact (sparse LU) and iterative (synchronous or in-place sweeps).
#include "tabular/policy_evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include <fmt/format.h>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>

#include "core/errors.hpp"
#include "tabular/dp_checks.hpp"
#include "tabular/parallel_sweep.hpp"
#include "tabular/sweep_model.hpp"

namespace rl::tabular {

namespace {

// One synchronous sweep over the states [begin, end):
//   v_{k+1}(s) = r^π(s) + γ Σ_s' P^π(s,s') v_k(s')          (S&B eq. 4.5)
// Reads v_k from `v`, writes v_{k+1} to `out`; returns max |v_{k+1}(s) − v_k(s)|.
double sweep_synchronous(const PolicyChain& chain, double gamma, const double* v, double* out,
                         int begin, int end) {
  const int* row = chain.state_begin.data();
  const double* reward = chain.reward.data();
  const double* prob = chain.prob.data();
  const State* next = chain.next.data();
  double delta = 0.0;
  for (State s = begin; s < end; ++s) {
    double expected = 0.0;  // Σ_s' P^π(s,s') v_k(s')
    for (int j = row[s]; j < row[s + 1]; ++j) expected += prob[j] * v[next[j]];
    const double value = reward[s] + gamma * expected;
    delta = std::max(delta, std::abs(value - v[s]));
    out[s] = value;
  }
  return delta;
}

}  // namespace

// One in-place sweep in the given order: each new value is used at once by later backups.
//   v(s) ← r^π(s) + γ Σ_s' P^π(s,s') v(s')                    (S&B eq. 4.5, in place)
double sweep_in_place(const PolicyChain& chain, double gamma, Values& v,
                      const std::vector<State>& order) {
  const int* row = chain.state_begin.data();
  const double* reward = chain.reward.data();
  const double* prob = chain.prob.data();
  const State* next = chain.next.data();
  double delta = 0.0;
  for (const State s : order) {
    double expected = 0.0;
    for (int j = row[s]; j < row[s + 1]; ++j) expected += prob[j] * v[next[j]];
    const double value = reward[s] + gamma * expected;
    delta = std::max(delta, std::abs(value - v[s]));
    v[s] = value;
  }
  return delta;
}

// The same update, position by position: w[i] is the value of chain.state[i].
double sweep_in_place(const OrderedChain& chain, double gamma, double* w) {
  const int* row = chain.row_begin.data();
  const double* reward = chain.reward.data();
  const double* prob = chain.prob.data();
  const int* next = chain.next.data();
  double delta = 0.0;
  for (int i = 0; i < chain.size(); ++i) {
    double expected = 0.0;  // Σ_s' P^π(s,s') v(s')
    for (int j = row[i]; j < row[i + 1]; ++j) expected += prob[j] * w[next[j]];
    const double value = reward[i] + gamma * expected;
    delta = std::max(delta, std::abs(value - w[i]));
    w[i] = value;
  }
  return delta;
}

void validate(const EvaluationOptions& options) {
  detail::check_gamma("EvaluationOptions", options.gamma);
  detail::check_theta("EvaluationOptions", options.theta);
  detail::check_count("EvaluationOptions", "max_sweeps", options.max_sweeps, 1, 1'000'000'000);
  detail::check_count("EvaluationOptions", "threads", options.threads, 1, 256);
  if (options.threads > 1 && options.mode == SweepMode::InPlace) {
    throw InvalidOption(fmt::format(
        "EvaluationOptions.threads = {} needs mode = Synchronous: an in-place sweep is sequential",
        options.threads));
  }
}

std::vector<State> states_never_terminating(const FiniteMdp& mdp, const TabularPolicy& policy) {
  policy.validate(mdp);
  const int num_states = mdp.num_states();
  // Edges s → s' that π follows with positive probability, stored backwards (predecessors of s').
  std::vector<int> pred_begin(static_cast<std::size_t>(num_states) + 1, 0);
  auto for_each_edge = [&](auto&& visit) {
    for (State s = 0; s < num_states; ++s) {
      for (int k = mdp.pair_begin(s); k < mdp.pair_end(s); ++k) {
        if (policy.prob(s, mdp.pair_action(k)) == 0.0) continue;
        for (const mdp::Outcome& o : mdp.pair_outcomes(k)) {
          if (o.prob > 0.0) visit(s, o.next);
        }
      }
    }
  };
  for_each_edge([&](State, State next) { ++pred_begin[static_cast<std::size_t>(next) + 1]; });
  for (std::size_t i = 1; i < pred_begin.size(); ++i) pred_begin[i] += pred_begin[i - 1];
  std::vector<State> preds(static_cast<std::size_t>(pred_begin.back()));
  std::vector<int> fill(pred_begin.begin(), pred_begin.end() - 1);
  for_each_edge([&](State s, State next) {
    preds[static_cast<std::size_t>(fill[static_cast<std::size_t>(next)]++)] = s;
  });

  // Breadth-first search backwards from the terminal states: can_end[s] when π may end from s.
  std::vector<char> can_end(static_cast<std::size_t>(num_states), 0);
  std::vector<State> queue(mdp.terminal_states().begin(), mdp.terminal_states().end());
  for (State t : queue) can_end[static_cast<std::size_t>(t)] = 1;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const auto s = static_cast<std::size_t>(queue[head]);
    for (int i = pred_begin[s]; i < pred_begin[s + 1]; ++i) {
      const State p = preds[static_cast<std::size_t>(i)];
      if (!can_end[static_cast<std::size_t>(p)]) {
        can_end[static_cast<std::size_t>(p)] = 1;
        queue.push_back(p);
      }
    }
  }
  std::vector<State> stuck;
  for (State s = 0; s < num_states; ++s) {
    if (!can_end[static_cast<std::size_t>(s)]) stuck.push_back(s);
  }
  return stuck;
}

Values evaluate_policy_exact(const FiniteMdp& mdp, const TabularPolicy& policy, double gamma) {
  detail::check_gamma("evaluate_policy_exact", gamma);
  policy.validate(mdp);
  // With γ = 1 the system is singular exactly when some state never terminates under π.
  if (gamma == 1.0) {
    const std::vector<State> stuck = states_never_terminating(mdp, policy);
    if (!stuck.empty()) {
      const State s = stuck.front();
      throw InvalidModel(fmt::format(
          "exact policy evaluation: the policy never terminates from state {} ({}) with γ = 1 "
          "({} such states), so I − γP^π is singular and v_π is undefined; use γ < 1 or a policy "
          "that reaches a terminal state",
          s, mdp.state_name(s), stuck.size()));
    }
  }

  // A = I − γ P^π   (column-major for SparseLU),   b = r^π.
  using ColMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor>;
  const int n = mdp.num_states();
  ColMatrix identity(n, n);
  identity.setIdentity();
  const ColMatrix a = identity - gamma * ColMatrix(mdp::transition_matrix(mdp, policy));
  const Eigen::VectorXd b = mdp::expected_rewards(mdp, policy);

  Eigen::SparseLU<ColMatrix, Eigen::COLAMDOrdering<int>> lu;
  lu.analyzePattern(a);
  lu.factorize(a);
  if (lu.info() != Eigen::Success) {
    throw InvalidModel(fmt::format("exact policy evaluation: I − γP^π is singular (γ = {}): {}",
                                   gamma, lu.lastErrorMessage()));
  }
  Values v = lu.solve(b);
  if (lu.info() != Eigen::Success || !v.allFinite()) {
    throw InvalidModel(fmt::format(
        "exact policy evaluation: the solve of (I − γP^π) v = r^π failed (γ = {})", gamma));
  }
  for (State t : mdp.terminal_states()) v[t] = 0.0;
  return v;
}

EvaluationResult evaluate_policy(const FiniteMdp& mdp, const TabularPolicy& policy,
                                 const EvaluationOptions& options, const SweepObserver& observer) {
  return evaluate_policy(mdp, policy, options, Values::Zero(mdp.num_states()), observer);
}

IterativePolicyEvaluation::IterativePolicyEvaluation(const FiniteMdp& mdp,
                                                     const TabularPolicy& policy,
                                                     const EvaluationOptions& options)
    : IterativePolicyEvaluation(mdp, policy, options, Values::Zero(mdp.num_states())) {}

IterativePolicyEvaluation::IterativePolicyEvaluation(const FiniteMdp& mdp,
                                                     const TabularPolicy& policy,
                                                     const EvaluationOptions& options,
                                                     Values initial)
    : IterativePolicyEvaluation(mdp, policy, options, std::move(initial),
                                options.mode == SweepMode::InPlace ? sweep_order(mdp, options.order)
                                                                   : std::vector<State>{}) {}

IterativePolicyEvaluation::IterativePolicyEvaluation(const FiniteMdp& mdp,
                                                     const TabularPolicy& policy,
                                                     const EvaluationOptions& options,
                                                     Values initial, std::vector<State> order)
    : options_(options), chain_(mdp, policy), v_(std::move(initial)), order_(std::move(order)) {
  validate(options);
  if (v_.size() != mdp.num_states()) {
    throw InvalidModel(fmt::format("evaluate_policy: initial values have {} entries, expected {}",
                                   v_.size(), mdp.num_states()));
  }
  for (State t : mdp.terminal_states()) v_[t] = 0.0;
  if (options.mode == SweepMode::Synchronous) {
    next_ = v_;
    parallel_ = std::make_unique<ParallelSweep>(chain_.state_begin, options.threads);
  } else if (order_.size() != static_cast<std::size_t>(mdp.num_states())) {
    throw InvalidModel(fmt::format("evaluate_policy: the sweep order has {} states, expected {}",
                                   order_.size(), mdp.num_states()));
  } else {
    ordered_ = OrderedChain(chain_, order_);
    w_.resize(order_.size());
  }
}

IterativePolicyEvaluation::~IterativePolicyEvaluation() = default;

void IterativePolicyEvaluation::sync_values() const {
  if (!values_stale_) return;
  for (std::size_t i = 0; i < w_.size(); ++i) v_[ordered_.state[i]] = w_[i];
  values_stale_ = false;
}

double IterativePolicyEvaluation::sweep() {
  const double gamma = options_.gamma;
  double delta = 0.0;
  if (options_.mode == SweepMode::InPlace) {
    // One in-place sweep (eq. 4.5) on the values in sweep order (see OrderedChain).
    if (values_changed_) {
      for (std::size_t i = 0; i < w_.size(); ++i) w_[i] = v_[ordered_.state[i]];
      values_changed_ = false;
    }
    delta = sweep_in_place(ordered_, gamma, w_.data());
    values_stale_ = true;
  } else {
    // v_{k+1} from v_k, split by state ranges over options.threads threads (one range on one).
    const double* v = v_.data();
    double* out = next_.data();
    delta = parallel_->run(
        [&](int begin, int end) { return sweep_synchronous(chain_, gamma, v, out, begin, end); });
    v_.swap(next_);
  }
  ++sweeps_;
  return delta;
}

EvaluationResult evaluate_policy(const FiniteMdp& mdp, const TabularPolicy& policy,
                                 const EvaluationOptions& options, Values initial,
                                 const SweepObserver& observer) {
  IterativePolicyEvaluation evaluation(mdp, policy, options, std::move(initial));
  EvaluationResult result;
  result.backups_per_sweep = evaluation.backups_per_sweep();
  result.residuals.reserve(static_cast<std::size_t>(std::min(options.max_sweeps, 4096)));
  while (result.sweeps < options.max_sweeps) {
    const double delta = evaluation.sweep();
    ++result.sweeps;
    result.delta = delta;
    result.residuals.push_back(delta);
    if (observer)
      observer(SweepInfo{
          .iteration = 0, .sweep = result.sweeps, .delta = delta, .values = evaluation.values()});
    if (!std::isfinite(delta)) break;  // diverged: report non-convergence at once
    if (delta < options.theta) {
      result.converged = true;
      break;
    }
  }
  result.values = std::move(evaluation.values());
  return result;
}

Values bellman_expectation_backup(const FiniteMdp& mdp, const TabularPolicy& policy,
                                  const Values& v, double gamma) {
  detail::check_gamma("bellman_expectation_backup", gamma);
  if (v.size() != mdp.num_states()) {
    throw InvalidModel(fmt::format("bellman_expectation_backup: v has {} entries, expected {}",
                                   v.size(), mdp.num_states()));
  }
  const PolicyChain chain(mdp, policy);
  Values out = Values::Zero(mdp.num_states());
  sweep_synchronous(chain, gamma, v.data(), out.data(), 0, mdp.num_states());
  return out;
}

}  // namespace rl::tabular
