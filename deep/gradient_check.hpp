// Finite-difference check of backpropagation: for each parameter θ_k,
//
//   numeric_k = (L(θ + h e_k) − L(θ − h e_k)) / 2h          (central difference, error O(h²))
//
// compared with the analytic gradient of Mlp::backward() by the relative error
//
//   |analytic_k − numeric_k| / max(|analytic_k| + |numeric_k|, floor)
//
// (the floor keeps gradients that are both ~0 from dividing noise by noise). The same is done for
// every input entry against Mlp::input_gradient(). Used by the tests of every activation and loss.
#pragma once

#include <Eigen/Core>
#include <functional>

#include "deep/mlp.hpp"

namespace rl::deep {

// A loss of the network's output (K×N); writes dL/d(output) into gradient and returns L.
using OutputLoss = std::function<double(const Eigen::MatrixXd& output, Eigen::MatrixXd& gradient)>;

struct GradientCheckOptions {
  double step = 1e-5;   // h
  double floor = 1e-8;  // denominator floor of the relative error
};

struct GradientCheckResult {
  double max_relative_error = 0.0;  // over parameters and inputs
  double max_parameter_error = 0.0;
  double max_input_error = 0.0;
  Eigen::Index worst_parameter = -1;  // index into parameters() of the largest parameter error
  double worst_analytic = 0.0, worst_numeric = 0.0;  // at worst_parameter
};

// Checks dL/dθ and dL/dx of loss(net.forward(input)). Leaves the parameters as they were
// (each perturbed entry is restored exactly) and the gradients as backward() left them.
GradientCheckResult check_gradients(Mlp& net, const Eigen::MatrixXd& input, const OutputLoss& loss,
                                    const GradientCheckOptions& options = {});

}  // namespace rl::deep
