// Deep Q-network (Mnih et al. 2015, "Human-level control through deep reinforcement learning",
// Algorithm 1) and its common extensions, for discrete actions on a ControlEnvironment.
//
// Q-learning (Sutton & Barto eq. 6.8) with a network Q(s, ·; θ), trained on mini-batches drawn
// from a replay memory, towards targets computed by a slowly updated copy θ⁻ (the target network):
//
//   y_j = r_j + γ^k_j (1 − terminated_j) max_a Q(s′_j, a; θ⁻)                         (DQN)
//   y_j = r_j + γ^k_j (1 − terminated_j) Q(s′_j, argmax_a Q(s′_j, a; θ); θ⁻)          (Double DQN)
//   L(θ) = (1/B) Σ_j w_j huber(Q(s_j, a_j; θ) − y_j)
//
// Only `terminated` stops the bootstrap: a time limit (`truncated`) ends the episode but s′ still
// has a future, so the target bootstraps from s′ (Pardo et al. 2018, "Time limits in RL").
// k_j = 1 for one-step transitions; with n-step returns r_j is R^(n) and k_j the steps summed
// (deep/n_step.hpp). w_j = 1 except with prioritized replay (deep/prioritized_replay.hpp).
//
// Plain DQN is observe() (store, sample, train_on, sync θ⁻ every C steps), train_on() (targets,
// the loss on the actions taken, one Adam step) and dqn_targets(). Each extension is one visible
// change at one named place:
//   - Double DQN (van Hasselt, Guez & Silver 2016, "Deep reinforcement learning with double
//     Q-learning"): double_dqn_targets(), the online network picks a′ and the target one
//     evaluates it, which removes most of max's overestimation bias;
//   - Dueling head (Wang et al. 2016, "Dueling network architectures for deep reinforcement
//     learning", eq. 9): a choice of network head, forward_q() / backward_q(). The last layer
//     outputs V(s) and A(s, ·), combined as Q(s, a) = V(s) + A(s, a) − (1/|A|) Σ_a′ A(s, a′)
//     (dueling_combine below). The two streams share the hidden layers (the paper gives each its
//     own fully connected layer as well); the combination is linear and has no parameters, so
//     its backward pass is two lines;
//   - prioritized replay (Schaul, Quan, Antonoglou & Silver 2016, "Prioritized experience
//     replay"): sample_batch() draws by priority and fills the importance weights w_j of the
//     loss, and observe() sets the sampled priorities from the new TD errors;
//   - n-step returns (Sutton & Barto §7.1): store() passes transitions through the n-step
//     accumulator, and the stored discount γ^k carries into the target;
//   - target network: θ⁻ ← τ θ + (1 − τ) θ⁻ every target_update_interval steps (update_target);
//     τ = 1 is the paper's hard copy every C steps, τ = 0.005 every step is Polyak averaging
//     (Lillicrap et al. 2016);
//   - Huber loss (or MSE) and gradient clipping by global norm; Adam.
//
// Behaviour: ε-greedy with ε decayed linearly from epsilon_start to epsilon_end over the first
// exploration_fraction · total_steps steps. Learning starts after learning_starts steps (the
// paper's "replay start size"), then one update every train_frequency steps.
//
// At a fixed batch size nothing is allocated per step: batches, targets, masks and gradients are
// members sized once, and the networks keep their own workspaces (deep/mlp.hpp).
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "deep/control_environment.hpp"
#include "deep/flush_denormals.hpp"
#include "deep/mlp.hpp"
#include "deep/n_step.hpp"
#include "deep/optimizers.hpp"
#include "deep/prioritized_replay.hpp"
#include "deep/replay_buffer.hpp"

namespace rl::deep {

enum class DqnLoss { huber, mse };

// A replacement for the targets (exercise 18 plugs its own in): y_j of a batch from
// Q(s′_j, ·; θ) (next_q_online) and Q(s′_j, ·; θ⁻) (next_q_target), A×B each; y has B entries.
using DqnTargetsFunction =
    std::function<void(const ReplayBatch& batch, const Eigen::MatrixXd& next_q_online,
                       const Eigen::MatrixXd& next_q_target, Eigen::VectorXd& y)>;

// The defaults are settings for CartPole-v1 within the usual ranges (Adam 2.5e-4 … 1e-3, replay
// 50k–100k, target copy every 500–1000 steps, ε 1 → 0.05 over 10–20% of the steps, learning from
// step 1000, one update of batch 64 per step). With them, greedy evaluation (100 episodes every
// 5,000 steps) reached an average of 475 within 100,000 steps for 5 of 5 seeds
// (benchmarks/dqn_bench.cpp, BM_SolveCartPole).
struct DqnOptions {
  // Network: {observation size, hidden…, actions}, ReLU hidden layers, linear output. With
  // dueling the last layer has actions + 1 outputs (V and the advantages).
  std::vector<int> layer_sizes = {4, 64, 64, 2};
  double learning_rate = 5e-4;  // Adam step size, > 0
  int batch_size = 64;          // ≥ 1
  double gamma = 0.99;          // discount in [0, 1]
  int buffer_size = 50000;      // replay capacity, ≥ batch_size
  int learning_starts = 1000;   // steps stored before the first update, ≥ batch_size
  int train_frequency = 1;      // one update every this many steps, ≥ 1
  // Linear ε schedule (per environment step).
  double epsilon_start = 1.0;         // in [0, 1]
  double epsilon_end = 0.05;          // in [0, 1]
  double exploration_fraction = 0.1;  // of total_steps, in [0, 1]; 0: ε = epsilon_end at once
  long long total_steps = 100000;     // the training budget the schedules refer to, ≥ 1
  // Target network: θ⁻ ← τ θ + (1 − τ) θ⁻ every target_update_interval steps.
  int target_update_interval = 500;  // C, ≥ 1
  double tau = 1.0;                  // in (0, 1]; 1: hard copy
  DqnLoss loss = DqnLoss::huber;
  double huber_delta = 1.0;     // > 0
  double max_grad_norm = 10.0;  // clip ‖∇θ L‖₂ to this; 0: no clipping
  bool double_dqn = false;
  bool dueling = false;
  bool prioritized = false;
  // With prioritized: α, β_0, ε of the replay; beta_steps 0 anneals β to 1 over total_steps.
  PrioritizedReplayOptions per = {.beta_steps = 0};
  int n_step = 1;              // ≥ 1
  double adam_epsilon = 1e-8;  // > 0
  // Empty (the default): dqn_targets, or double_dqn_targets. Set: this function computes the
  // targets instead, given both networks' outputs on s′ (double_dqn is then not consulted).
  DqnTargetsFunction targets_function = {};
};

// The dueling aggregation (Wang et al. 2016, eq. 9) for a batch: streams is (1 + A)×B with
// V in row 0 and A(·, a) in row 1 + a; q (A×B) gets Q(a) = V + A(a) − mean_a′ A(a′).
void dueling_combine(const Eigen::Ref<const Eigen::MatrixXd>& streams, Eigen::MatrixXd& q);
// Its backward pass: given G = dL/dQ (A×B), dL/dV = Σ_a G(a) and dL/dA(a) = G(a) − mean_a′ G(a′).
void dueling_backward(const Eigen::Ref<const Eigen::MatrixXd>& dq, Eigen::MatrixXd& dstreams);

// The targets y_j of a batch, one function per variant, from the networks' outputs on s′_j
// (A×B: row a, column j is Q(s′_j, a)). y is resized to the batch.
// DQN (Mnih et al. 2015): y_j = r_j + γ^k_j (1 − terminated_j) max_a Q(s′_j, a; θ⁻).
void dqn_targets(const ReplayBatch& batch, const Eigen::MatrixXd& next_q_target,
                 Eigen::VectorXd& y);
// Double DQN (van Hasselt et al. 2016, eq. 4): the online network selects, the target network
// evaluates: y_j = r_j + γ^k_j (1 − terminated_j) Q(s′_j, argmax_a Q(s′_j, a; θ); θ⁻) (the first
// of equal maxima).
void double_dqn_targets(const ReplayBatch& batch, const Eigen::MatrixXd& next_q_online,
                        const Eigen::MatrixXd& next_q_target, Eigen::VectorXd& y);

// What one update did.
struct DqnUpdate {
  bool trained = false;  // false: only stored (before learning_starts, or between updates)
  double loss = std::numeric_limits<double>::quiet_NaN();
  double mean_q = std::numeric_limits<double>::quiet_NaN();       // mean Q(s_j, a_j) of the batch
  double mean_target = std::numeric_limits<double>::quiet_NaN();  // mean y_j
  double grad_norm = std::numeric_limits<double>::quiet_NaN();  // ‖∇θ L‖₂ before clipping
  double epsilon = 0.0;                                         // the ε act() uses after this step
  bool target_updated = false;                                  // θ⁻ was updated after this step
};

class Dqn {
 public:
  // Validates the options (rl::InvalidOption naming the option and its range) and initialises the
  // online network from rng (He initialisation, deep/mlp.hpp); the target starts as its copy.
  Dqn(const DqnOptions& options, Rng& rng);

  // ---- acting ----
  // ε-greedy with the current ε: a uniformly random action with probability ε, else greedy().
  int act(std::span<const double> obs, Rng& rng) const;
  // argmax_a Q(obs, a; θ) (the first of equal values).
  int greedy(std::span<const double> obs) const;
  // Q(obs, ·; θ) (after the dueling combination). A reference valid until the next call.
  const Eigen::VectorXd& q_values(std::span<const double> obs) const;

  // ---- learning ----
  // Stores the transition (through the n-step accumulator), counts the step, and every
  // train_frequency steps from learning_starts on samples a batch and trains on it (train_on),
  // then updates the target network when its interval has come.
  DqnUpdate observe(const Transition& t, Rng& rng);
  // One gradient step on a given batch (the caller fills it; batch.size() may differ from
  // batch_size, which then reallocates the workspaces). Returns loss, mean Q, and writes the TD
  // errors y_j − Q(s_j, a_j) into td_errors() (prioritized replay uses them).
  DqnUpdate train_on(const ReplayBatch& batch);
  // The targets y_j of a batch (dqn_targets, or double_dqn_targets), with the current θ and θ⁻.
  void compute_targets(const ReplayBatch& batch, Eigen::VectorXd& targets);
  // θ⁻ ← τ θ + (1 − τ) θ⁻ (τ = 1: a copy).
  void update_target();

  // ---- state ----
  double epsilon() const { return epsilon_; }
  double epsilon_at(long long step) const;  // the linear schedule
  long long steps() const { return steps_; }
  long long updates() const { return updates_; }
  int num_actions() const { return num_actions_; }
  int observation_size() const { return options_.layer_sizes.front(); }
  const DqnOptions& options() const { return options_; }
  Mlp& online() { return online_; }
  const Mlp& online() const { return online_; }
  Mlp& target() { return target_; }
  const Mlp& target() const { return target_; }
  const Eigen::VectorXd& td_errors() const { return td_; }
  // The replay memory: the uniform buffer, or the prioritized replay's storage.
  const ReplayBuffer& replay() const;
  // The prioritized replay (its priorities and sum tree), or nullptr without prioritized.
  const PrioritizedReplay* prioritized_replay() const { return prioritized_.get(); }
  // The batch of the last update observe() made (its slots, weights and transitions).
  const ReplayBatch& last_batch() const { return batch_; }
  int replay_size() const { return replay().size(); }

  // The online network to / from a file (deep/mlp.hpp's format); load() also copies it to the
  // target network. Throws as Mlp::save / Mlp::load_parameters (a different architecture too).
  void save(const std::string& path) const { online_.save(path); }
  void load(const std::string& path);

 private:
  // The network head. forward_q: Q(s, ·) of a batch through `net` into out (the output itself,
  // or with dueling the combination of its V and A streams). backward_q: dL/d(output) of the
  // online network from dL/dQ (dq itself, or with dueling dueling_backward's into dstreams_).
  void forward_q(Mlp& net, const Eigen::MatrixXd& obs, Eigen::MatrixXd& out);
  const Eigen::MatrixXd& backward_q(const Eigen::MatrixXd& dq);
  // The replay: store() adds the transitions the n-step accumulator completes; sample_batch()
  // fills batch_ uniformly, or by priority with importance weights (prioritized).
  void store(const Transition& t);
  void sample_batch(Rng& rng);
  void resize_workspace(int batch);

  DqnOptions options_;
  int num_actions_;
  Mlp online_;
  Mlp target_;
  Adam optimizer_;
  std::unique_ptr<ReplayBuffer> uniform_;
  std::unique_ptr<PrioritizedReplay> prioritized_;
  NStepAccumulator n_step_;
  ReplayBatch batch_;
  long long steps_ = 0;
  long long updates_ = 0;
  double epsilon_;
  // Workspaces (sized for batch_size).
  Eigen::MatrixXd q_;              // A×B, Q(s_j, ·; θ)
  Eigen::MatrixXd next_q_target_;  // A×B, Q(s′_j, ·; θ⁻)
  Eigen::MatrixXd next_q_online_;  // A×B, Q(s′_j, ·; θ) (Double DQN)
  Eigen::MatrixXd loss_target_;    // A×B, Q with y_j at (a_j, j)
  Eigen::MatrixXd mask_;           // A×B, 1 at (a_j, j)
  Eigen::MatrixXd dq_;             // A×B, dL/dQ
  Eigen::MatrixXd dstreams_;       // (A+1)×B, dL/d(V, A) (dueling)
  Eigen::VectorXd y_;              // B targets
  Eigen::VectorXd td_;             // B TD errors
  mutable PredictBuffer predict_buffer_;
  mutable Eigen::VectorXd q_single_;
};

// ---- the training loop ---------------------------------------------------------------------

struct DqnStepInfo {
  long long step = 0;  // 1-based environment step
  int episode = 0;     // 0-based episode of this step
  int action = 0;
  double reward = 0.0;
  const DqnUpdate* update = nullptr;
};

struct DqnEpisodeInfo {
  int episode = 0;     // 0-based
  long long step = 0;  // environment steps so far (including this episode)
  double total_reward = 0.0;
  int length = 0;
  bool terminated = false;
  double epsilon = 0.0;  // at the end of the episode
};

struct DqnEvaluation {
  long long step = 0;        // training steps done before the evaluation
  double mean_return = 0.0;  // over the episodes, greedy (ε = 0)
  double min_return = 0.0;
  double max_return = 0.0;
  double mean_length = 0.0;
  // Overestimation (van Hasselt et al. 2016, Fig. 3): the network's estimate of the start
  // states, mean max_a Q(s_0, a; θ), against what the greedy policy actually got from them,
  // the mean discounted return Σ_t γ^t r_{t+1} (γ the agent's).
  double mean_start_q = 0.0;
  double mean_discounted_return = 0.0;
  std::vector<double> returns;
};

struct DqnTrainingOptions {
  long long steps = 0;          // environment steps; 0: the agent's total_steps
  int eval_every = 5000;        // greedy evaluation every this many steps; 0: never
  int eval_episodes = 100;      // episodes per evaluation, ≥ 1
  std::uint64_t eval_seed = 0;  // evaluation k draws its start states from make_rng(eval_seed, k)
  // Stop after the first evaluation whose mean return is ≥ this (e.g. 475 for CartPole).
  double stop_at_return = std::numeric_limits<double>::infinity();
};

struct DqnObservers {
  std::function<void(const DqnStepInfo&)> on_step;
  std::function<void(const DqnEpisodeInfo&)> on_episode;
  std::function<void(const DqnEvaluation&)> on_evaluation;
};

struct DqnTrainingResult {
  long long steps = 0;
  int episodes = 0;
  std::vector<double> episode_returns;  // of the training (ε-greedy) episodes
  std::vector<long long> episode_ends;  // the step at which each ended
  std::vector<DqnEvaluation> evaluations;
  // The step of the first evaluation with mean return ≥ threshold, or −1.
  long long first_step_reaching(double threshold) const;
};

// Runs `agent` on `env` for options.steps steps (the episode in progress at the end is left
// unfinished), evaluating greedily on `eval_env` (a separate instance, so evaluation does not
// disturb the training episode) every eval_every steps. Runs under FlushDenormals.
DqnTrainingResult train_dqn(Dqn& agent, ControlEnvironment& env, ControlEnvironment& eval_env,
                            Rng& rng, const DqnTrainingOptions& options = {},
                            const DqnObservers& observers = {});

// `episodes` greedy episodes (ε = 0) of `agent` on `env`, start states from rng.
DqnEvaluation evaluate_greedy(const Dqn& agent, ControlEnvironment& env, int episodes, Rng& rng);

}  // namespace rl::deep
