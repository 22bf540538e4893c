// Apprenticeship learning by the projection method (Abbeel & Ng 2004, "Apprenticeship Learning
// via Inverse Reinforcement Learning", §3.1).
//
// With r(s) = wᵀφ(s), a policy's value is wᵀμ(π), μ(π) = E[Σ_t γ^t φ(s_t) | π] its discounted
// feature expectations. Find policies whose mixture matches the expert's μ_E:
//
//   μ̄⁽⁰⁾ = μ(π⁽⁰⁾)                                        (π⁽⁰⁾: uniform over legal actions)
//   for i = 1, 2, ...
//     w⁽ⁱ⁾ = μ_E − μ̄⁽ⁱ⁻¹⁾,   t⁽ⁱ⁾ = ‖w⁽ⁱ⁾‖₂;   stop when t⁽ⁱ⁾ ≤ ε
//     π⁽ⁱ⁾ = an optimal policy for the reward w⁽ⁱ⁾ᵀφ      (value iteration)
//     μ̄⁽ⁱ⁾ = μ̄⁽ⁱ⁻¹⁾ + α (μ⁽ⁱ⁾ − μ̄⁽ⁱ⁻¹⁾),
//            α = (μ⁽ⁱ⁾ − μ̄⁽ⁱ⁻¹⁾)ᵀ(μ_E − μ̄⁽ⁱ⁻¹⁾) / ‖μ⁽ⁱ⁾ − μ̄⁽ⁱ⁻¹⁾‖²   (clipped to [0, 1])
//
// μ̄⁽ⁱ⁾ is the orthogonal projection of μ_E onto the segment from μ̄⁽ⁱ⁻¹⁾ to μ⁽ⁱ⁾, so it stays a
// mixture Σ_j λ_j μ⁽ʲ⁾ of the policies found (the λ are kept), and t falls to ε within
// O(k/((1−γ)²ε²) log(k/((1−γ)ε))) iterations (the paper's Theorem 1).
//
// A state's reward is paid on leaving it (tabular/irl_problem.hpp: state_reward_mdp): μ counts
// the non-terminal states visited. Starts are the demonstrations' empirical start distribution,
// as μ_E is measured from them.
#pragma once

#include <span>
#include <vector>

#include <Eigen/Core>

#include "mdp/finite_mdp.hpp"
#include "mdp/policy.hpp"
#include "tabular/irl_problem.hpp"

namespace rl::tabular {

struct ApprenticeshipOptions {
  double gamma = 0.95;       // discount of μ, [0, 1)
  double epsilon = 0.01;     // stop when t = ‖μ_E − μ̄‖₂ ≤ ε, (0, ∞)
  int max_iterations = 100;  // policies found after π⁽⁰⁾ at most, [1, 100000]
  // μ(π) by the discounted forward recursion is truncated once the mass still to come,
  // γ^t ‖d_t‖₁ / (1 − γ), is below this, (0, 1).
  double feature_tolerance = 1e-12;
  double solver_theta = 1e-10;  // value iteration's stopping threshold for each π⁽ⁱ⁾, (0, 1)
};

// Throws InvalidOption naming the option, its value and the allowed range.
void validate(const ApprenticeshipOptions& options);

// μ(π) = Σ_t γ^t Σ_s d_t(s) φ(s) over non-terminal s, d_0 = d0, d_{t+1} = d_t P^π, by the forward
// recursion (truncated at `tolerance` as in ApprenticeshipOptions::feature_tolerance).
Eigen::VectorXd discounted_feature_expectations(const mdp::FiniteMdp& mdp,
                                                const mdp::TabularPolicy& policy,
                                                const Eigen::MatrixXd& features,
                                                const Eigen::VectorXd& d0, double gamma,
                                                double tolerance = 1e-12);

// μ_E = mean over the demonstrations of Σ_t γ^t φ(s_t), over the non-terminal states visited.
Eigen::VectorXd empirical_discounted_features(const mdp::FiniteMdp& mdp,
                                              const Eigen::MatrixXd& features,
                                              std::span<const Demonstration> demos, double gamma);

struct ApprenticeshipIteration {
  int iteration = 0;        // i; 0 is the uniform start policy
  Eigen::VectorXd weights;  // w⁽ⁱ⁾ = μ_E − μ̄⁽ⁱ⁻¹⁾ (zeros for i = 0)
  double margin = 0.0;  // t⁽ⁱ⁾ = ‖w⁽ⁱ⁾‖₂ (for i = 0: ‖μ_E − μ⁽⁰⁾‖₂)
  mdp::TabularPolicy policy{0, 0};  // π⁽ⁱ⁾, uniform over tied optimal actions
  Eigen::VectorXd mu;               // μ(π⁽ⁱ⁾)
  Eigen::VectorXd mu_bar;           // μ̄⁽ⁱ⁾ after the projection
  double distance = 0.0;            // ‖μ_E − μ̄⁽ⁱ⁾‖₂, the next margin
};

struct ApprenticeshipResult {
  Eigen::VectorXd expert_mu;                        // μ_E
  std::vector<ApprenticeshipIteration> iterations;  // π⁽⁰⁾, π⁽¹⁾, ...
  std::vector<double> mixture;  // λ_j ≥ 0, Σ λ_j = 1: μ̄ = Σ_j λ_j μ⁽ʲ⁾ of the last iteration
  int closest = 0;              // the iteration whose own μ⁽ʲ⁾ is nearest μ_E
  bool converged = false;  // ‖μ_E − μ̄‖₂ ≤ ε
};

// The projection method on `mdp` with features Φ (S × K) from the demonstrations.
ApprenticeshipResult apprenticeship_projection(const mdp::FiniteMdp& mdp,
                                               const Eigen::MatrixXd& features,
                                               std::span<const Demonstration> demos,
                                               const ApprenticeshipOptions& options = {});

}  // namespace rl::tabular
