#include "deep/sac.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "deep/control_environments.hpp"
#include "deep/policy_heads.hpp"

namespace rl::deep {
namespace {

const SacOptions& checked(const SacOptions& o) {
  const OptionCheck check("SacOptions");
  check.hidden_sizes("hidden", o.hidden);
  check.positive("actor_learning_rate", o.actor_learning_rate);
  check.positive("critic_learning_rate", o.critic_learning_rate);
  check.positive("alpha_learning_rate", o.alpha_learning_rate);
  check.unit("gamma", o.gamma);
  check.unit("tau", o.tau);
  check.at_least("batch_size", o.batch_size, 1);
  check.at_least("buffer_size", o.buffer_size, o.batch_size);
  check.at_least("start_steps", o.start_steps, 0);
  check.at_least("update_after", o.update_after, o.batch_size);
  check.positive("initial_alpha", o.initial_alpha);
  if (o.target_entropy && !std::isfinite(*o.target_entropy))
    check.fail(fmt::format("target_entropy must be finite, got {}", *o.target_entropy));
  if (!std::isfinite(o.log_std_min) || !std::isfinite(o.log_std_max) ||
      !(o.log_std_min < o.log_std_max)) {
    check.fail(
        fmt::format("log_std_min and log_std_max must be finite with min < max, got {} and {}",
                    o.log_std_min, o.log_std_max));
  }
  return o;
}

MlpOptions gaussian_actor_network(int obs_size, int action_size, const std::vector<int>& hidden) {
  MlpOptions m;
  m.layer_sizes.push_back(obs_size);
  m.layer_sizes.insert(m.layer_sizes.end(), hidden.begin(), hidden.end());
  m.layer_sizes.push_back(2 * action_size);  // μ and log σ
  m.hidden = Activation::relu;
  m.output = Activation::identity;
  return m;
}

// softplus(x) = log(1 + eˣ), stable for large |x|.
double softplus(double x) {
  return std::max(x, 0.0) + std::log1p(std::exp(-std::abs(x)));
}

constexpr double kHalfLog2Pi = 0.91893853320467274178;  // ½ log 2π

}  // namespace

Sac::Sac(const SacOptions& options, Rng& rng)
    : Sac(make_control_environment(checked(options).environment), options, rng) {}

Sac::Sac(std::unique_ptr<ControlEnvironment> env, const SacOptions& options, Rng& rng)
    : options_(checked(options)),
      env_(std::move(env)),
      bounds_(env_.env()),
      target_entropy_(options.target_entropy.value_or(-static_cast<double>(bounds_.size()))),
      actor_(gaussian_actor_network(env_.env().observation_size(), bounds_.size(), options.hidden),
             rng),
      critic1_(critic_network(env_.env().observation_size(), bounds_.size(), options.hidden), rng),
      critic2_(critic_network(env_.env().observation_size(), bounds_.size(), options.hidden), rng),
      target_critic1_(critic1_),
      target_critic2_(critic2_),
      actor_optimizer_(actor_.num_parameters(), {.learning_rate = options.actor_learning_rate}),
      critic1_optimizer_(critic1_.num_parameters(),
                         {.learning_rate = options.critic_learning_rate}),
      critic2_optimizer_(critic2_.num_parameters(),
                         {.learning_rate = options.critic_learning_rate}),
      log_alpha_(Eigen::VectorXd::Constant(1, std::log(options.initial_alpha))),
      alpha_gradient_(Eigen::VectorXd::Zero(1)),
      alpha_optimizer_(1, {.learning_rate = options.alpha_learning_rate}),
      replay_(options.buffer_size, env_.env().observation_size(), bounds_.size()),
      batch_(env_.env().observation_size(), bounds_.size(), options.batch_size),
      action_(static_cast<std::size_t>(bounds_.size()), 0.0) {
  resize_workspace(options.batch_size);
}

void Sac::resize_workspace(int batch) {
  const int n = env_.env().observation_size();
  const int d = bounds_.size();
  critic_input_.resize(n + d, batch);
  log_std_.resize(d, batch);
  raw_.resize(d, batch);
  squashed_.resize(d, batch);
  actions_.resize(d, batch);
  log_prob_.resize(batch);
  next_noise_.resize(d, batch);
  actor_noise_.resize(d, batch);
  dq1_.resize(1, batch);
  dq2_.resize(1, batch);
  dactor_.resize(2 * d, batch);
  y_.resize(batch);
}

double Sac::alpha() const {
  return std::exp(log_alpha_[0]);
}

// ---- acting ----------------------------------------------------------------------------------

void Sac::mean_action(std::span<const double> obs, std::span<double> action) const {
  const Eigen::VectorXd& out = actor_.predict(as_vector(obs), predict_buffer_);
  for (int i = 0; i < bounds_.size(); ++i) {
    action[static_cast<std::size_t>(i)] =
        bounds_.center[i] + bounds_.half_range[i] * std::tanh(out[i]);  // tanh of the mean
  }
}

void Sac::sample_action(std::span<const double> obs, Rng& rng, std::span<double> action) const {
  const Eigen::VectorXd& out = actor_.predict(as_vector(obs), predict_buffer_);
  const int d = bounds_.size();
  for (int i = 0; i < d; ++i) {
    const double log_std = std::clamp(out[d + i], options_.log_std_min, options_.log_std_max);
    const double u = out[i] + std::exp(log_std) * standard_normal(rng);  // u = μ + σ ε
    action[static_cast<std::size_t>(i)] = bounds_.center[i] + bounds_.half_range[i] * std::tanh(u);
  }
}

int Sac::test_action(std::span<const double> obs, std::span<double> action) {
  mean_action(obs, action);
  return 0;
}

double Sac::q_value(std::span<const double> obs, std::span<const double> action) const {
  single_input_.resize(static_cast<Eigen::Index>(obs.size() + action.size()));
  single_input_ << as_vector(obs), as_vector(action);
  const double q1 = critic1_.predict(single_input_, predict_buffer_)[0];
  return std::min(q1, critic2_.predict(single_input_, predict_buffer_)[0]);
}

// ---- learning --------------------------------------------------------------------------------

void Sac::squashed_sample(const Eigen::MatrixXd& out, const Eigen::MatrixXd& noise) {
  const int d = bounds_.size();
  const Eigen::Index b = out.cols();
  if (noise.rows() != d || noise.cols() != b) {
    throw std::invalid_argument(fmt::format("Sac: the noise ε is {}×{}, the batch needs {}×{}",
                                            noise.rows(), noise.cols(), d, b));
  }
  if (log_prob_.size() != b) resize_workspace(static_cast<int>(b));
  for (Eigen::Index j = 0; j < b; ++j) {
    double log_prob = 0.0;
    for (int i = 0; i < d; ++i) {
      const double log_std = std::clamp(out(d + i, j), options_.log_std_min, options_.log_std_max);
      const double eps = noise(i, j);
      const double u = out(i, j) + std::exp(log_std) * eps;  // u = μ + σ ε
      log_std_(i, j) = log_std;
      raw_(i, j) = u;
      squashed_(i, j) = std::tanh(u);
      actions_(i, j) = bounds_.center[i] + bounds_.half_range[i] * squashed_(i, j);
      // log N(u; μ, σ) with (u − μ)/σ = ε, minus log(1 − tanh² u) = 2 (log 2 − u − softplus(−2u))
      log_prob += -0.5 * eps * eps - log_std - kHalfLog2Pi -
                  2.0 * (std::numbers::ln2 - u - softplus(-2.0 * u));
    }
    log_prob_[j] = log_prob;
  }
}

void Sac::compute_targets(const ContinuousReplayBatch& batch, const Eigen::MatrixXd& next_noise,
                          Eigen::VectorXd& targets) {
  squashed_sample(actor_.forward(batch.next_obs), next_noise);  // ã′ ~ π(·|s′), log π(ã′|s′)
  stack_critic_input(batch.next_obs, actions_, critic_input_);
  const Eigen::MatrixXd& q1 = target_critic1_.forward(critic_input_);
  const Eigen::MatrixXd& q2 = target_critic2_.forward(critic_input_);
  // y = r + γ (1 − terminated) (min Q′(s′, ã′) − α log π(ã′|s′)): truncation still bootstraps.
  targets = batch.rewards.array() +
            options_.gamma * (1.0 - batch.terminated.array()) *
                (q1.row(0).cwiseMin(q2.row(0)).transpose().array() - alpha() * log_prob_.array());
}

double Sac::actor_loss(const Eigen::MatrixXd& obs, const Eigen::MatrixXd& noise) {
  squashed_sample(actor_.forward(obs), noise);  // ã = tanh(μ + σ ε), log π(ã|s)
  stack_critic_input(obs, actions_, critic_input_);
  const Eigen::MatrixXd& q1 = critic1_.forward(critic_input_);
  const Eigen::MatrixXd& q2 = critic2_.forward(critic_input_);
  // L(θ) = (1/B) Σ_j [α log π(ã_j|s_j) − min(Q1, Q2)(s_j, ã_j)]
  return (alpha() * log_prob_.array() - q1.row(0).cwiseMin(q2.row(0)).transpose().array()).mean();
}

double Sac::actor_gradient(const Eigen::MatrixXd& obs, const Eigen::MatrixXd& noise) {
  const double loss = actor_loss(obs, noise);
  const int d = bounds_.size();
  const Eigen::Index b = obs.cols();
  const double inv_b = 1.0 / static_cast<double>(b);
  const double a = alpha();
  // −min Q: dL/dQ_j = −1/B on the smaller critic of each sample, 0 on the other.
  const Eigen::MatrixXd& q1 = critic1_.output();
  const Eigen::MatrixXd& q2 = critic2_.output();
  for (Eigen::Index j = 0; j < b; ++j) {
    const bool first = q1(0, j) <= q2(0, j);
    dq1_(0, j) = first ? -inv_b : 0.0;
    dq2_(0, j) = first ? 0.0 : -inv_b;
  }
  critic1_.backward(dq1_);
  critic2_.backward(dq2_);
  const auto g1 = critic1_.input_gradient().bottomRows(d);  // dL/da through Q1 (D×B)
  const auto g2 = critic2_.input_gradient().bottomRows(d);
  const Eigen::MatrixXd& out = actor_.output();
  for (Eigen::Index j = 0; j < b; ++j) {
    for (int i = 0; i < d; ++i) {
      const double t = squashed_(i, j);
      const double dl_da = g1(i, j) + g2(i, j);
      // ∂L/∂u = (1/B) α 2 tanh u + dL/da · half (1 − tanh² u)
      const double dl_du = inv_b * a * 2.0 * t + dl_da * bounds_.half_range[i] * (1.0 - t * t);
      dactor_(i, j) = dl_du;  // ∂u/∂μ = 1
      const double raw_log_std = out(d + i, j);
      const bool clamped = raw_log_std < options_.log_std_min || raw_log_std > options_.log_std_max;
      // ∂L/∂log σ = −α/B (from −log σ in log π) + ∂L/∂u · σ ε
      dactor_(d + i, j) =
          clamped ? 0.0 : -inv_b * a + dl_du * std::exp(log_std_(i, j)) * noise(i, j);
    }
  }
  actor_.backward(dactor_);
  return loss;
}

double Sac::alpha_loss(const Eigen::MatrixXd& obs, const Eigen::MatrixXd& noise) {
  squashed_sample(actor_.forward(obs), noise);
  return -log_alpha_[0] * (log_prob_.mean() + target_entropy_);  // −log α · mean(log π + H̄)
}

double Sac::alpha_gradient(const Eigen::MatrixXd& obs, const Eigen::MatrixXd& noise) {
  squashed_sample(actor_.forward(obs), noise);
  return -(log_prob_.mean() + target_entropy_);  // ∂L(α)/∂log α, log π held fixed
}

void Sac::update_targets() {
  target_critic1_.soft_update(critic1_, options_.tau);
  target_critic2_.soft_update(critic2_, options_.tau);
}

SacUpdate Sac::update(const ContinuousReplayBatch& batch, Rng& rng) {
  if (batch.size() != y_.size()) resize_workspace(batch.size());
  for (Eigen::MatrixXd* m : {&next_noise_, &actor_noise_}) {
    for (Eigen::Index j = 0; j < m->cols(); ++j) {
      for (Eigen::Index i = 0; i < m->rows(); ++i) (*m)(i, j) = standard_normal(rng);
    }
  }
  return update(batch, next_noise_, actor_noise_);
}

SacUpdate Sac::update(const ContinuousReplayBatch& batch, const Eigen::MatrixXd& next_noise,
                      const Eigen::MatrixXd& actor_noise) {
  if (batch.size() != y_.size()) resize_workspace(batch.size());
  SacUpdate u;
  // 1. Both critics towards the soft clipped double-Q target.
  compute_targets(batch, next_noise, y_);
  u.mean_target = y_.mean();
  stack_critic_input(batch.obs, batch.actions, critic_input_);
  u.critic1_loss = critic_regression_step(critic1_, critic1_optimizer_, critic_input_, y_, dq1_);
  u.critic2_loss = critic_regression_step(critic2_, critic2_optimizer_, critic_input_, y_, dq2_);
  u.critic_loss = 0.5 * (u.critic1_loss + u.critic2_loss);
  // 2. The actor, by the reparameterisation gradient (with the updated critics).
  u.actor_loss = actor_gradient(batch.obs, actor_noise);
  actor_optimizer_.step(actor_);
  u.mean_log_prob = log_prob_.mean();  // of the actor's pass, before its step
  // 3. The temperature: L(α) = −log α (mean log π + H̄), log π of the same pass.
  if (options_.automatic_alpha) {
    u.alpha_gradient = -(u.mean_log_prob + target_entropy_);
    u.alpha_loss = log_alpha_[0] * u.alpha_gradient;
    alpha_gradient_[0] = u.alpha_gradient;
    alpha_optimizer_.step(log_alpha_, alpha_gradient_);
  }
  u.alpha = alpha();
  // 4. Target critics.
  update_targets();
  ++updates_;
  return u;
}

TrainingChunk Sac::train(long long steps, Rng& rng) {
  TrainingChunk chunk;
  UpdateStatsSum sums;
  for (long long k = 0; k < steps; ++k) {
    if (env_.needs_reset()) env_.reset(rng);
    if (steps_ < options_.start_steps) {
      uniform_random_action(bounds_, rng, action_);
    } else {
      sample_action(env_.observation(), rng, action_);
    }
    ++steps_;
    env_.step(action_, rng, replay_, steps_, chunk);
    ++chunk.steps;
    if (steps_ >= options_.update_after) {
      replay_.sample(batch_, rng);
      const SacUpdate u = update(batch_, rng);
      sums.add_value_loss(u.critic_loss);
      sums.add_policy_loss(u.actor_loss);
      sums.entropy += -u.mean_log_prob;
      sums.entropy_coefficient += u.alpha;
    }
  }
  chunk.stats = sums.mean(true);
  return chunk;
}

}  // namespace rl::deep
