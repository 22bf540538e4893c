#include "deep/dynamics_ensemble.hpp"

#include <cmath>
#include <utility>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "deep/losses.hpp"
#include "deep/option_check.hpp"

namespace rl::deep {

// ---- TransitionDataset ----

TransitionDataset::TransitionDataset(int state_size, int action_size)
    : n_(state_size), d_(action_size) {
  if (state_size < 1 || action_size < 1)
    throw InvalidOption(
        fmt::format("TransitionDataset: state size {} and action size {} must be >= 1", state_size,
                    action_size));
}

void TransitionDataset::add(std::span<const double> s, std::span<const double> a,
                            std::span<const double> s2) {
  if (s.size() != static_cast<std::size_t>(n_) || s2.size() != static_cast<std::size_t>(n_) ||
      a.size() != static_cast<std::size_t>(d_))
    throw InvalidOption(
        fmt::format("TransitionDataset::add: sizes {}, {}, {}; the dataset holds states of {} and "
                    "actions of {}",
                    s.size(), a.size(), s2.size(), n_, d_));
  const auto keep = [](std::vector<double>& v, std::span<const double> x, std::size_t at) {
    if (v.size() < at + x.size()) v.resize(std::max(2 * v.size(), at + x.size()));
    std::copy(x.begin(), x.end(), v.begin() + static_cast<std::ptrdiff_t>(at));
  };
  const auto col = static_cast<std::size_t>(size_);
  keep(states_, s, col * static_cast<std::size_t>(n_));
  keep(actions_, a, col * static_cast<std::size_t>(d_));
  keep(next_states_, s2, col * static_cast<std::size_t>(n_));
  ++size_;
}

Eigen::Map<const Eigen::MatrixXd> TransitionDataset::states() const {
  return {states_.data(), n_, size_};
}
Eigen::Map<const Eigen::MatrixXd> TransitionDataset::actions() const {
  return {actions_.data(), d_, size_};
}
Eigen::Map<const Eigen::MatrixXd> TransitionDataset::next_states() const {
  return {next_states_.data(), n_, size_};
}

// ---- normalisation ----

namespace {

// Per-row mean and population standard deviation; σ < 1e-8 becomes 1 (a constant component).
void row_statistics(const Eigen::Ref<const Eigen::MatrixXd>& x, Eigen::VectorXd& mean,
                    Eigen::VectorXd& stddev) {
  mean = x.rowwise().mean();
  stddev = ((x.colwise() - mean).array().square().rowwise().sum() / static_cast<double>(x.cols()))
               .sqrt()
               .matrix();
  for (Eigen::Index i = 0; i < stddev.size(); ++i)
    if (!(stddev(i) >= 1e-8)) stddev(i) = 1.0;
}

}  // namespace

Normalization compute_normalization(const TransitionDataset& data) {
  if (data.size() == 0) throw InvalidOption("compute_normalization: the dataset is empty");
  const int n = data.state_size(), d = data.action_size();
  Eigen::MatrixXd inputs(n + d, data.size());
  inputs.topRows(n) = data.states();
  inputs.bottomRows(d) = data.actions();
  Normalization norm;
  row_statistics(inputs, norm.input_mean, norm.input_std);
  row_statistics(data.next_states() - data.states(), norm.delta_mean, norm.delta_std);
  return norm;
}

// ---- DynamicsEnsemble ----

DynamicsEnsemble::DynamicsEnsemble(int state_size, int action_size,
                                   const DynamicsEnsembleOptions& o, Rng& rng)
    : n_(state_size), d_(action_size), options_(o) {
  const OptionCheck check("DynamicsEnsembleOptions");
  check.at_least("members", o.members, 1);
  check.hidden_sizes("hidden", o.hidden);
  check.positive("learning_rate", o.learning_rate);
  check.at_least("batch_size", o.batch_size, 1);
  if (state_size < 1 || action_size < 1)
    throw InvalidOption(
        fmt::format("DynamicsEnsemble: state size {} and action size {} must be >= 1", state_size,
                    action_size));
  const MlpOptions net{.layer_sizes = mlp_layer_sizes(n_ + d_, o.hidden, n_),
                       .hidden = o.activation,
                       .output = Activation::identity,
                       .activations = {}};
  for (int k = 0; k < o.members; ++k) {
    nets_.emplace_back(net, rng);
    optimizers_.emplace_back(nets_.back().num_parameters(),
                             AdamOptions{.learning_rate = o.learning_rate});
  }
  norm_ = {.input_mean = Eigen::VectorXd::Zero(n_ + d_),
           .input_std = Eigen::VectorXd::Ones(n_ + d_),
           .delta_mean = Eigen::VectorXd::Zero(n_),
           .delta_std = Eigen::VectorXd::Ones(n_)};
}

void DynamicsEnsemble::set_normalization(const Normalization& norm) {
  if (norm.input_mean.size() != n_ + d_ || norm.input_std.size() != n_ + d_ ||
      norm.delta_mean.size() != n_ || norm.delta_std.size() != n_)
    throw InvalidOption(fmt::format(
        "DynamicsEnsemble::set_normalization: the statistics must have {} input and {} state "
        "entries",
        n_ + d_, n_));
  norm_ = norm;
}

void DynamicsEnsemble::normalize_inputs(const Eigen::Ref<const Eigen::MatrixXd>& states,
                                        const Eigen::Ref<const Eigen::MatrixXd>& actions,
                                        Eigen::MatrixXd& out) const {
  out.resize(n_ + d_, states.cols());  // no allocation at an unchanged size
  out.topRows(n_) = ((states.colwise() - norm_.input_mean.head(n_)).array().colwise() /
                     norm_.input_std.head(n_).array())
                        .matrix();
  out.bottomRows(d_) = ((actions.colwise() - norm_.input_mean.tail(d_)).array().colwise() /
                        norm_.input_std.tail(d_).array())
                           .matrix();
}

void DynamicsEnsemble::predict(int member, const Eigen::Ref<const Eigen::MatrixXd>& states,
                               const Eigen::Ref<const Eigen::MatrixXd>& actions,
                               Eigen::Ref<Eigen::MatrixXd> next) {
  normalize_inputs(states, actions, input_);
  const Eigen::MatrixXd& delta = nets_[static_cast<std::size_t>(member)].forward(input_);
  next = states +
         ((delta.array().colwise() * norm_.delta_std.array()).colwise() + norm_.delta_mean.array())
             .matrix();
}

EnsembleTraining DynamicsEnsemble::train(const TransitionDataset& data, int gradient_steps,
                                         Rng& rng) {
  if (data.state_size() != n_ || data.action_size() != d_ || data.size() == 0)
    throw InvalidOption(fmt::format(
        "DynamicsEnsemble::train: a dataset of {} transitions of sizes {}/{}; the ensemble needs "
        "at least one of sizes {}/{}",
        data.size(), data.state_size(), data.action_size(), n_, d_));
  norm_ = compute_normalization(data);
  const int b = options_.batch_size;
  batch_states_.resize(n_, b);
  batch_actions_.resize(d_, b);
  batch_next_.resize(n_, b);
  EnsembleTraining record;
  record.gradient_steps = gradient_steps;
  const auto states = data.states();
  const auto actions = data.actions();
  const auto next = data.next_states();
  for (int k = 0; k < members(); ++k) {
    Mlp& net = nets_[static_cast<std::size_t>(k)];
    double loss = 0.0;
    for (int step = 0; step < gradient_steps; ++step) {
      for (int j = 0; j < b; ++j) {
        const int i = uniform_int(rng, data.size());
        batch_states_.col(j) = states.col(i);
        batch_actions_.col(j) = actions.col(i);
        batch_next_.col(j) = next.col(i);
      }
      normalize_inputs(batch_states_, batch_actions_, input_);
      // The normalised target (s′ − s − μ_Δ) / σ_Δ.
      target_ = (((batch_next_ - batch_states_).colwise() - norm_.delta_mean).array().colwise() /
                 norm_.delta_std.array())
                    .matrix();
      loss = mse_loss(net.forward(input_), target_, gradient_);
      net.backward(gradient_);
      optimizers_[static_cast<std::size_t>(k)].step(net);
      if (step == 0) record.first_losses.push_back(loss);
    }
    record.last_losses.push_back(loss);
  }
  return record;
}

double DynamicsEnsemble::normalized_loss(int member, const TransitionDataset& data) {
  normalize_inputs(data.states(), data.actions(), input_);
  target_ = (((data.next_states() - data.states()).colwise() - norm_.delta_mean).array().colwise() /
             norm_.delta_std.array())
                .matrix();
  return mse_loss(nets_[static_cast<std::size_t>(member)].forward(input_), target_, gradient_);
}

// ---- EnsembleModel ----

EnsembleModel::EnsembleModel(DynamicsEnsemble& ensemble, BatchReward reward)
    : ensemble_(ensemble), reward_(std::move(reward)) {
  if (!reward_) throw InvalidOption("EnsembleModel: the reward function is empty");
}

void EnsembleModel::step(const Eigen::Ref<const Eigen::MatrixXd>& states,
                         const Eigen::Ref<const Eigen::MatrixXd>& actions,
                         Eigen::Ref<Eigen::MatrixXd> next, Eigen::Ref<Eigen::VectorXd> rewards) {
  const Eigen::Index k_members = ensemble_.members();
  const Eigen::Index p = states.cols() / k_members;
  for (Eigen::Index k = 0; k < k_members; ++k)
    ensemble_.predict(static_cast<int>(k), states.middleCols(k * p, p),
                      actions.middleCols(k * p, p), next.middleCols(k * p, p));
  reward_(states, actions, next, rewards);
}

}  // namespace rl::deep
