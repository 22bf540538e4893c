#include "deep/reinforce.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "deep/control_environments.hpp"
#include "deep/flush_denormals.hpp"
#include "deep/short_corridor.hpp"

namespace rl::deep {

namespace {

bool positive_finite(double x) {
  return x > 0.0 && std::isfinite(x);
}

// A sample of the distribution `probs` by inversion of the CDF with one uniform01 draw: the
// smallest i with u < Σ_{k≤i} π_k, or the last action if rounding leaves u above the total.
int sample_index(const Eigen::VectorXd& probs, Rng& rng) {
  const double u = uniform01(rng);
  double cumulative = 0.0;
  for (Eigen::Index i = 0; i < probs.size(); ++i) {
    cumulative += probs(i);
    if (u < cumulative) return static_cast<int>(i);
  }
  return static_cast<int>(probs.size() - 1);
}

// probs = softmax(logits), computed stably (the largest logit subtracted first).
void softmax(const Eigen::Ref<const Eigen::VectorXd>& logits, Eigen::VectorXd& probs) {
  probs = (logits.array() - logits.maxCoeff()).exp();
  probs /= probs.sum();
}

}  // namespace

// =============================== (1) Linear softmax REINFORCE ===============================

LinearFeatures short_corridor_features() {
  LinearFeatures f;
  for (int s = 0; s < ShortCorridor::kNumStates; ++s) {
    f.policy.push_back(Eigen::MatrixXd::Identity(2, 2));  // column a = x(s, a) = e_a
    f.value.push_back(Eigen::VectorXd::Ones(1));          // v̂(s, w) = w
  }
  return f;
}

std::vector<double> short_corridor_initial_theta(double p_right) {
  if (!(p_right > 0.0 && p_right < 1.0)) {
    throw InvalidOption(
        fmt::format("short_corridor_initial_theta: p_right must be in (0, 1), got {}", p_right));
  }
  // π(right) = 1 / (1 + exp(θ_left − θ_right)) = p  ⇔  θ_right − θ_left = logit p.
  const double half_logit = 0.5 * std::log(p_right / (1.0 - p_right));
  return {half_logit, -half_logit};
}

namespace {

void check_linear(const LinearFeatures& f, const LinearReinforceOptions& o) {
  auto fail = [](const std::string& what) {
    throw InvalidOption("LinearReinforceOptions: " + what);
  };
  if (!positive_finite(o.alpha)) fail(fmt::format("alpha must be finite and > 0, got {}", o.alpha));
  if (!positive_finite(o.alpha_w)) {
    fail(fmt::format("alpha_w must be finite and > 0, got {}", o.alpha_w));
  }
  if (!(o.gamma >= 0.0 && o.gamma <= 1.0)) {
    fail(fmt::format("gamma must be in [0, 1], got {}", o.gamma));
  }
  if (!f.policy.empty() &&
      !(o.min_probability >= 0.0 &&
        o.min_probability * static_cast<double>(f.policy.front().cols()) < 1.0)) {
    fail(fmt::format("min_probability must be in [0, 1/A) = [0, {}), got {}",
                     1.0 / static_cast<double>(f.policy.front().cols()), o.min_probability));
  }
  if (o.max_episode_steps < 1) {
    fail(fmt::format("max_episode_steps must be >= 1, got {}", o.max_episode_steps));
  }
  if (f.policy.empty()) fail("features.policy needs one d×A matrix per state, got none");
  const Eigen::Index d = f.policy.front().rows(), actions = f.policy.front().cols();
  if (d < 1 || actions < 1) fail("features.policy matrices must be at least 1×1");
  for (const Eigen::MatrixXd& x : f.policy) {
    if (x.rows() != d || x.cols() != actions) {
      fail(fmt::format("features.policy matrices must all be {}×{}, got {}×{}", d, actions,
                       x.rows(), x.cols()));
    }
    if (!x.allFinite()) fail("features.policy holds a non-finite number");
  }
  if (!o.initial_theta.empty() && static_cast<Eigen::Index>(o.initial_theta.size()) != d) {
    fail(fmt::format("initial_theta must have {} entries (or none), got {}", d,
                     o.initial_theta.size()));
  }
  for (double v : o.initial_theta) {
    if (!std::isfinite(v)) fail(fmt::format("initial_theta must be finite, got {}", v));
  }
  if (!o.baseline) return;
  if (f.value.size() != f.policy.size()) {
    fail(fmt::format("with baseline, features.value needs one vector per state ({}), got {}",
                     f.policy.size(), f.value.size()));
  }
  const Eigen::Index dw = f.value.front().size();
  for (const Eigen::VectorXd& x : f.value) {
    if (x.size() != dw || dw < 1) {
      fail(fmt::format("features.value vectors must all have {} >= 1 entries", dw));
    }
    if (!x.allFinite()) fail("features.value holds a non-finite number");
  }
  if (!o.initial_w.empty() && static_cast<Eigen::Index>(o.initial_w.size()) != dw) {
    fail(fmt::format("initial_w must have {} entries (or none), got {}", dw, o.initial_w.size()));
  }
  for (double v : o.initial_w) {
    if (!std::isfinite(v)) fail(fmt::format("initial_w must be finite, got {}", v));
  }
}

Eigen::VectorXd from_vector(const std::vector<double>& v, Eigen::Index size) {
  if (v.empty()) return Eigen::VectorXd::Zero(size);
  return Eigen::Map<const Eigen::VectorXd>(v.data(), size);
}

}  // namespace

LinearSoftmaxReinforce::LinearSoftmaxReinforce(LinearFeatures features,
                                               const LinearReinforceOptions& options)
    : features_(std::move(features)), options_(options) {
  check_linear(features_, options_);
  const Eigen::Index d = features_.policy.front().rows();
  theta_ = from_vector(options_.initial_theta, d);
  const Eigen::Index dw = features_.value.empty() ? 0 : features_.value.front().size();
  w_ = from_vector(options_.initial_w, dw);
  probs_.resize(features_.policy.front().cols());
  grad_log_pi_.resize(d);
}

void LinearSoftmaxReinforce::update_probabilities(State s) {
  const Eigen::MatrixXd& x = features_.policy[static_cast<size_t>(s)];
  probs_.noalias() = x.transpose() * theta_;  // h(s, a, θ) = θᵀ x(s, a)
  softmax(probs_, probs_);
  const double floor = options_.min_probability;  // see LinearReinforceOptions
  Eigen::Index smallest = 0;
  if (floor > 0.0 && probs_.minCoeff(&smallest) < floor) {
    probs_.setConstant((1.0 - floor) / static_cast<double>(probs_.size() - 1));
    probs_(smallest) = floor;
  }
}

const Eigen::VectorXd& LinearSoftmaxReinforce::action_probabilities(State s) {
  if (s < 0 || s >= static_cast<State>(features_.policy.size())) {
    throw std::out_of_range(fmt::format("LinearSoftmaxReinforce: state {} is not in [0, {})", s,
                                        features_.policy.size()));
  }
  update_probabilities(s);
  return probs_;
}

Action LinearSoftmaxReinforce::act(State s, Rng& rng) {
  return sample_index(action_probabilities(s), rng);
}

LinearEpisode LinearSoftmaxReinforce::run_episode(rl::mdp::Environment& env, Rng& rng) {
  episode_.clear();
  LinearEpisode result;
  State s = env.reset(rng);
  for (;;) {
    const Action a = act(s, rng);
    const rl::mdp::StepResult r = env.step(a, rng);
    episode_.push_back({.state = s, .action = a, .reward = r.reward});
    result.total_reward += r.reward;
    if (r.terminated || r.truncated) {
      result.truncated = r.truncated && !r.terminated;
      break;
    }
    if (static_cast<int>(episode_.size()) == options_.max_episode_steps) {
      result.truncated = true;
      break;
    }
    s = r.next;
  }
  result.length = static_cast<int>(episode_.size());
  learn(episode_);
  return result;
}

void LinearSoftmaxReinforce::learn(std::span<const LinearStep> episode) {
  const size_t T = episode.size();
  const double gamma = options_.gamma;
  // G_t = R_{t+1} + γ G_{t+1}, backwards from G_{T−1} = R_T.
  returns_.resize(T);
  double g = 0.0;
  for (size_t t = T; t-- > 0;) {
    g = episode[t].reward + gamma * g;
    returns_[t] = g;
  }
  double gamma_t = 1.0;  // γ^t
  for (size_t t = 0; t < T; ++t) {
    const auto s = static_cast<size_t>(episode[t].state);
    const Eigen::MatrixXd& x = features_.policy[s];
    update_probabilities(episode[t].state);
    // ∇ ln π(A_t|S_t, θ) = x(S_t, A_t) − Σ_b π(b|S_t, θ) x(S_t, b)       (eq. 13.9)
    grad_log_pi_.noalias() = -x * probs_;
    grad_log_pi_ += x.col(episode[t].action);
    const double G = returns_[t];
    if (options_.baseline) {
      const Eigen::VectorXd& xw = features_.value[s];
      const double delta = G - w_.dot(xw);                          // δ = G − v̂(S_t, w)
      w_ += options_.alpha_w * delta * xw;                          // w ← w + α^w δ ∇v̂
      theta_ += (options_.alpha * gamma_t * delta) * grad_log_pi_;  // eq. 13.11
    } else {
      theta_ += (options_.alpha * gamma_t * G) * grad_log_pi_;  // eq. 13.8
    }
    gamma_t *= gamma;
  }
}

std::vector<double> short_corridor_learning_curve(const LinearReinforceOptions& options,
                                                  int episodes, int runs, std::uint64_t seed) {
  if (episodes < 1) {
    throw InvalidOption(
        fmt::format("short_corridor_learning_curve: episodes must be >= 1, got {}", episodes));
  }
  if (runs < 1) {
    throw InvalidOption(
        fmt::format("short_corridor_learning_curve: runs must be >= 1, got {}", runs));
  }
  std::vector<double> mean(static_cast<size_t>(episodes), 0.0);
  const LinearFeatures features = short_corridor_features();
  for (int r = 0; r < runs; ++r) {
    Rng rng = make_rng(seed, static_cast<std::uint64_t>(r));
    LinearSoftmaxReinforce agent(features, options);
    ShortCorridor env;
    for (auto& m : mean) m += agent.run_episode(env, rng).total_reward;
  }
  for (auto& m : mean) m /= runs;
  return mean;
}

std::vector<LearningCurve> short_corridor_figure_13_1(int episodes, int runs, std::uint64_t seed) {
  std::vector<LearningCurve> curves;
  for (const int exponent : {12, 13, 14}) {
    const LinearReinforceOptions o{.alpha = std::ldexp(1.0, -exponent),
                                   .initial_theta = short_corridor_initial_theta(0.05),
                                   .min_probability = 0.05};
    curves.push_back({fmt::format("alpha = 2^-{}", exponent),
                      short_corridor_learning_curve(o, episodes, runs, seed)});
  }
  return curves;
}

std::vector<LearningCurve> short_corridor_figure_13_2(int episodes, int runs, std::uint64_t seed) {
  const LinearReinforceOptions with{.alpha = 0x1p-9,
                                    .baseline = true,
                                    .alpha_w = 0x1p-6,
                                    .initial_theta = short_corridor_initial_theta(0.05),
                                    .min_probability = 0.05};
  const LinearReinforceOptions without{.alpha = 0x1p-13,
                                       .initial_theta = short_corridor_initial_theta(0.05),
                                       .min_probability = 0.05};
  return {
      {"REINFORCE with baseline, alpha_theta = 2^-9, alpha_w = 2^-6",
       short_corridor_learning_curve(with, episodes, runs, seed)},
      {"REINFORCE, alpha = 2^-13", short_corridor_learning_curve(without, episodes, runs, seed)},
  };
}

// ==================================== (2) Neural REINFORCE ==================================

namespace {

const ReinforceOptions& checked(const ReinforceOptions& o) {
  auto fail = [](const std::string& what) { throw InvalidOption("ReinforceOptions: " + what); };
  for (const int n : o.hidden) {
    if (n < 1) fail(fmt::format("hidden layer sizes must all be >= 1, got {}", n));
  }
  for (const int n : o.value_hidden) {
    if (n < 1) fail(fmt::format("value_hidden layer sizes must all be >= 1, got {}", n));
  }
  if (!positive_finite(o.learning_rate)) {
    fail(fmt::format("learning_rate must be finite and > 0, got {}", o.learning_rate));
  }
  if (!positive_finite(o.value_learning_rate)) {
    fail(fmt::format("value_learning_rate must be finite and > 0, got {}", o.value_learning_rate));
  }
  if (o.value_updates < 1) fail(fmt::format("value_updates must be >= 1, got {}", o.value_updates));
  if (o.episodes_per_update < 1) {
    fail(fmt::format("episodes_per_update must be >= 1, got {}", o.episodes_per_update));
  }
  if (!(o.gamma >= 0.0 && o.gamma <= 1.0)) {
    fail(fmt::format("gamma must be in [0, 1], got {}", o.gamma));
  }
  if (!(o.max_grad_norm >= 0.0 && std::isfinite(o.max_grad_norm))) {
    fail(fmt::format("max_grad_norm must be finite and >= 0 (0: no clipping), got {}",
                     o.max_grad_norm));
  }
  if (!positive_finite(o.adam_epsilon)) {
    fail(fmt::format("adam_epsilon must be finite and > 0, got {}", o.adam_epsilon));
  }
  return o;
}

std::unique_ptr<ControlEnvironment> make_environment(const ReinforceOptions& o) {
  try {
    return make_control_environment(o.environment);
  } catch (const InvalidOption& e) {
    throw InvalidOption(std::string("ReinforceOptions: environment: ") + e.what());
  }
}

MlpOptions network(int inputs, const std::vector<int>& hidden, int outputs, Activation f) {
  return {.layer_sizes = mlp_layer_sizes(inputs, hidden, outputs),
          .hidden = f,
          .output = Activation::identity};
}

}  // namespace

Reinforce::Reinforce(const ReinforceOptions& options, Rng& rng)
    : options_(checked(options)),
      env_(make_environment(options)),
      num_actions_(env_->num_actions()),
      policy_(network(env_->observation_size(), options.hidden, num_actions_, options.activation),
              rng),
      policy_optimizer_(policy_.num_parameters(),
                        {.learning_rate = options.learning_rate, .epsilon = options.adam_epsilon}) {
  const int obs_size = env_->observation_size();
  if (options.baseline) {
    value_ =
        std::make_unique<Mlp>(network(obs_size, options.value_hidden, 1, options.activation), rng);
    value_optimizer_ = std::make_unique<Adam>(
        value_->num_parameters(),
        AdamOptions{.learning_rate = options.value_learning_rate, .epsilon = options.adam_epsilon});
    value_gradient_.resize(value_->num_parameters());
  }
  // Room for a whole batch of episodes at the time limit, in whole blocks of kBlockColumns.
  const long long steps = static_cast<long long>(options.episodes_per_update) * env_->time_limit();
  const long long capacity = (steps + kBlockColumns - 1) / kBlockColumns * kBlockColumns;
  const auto n = static_cast<Eigen::Index>(capacity);
  observations_ = Eigen::MatrixXd::Zero(obs_size, n);  // zeros: the padding columns are finite
  actions_.assign(static_cast<size_t>(capacity), 0);
  rewards_ = Eigen::VectorXd::Zero(n);
  const auto episodes = static_cast<size_t>(options.episodes_per_update);
  episode_starts_.assign(episodes + 1, 0);
  episode_terminated_.assign(episodes, false);
  final_observations_ = Eigen::MatrixXd::Zero(obs_size, options.episodes_per_update);
  episode_returns_.assign(episodes, 0.0);
  values_ = Eigen::VectorXd::Zero(n);
  returns_ = Eigen::VectorXd::Zero(n);
  advantages_ = Eigen::VectorXd::Zero(n);
  output_gradient_ = Eigen::MatrixXd::Zero(num_actions_, kBlockColumns);
  value_output_gradient_ = Eigen::MatrixXd::Zero(1, kBlockColumns);
  policy_gradient_.resize(policy_.num_parameters());
  probabilities_.resize(num_actions_);
  // Size the single-sample buffers now, so that the first bootstrap from a truncated episode
  // (possibly hundreds of episodes in) allocates nothing either.
  policy_.predict(final_observations_.col(0), predict_buffer_);
  if (value_) value_->predict(final_observations_.col(0), value_predict_buffer_);
}

std::string Reinforce::name() const {
  return options_.baseline ? "REINFORCE+baseline" : "REINFORCE";
}

int Reinforce::act(std::span<const double> obs, Rng& rng) {
  softmax(policy_.predict(as_vector(obs), predict_buffer_), probabilities_);
  return sample_index(probabilities_, rng);
}

int Reinforce::test_action(std::span<const double> obs, std::span<double> /*action*/) {
  const Eigen::VectorXd& logits = policy_.predict(as_vector(obs), predict_buffer_);
  Eigen::Index best = 0;
  for (Eigen::Index i = 1; i < logits.size(); ++i) {
    if (logits(i) > logits(best)) best = i;
  }
  return static_cast<int>(best);
}

double Reinforce::run_episode(Rng& rng) {
  if (batch_episodes_ == options_.episodes_per_update) {
    throw std::logic_error("Reinforce::run_episode: the batch is full; call update() first");
  }
  const auto e = static_cast<size_t>(batch_episodes_);
  double total = 0.0;
  std::span<const double> obs = env_->reset(rng);
  for (;;) {
    if (batch_steps_ == observations_.cols()) {
      throw std::logic_error("Reinforce::run_episode: episode longer than the time limit");
    }
    const auto t = static_cast<size_t>(batch_steps_);
    observations_.col(batch_steps_) = as_vector(obs);
    const int a = act(obs, rng);
    const ControlStep s = env_->step(a, rng);
    actions_[t] = a;
    rewards_(batch_steps_) = s.reward;
    ++batch_steps_;
    ++steps_done_;
    total += s.reward;
    if (s.terminated || s.truncated) {
      episode_terminated_[e] = s.terminated;
      final_observations_.col(batch_episodes_) = as_vector(s.observation);
      break;
    }
    obs = s.observation;
  }
  episode_returns_[e] = total;
  ++batch_episodes_;
  episode_starts_[e + 1] = batch_steps_;
  return total;
}

void Reinforce::compute_returns_and_advantages() {
  const int n = batch_steps_;
  const double gamma = options_.gamma;
  // The baseline v̂(s_t; w), one block of columns at a time.
  if (value_) {
    for (int start = 0; start < n; start += kBlockColumns) {
      const Eigen::MatrixXd& v = value_->forward(observations_.middleCols(start, kBlockColumns));
      values_.segment(start, kBlockColumns) = v.row(0).transpose();
    }
  }
  for (int e = 0; e < batch_episodes_; ++e) {
    const int begin = episode_starts_[static_cast<size_t>(e)];
    const int end = episode_starts_[static_cast<size_t>(e) + 1];
    // Reward-to-go G_t = r_t + γ G_{t+1}; after a time limit G_T = v̂(s_T) with a baseline.
    double g = 0.0;
    if (value_ && !episode_terminated_[static_cast<size_t>(e)]) {
      g = value_->predict(final_observations_.col(e), value_predict_buffer_)(0);
    }
    for (int t = end - 1; t >= begin; --t) {
      g = rewards_(t) + gamma * g;
      returns_(t) = g;
    }
    for (int t = begin; t < end; ++t) {
      double a =
          options_.weight == PolicyGradientWeight::episode_return ? returns_(begin) : returns_(t);
      if (value_) a -= values_(t);  // A_t = G_t − v̂(s_t)       (eq. 13.11)
      advantages_(t) = a;
    }
  }
  if (options_.normalize_advantages) {
    auto a = advantages_.head(n);
    const double mean = a.mean();
    const double stdev = std::sqrt((a.array() - mean).square().mean());
    a = (a.array() - mean) / (stdev + 1e-8);  // as normalize_advantages (deep/advantages.hpp)
  }
  if (options_.discount_weighting) {
    for (int e = 0; e < batch_episodes_; ++e) {
      double gamma_t = 1.0;
      for (int t = episode_starts_[static_cast<size_t>(e)];
           t < episode_starts_[static_cast<size_t>(e) + 1]; ++t) {
        advantages_(t) *= gamma_t;
        gamma_t *= gamma;
      }
    }
  }
}

double Reinforce::policy_step(ReinforceUpdate& u) {
  const int n = batch_steps_;
  const double inv_n = 1.0 / n;
  double loss = 0.0, entropy = 0.0;
  policy_gradient_.setZero();
  for (int start = 0; start < n; start += kBlockColumns) {
    const int columns = std::min(kBlockColumns, n - start);
    const Eigen::MatrixXd& logits = policy_.forward(observations_.middleCols(start, kBlockColumns));
    output_gradient_.setZero();  // padding columns keep weight 0
    for (int j = 0; j < columns; ++j) {
      const int t = start + j;
      const auto a = static_cast<Eigen::Index>(actions_[static_cast<size_t>(t)]);
      const auto z = logits.col(j);
      const double max = z.maxCoeff();
      const double log_sum = max + std::log((z.array() - max).exp().sum());  // log Σ_i exp z_i
      probabilities_ = (z.array() - log_sum).exp();                          // π_i
      const double log_pi = z(a) - log_sum;                                  // log π(a_t|s_t)
      const double weight = advantages_(t) * inv_n;
      loss -= weight * log_pi;  // L = −(1/N) Σ_t A_t log π(a_t|s_t)
      entropy -= inv_n * probabilities_.dot((z.array() - log_sum).matrix());  // H = −Σ π log π
      // dL/dz_i = −(A_t/N) (1[i = a_t] − π_i)        (∂ log π(a)/∂z, deep/policy_heads.hpp)
      output_gradient_.col(j) = weight * probabilities_;
      output_gradient_(a, j) -= weight;
    }
    policy_.backward(output_gradient_);
    policy_gradient_ += policy_.gradients();
  }
  u.entropy = entropy;
  u.policy_grad_norm = policy_gradient_.norm();
  clipped_policy_gradient_ = policy_gradient_;
  if (options_.max_grad_norm > 0.0) {
    clip_gradient_norm(clipped_policy_gradient_, options_.max_grad_norm);
  }
  policy_optimizer_.step(policy_.parameters(), clipped_policy_gradient_);
  return loss;
}

double Reinforce::value_step() {
  const int n = batch_steps_;
  const double inv_n = 1.0 / n;
  double loss = 0.0;
  value_gradient_.setZero();
  for (int start = 0; start < n; start += kBlockColumns) {
    const int columns = std::min(kBlockColumns, n - start);
    const Eigen::MatrixXd& v = value_->forward(observations_.middleCols(start, kBlockColumns));
    value_output_gradient_.setZero();
    for (int j = 0; j < columns; ++j) {
      const double error = v(0, j) - returns_(start + j);
      loss += inv_n * error * error;                       // L_v = (1/N) Σ_t (v̂(s_t) − G_t)²
      value_output_gradient_(0, j) = 2.0 * inv_n * error;  // dL_v/dv̂
    }
    value_->backward(value_output_gradient_);
    value_gradient_ += value_->gradients();
  }
  clipped_value_gradient_ = value_gradient_;
  if (options_.max_grad_norm > 0.0) {
    clip_gradient_norm(clipped_value_gradient_, options_.max_grad_norm);
  }
  value_optimizer_->step(value_->parameters(), clipped_value_gradient_);
  return loss;
}

ReinforceUpdate Reinforce::update() {
  if (batch_episodes_ == 0) {
    throw std::logic_error("Reinforce::update: no episode in the batch (call run_episode())");
  }
  ReinforceUpdate u;
  u.episodes = batch_episodes_;
  u.steps = batch_steps_;
  double total = 0.0;
  for (int e = 0; e < batch_episodes_; ++e) total += episode_returns_[static_cast<size_t>(e)];
  u.mean_return = total / batch_episodes_;

  compute_returns_and_advantages();
  u.policy_loss = policy_step(u);
  if (value_) {
    for (int k = 0; k < options_.value_updates; ++k) {
      const double loss = value_step();
      if (k == 0) u.value_loss = loss;
    }
  }
  batch_steps_ = 0;
  batch_episodes_ = 0;
  return u;
}

TrainingChunk Reinforce::train(long long steps, Rng& rng) {
  const FlushDenormals flush;
  TrainingChunk chunk;
  const long long start = steps_done_;
  double policy_loss = 0.0, value_loss = 0.0, entropy = 0.0;
  while (steps_done_ - start < steps) {
    chunk.episode_returns.push_back(run_episode(rng));
    chunk.episode_ends.push_back(steps_done_);
    if (batch_episodes_ == options_.episodes_per_update) {
      const ReinforceUpdate u = update();
      ++chunk.stats.updates;
      policy_loss += u.policy_loss;
      value_loss += u.value_loss;
      entropy += u.entropy;
    }
  }
  chunk.steps = steps_done_ - start;
  if (chunk.stats.updates > 0) {
    const auto k = static_cast<double>(chunk.stats.updates);
    chunk.stats.policy_loss = policy_loss / k;
    chunk.stats.entropy = entropy / k;
    if (value_) chunk.stats.value_loss = value_loss / k;
  }
  return chunk;
}

}  // namespace rl::deep
