// Exercise 19, solved the way the toolkit does it: rl::deep::categorical_log_prob_gradient
// (deep/policy_heads.cpp) for eq. 13.9, and the returns and the loop over t of
// rl::deep::LinearSoftmaxReinforce::learn (deep/reinforce.cpp) for eq. 13.8.
#include <Eigen/Core>

#include "deep/policy_heads.hpp"
#include "exercises/19-reinforce/reinforce.hpp"

namespace rl::exercises {

std::vector<double> softmax_log_gradient(const std::vector<double>& preferences, int action) {
  const Eigen::Map<const Eigen::MatrixXd> logits(preferences.data(),
                                                 static_cast<Eigen::Index>(preferences.size()), 1);
  const Eigen::MatrixXd g = deep::categorical_log_prob_gradient(logits, {action});
  return {g.data(), g.data() + g.size()};  // 1[b = a] − π(b)
}

std::vector<double> reinforce_returns(const std::vector<double>& rewards, double gamma) {
  // G_t = R_{t+1} + γ G_{t+1}, backwards from G_{T−1} = R_T.
  std::vector<double> returns(rewards.size());
  double g = 0.0;
  for (std::size_t t = rewards.size(); t-- > 0;) {
    g = rewards[t] + gamma * g;
    returns[t] = g;
  }
  return returns;
}

void reinforce_corridor_update(std::vector<double>& theta, const std::vector<int>& actions,
                               const std::vector<double>& rewards, double alpha, double gamma) {
  const std::vector<double> returns = reinforce_returns(rewards, gamma);
  double gamma_t = 1.0;  // γ^t
  for (std::size_t t = 0; t < actions.size(); ++t) {
    // ∇ ln π(A_t | θ) with the θ of this step (h = θ: the corridor's features are e_b)
    const std::vector<double> grad = softmax_log_gradient(theta, actions[t]);
    const double step = alpha * gamma_t * returns[t];
    for (std::size_t b = 0; b < theta.size(); ++b) theta[b] += step * grad[b];  // eq. 13.8
    gamma_t *= gamma;
  }
}

}  // namespace rl::exercises
