#include "deep/stochastic_policy.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <string>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "deep/control_environment.hpp"  // as_vector
#include "deep/policy_heads.hpp"         // standard_normal

namespace rl::deep {
namespace {

constexpr double half_log_2pi = 0.91893853320467274178;  // ½ log 2π

const StochasticPolicyOptions& checked(const StochasticPolicyOptions& o) {
  auto fail = [](const std::string& what) {
    throw InvalidOption("StochasticPolicyOptions: " + what);
  };
  if (o.layer_sizes.size() < 2) fail("layer_sizes needs at least {observations, outputs}");
  for (const int n : o.layer_sizes) {
    if (n < 1) fail(fmt::format("layer_sizes must all be >= 1, got {}", n));
  }
  if (!o.continuous && o.layer_sizes.back() < 2) {
    fail(fmt::format("a discrete policy needs >= 2 actions (the last layer size), got {}",
                     o.layer_sizes.back()));
  }
  if (!(o.initial_log_std >= -20.0 && o.initial_log_std <= 2.0)) {
    fail(fmt::format("initial_log_std must be in [-20, 2], got {}", o.initial_log_std));
  }
  if (!(o.output_scale > 0.0 && o.output_scale <= 1.0)) {
    fail(fmt::format("output_scale must be in (0, 1], got {}", o.output_scale));
  }
  return o;
}

MlpOptions network_options(const StochasticPolicyOptions& o) {
  return {.layer_sizes = o.layer_sizes, .hidden = o.hidden, .output = Activation::identity};
}

}  // namespace

StochasticPolicy::StochasticPolicy(const StochasticPolicyOptions& options, Rng& rng)
    : options_(checked(options)), net_(network_options(options_), rng) {
  net_.weights(net_.num_layers() - 1) *= options_.output_scale;
  if (options_.continuous) {
    log_std_ = Eigen::VectorXd::Constant(net_.output_size(), options_.initial_log_std);
    log_std_grad_ = Eigen::VectorXd::Zero(net_.output_size());
  }
  probs_.resize(net_.output_size());
}

PolicySample StochasticPolicy::act(std::span<const double> obs, Rng& rng,
                                   std::span<double> action) {
  const Eigen::VectorXd& out = net_.predict(as_vector(obs), predict_buffer_);
  PolicySample sample;
  if (!continuous()) {
    // π = softmax(z), then the smallest i with u < Σ_{k≤i} π_k (categorical_sample's rule).
    const double max_logit = out.maxCoeff();
    probs_ = (out.array() - max_logit).exp();
    const double total = probs_.sum();
    probs_ /= total;
    const double u = uniform01(rng);
    const int k = static_cast<int>(probs_.size());
    int a = k - 1;
    double cumulative = 0.0;
    for (int i = 0; i < k; ++i) {
      cumulative += probs_(i);
      if (u < cumulative) {
        a = i;
        break;
      }
    }
    sample.action = a;
    sample.log_prob = out(a) - max_logit - std::log(total);  // z_a − log Σ exp z
    return sample;
  }
  // u = μ + σ ε, log N(u; μ, σ) = Σ_i [−½ ε_i² − log σ_i − ½ log 2π]
  if (action.size() != static_cast<std::size_t>(out.size())) {
    throw InvalidOption(fmt::format("StochasticPolicy::act: the action has {} entries, needs {}",
                                    action.size(), out.size()));
  }
  double log_prob = 0.0;
  for (Eigen::Index i = 0; i < out.size(); ++i) {
    const double eps = standard_normal(rng);
    action[static_cast<std::size_t>(i)] = out(i) + std::exp(log_std_(i)) * eps;
    log_prob += -0.5 * eps * eps - log_std_(i) - half_log_2pi;
  }
  sample.log_prob = log_prob;
  return sample;
}

int StochasticPolicy::test_action(std::span<const double> obs, std::span<double> action) {
  const Eigen::VectorXd& out = net_.predict(as_vector(obs), predict_buffer_);
  if (!continuous()) {
    Eigen::Index best = 0;
    out.maxCoeff(&best);  // the first maximum
    return static_cast<int>(best);
  }
  if (action.size() != static_cast<std::size_t>(out.size())) {
    throw InvalidOption(
        fmt::format("StochasticPolicy::test_action: the action has {} entries, needs {}",
                    action.size(), out.size()));
  }
  for (Eigen::Index i = 0; i < out.size(); ++i) action[static_cast<std::size_t>(i)] = out(i);
  return 0;
}

void StochasticPolicy::resize_workspace(Eigen::Index n) {
  const Eigen::Index rows = net_.output_size();
  log_probs_.resize(n);
  entropies_.resize(n);
  head_.resize(rows, n);
  actions_.resize(action_rows(), n);
  output_gradient_.resize(rows, n);
}

const Eigen::VectorXd& StochasticPolicy::evaluate(
    const Eigen::Ref<const Eigen::MatrixXd>& obs,
    const Eigen::Ref<const Eigen::MatrixXd>& actions) {
  if (actions.rows() != action_rows() || actions.cols() != obs.cols()) {
    throw InvalidOption(fmt::format(
        "StochasticPolicy::evaluate: actions are {}x{}, need {}x{} (one column per observation)",
        actions.rows(), actions.cols(), action_rows(), obs.cols()));
  }
  const Eigen::MatrixXd& out = net_.forward(obs);  // validates obs
  const Eigen::Index n = out.cols();
  if (log_probs_.size() != n) resize_workspace(n);
  actions_ = actions;

  if (!continuous()) {
    const int k = num_actions();
    for (Eigen::Index j = 0; j < n; ++j) {
      const double a_value = actions_(0, j);
      const int a = static_cast<int>(a_value);
      if (!(a_value >= 0.0 && a_value < k) || a != a_value) {
        throw InvalidOption(fmt::format(
            "StochasticPolicy::evaluate: action {} of column {} is not an index in [0, {})",
            a_value, j, k));
      }
      // log π(i|s) = z_i − log Σ_k exp z_k;  H = −Σ_i π_i log π_i
      const double max_logit = out.col(j).maxCoeff();
      const double log_sum = max_logit + std::log((out.col(j).array() - max_logit).exp().sum());
      head_.col(j) = out.col(j).array() - log_sum;
      log_probs_(j) = head_(a, j);
      entropies_(j) = -(head_.col(j).array().exp() * head_.col(j).array()).sum();
    }
    return log_probs_;
  }

  // z = (u − μ)/σ, log π = Σ_i [−½ z_i² − log σ_i − ½ log 2π], H = Σ_i [log σ_i + ½ log(2πe)]
  const double log_std_sum = log_std_.sum();
  const double d = static_cast<double>(log_std_.size());
  for (Eigen::Index j = 0; j < n; ++j) {
    for (Eigen::Index i = 0; i < head_.rows(); ++i) {
      head_(i, j) = (actions_(i, j) - out(i, j)) * std::exp(-log_std_(i));
    }
    log_probs_(j) = -0.5 * head_.col(j).squaredNorm() - log_std_sum - d * half_log_2pi;
    entropies_(j) = log_std_sum + d * (half_log_2pi + 0.5);
  }
  return log_probs_;
}

void StochasticPolicy::backward(const Eigen::Ref<const Eigen::VectorXd>& log_prob_weights,
                                const Eigen::Ref<const Eigen::VectorXd>& entropy_weights) {
  const Eigen::Index n = log_probs_.size();
  if (n == 0) throw InvalidOption("StochasticPolicy::backward: call evaluate() first");
  if (log_prob_weights.size() != n || entropy_weights.size() != n) {
    throw InvalidOption(fmt::format(
        "StochasticPolicy::backward: {} log-prob and {} entropy weights for a batch of {}",
        log_prob_weights.size(), entropy_weights.size(), n));
  }
  if (!continuous()) {
    for (Eigen::Index j = 0; j < n; ++j) {
      const double w = log_prob_weights(j);
      const double e = entropy_weights(j);
      const int a = static_cast<int>(actions_(0, j));
      for (Eigen::Index i = 0; i < head_.rows(); ++i) {
        const double log_p = head_(i, j);
        const double p = std::exp(log_p);
        // dL/dz_i = −w (1[i = a] − π_i) − e (−π_i (log π_i + H))
        const double dlog_prob = (i == a ? 1.0 : 0.0) - p;
        const double dentropy = -p * (log_p + entropies_(j));
        output_gradient_(i, j) = -w * dlog_prob - e * dentropy;
      }
    }
  } else {
    // dL/dμ_ij = −w_j z_ij / σ_i;   dL/d log σ_i = −Σ_j w_j (z_ij² − 1) − Σ_j e_j
    log_std_grad_.setConstant(-entropy_weights.sum());
    for (Eigen::Index j = 0; j < n; ++j) {
      const double w = log_prob_weights(j);
      for (Eigen::Index i = 0; i < head_.rows(); ++i) {
        const double z = head_(i, j);
        output_gradient_(i, j) = -w * z * std::exp(-log_std_(i));
        log_std_grad_(i) -= w * (z * z - 1.0);
      }
    }
  }
  net_.backward(output_gradient_);
}

StochasticPolicyOptions policy_options_for(const ControlEnvironment& env, bool continuous,
                                           const std::vector<int>& hidden_sizes, Activation hidden,
                                           double initial_log_std, double output_scale) {
  const int outputs = continuous ? env.action_size() : env.num_actions();
  return {.layer_sizes = mlp_layer_sizes(env.observation_size(), hidden_sizes, outputs),
          .hidden = hidden,
          .continuous = continuous,
          .initial_log_std = initial_log_std,
          .output_scale = output_scale};
}

}  // namespace rl::deep
