#include "deep/gradient_check.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"

namespace rl::deep {

namespace {

double relative_error(double analytic, double numeric, double floor) {
  return std::abs(analytic - numeric) / std::max(std::abs(analytic) + std::abs(numeric), floor);
}

}  // namespace

GradientCheckResult check_gradients(Mlp& net, const Eigen::MatrixXd& input, const OutputLoss& loss,
                                    const GradientCheckOptions& options) {
  if (!(options.step > 0.0)) {
    throw InvalidOption(
        fmt::format("GradientCheckOptions.step = {}: allowed: a finite number > 0", options.step));
  }
  if (!(options.floor > 0.0)) {
    throw InvalidOption(fmt::format("GradientCheckOptions.floor = {}: allowed: a finite number > 0",
                                    options.floor));
  }
  Eigen::MatrixXd out_grad;
  // The analytic gradients.
  loss(net.forward(input), out_grad);
  net.backward(out_grad);
  const Eigen::VectorXd analytic = net.gradients();
  const Eigen::MatrixXd analytic_input = net.input_gradient();

  Eigen::MatrixXd scratch;
  auto loss_at = [&](const Eigen::MatrixXd& x) { return loss(net.forward(x), scratch); };
  const double h = options.step;
  GradientCheckResult r;

  // Parameters: θ_k ± h.
  Eigen::VectorXd& theta = net.parameters();
  for (Eigen::Index k = 0; k < theta.size(); ++k) {
    const double saved = theta[k];
    theta[k] = saved + h;
    const double plus = loss_at(input);
    theta[k] = saved - h;
    const double minus = loss_at(input);
    theta[k] = saved;
    const double numeric = (plus - minus) / (2.0 * h);
    const double e = relative_error(analytic[k], numeric, options.floor);
    if (e > r.max_parameter_error || r.worst_parameter < 0) {
      r.max_parameter_error = e;
      r.worst_parameter = k;
      r.worst_analytic = analytic[k];
      r.worst_numeric = numeric;
    }
  }
  // Inputs: x_ij ± h.
  Eigen::MatrixXd x = input;
  for (Eigen::Index j = 0; j < x.cols(); ++j) {
    for (Eigen::Index i = 0; i < x.rows(); ++i) {
      const double saved = x(i, j);
      x(i, j) = saved + h;
      const double plus = loss_at(x);
      x(i, j) = saved - h;
      const double minus = loss_at(x);
      x(i, j) = saved;
      const double numeric = (plus - minus) / (2.0 * h);
      r.max_input_error =
          std::max(r.max_input_error, relative_error(analytic_input(i, j), numeric, options.floor));
    }
  }
  r.max_relative_error = std::max(r.max_parameter_error, r.max_input_error);

  // Leave the network as backward() left it for `input`.
  loss(net.forward(input), out_grad);
  net.backward(out_grad);
  return r;
}

}  // namespace rl::deep
