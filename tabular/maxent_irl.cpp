// Maximum-entropy IRL: the backward pass (log partition functions), the forward pass (state
// visitation frequencies) and gradient ascent on θ, as in Ziebart et al. 2008, Algorithm 1.
#include "tabular/maxent_irl.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include <fmt/format.h>

#include "core/errors.hpp"

namespace rl::tabular {

namespace {

constexpr double kMinusInfinity = -std::numeric_limits<double>::infinity();

void size_policy(SoftPolicy& policy, const mdp::FiniteMdp& mdp, int horizon) {
  policy.horizon = horizon;
  policy.num_pairs = mdp.num_pairs();
  policy.log_probs.assign(
      static_cast<std::size_t>(horizon - 1) * static_cast<std::size_t>(mdp.num_pairs()), 0.0);
  policy.log_partition = Eigen::VectorXd::Zero(mdp.num_states());
}

// The backward pass into preallocated buffers: `policy` sized by size_policy, v and next_v with S
// entries, q with one entry per pair.
void backward_pass(const mdp::FiniteMdp& mdp, const Eigen::VectorXd& reward, SoftPolicy& policy,
                   Eigen::VectorXd& v, Eigen::VectorXd& next_v, Eigen::VectorXd& q) {
  const int horizon = policy.horizon;
  const int pairs = mdp.num_pairs();
  next_v = reward;  // V_{T−1}(s) = r(s): the last state of a path takes no action
  for (int t = horizon - 2; t >= 0; --t) {
    double* log_pi = policy.log_probs.data() + static_cast<std::size_t>(t) * pairs;
    for (State s = 0; s < mdp.num_states(); ++s) {
      if (mdp.is_terminal(s)) {
        v[s] = reward[s];  // a path ends here
        continue;
      }
      // Q_t(s,a) = log Σ_s' p(s'|s,a) exp V_{t+1}(s'), shifted by the largest V_{t+1}(s').
      double z_max = kMinusInfinity;
      for (int k = mdp.pair_begin(s); k < mdp.pair_end(s); ++k) {
        double m = kMinusInfinity;
        for (const mdp::Outcome& o : mdp.pair_outcomes(k)) {
          if (o.prob > 0.0) m = std::max(m, next_v[o.next]);
        }
        double sum = 0.0;
        for (const mdp::Outcome& o : mdp.pair_outcomes(k))
          sum += o.prob * std::exp(next_v[o.next] - m);
        q[k] = m + std::log(sum);
        z_max = std::max(z_max, q[k]);
      }
      // V_t(s) = r(s) + log Σ_a exp Q_t(s,a);  log π_t(a|s) = Q_t(s,a) − log Σ_a exp Q_t(s,a).
      double z_sum = 0.0;
      for (int k = mdp.pair_begin(s); k < mdp.pair_end(s); ++k) z_sum += std::exp(q[k] - z_max);
      const double log_z = z_max + std::log(z_sum);
      v[s] = reward[s] + log_z;
      for (int k = mdp.pair_begin(s); k < mdp.pair_end(s); ++k) log_pi[k] = q[k] - log_z;
    }
    v.swap(next_v);
  }
  policy.log_partition = next_v;  // V_0
}

// The forward pass into visitation.per_step (S × T) and visitation.total (S).
void forward_pass(const mdp::FiniteMdp& mdp, const SoftPolicy& policy, const Eigen::VectorXd& d0,
                  StateVisitation& visitation) {
  const int horizon = policy.horizon;
  const int pairs = mdp.num_pairs();
  Eigen::MatrixXd& d = visitation.per_step;
  d.col(0) = d0;
  for (int t = 0; t + 1 < horizon; ++t) {
    const double* log_pi = policy.log_probs.data() + static_cast<std::size_t>(t) * pairs;
    double* next = d.col(t + 1).data();
    const double* now = d.col(t).data();
    std::fill(next, next + mdp.num_states(), 0.0);
    for (State s = 0; s < mdp.num_states(); ++s) {
      if (now[s] == 0.0 || mdp.is_terminal(s)) continue;  // terminal states pass nothing on
      for (int k = mdp.pair_begin(s); k < mdp.pair_end(s); ++k) {
        const double mass = now[s] * std::exp(log_pi[k]);  // D_t(s) π_t(a|s)
        for (const mdp::Outcome& o : mdp.pair_outcomes(k)) next[o.next] += mass * o.prob;
      }
    }
  }
  visitation.total.noalias() = d.rowwise().sum();
}

void check_horizon(const char* where, int horizon) {
  if (horizon < 1 || horizon > 100000) {
    throw_invalid_option(fmt::format("{}: horizon", where), std::to_string(horizon),
                         "1 to 100000 states per path");
  }
}

void check_reward(const mdp::FiniteMdp& mdp, const Eigen::VectorXd& reward) {
  if (reward.size() != mdp.num_states() || !reward.allFinite()) {
    throw InvalidModel(
        fmt::format("maxent_backward_pass: reward has {} entries{}: allowed: {} finite entries",
                    reward.size(), reward.allFinite() ? "" : ", not all finite", mdp.num_states()));
  }
}

}  // namespace

void validate(const MaxEntIrlOptions& options) {
  check_horizon("MaxEntIrlOptions", options.horizon);
  if (!(options.learning_rate > 0.0 && options.learning_rate <= 1000.0)) {
    throw_invalid_option("MaxEntIrlOptions.learning_rate", fmt::format("{}", options.learning_rate),
                         "(0, 1000]");
  }
  if (options.iterations < 1 || options.iterations > 10'000'000) {
    throw_invalid_option("MaxEntIrlOptions.iterations", std::to_string(options.iterations),
                         "1 to 10000000");
  }
  if (!(options.tolerance >= 0.0 && std::isfinite(options.tolerance))) {
    throw_invalid_option("MaxEntIrlOptions.tolerance", fmt::format("{}", options.tolerance),
                         "a finite number ≥ 0");
  }
  if (!options.initial_theta.allFinite()) {
    throw_invalid_option("MaxEntIrlOptions.initial_theta", "not finite", "finite entries");
  }
  if (options.step == GradientStep::Exponentiated && (options.initial_theta.array() == 0.0).any()) {
    throw_invalid_option("MaxEntIrlOptions.initial_theta", "a vector with a zero entry",
                         "no zero entries with step = Exponentiated (its steps keep every sign)");
  }
}

SoftPolicy maxent_backward_pass(const mdp::FiniteMdp& mdp, const Eigen::VectorXd& reward,
                                int horizon) {
  check_horizon("maxent_backward_pass", horizon);
  check_reward(mdp, reward);
  SoftPolicy policy;
  size_policy(policy, mdp, horizon);
  Eigen::VectorXd v(mdp.num_states()), next_v(mdp.num_states()), q(mdp.num_pairs());
  backward_pass(mdp, reward, policy, v, next_v, q);
  return policy;
}

StateVisitation maxent_forward_pass(const mdp::FiniteMdp& mdp, const SoftPolicy& policy,
                                    const Eigen::VectorXd& d0) {
  if (policy.num_pairs != mdp.num_pairs() || policy.horizon < 1 ||
      policy.log_probs.size() != static_cast<std::size_t>(policy.horizon - 1) *
                                     static_cast<std::size_t>(mdp.num_pairs())) {
    throw InvalidModel("maxent_forward_pass: the policy was not made for this MDP");
  }
  if (d0.size() != mdp.num_states() || !d0.allFinite() || (d0.array() < 0.0).any() ||
      std::abs(d0.sum() - 1.0) > 1e-9) {
    throw InvalidModel(fmt::format(
        "maxent_forward_pass: d0 has {} entries summing to {}: allowed: a distribution over the "
        "{} states",
        d0.size(), d0.sum(), mdp.num_states()));
  }
  StateVisitation visitation{.per_step = Eigen::MatrixXd(mdp.num_states(), policy.horizon),
                             .total = Eigen::VectorXd(mdp.num_states())};
  forward_pass(mdp, policy, d0, visitation);
  return visitation;
}

Eigen::VectorXd empirical_feature_counts(const Eigen::MatrixXd& features,
                                         std::span<const Demonstration> demos) {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(features.cols());
  if (demos.empty()) return f;
  for (const Demonstration& d : demos) {
    for (const State s : d.states) f += features.row(s).transpose();
  }
  return f / static_cast<double>(demos.size());
}

double demonstrations_log_likelihood(const mdp::FiniteMdp& mdp, const SoftPolicy& policy,
                                     std::span<const Demonstration> demos) {
  validate_demonstrations(mdp, demos, policy.horizon, "demonstrations_log_likelihood");
  double total = 0.0;
  for (const Demonstration& d : demos) {
    for (int t = 0; t + 1 < d.length(); ++t) {
      const std::size_t i = static_cast<std::size_t>(t);
      total += policy.log_prob(t, mdp.pair_index(d.states[i], d.actions[i]));
    }
  }
  return total / static_cast<double>(demos.size());
}

MaxEntIrlIteration maxent_evaluate(const mdp::FiniteMdp& mdp, const Eigen::MatrixXd& features,
                                   std::span<const Demonstration> demos,
                                   const Eigen::VectorXd& theta, int horizon) {
  MaxEntIrl irl(mdp, features, std::vector<Demonstration>(demos.begin(), demos.end()),
                {.horizon = horizon, .initial_theta = theta});
  return irl.step();
}

MaxEntIrl::MaxEntIrl(const mdp::FiniteMdp& mdp, Eigen::MatrixXd features,
                     std::vector<Demonstration> demonstrations, const MaxEntIrlOptions& options)
    : mdp_(&mdp),
      features_(std::move(features)),
      demos_(std::move(demonstrations)),
      options_(options) {
  validate(options_);
  validate_features(mdp, features_, "MaxEntIrl");
  validate_demonstrations(mdp, demos_, options_.horizon, "MaxEntIrl");
  const Eigen::Index k = features_.cols();
  if (options_.initial_theta.size() == 0) {
    theta_ = options_.step == GradientStep::Plain ? Eigen::VectorXd::Zero(k)
                                                  : Eigen::VectorXd::Constant(k, -1.0);
  } else if (options_.initial_theta.size() != k) {
    throw_invalid_option("MaxEntIrlOptions.initial_theta",
                         fmt::format("{} entries", options_.initial_theta.size()),
                         fmt::format("empty or {} entries (one per feature)", k));
  } else {
    theta_ = options_.initial_theta;
  }
  expert_features_ = empirical_feature_counts(features_, demos_);
  d0_ = empirical_start_distribution(mdp.num_states(), demos_);
  size_policy(policy_, mdp, options_.horizon);
  visitation_.per_step = Eigen::MatrixXd::Zero(mdp.num_states(), options_.horizon);
  visitation_.total = Eigen::VectorXd::Zero(mdp.num_states());
  reward_ = Eigen::VectorXd::Zero(mdp.num_states());
  next_v_ = Eigen::VectorXd::Zero(mdp.num_states());
  v_ = Eigen::VectorXd::Zero(mdp.num_states());
  q_ = Eigen::VectorXd::Zero(mdp.num_pairs());
}

MaxEntIrlIteration MaxEntIrl::step() {
  reward_.noalias() = features_ * theta_;                   // r(s) = θᵀφ(s)
  backward_pass(*mdp_, reward_, policy_, v_, next_v_, q_);  // π_t(a|s)
  forward_pass(*mdp_, policy_, d0_, visitation_);           // D(s)

  MaxEntIrlIteration record;
  record.iteration = iteration_;
  record.theta = theta_;
  record.learner_features = features_.transpose() * visitation_.total;  // Σ_s D(s) φ(s)
  record.gradient = expert_features_ - record.learner_features;         // f̃ − E_θ[f]
  record.gap = record.gradient.norm();
  double ll = 0.0;
  for (const Demonstration& d : demos_) {
    for (int t = 0; t + 1 < d.length(); ++t) {
      const std::size_t i = static_cast<std::size_t>(t);
      ll += policy_.log_prob(t, mdp_->pair_index(d.states[i], d.actions[i]));
    }
  }
  record.log_likelihood = ll / static_cast<double>(demos_.size());

  // The ascent step.
  const double eta = options_.learning_rate;
  if (options_.step == GradientStep::Plain) {
    theta_ += eta * record.gradient;  // θ ← θ + η ∇L
  } else {
    for (Eigen::Index k = 0; k < theta_.size(); ++k) {  // |θ_k| ← |θ_k| exp(η sign(θ_k) ∇L_k)
      const double sign = theta_[k] > 0.0 ? 1.0 : -1.0;
      theta_[k] *= std::exp(eta * sign * record.gradient[k]);
    }
  }
  ++iteration_;
  return record;
}

MaxEntIrlResult maxent_irl(const mdp::FiniteMdp& mdp, const Eigen::MatrixXd& features,
                           std::span<const Demonstration> demos, const MaxEntIrlOptions& options,
                           const MaxEntIrlObserver& observer) {
  MaxEntIrl irl(mdp, features, std::vector<Demonstration>(demos.begin(), demos.end()), options);
  MaxEntIrlResult result;
  result.history.reserve(static_cast<std::size_t>(std::min(options.iterations, 100000)));
  Eigen::VectorXd theta = irl.theta();
  for (int i = 0; i < options.iterations; ++i) {
    MaxEntIrlIteration record = irl.step();
    if (observer) observer(record);
    const bool done = record.gap <= options.tolerance;
    if (done) theta = record.theta;
    result.history.push_back(std::move(record));
    if (done) {
      result.converged = true;
      break;
    }
    theta = irl.theta();
  }
  result.theta = theta;
  result.reward = features * theta;
  result.policy = maxent_backward_pass(mdp, result.reward, options.horizon);
  return result;
}

}  // namespace rl::tabular
