// Losses for column-per-sample batches (see deep/mlp.hpp): each returns the loss of the batch and
// writes its gradient with respect to its input, ready for Mlp::backward().
//
// For a prediction P (K×N: N samples, K outputs), a target T, per-sample weights w_j and a mask
// m_ij ∈ {0, 1}, every loss here is
//
//   L = (1/N) Σ_j w_j Σ_i m_ij ℓ(P_ij, T_ij)
//
// the mean over the N samples (columns) of the weighted sum over the unmasked outputs. Dividing
// by N, not by the number of unmasked entries, keeps DQN's loss the mean over the batch of the
// chosen action's error. Without weights w_j = 1; without a mask m_ij = 1.
//   - sample weights: the importance-sampling weights of prioritized replay (Schaul et al. 2016);
//     any finite value is allowed (policy gradients weight by advantages, which can be negative).
//   - mask: DQN only backpropagates through the output of the action taken: m_ij = 1 for
//     i = a_j, 0 elsewhere. Masked entries get gradient exactly 0.
// The gradient matrix is resized to the prediction's shape (no allocation if it already has it).
#pragma once

#include <Eigen/Core>
#include <vector>

namespace rl::deep {

struct LossWeighting {
  const Eigen::VectorXd* sample_weights = nullptr;  // N entries, one per column; nullptr: all 1
  const Eigen::MatrixXd* mask = nullptr;            // K×N of 0/1; nullptr: all 1
};

// Mean squared error, ℓ = (p − t)², dℓ/dp = 2 (p − t).
double mse_loss(const Eigen::Ref<const Eigen::MatrixXd>& prediction,
                const Eigen::Ref<const Eigen::MatrixXd>& target, Eigen::MatrixXd& gradient,
                const LossWeighting& weighting = {});

// Huber loss (Huber 1964; the "smooth L1" of DQN, Mnih et al. 2015), e = p − t:
//   ℓ = ½ e²            if |e| ≤ δ         dℓ/dp = e
//   ℓ = δ (|e| − ½ δ)   otherwise          dℓ/dp = δ sign(e)
// so the gradient is e clipped to [−δ, δ]. δ > 0 (rl::InvalidOption otherwise).
double huber_loss(const Eigen::Ref<const Eigen::MatrixXd>& prediction,
                  const Eigen::Ref<const Eigen::MatrixXd>& target, Eigen::MatrixXd& gradient,
                  double delta = 1.0, const LossWeighting& weighting = {});

// Softmax cross-entropy of logits Z (K×N) against target distributions T (K×N, each column a
// probability vector over the unmasked classes):
//   ℓ_j = −Σ_i T_ij log softmax(Z)_ij,     dℓ_j/dZ_ij = softmax(Z)_ij Σ_k T_kj − T_ij
// (= softmax − T when the column of T sums to 1). A mask here removes classes from the softmax
// (illegal actions): masked logits get probability 0 and gradient 0; each column needs at least
// one unmasked class. Computed stably (the column maximum is subtracted first).
double softmax_cross_entropy(const Eigen::Ref<const Eigen::MatrixXd>& logits,
                             const Eigen::Ref<const Eigen::MatrixXd>& target,
                             Eigen::MatrixXd& gradient, const LossWeighting& weighting = {});
// The same with integer class labels (one per column, in [0, K)): T is one-hot,
// ℓ_j = −log softmax(Z)_{label_j, j}. Throws rl::InvalidOption for a label out of range.
double softmax_cross_entropy(const Eigen::Ref<const Eigen::MatrixXd>& logits,
                             const std::vector<int>& labels, Eigen::MatrixXd& gradient,
                             const LossWeighting& weighting = {});

// log-softmax of each column, y_ij = z_ij − log Σ_k exp z_kj (stable), a layer rather than a
// loss: with mask, masked entries are excluded from the sum and set to −∞ in y.
void log_softmax(const Eigen::Ref<const Eigen::MatrixXd>& logits, Eigen::MatrixXd& log_probs,
                 const Eigen::MatrixXd* mask = nullptr);
// Its backward pass: given y = log_softmax(z) and G = dL/dy, writes
//   dL/dz_ij = G_ij − softmax_ij Σ_k G_kj       (softmax = exp y; masked entries: 0)
void log_softmax_backward(const Eigen::Ref<const Eigen::MatrixXd>& log_probs,
                          const Eigen::Ref<const Eigen::MatrixXd>& output_gradient,
                          Eigen::MatrixXd& input_gradient, const Eigen::MatrixXd* mask = nullptr);

}  // namespace rl::deep
