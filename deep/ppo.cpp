#include "deep/ppo.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "deep/option_check.hpp"

namespace rl::deep {
namespace {

void check_epsilon(const char* fn, double epsilon) {
  if (!(epsilon > 0.0 && epsilon < 1.0)) {
    throw InvalidOption(fmt::format("{}: epsilon must be in (0, 1), got {}", fn, epsilon));
  }
}

void check_sample(const char* fn, double ratio, double advantage, double epsilon) {
  check_epsilon(fn, epsilon);
  if (!(ratio >= 0.0) || !std::isfinite(ratio)) {
    throw InvalidOption(fmt::format("{}: ratio must be finite and >= 0, got {}", fn, ratio));
  }
  if (!std::isfinite(advantage)) {
    throw InvalidOption(fmt::format("{}: advantage must be finite, got {}", fn, advantage));
  }
}

const PpoOptions& checked(const PpoOptions& o) {
  const OptionCheck check("PpoOptions");
  check.at_least("num_envs", o.num_envs, 1);
  check.at_least("num_steps", o.num_steps, 1);
  check.at_least("epochs", o.epochs, 1);
  const long long n = static_cast<long long>(o.num_envs) * o.num_steps;
  if (o.num_minibatches < 1 || o.num_minibatches > n || n % o.num_minibatches != 0) {
    check.fail(fmt::format(
        "num_minibatches must be in [1, num_envs * num_steps = {}] and divide it, got {}", n,
        o.num_minibatches));
  }
  check.hidden_sizes("hidden_sizes", o.hidden_sizes);
  check.unit("gamma", o.gamma);
  check.unit("gae_lambda", o.gae_lambda);
  if (!(o.clip_epsilon > 0.0 && o.clip_epsilon < 1.0)) {
    check.fail(fmt::format("clip_epsilon must be in (0, 1), got {}", o.clip_epsilon));
  }
  check.positive("kl_target", o.kl_target);
  check.positive("initial_kl_coefficient", o.initial_kl_coefficient);
  check.non_negative("value_coefficient", o.value_coefficient);
  check.non_negative("entropy_coefficient", o.entropy_coefficient);
  check.positive("learning_rate", o.learning_rate);
  check.positive("adam_epsilon", o.adam_epsilon);
  check.at_least("total_steps", o.total_steps, 1);
  check.non_negative("max_grad_norm (0: no clipping)", o.max_grad_norm);
  if (!(o.initial_log_std >= -20.0 && o.initial_log_std <= 2.0)) {
    check.fail(fmt::format("initial_log_std must be in [-20, 2], got {}", o.initial_log_std));
  }
  if (!(o.policy_output_scale > 0.0 && o.policy_output_scale <= 1.0)) {
    check.fail(fmt::format("policy_output_scale must be in (0, 1], got {}", o.policy_output_scale));
  }
  return o;
}

}  // namespace

double ppo_clip_objective(double ratio, double advantage, double epsilon) {
  check_sample("ppo_clip_objective", ratio, advantage, epsilon);
  const double clipped = std::clamp(ratio, 1.0 - epsilon, 1.0 + epsilon);
  return std::min(ratio * advantage, clipped * advantage);  // eq. 7
}

double ppo_clip_objective_gradient(double ratio, double advantage, double epsilon) {
  check_sample("ppo_clip_objective_gradient", ratio, advantage, epsilon);
  const bool unclipped_is_min = advantage >= 0.0 ? ratio <= 1.0 + epsilon : ratio >= 1.0 - epsilon;
  return unclipped_is_min ? advantage : 0.0;
}

double adaptive_kl_update(double beta, double kl, double kl_target) {
  if (!(beta > 0.0) || !std::isfinite(beta)) {
    throw InvalidOption(
        fmt::format("adaptive_kl_update: beta must be finite and > 0, got {}", beta));
  }
  if (!std::isfinite(kl)) {
    throw InvalidOption(fmt::format("adaptive_kl_update: kl must be finite, got {}", kl));
  }
  if (!(kl_target > 0.0) || !std::isfinite(kl_target)) {
    throw InvalidOption(
        fmt::format("adaptive_kl_update: kl_target must be finite and > 0, got {}", kl_target));
  }
  if (kl < kl_target / 1.5) return beta / 2.0;  // PPO paper §4
  if (kl > kl_target * 1.5) return beta * 2.0;
  return beta;
}

Ppo::Ppo(const PpoOptions& options, Rng& rng)
    : options_(checked(options)),
      collector_(options_.environment, options_.num_envs, options_.num_steps,
                 options_.continuous_actions),
      policy_(policy_options_for(collector_.environment(0), options_.continuous_actions,
                                 options_.hidden_sizes, options_.hidden, options_.initial_log_std,
                                 options_.policy_output_scale),
              rng),
      value_(MlpOptions{.layer_sizes =
                            mlp_layer_sizes(policy_.observation_size(), options_.hidden_sizes, 1),
                        .hidden = options_.hidden},
             rng),
      policy_adam_(policy_.network().num_parameters(),
                   {.learning_rate = options_.learning_rate, .epsilon = options_.adam_epsilon}),
      value_adam_(value_.num_parameters(),
                  {.learning_rate = options_.learning_rate, .epsilon = options_.adam_epsilon}),
      beta_(options_.initial_kl_coefficient) {
  if (policy_.continuous()) {
    log_std_adam_.emplace(
        policy_.log_std().size(),
        AdamOptions{.learning_rate = options_.learning_rate, .epsilon = options_.adam_epsilon});
  }
  const int n = options_.num_envs * options_.num_steps;
  const int m = n / options_.num_minibatches;
  order_.resize(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) order_[static_cast<std::size_t>(j)] = j;
  minibatch_.resize(policy_.observation_size(), policy_.action_rows(), m);
  normalized_.resize(static_cast<std::size_t>(m));
  ratio_.setZero(m);
  log_prob_weights_.setZero(m);
  entropy_weights_.setZero(m);
  value_gradient_.setZero(1, m);
}

PpoLoss Ppo::loss_and_gradients(const OnPolicyBatch& mb) {
  const Eigen::Index m = mb.size();
  const double inv_m = 1.0 / static_cast<double>(m);
  if (ratio_.size() != m) {
    ratio_.resize(m);
    log_prob_weights_.resize(m);
    entropy_weights_.resize(m);
    value_gradient_.resize(1, m);
  }
  const double epsilon = options_.clip_epsilon;
  const bool clip = options_.variant == PpoVariant::clip;
  PpoLoss loss;

  // Actor. For each sample, the surrogate s_j and ds_j/d log π_j (= ds_j/dr · r, as dr/d log π =
  // r):
  //   clip (eq. 7):  s = min(r Â, clip(r, 1 − ε, 1 + ε) Â)
  //   KL (eq. 8):    s = r Â − β k3,  k3 = (r − 1) − log r,  dk3/d log π = r − 1
  // and L_π = −(1/M) Σ s_j − c2 (1/M) Σ H_j, so StochasticPolicy::backward gets w_j = s′_j / M.
  const Eigen::VectorXd& log_probs = policy_.evaluate(mb.obs, mb.actions);
  double surrogate = 0.0;
  int clipped = 0;
  for (Eigen::Index j = 0; j < m; ++j) {
    const double log_ratio = log_probs(j) - mb.log_probs(j);
    const double r = std::exp(log_ratio);
    const double a = mb.advantages(j);
    const double k3 = (r - 1.0) - log_ratio;
    double s = 0.0, ds = 0.0;
    if (clip && options_.clip_surrogate) {
      const PpoSurrogate c = options_.clip_surrogate(r, a, epsilon);
      s = c.value;
      ds = c.d_log_prob;
    } else if (clip) {
      s = ppo_clip_objective(r, a, epsilon);
      ds = ppo_clip_objective_gradient(r, a, epsilon) * r;
    } else {
      s = r * a - beta_ * k3;
      ds = r * a - beta_ * (r - 1.0);
    }
    ratio_(j) = r;
    surrogate += s;
    log_prob_weights_(j) = ds * inv_m;
    loss.approx_kl += -log_ratio;
    loss.kl_k3 += k3;
    if (std::abs(r - 1.0) > epsilon) ++clipped;
  }
  entropy_weights_.setConstant(options_.entropy_coefficient * inv_m);
  policy_.backward(log_prob_weights_, entropy_weights_);
  loss.policy_loss = -surrogate * inv_m;
  loss.entropy = policy_.entropies().mean();
  loss.approx_kl *= inv_m;
  loss.kl_k3 *= inv_m;
  loss.clip_fraction = static_cast<double>(clipped) * inv_m;

  // Critic (eq. 9's L^VF): c1 (1/M) Σ (V(s_j) − V^targ_j)²
  const Eigen::MatrixXd& v = value_.forward(mb.obs);
  loss.value_loss = (v.row(0) - mb.returns.transpose()).squaredNorm() * inv_m;
  value_gradient_ =
      (v.row(0) - mb.returns.transpose()) * (2.0 * options_.value_coefficient * inv_m);
  value_.backward(value_gradient_);

  loss.total = loss.policy_loss + options_.value_coefficient * loss.value_loss -
               options_.entropy_coefficient * loss.entropy;
  return loss;
}

PpoLoss Ppo::update_minibatch(const OnPolicyBatch& minibatch) {
  PpoLoss loss = loss_and_gradients(minibatch);
  Eigen::VectorXd& policy_grad = policy_.network().gradients();
  Eigen::VectorXd& log_std_grad = policy_.log_std_gradient();  // empty for discrete actions
  Eigen::VectorXd& value_grad = value_.gradients();
  const double max_norm = options_.max_grad_norm > 0.0 ? options_.max_grad_norm
                                                       : std::numeric_limits<double>::infinity();
  loss.grad_norm = clip_joint_gradient_norm({&policy_grad, &log_std_grad, &value_grad}, max_norm);
  policy_adam_.step(policy_.network().parameters(), policy_grad);
  if (policy_.continuous()) log_std_adam_->step(policy_.log_std(), log_std_grad);
  value_adam_.step(value_.parameters(), value_grad);
  ++updates_;
  return loss;
}

void Ppo::gather_minibatch(int first) {
  const OnPolicyBatch& all = collector_.batch();
  for (int c = 0; c < minibatch_.size(); ++c) {
    const int j = order_[static_cast<std::size_t>(first + c)];
    minibatch_.obs.col(c) = all.obs.col(j);
    minibatch_.actions.col(c) = all.actions.col(j);
    minibatch_.log_probs(c) = all.log_probs(j);
    minibatch_.advantages(c) = all.advantages(j);
    minibatch_.returns(c) = all.returns(j);
  }
  if (options_.normalize_advantages) {
    for (int c = 0; c < minibatch_.size(); ++c) {
      normalized_[static_cast<std::size_t>(c)] = minibatch_.advantages(c);
    }
    normalize_advantages(normalized_);
    for (int c = 0; c < minibatch_.size(); ++c) {
      minibatch_.advantages(c) = normalized_[static_cast<std::size_t>(c)];
    }
  }
}

UpdateStats Ppo::update_rollout(Rng& rng) {
  collector_.compute_advantages(options_.gamma, options_.gae_lambda);
  const int n = collector_.batch().size();
  const int m = minibatch_.size();
  if (options_.anneal_learning_rate) {  // lr · (1 − steps_done / total_steps), down to 0
    const double lr =
        options_.learning_rate * std::max(0.0, 1.0 - static_cast<double>(steps_done()) /
                                                         static_cast<double>(options_.total_steps));
    policy_adam_.set_learning_rate(lr);
    value_adam_.set_learning_rate(lr);
    if (log_std_adam_) log_std_adam_->set_learning_rate(lr);
  }
  UpdateStats stats;
  stats.policy_loss = stats.value_loss = stats.entropy = stats.clip_fraction = 0.0;
  double last_epoch_kl = 0.0, last_epoch_k3 = 0.0;
  for (int epoch = 0; epoch < options_.epochs; ++epoch) {
    for (int i = n - 1; i > 0; --i) {  // Fisher–Yates shuffle
      std::swap(order_[static_cast<std::size_t>(i)],
                order_[static_cast<std::size_t>(uniform_int(rng, i + 1))]);
    }
    for (int first = 0; first + m <= n; first += m) {
      gather_minibatch(first);
      const PpoLoss loss = update_minibatch(minibatch_);
      stats.policy_loss += loss.policy_loss;
      stats.value_loss += loss.value_loss;
      stats.entropy += loss.entropy;
      stats.clip_fraction += loss.clip_fraction;
      ++stats.updates;
      if (epoch == options_.epochs - 1) {
        last_epoch_kl += loss.approx_kl;
        last_epoch_k3 += loss.kl_k3;
      }
    }
  }
  const double updates = static_cast<double>(stats.updates);
  const double per_epoch = static_cast<double>(options_.num_minibatches);
  stats.policy_loss /= updates;
  stats.value_loss /= updates;
  stats.entropy /= updates;
  stats.clip_fraction /= updates;
  stats.approx_kl = last_epoch_kl / per_epoch;
  if (options_.variant == PpoVariant::adaptive_kl) {
    beta_ = adaptive_kl_update(beta_, last_epoch_k3 / per_epoch, options_.kl_target);  // §4
    stats.kl_coefficient = beta_;
  }
  return stats;
}

TrainingChunk Ppo::train(long long steps, Rng& rng) {
  TrainingChunk chunk;
  const long long k = options_.num_envs;
  long long sync_steps = (std::max(steps, 0LL) + k - 1) / k;
  UpdateStats sum;
  sum.policy_loss = sum.value_loss = sum.entropy = sum.clip_fraction = sum.approx_kl = 0.0;
  int rollouts = 0;
  while (sync_steps > 0) {
    const int taken = collector_.collect(
        policy_, value_, rng, static_cast<int>(std::min<long long>(sync_steps, INT_MAX)));
    sync_steps -= taken;
    chunk.steps += taken * k;
    for (std::size_t e = 0; e < collector_.finished_returns().size(); ++e) {
      chunk.episode_returns.push_back(collector_.finished_returns()[e]);
      chunk.episode_ends.push_back(collector_.finished_steps()[e] * k);
    }
    if (!collector_.full()) continue;
    const UpdateStats s = update_rollout(rng);
    sum.updates += s.updates;
    sum.policy_loss += s.policy_loss;
    sum.value_loss += s.value_loss;
    sum.entropy += s.entropy;
    sum.clip_fraction += s.clip_fraction;
    sum.approx_kl += s.approx_kl;
    ++rollouts;
  }
  chunk.stats.updates = sum.updates;
  if (rollouts > 0) {  // means over the rollouts of this call
    const double r = static_cast<double>(rollouts);
    chunk.stats.policy_loss = sum.policy_loss / r;
    chunk.stats.value_loss = sum.value_loss / r;
    chunk.stats.entropy = sum.entropy / r;
    chunk.stats.clip_fraction = sum.clip_fraction / r;
    chunk.stats.approx_kl = sum.approx_kl / r;
  }
  if (options_.variant == PpoVariant::adaptive_kl) chunk.stats.kl_coefficient = beta_;
  return chunk;
}

}  // namespace rl::deep
