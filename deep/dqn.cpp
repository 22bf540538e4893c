#include "deep/dqn.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "deep/losses.hpp"
#include "deep/option_check.hpp"

namespace rl::deep {
namespace {

const DqnOptions& checked(const DqnOptions& o) {
  const OptionCheck check("DqnOptions");
  auto str = [](double v) { return fmt::format("{}", v); };
  if (o.layer_sizes.size() < 2) {
    check.fail("layer_sizes", fmt::format("{} sizes", o.layer_sizes.size()),
               "at least {inputs, actions}");
  }
  check.hidden_sizes("layer_sizes", o.layer_sizes);
  check.positive("learning_rate", o.learning_rate);
  check.at_least("batch_size", o.batch_size, 1);
  check.unit("gamma", o.gamma);
  check.at_least("buffer_size", o.buffer_size, o.batch_size);
  check.at_least("learning_starts", o.learning_starts, o.batch_size);
  check.at_least("train_frequency", o.train_frequency, 1);
  check.unit("epsilon_start", o.epsilon_start);
  check.unit("epsilon_end", o.epsilon_end);
  check.unit("exploration_fraction", o.exploration_fraction);
  check.at_least("total_steps", o.total_steps, 1);
  check.at_least("target_update_interval", o.target_update_interval, 1);
  if (!(o.tau > 0.0 && o.tau <= 1.0)) check.fail("tau", str(o.tau), "(0, 1]");
  check.positive("huber_delta", o.huber_delta);
  if (!(o.max_grad_norm >= 0.0)) {
    check.fail("max_grad_norm", str(o.max_grad_norm), "a number >= 0 (0: no clipping)");
  }
  check.at_least("n_step", o.n_step, 1);
  check.positive("adam_epsilon", o.adam_epsilon);
  return o;
}

// The network's layer sizes: the dueling network has one more output, V(s).
MlpOptions network_options(const DqnOptions& o) {
  MlpOptions m;
  m.layer_sizes = o.layer_sizes;  // ReLU hidden layers, identity output
  if (o.dueling) ++m.layer_sizes.back();
  return m;
}

PrioritizedReplayOptions per_options(const DqnOptions& o) {
  PrioritizedReplayOptions p = o.per;
  if (p.beta_steps == 0) p.beta_steps = o.total_steps;
  return p;
}

Eigen::Map<const Eigen::VectorXd> as_column(std::span<const double> v) {
  return {v.data(), static_cast<Eigen::Index>(v.size())};
}

}  // namespace

// ---- the dueling aggregation (Wang et al. 2016, eq. 9) --------------------------------------

void dueling_combine(const Eigen::Ref<const Eigen::MatrixXd>& streams, Eigen::MatrixXd& q) {
  const Eigen::Index actions = streams.rows() - 1;
  q.resize(actions, streams.cols());
  for (Eigen::Index j = 0; j < streams.cols(); ++j) {
    const double v = streams(0, j);
    const auto advantages = streams.col(j).tail(actions);
    q.col(j) = (v - advantages.mean()) + advantages.array();  // V + A(a) − mean A
  }
}

void dueling_backward(const Eigen::Ref<const Eigen::MatrixXd>& dq, Eigen::MatrixXd& dstreams) {
  const Eigen::Index actions = dq.rows();
  dstreams.resize(actions + 1, dq.cols());
  for (Eigen::Index j = 0; j < dq.cols(); ++j) {
    const double sum = dq.col(j).sum();
    dstreams(0, j) = sum;  // ∂Q(a)/∂V = 1
    dstreams.col(j).tail(actions) =
        dq.col(j).array() - sum / actions;  // ∂Q(a)/∂A(b) = [a=b] − 1/|A|
  }
}

// ---- Dqn -------------------------------------------------------------------------------------

Dqn::Dqn(const DqnOptions& options, Rng& rng)
    : options_(checked(options)),
      num_actions_(options.layer_sizes.back()),
      online_(network_options(options), rng),
      target_(online_),
      optimizer_(online_.num_parameters(),
                 {.learning_rate = options.learning_rate, .epsilon = options.adam_epsilon}),
      n_step_(options.layer_sizes.front(), options.n_step, options.gamma),
      batch_(options.layer_sizes.front(), options.batch_size),
      epsilon_(epsilon_at(0)) {
  const int obs_size = options.layer_sizes.front();
  if (options.prioritized) {
    prioritized_ =
        std::make_unique<PrioritizedReplay>(options.buffer_size, obs_size, per_options(options));
  } else {
    uniform_ = std::make_unique<ReplayBuffer>(options.buffer_size, obs_size);
  }
  resize_workspace(options.batch_size);
}

void Dqn::resize_workspace(int batch) {
  q_.resize(num_actions_, batch);
  next_q_target_.resize(num_actions_, batch);
  next_q_online_.resize(num_actions_, batch);
  loss_target_.resize(num_actions_, batch);
  mask_.resize(num_actions_, batch);
  dq_.resize(num_actions_, batch);
  dstreams_.resize(num_actions_ + 1, batch);
  y_.resize(batch);
  td_.resize(batch);
}

double Dqn::epsilon_at(long long step) const {
  const double span = options_.exploration_fraction * static_cast<double>(options_.total_steps);
  const double progress = span <= 0.0 ? 1.0 : static_cast<double>(step) / span;
  if (progress >= 1.0) return options_.epsilon_end;
  return options_.epsilon_start + (options_.epsilon_end - options_.epsilon_start) * progress;
}

const ReplayBuffer& Dqn::replay() const {
  return prioritized_ ? prioritized_->buffer() : *uniform_;
}

const Eigen::VectorXd& Dqn::q_values(std::span<const double> obs) const {
  if (static_cast<int>(obs.size()) != observation_size()) {
    throw std::invalid_argument(fmt::format("Dqn: observation has {} entries; the network takes {}",
                                            obs.size(), observation_size()));
  }
  const Eigen::VectorXd& out = online_.predict(as_column(obs), predict_buffer_);
  if (!options_.dueling) return out;
  q_single_.resize(num_actions_);
  q_single_ = (out(0) - out.tail(num_actions_).mean()) + out.tail(num_actions_).array();
  return q_single_;
}

int Dqn::greedy(std::span<const double> obs) const {
  const Eigen::VectorXd& q = q_values(obs);
  Eigen::Index best = 0;
  q.maxCoeff(&best);  // the first maximum
  return static_cast<int>(best);
}

int Dqn::act(std::span<const double> obs, Rng& rng) const {
  if (uniform01(rng) < epsilon_) return uniform_int(rng, num_actions_);
  return greedy(obs);
}

// ---- the targets, one function per variant --------------------------------------------------

void dqn_targets(const ReplayBatch& batch, const Eigen::MatrixXd& next_q_target,
                 Eigen::VectorXd& y) {
  y.resize(batch.size());
  for (int j = 0; j < batch.size(); ++j) {
    const double bootstrap = next_q_target.col(j).maxCoeff();  // max_a Q(s′, a; θ⁻)
    // y = r + γ^k (1 − terminated) · bootstrap: truncation does not stop the bootstrap.
    y(j) = batch.rewards(j) + batch.discounts(j) * (1.0 - batch.terminated(j)) * bootstrap;
  }
}

void double_dqn_targets(const ReplayBatch& batch, const Eigen::MatrixXd& next_q_online,
                        const Eigen::MatrixXd& next_q_target, Eigen::VectorXd& y) {
  y.resize(batch.size());
  for (int j = 0; j < batch.size(); ++j) {
    Eigen::Index a_star = 0;
    next_q_online.col(j).maxCoeff(&a_star);             // argmax by the online network …
    const double bootstrap = next_q_target(a_star, j);  // … evaluated by the target network
    y(j) = batch.rewards(j) + batch.discounts(j) * (1.0 - batch.terminated(j)) * bootstrap;
  }
}

// ---- DQN (Mnih et al. 2015, Algorithm 1) ------------------------------------------------------

DqnUpdate Dqn::observe(const Transition& t, Rng& rng) {
  store(t);  // into the replay memory D
  ++steps_;
  epsilon_ = epsilon_at(steps_);

  DqnUpdate u;
  if (steps_ >= options_.learning_starts && steps_ % options_.train_frequency == 0 &&
      replay_size() >= options_.batch_size) {
    sample_batch(rng);  // a random minibatch of transitions from D
    u = train_on(batch_);
    // Prioritized replay: p_j ← |δ_j| + ε for the transitions just replayed.
    if (prioritized_) prioritized_->update_priorities(batch_.indices, td_);
  }
  if (steps_ % options_.target_update_interval == 0) {  // every C steps: θ⁻ ← θ
    update_target();
    u.target_updated = true;
  }
  u.epsilon = epsilon_;
  return u;
}

DqnUpdate Dqn::train_on(const ReplayBatch& batch) {
  const int b = batch.size();
  if (q_.cols() != b) resize_workspace(b);
  compute_targets(batch, y_);         // y_j from θ⁻ on s′_j, before the pass on s_j
  forward_q(online_, batch.obs, q_);  // Q(s_j, ·; θ), cached for the backward pass

  // The loss on the actions taken only: Q(s_j, a_j; θ) against y_j, the other actions keep their
  // own value as target (no gradient). w_j = 1, or prioritized replay's importance weights.
  loss_target_ = q_;
  mask_.setZero();
  double sum_q = 0.0;
  for (int j = 0; j < b; ++j) {
    const int a = batch.actions[static_cast<std::size_t>(j)];
    loss_target_(a, j) = y_(j);
    mask_(a, j) = 1.0;
    td_(j) = y_(j) - q_(a, j);  // δ_j = y_j − Q(s_j, a_j; θ)
    sum_q += q_(a, j);
  }
  const LossWeighting weighting{.sample_weights = &batch.weights, .mask = &mask_};
  DqnUpdate u;
  u.loss = options_.loss == DqnLoss::huber
               ? huber_loss(q_, loss_target_, dq_, options_.huber_delta, weighting)
               : mse_loss(q_, loss_target_, dq_, weighting);

  // Backward pass and one Adam step on the (clipped) gradient.
  online_.backward(backward_q(dq_));
  u.grad_norm = options_.max_grad_norm > 0.0
                    ? clip_gradient_norm(online_.gradients(), options_.max_grad_norm)
                    : online_.gradients().norm();
  optimizer_.step(online_);
  ++updates_;

  u.trained = true;
  u.mean_q = sum_q / b;
  u.mean_target = y_.mean();
  u.epsilon = epsilon_;
  return u;
}

void Dqn::compute_targets(const ReplayBatch& batch, Eigen::VectorXd& targets) {
  if (q_.cols() != batch.size()) resize_workspace(batch.size());
  forward_q(target_, batch.next_obs, next_q_target_);  // Q(s′, ·; θ⁻)
  if (options_.targets_function) {
    forward_q(online_, batch.next_obs, next_q_online_);  // Q(s′, ·; θ), for it to ignore or use
    options_.targets_function(batch, next_q_online_, next_q_target_, targets);
  } else if (options_.double_dqn) {
    forward_q(online_, batch.next_obs, next_q_online_);  // Q(s′, ·; θ)
    double_dqn_targets(batch, next_q_online_, next_q_target_, targets);
  } else {
    dqn_targets(batch, next_q_target_, targets);
  }
}

// ---- the variants' other places -------------------------------------------------------------

void Dqn::forward_q(Mlp& net, const Eigen::MatrixXd& obs, Eigen::MatrixXd& out) {
  const Eigen::MatrixXd& raw = net.forward(obs);
  if (options_.dueling) {
    dueling_combine(raw, out);  // Q = V + A − mean A
  } else {
    out = raw;
  }
}

const Eigen::MatrixXd& Dqn::backward_q(const Eigen::MatrixXd& dq) {
  if (!options_.dueling) return dq;
  dueling_backward(dq, dstreams_);
  return dstreams_;
}

void Dqn::store(const Transition& t) {
  // Through the n-step accumulator (with n = 1 it passes t on with discount γ).
  const int ready = n_step_.push(t);
  for (int i = 0; i < ready; ++i) {
    if (prioritized_) {
      prioritized_->add(n_step_.emitted(i), n_step_.emitted_discount(i));
    } else {
      uniform_->add(n_step_.emitted(i), n_step_.emitted_discount(i));
    }
  }
}

void Dqn::sample_batch(Rng& rng) {
  if (prioritized_) {
    prioritized_->sample(batch_, rng, annealed_beta(prioritized_->options(), steps_));
  } else {
    uniform_->sample(batch_, rng);
  }
}

void Dqn::update_target() {
  if (options_.tau >= 1.0) {
    target_.copy_from(online_);  // θ⁻ ← θ
  } else {
    target_.soft_update(online_, options_.tau);  // θ⁻ ← τ θ + (1 − τ) θ⁻
  }
}

void Dqn::load(const std::string& path) {
  online_.load_parameters(path);
  target_.copy_from(online_);
}

// ---- training loop ---------------------------------------------------------------------------

long long DqnTrainingResult::first_step_reaching(double threshold) const {
  for (const DqnEvaluation& e : evaluations) {
    if (e.mean_return >= threshold) return e.step;
  }
  return -1;
}

DqnEvaluation evaluate_greedy(const Dqn& agent, ControlEnvironment& env, int episodes, Rng& rng) {
  if (episodes < 1)
    throw InvalidOption(fmt::format("evaluate_greedy: episodes must be >= 1, got {}", episodes));
  DqnEvaluation e;
  e.returns.reserve(static_cast<std::size_t>(episodes));
  long long steps = 0;
  const double gamma = agent.options().gamma;
  double sum_start_q = 0.0;
  double sum_discounted = 0.0;
  for (int k = 0; k < episodes; ++k) {
    std::span<const double> obs = env.reset(rng);
    sum_start_q += agent.q_values(obs).maxCoeff();
    double total = 0.0;
    double discount = 1.0;
    for (;;) {
      const ControlStep s = env.step(agent.greedy(obs), rng);
      total += s.reward;
      sum_discounted += discount * s.reward;
      discount *= gamma;
      ++steps;
      if (s.terminated || s.truncated) break;
      obs = s.observation;
    }
    e.returns.push_back(total);
  }
  e.mean_return = 0.0;
  for (const double r : e.returns) e.mean_return += r;
  e.mean_return /= episodes;
  e.min_return = *std::min_element(e.returns.begin(), e.returns.end());
  e.max_return = *std::max_element(e.returns.begin(), e.returns.end());
  e.mean_length = static_cast<double>(steps) / episodes;
  e.mean_start_q = sum_start_q / episodes;
  e.mean_discounted_return = sum_discounted / episodes;
  return e;
}

DqnTrainingResult train_dqn(Dqn& agent, ControlEnvironment& env, ControlEnvironment& eval_env,
                            Rng& rng, const DqnTrainingOptions& options,
                            const DqnObservers& observers) {
  const long long total = options.steps > 0 ? options.steps : agent.options().total_steps;
  if (options.eval_every < 0) {
    throw InvalidOption(
        fmt::format("DqnTrainingOptions: eval_every must be >= 0, got {}", options.eval_every));
  }
  if (options.eval_episodes < 1) {
    throw InvalidOption(fmt::format("DqnTrainingOptions: eval_episodes must be >= 1, got {}",
                                    options.eval_episodes));
  }
  if (env.observation_size() != agent.observation_size() ||
      env.num_actions() != agent.num_actions()) {
    throw InvalidOption(fmt::format(
        "train_dqn: {} has {} observations and {} actions; the network takes {} and gives {}",
        env.name(), env.observation_size(), env.num_actions(), agent.observation_size(),
        agent.num_actions()));
  }
  const FlushDenormals flush;
  DqnTrainingResult result;
  // The environment's observation buffer is overwritten by step(), so s is kept in a copy.
  Eigen::VectorXd obs = as_column(env.reset(rng));
  const std::span<const double> obs_view(obs.data(), static_cast<std::size_t>(obs.size()));
  double episode_return = 0.0;
  int episode_length = 0;
  int evaluations = 0;
  for (long long step = 1; step <= total; ++step) {
    const int a = agent.act(obs_view, rng);
    const ControlStep s = env.step(a, rng);
    const DqnUpdate u = agent.observe({.obs = obs_view,
                                       .action = a,
                                       .reward = s.reward,
                                       .next_obs = s.observation,
                                       .terminated = s.terminated,
                                       .truncated = s.truncated},
                                      rng);
    episode_return += s.reward;
    ++episode_length;
    if (observers.on_step) {
      observers.on_step({.step = step,
                         .episode = result.episodes,
                         .action = a,
                         .reward = s.reward,
                         .update = &u});
    }
    if (s.terminated || s.truncated) {
      result.episode_returns.push_back(episode_return);
      result.episode_ends.push_back(step);
      if (observers.on_episode) {
        observers.on_episode({.episode = result.episodes,
                              .step = step,
                              .total_reward = episode_return,
                              .length = episode_length,
                              .terminated = s.terminated,
                              .epsilon = agent.epsilon()});
      }
      ++result.episodes;
      episode_return = 0.0;
      episode_length = 0;
      obs = as_column(env.reset(rng));
    } else {
      obs = as_column(s.observation);
    }
    result.steps = step;
    if (options.eval_every > 0 && step % options.eval_every == 0) {
      Rng eval_rng = make_rng(options.eval_seed, static_cast<std::uint64_t>(evaluations++));
      DqnEvaluation e = evaluate_greedy(agent, eval_env, options.eval_episodes, eval_rng);
      e.step = step;
      if (observers.on_evaluation) observers.on_evaluation(e);
      const bool done = e.mean_return >= options.stop_at_return;
      result.evaluations.push_back(std::move(e));
      if (done) break;
    }
  }
  return result;
}

}  // namespace rl::deep
