// Policy heads: the distribution a policy network's output parameterises, for policy gradients
// (REINFORCE, A2C, PPO) and actor-critic methods (SAC). Each head gives, per sample,
//   - log π(a|s), the log-probability of an action,
//   - the entropy H(π(·|s)),
//   - sampling with rl::Rng,
//   - ∂ log π(a|s) / ∂(head input), so a learner can turn a loss such as
//       L = −(1/N) Σ_j A_j log π(a_j|s_j)
//     into dL/d(network output) (column j scaled by −A_j/N) and call Mlp::backward().
//
// Layout: COLUMN PER SAMPLE, as in deep/mlp.hpp. A batch of N samples is a matrix with N columns;
// per-sample results (log-probs, entropies) are Eigen::VectorXd with N entries.
//
// Every function validates its inputs and throws rl::InvalidOption naming the function and the
// problem: mismatched shapes, an empty batch, NaN or infinite inputs, an action out of range.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/types.hpp"

namespace rl::deep {

// ================================ Categorical (softmax) =================================
//
// Logits Z (K×N, K actions): π(i | s_j) = softmax(Z_·j)_i = exp Z_ij / Σ_k exp Z_kj.
// Optional mask (K×N of 0/1, as in deep/losses.hpp): masked (illegal) actions get probability 0
// and are excluded from every sum; each column needs at least one legal action. Masked entries
// of every gradient are exactly 0.

// The K×N matrix of log π(i | s_j) (−∞ at masked entries); the stable log_softmax of
// deep/losses.hpp.
Eigen::MatrixXd categorical_log_probs(const Eigen::Ref<const Eigen::MatrixXd>& logits,
                                      const Eigen::MatrixXd* mask = nullptr);

// log π(a_j | s_j) = Z_{a_j j} − log Σ_k exp Z_kj, one entry per column.
// Throws rl::InvalidOption if actions.size() ≠ N, an action is outside [0, K) or masked.
Eigen::VectorXd categorical_log_prob(const Eigen::Ref<const Eigen::MatrixXd>& logits,
                                     const std::vector<Action>& actions,
                                     const Eigen::MatrixXd* mask = nullptr);

// ∂ log π(a_j | s_j) / ∂Z_ij = 1[i = a_j] − π(i | s_j)          (K×N; masked entries 0)
Eigen::MatrixXd categorical_log_prob_gradient(const Eigen::Ref<const Eigen::MatrixXd>& logits,
                                              const std::vector<Action>& actions,
                                              const Eigen::MatrixXd* mask = nullptr);

// H_j = −Σ_i π(i|s_j) log π(i|s_j), in nats (terms with π = 0 count 0), one entry per column.
Eigen::VectorXd categorical_entropy(const Eigen::Ref<const Eigen::MatrixXd>& logits,
                                    const Eigen::MatrixXd* mask = nullptr);

// ∂H_j / ∂Z_ij = −π_i (log π_i + H_j)        (K×N; for an entropy bonus c2·H as in PPO)
// From ∂ log π_k/∂Z_i = 1[k = i] − π_i: ∂H/∂Z_i = −Σ_k π_k (1[k=i] − π_i)(log π_k + 1).
Eigen::MatrixXd categorical_entropy_gradient(const Eigen::Ref<const Eigen::MatrixXd>& logits,
                                             const Eigen::MatrixXd* mask = nullptr);

// One action per column by inversion of the CDF: one uniform01 draw u per column, and the
// smallest legal i with u < Σ_{k≤i} π_k (the last legal action if rounding leaves u above the
// total). Columns are sampled in order, so a seed gives the same actions everywhere.
std::vector<Action> categorical_sample(const Eigen::Ref<const Eigen::MatrixXd>& logits, Rng& rng,
                                       const Eigen::MatrixXd* mask = nullptr);

// ============================== Diagonal Gaussian =======================================
//
// Mean μ and log σ (both D×N, D action dimensions): u ~ N(μ, diag σ²), σ = exp(log σ).
//   - state-dependent log σ: the network outputs it, one column per sample;
//   - state-independent log σ (a parameter vector, as in PPO's continuous control): the caller
//     passes the same column N times, log_std = v.replicate(1, N), and sums the log σ gradient
//     over the columns (gradient.rowwise().sum()) to get ∂/∂v.
//
// Tanh squashing (Squash::tanh, as in SAC, Haarnoja et al. 2018, Appendix C): the action is
// a = tanh(u), in (−1, 1)^D. Its density follows from the change of variables a = tanh(u),
// da/du = 1 − tanh²(u):
//   log p(a) = log N(u; μ, σ) − Σ_i log(1 − tanh²(u_i))
// and log(1 − tanh²(u)) is computed without cancellation (Spinning Up's SAC) as
//   log(1 − tanh²(u)) = 2 (log 2 − u − softplus(−2u)),     softplus(x) = log(1 + eˣ),
// from 1 − tanh²(u) = 4 / (eᵘ + e⁻ᵘ)² = 4 e⁻²ᵘ / (1 + e⁻²ᵘ)².
//
// Every function takes the PRE-squash value u (D×N), which the sampler returns alongside a:
// tanh cannot be inverted accurately near ±1, so a learner stores u with each transition. Without
// squashing u is the action itself.

enum class Squash { none, tanh };

// One standard normal draw by the Box–Muller transform (Box & Muller 1958) from two uniform01
// draws u1, u2 (always exactly two, so the stream position is predictable):
//   z = √(−2 log(1 − u1)) · cos(2π u2)
// (1 − u1 lies in (0, 1], so the logarithm is finite; the paired sine value is not used).
double standard_normal(Rng& rng);

struct GaussianSample {
  Eigen::MatrixXd raw;       // u = μ + σ ⊙ ε, ε ~ N(0, I) (D×N)
  Eigen::MatrixXd action;    // a = u, or tanh(u) with Squash::tanh (D×N)
  Eigen::VectorXd log_prob;  // log p(a) of each column (with the tanh correction if squashed)
};

// Samples one action per column: ε_ij = standard_normal(rng), column by column, row by row.
GaussianSample gaussian_sample(const Eigen::Ref<const Eigen::MatrixXd>& mean,
                               const Eigen::Ref<const Eigen::MatrixXd>& log_std, Rng& rng,
                               Squash squash = Squash::none);

// log p of each column, with z = (u − μ)/σ:
//   log N(u; μ, σ) = Σ_i [ −½ z_i² − log σ_i − ½ log 2π ]
// minus Σ_i 2 (log 2 − u_i − softplus(−2u_i)) with Squash::tanh.
Eigen::VectorXd gaussian_log_prob(const Eigen::Ref<const Eigen::MatrixXd>& mean,
                                  const Eigen::Ref<const Eigen::MatrixXd>& log_std,
                                  const Eigen::Ref<const Eigen::MatrixXd>& raw,
                                  Squash squash = Squash::none);

// ∂ log p / ∂μ and ∂ log p / ∂ log σ at a fixed u (the score function of REINFORCE and PPO):
//   ∂/∂μ_i     = z_i / σ_i = (u_i − μ_i) / σ_i²
//   ∂/∂log σ_i = z_i² − 1
// The tanh correction depends on u only, so these hold with and without squashing.
struct GaussianGradient {
  Eigen::MatrixXd mean;     // D×N
  Eigen::MatrixXd log_std;  // D×N
};
GaussianGradient gaussian_log_prob_gradient(const Eigen::Ref<const Eigen::MatrixXd>& mean,
                                            const Eigen::Ref<const Eigen::MatrixXd>& log_std,
                                            const Eigen::Ref<const Eigen::MatrixXd>& raw);

// Entropy of N(μ, diag σ²) per column: H = Σ_i (log σ_i + ½ log(2πe)); ∂H/∂log σ_i = 1,
// ∂H/∂μ = 0. With tanh squashing the entropy has no closed form: SAC estimates it by −log p(a)
// of sampled actions, and this function gives the entropy of the pre-squash Gaussian.
Eigen::VectorXd gaussian_entropy(const Eigen::Ref<const Eigen::MatrixXd>& log_std);

}  // namespace rl::deep
