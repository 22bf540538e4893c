// Maximum-entropy inverse reinforcement learning (Ziebart, Maas, Bagnell & Dey 2008, "Maximum
// Entropy Inverse Reinforcement Learning", Algorithm 1).
//
// A reward linear in state features, r(s) = θᵀφ(s). Paths of at most T states are exponentially
// more likely the more reward they collect, P(ζ) ∝ exp(θᵀf_ζ) with f_ζ = Σ_{s∈ζ} φ(s); θ is the
// maximum-likelihood fit to the demonstrations. One iteration:
//
//   backward pass   V_{T−1}(s) = r(s);   for t = T−2 … 0:
//                     Q_t(s,a) = log Σ_s' p(s'|s,a) exp V_{t+1}(s')        (log Z_{a_ij} − r(s))
//                     V_t(s)   = r(s) + log Σ_a exp Q_t(s,a)                (log Z_{s_i})
//                     π_t(a|s) = exp(Q_t(s,a) − V_t(s) + r(s))
//   forward pass    D_0 = the demonstrations' start distribution
//                     D_{t+1}(s') = Σ_s Σ_a D_t(s) π_t(a|s) p(s'|s,a)   (s not terminal)
//                     D(s) = Σ_t D_t(s)                                     (visitation frequency)
//   gradient        ∇L(θ) = f̃ − Σ_s D(s) φ(s)      (f̃: the demonstrations' mean feature count)
//   ascent          θ ← θ + η ∇L                    (plain), or
//                   |θ_k| ← |θ_k| exp(η sign(θ_k) ∇L_k)   (exponentiated, signs kept)
//
// Algorithm 1 keeps the local action probabilities of its last backward iteration for every step;
// here π_t depends on the steps left, which makes D exactly the visitation of paths of at most T
// states. Terminal states end a path: V_t(s) = r(s) there and they pass no mass on. All is in log
// space, so large rewards and long horizons do not overflow. With deterministic dynamics the
// gradient is exactly that of the demonstrations' mean log-likelihood
// L(θ) = mean_ζ Σ_t log π_t(a_t|s_t) = mean_ζ θᵀf_ζ − log Z(s_0), provided each demonstration ends
// in a terminal state or visits exactly T states (otherwise the missing tail counts against it).
// With stochastic dynamics it is the gradient of the paper's approximate path distribution for
// non-deterministic MDPs, P(ζ) ∝ exp(θᵀf_ζ) Π_t p(s_{t+1}|s_t,a_t), whose partition function the
// backward pass computes.
#pragma once

#include <functional>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "mdp/finite_mdp.hpp"
#include "tabular/irl_problem.hpp"

namespace rl::tabular {

enum class GradientStep { Plain, Exponentiated };

struct MaxEntIrlOptions {
  int horizon = 30;            // T, the most states a path visits, [1, 100000]
  double learning_rate = 0.1;  // η, (0, 1000]
  GradientStep step = GradientStep::Plain;
  int iterations = 200;  // gradient steps at most, [1, 10000000]
  double tolerance = 0;  // stop when the gap ‖f̃ − E_θ[f]‖ ≤ tolerance, [0, ∞)
  // θ₀, K entries; empty: zeros for Plain, −1 for Exponentiated (whose steps keep every sign and
  // so need θ₀ without zero entries).
  Eigen::VectorXd initial_theta{};
};

// Throws InvalidOption naming the option, its value and the allowed range.
void validate(const MaxEntIrlOptions& options);

// The backward pass's result: the time-dependent MaxEnt policy.
struct SoftPolicy {
  int horizon = 0;                // T
  int num_pairs = 0;              // the MDP's legal (s, a) pairs
  std::vector<double> log_probs;  // (T−1) × pairs: log π_t(a|s) at [t · pairs + pair(s, a)]
  Eigen::VectorXd log_partition;  // V_0(s) = log Z(s), the soft value of starting in s

  double log_prob(int t, int pair) const {
    return log_probs[static_cast<std::size_t>(t) * static_cast<std::size_t>(num_pairs) +
                     static_cast<std::size_t>(pair)];
  }
};

// Backward pass for the state reward r (one entry per state) over horizon T ≥ 1.
SoftPolicy maxent_backward_pass(const mdp::FiniteMdp& mdp, const Eigen::VectorXd& reward,
                                int horizon);

struct StateVisitation {
  Eigen::MatrixXd per_step;  // S × T: column t is D_t
  Eigen::VectorXd total;     // D(s) = Σ_t D_t(s)
};

// Forward pass of `policy` from the start distribution d0 (one entry per state).
StateVisitation maxent_forward_pass(const mdp::FiniteMdp& mdp, const SoftPolicy& policy,
                                    const Eigen::VectorXd& d0);

// f̃ = mean over the demonstrations of Σ_{s∈ζ} φ(s).
Eigen::VectorXd empirical_feature_counts(const Eigen::MatrixXd& features,
                                         std::span<const Demonstration> demos);

// mean over the demonstrations of Σ_t log π_t(a_t|s_t), the log-likelihood of their actions.
double demonstrations_log_likelihood(const mdp::FiniteMdp& mdp, const SoftPolicy& policy,
                                     std::span<const Demonstration> demos);

// What one iteration saw at θ (before its step).
struct MaxEntIrlIteration {
  int iteration = 0;                 // 0, 1, ...
  Eigen::VectorXd theta;             // θ at which the passes ran
  Eigen::VectorXd learner_features;  // E_θ[f] = Σ_s D(s) φ(s)
  Eigen::VectorXd gradient;          // f̃ − E_θ[f]
  double gap = 0.0;                  // ‖f̃ − E_θ[f]‖₂
  double log_likelihood = 0.0;       // mean_ζ Σ_t log π_t(a_t|s_t)
};

// The gradient and what goes with it at θ, without a step (for tests and lessons).
MaxEntIrlIteration maxent_evaluate(const mdp::FiniteMdp& mdp, const Eigen::MatrixXd& features,
                                   std::span<const Demonstration> demos,
                                   const Eigen::VectorXd& theta, int horizon);

// MaxEnt IRL one gradient step at a time. Validates everything in the constructor and holds its
// buffers, so a step allocates nothing inside the passes. Keeps a pointer to `mdp`, which must
// outlive it; the features and demonstrations are copied.
class MaxEntIrl {
 public:
  MaxEntIrl(const mdp::FiniteMdp& mdp, Eigen::MatrixXd features,
            std::vector<Demonstration> demonstrations, const MaxEntIrlOptions& options = {});

  // Backward pass, forward pass and gradient at the current θ, then one ascent step. Returns what
  // it saw before the step.
  MaxEntIrlIteration step();

  const Eigen::VectorXd& theta() const { return theta_; }
  Eigen::VectorXd reward() const { return features_ * theta_; }  // r(s) = θᵀφ(s)
  const SoftPolicy& policy() const { return policy_; }           // of the last step's θ
  const StateVisitation& visitation() const { return visitation_; }
  const Eigen::VectorXd& expert_features() const { return expert_features_; }  // f̃
  const Eigen::VectorXd& start_distribution() const { return d0_; }
  int iterations_done() const { return iteration_; }

 private:
  const mdp::FiniteMdp* mdp_;
  Eigen::MatrixXd features_;
  std::vector<Demonstration> demos_;
  MaxEntIrlOptions options_;
  Eigen::VectorXd theta_;
  Eigen::VectorXd expert_features_;
  Eigen::VectorXd d0_;
  SoftPolicy policy_;
  StateVisitation visitation_;
  Eigen::VectorXd reward_;  // buffer: Φθ
  Eigen::VectorXd next_v_;  // buffer: V_{t+1}
  Eigen::VectorXd v_;       // buffer: V_t
  Eigen::VectorXd q_;       // buffer: Q_t(s, ·) per pair
  int iteration_ = 0;
};

using MaxEntIrlObserver = std::function<void(const MaxEntIrlIteration&)>;

struct MaxEntIrlResult {
  Eigen::VectorXd theta;                    // the last θ
  Eigen::VectorXd reward;                   // Φθ
  SoftPolicy policy;                        // the MaxEnt policy of the last evaluated θ
  std::vector<MaxEntIrlIteration> history;  // every iteration
  bool converged = false;                   // the gap fell to the tolerance
};

// Runs MaxEntIrl for options.iterations steps, or until the gap is at most options.tolerance
// (the θ of that evaluation is returned and no step is taken from it).
MaxEntIrlResult maxent_irl(const mdp::FiniteMdp& mdp, const Eigen::MatrixXd& features,
                           std::span<const Demonstration> demos,
                           const MaxEntIrlOptions& options = {},
                           const MaxEntIrlObserver& observer = {});

}  // namespace rl::tabular
