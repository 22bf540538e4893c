// An ensemble of neural-network dynamics models (Nagabandi, Kahn, Fearing & Levine 2018, "Neural
// network dynamics for model-based deep reinforcement learning with model-free fine-tuning",
// §IV.A; the ensemble as in PETS, Chua, Calandra, McAllister & Levine 2018, with deterministic
// heads). Each member is an MLP f_θk that predicts the CHANGE of the state from normalised inputs:
//
//   x = ((s, a) − μ_x) / σ_x,     Δ̂ = f_θk(x),     ŝ′ = s + μ_Δ + σ_Δ ⊙ Δ̂
//   L(θk) = (1/B) Σ_j ‖ f_θk(x_j) − (s′_j − s_j − μ_Δ) / σ_Δ ‖²      (Adam, mini-batches of B)
//
// with μ_x, σ_x, μ_Δ, σ_Δ the per-component means and (population) standard deviations of the
// inputs and of the targets s′ − s over all the transitions collected so far (a component with
// σ < 1e-8 uses σ = 1). The members differ by their initial weights and by the order of their
// mini-batches (each draws its own, uniformly with replacement: a bootstrap of the data, as PETS).
//
// EnsembleModel makes the ensemble a batched model for planning (deep/mpc_model.hpp) with one
// particle per member: member k steps columns [k·P, (k+1)·P), so a candidate's score is its
// return averaged over the members, each member propagating its own prediction for the whole
// horizon (PETS's TS∞). The reward is a known function of (s, a, s′), as in both papers.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <span>
#include <vector>

#include "deep/mlp.hpp"
#include "deep/mpc_model.hpp"
#include "deep/optimizers.hpp"

namespace rl::deep {

// Transitions (s, a, s′), stored column by column; grows by doubling (amortised, no allocation
// per transition on average).
class TransitionDataset {
 public:
  TransitionDataset(int state_size, int action_size);
  void add(std::span<const double> state, std::span<const double> action,
           std::span<const double> next_state);
  void clear() { size_ = 0; }
  int size() const { return size_; }
  int state_size() const { return n_; }
  int action_size() const { return d_; }
  // Views of the first size() columns.
  Eigen::Map<const Eigen::MatrixXd> states() const;       // n×N
  Eigen::Map<const Eigen::MatrixXd> actions() const;      // d×N
  Eigen::Map<const Eigen::MatrixXd> next_states() const;  // n×N

 private:
  int n_, d_;
  int size_ = 0;
  std::vector<double> states_, actions_, next_states_;
};

struct DynamicsEnsembleOptions {
  int members = 3;                           // K networks, >= 1
  std::vector<int> hidden = {64};            // hidden layers of each member
  Activation activation = Activation::relu;  // of the hidden layers (the output is linear)
  double learning_rate = 1e-3;               // Adam, > 0
  int batch_size = 64;                       // >= 1
};

// The normalisation statistics (all from the data).
struct Normalization {
  Eigen::VectorXd input_mean, input_std;  // of (s, a): n + d entries
  Eigen::VectorXd delta_mean, delta_std;  // of s′ − s: n entries
};

// Per-component means and standard deviations of the dataset's inputs (s, a) and of s′ − s.
// Throws rl::InvalidOption for an empty dataset.
Normalization compute_normalization(const TransitionDataset& data);

struct EnsembleTraining {
  int gradient_steps = 0;            // per member
  std::vector<double> first_losses;  // per member: the normalised MSE of its first mini-batch
  std::vector<double> last_losses;   // and of its last
};

class DynamicsEnsemble {
 public:
  // Validates the options (rl::InvalidOption naming the option) and initialises each member from
  // rng. The normalisation starts as the identity (means 0, stds 1).
  DynamicsEnsemble(int state_size, int action_size, const DynamicsEnsembleOptions& options,
                   Rng& rng);

  // Recomputes the normalisation from all of `data`, then takes `gradient_steps` Adam steps on
  // each member, on mini-batches drawn uniformly with replacement. The networks keep training
  // from where they were (as Nagabandi et al. do between iterations).
  EnsembleTraining train(const TransitionDataset& data, int gradient_steps, Rng& rng);

  // Member k's prediction of s′ for every column of states (n×B) and actions (d×B), written to
  // next (n×B). Allocates nothing while B stays the same.
  void predict(int member, const Eigen::Ref<const Eigen::MatrixXd>& states,
               const Eigen::Ref<const Eigen::MatrixXd>& actions, Eigen::Ref<Eigen::MatrixXd> next);
  // The mean squared error of member k's normalised prediction on the whole dataset (the loss
  // it is trained on).
  double normalized_loss(int member, const TransitionDataset& data);

  int members() const { return static_cast<int>(nets_.size()); }
  int state_size() const { return n_; }
  int action_size() const { return d_; }
  const Normalization& normalization() const { return norm_; }
  void set_normalization(const Normalization& norm);  // sizes checked
  Mlp& member(int k) { return nets_[static_cast<std::size_t>(k)]; }
  const DynamicsEnsembleOptions& options() const { return options_; }

 private:
  void normalize_inputs(const Eigen::Ref<const Eigen::MatrixXd>& states,
                        const Eigen::Ref<const Eigen::MatrixXd>& actions,
                        Eigen::MatrixXd& out) const;

  int n_, d_;
  DynamicsEnsembleOptions options_;
  std::vector<Mlp> nets_;
  std::vector<Adam> optimizers_;
  Normalization norm_;
  // Workspaces.
  Eigen::MatrixXd input_, target_, gradient_, batch_states_, batch_actions_, batch_next_;
};

// A known reward of a batch: rewards(j) = r(states(:, j), actions(:, j), next(:, j)).
using BatchReward = std::function<void(const Eigen::Ref<const Eigen::MatrixXd>& states,
                                       const Eigen::Ref<const Eigen::MatrixXd>& actions,
                                       const Eigen::Ref<const Eigen::MatrixXd>& next,
                                       Eigen::Ref<Eigen::VectorXd> rewards)>;

// The ensemble as a planning model: particles() = members, member k on columns [k·P, (k+1)·P).
class EnsembleModel final : public BatchModel {
 public:
  EnsembleModel(DynamicsEnsemble& ensemble, BatchReward reward);
  int state_size() const override { return ensemble_.state_size(); }
  int action_size() const override { return ensemble_.action_size(); }
  int particles() const override { return ensemble_.members(); }
  void step(const Eigen::Ref<const Eigen::MatrixXd>& states,
            const Eigen::Ref<const Eigen::MatrixXd>& actions, Eigen::Ref<Eigen::MatrixXd> next,
            Eigen::Ref<Eigen::VectorXd> rewards) override;

 private:
  DynamicsEnsemble& ensemble_;
  BatchReward reward_;
};

}  // namespace rl::deep
