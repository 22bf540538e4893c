#include "deep/losses.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "core/errors.hpp"

namespace rl::deep {

namespace {

void check_weighting(const char* loss, Eigen::Index rows, Eigen::Index cols,
                     const LossWeighting& w) {
  if (cols < 1) throw InvalidOption(fmt::format("{}: the batch has no columns", loss));
  if (w.sample_weights != nullptr && w.sample_weights->size() != cols) {
    throw InvalidOption(fmt::format("{}: {} sample weights for a batch of {} columns", loss,
                                    w.sample_weights->size(), cols));
  }
  if (w.mask != nullptr && (w.mask->rows() != rows || w.mask->cols() != cols)) {
    throw InvalidOption(fmt::format("{}: mask is {}×{}, the prediction {}×{}", loss, w.mask->rows(),
                                    w.mask->cols(), rows, cols));
  }
}

void check_same_shape(const char* loss, const Eigen::Ref<const Eigen::MatrixXd>& p,
                      const Eigen::Ref<const Eigen::MatrixXd>& t) {
  if (p.rows() != t.rows() || p.cols() != t.cols()) {
    throw InvalidOption(fmt::format("{}: prediction is {}×{}, target {}×{}", loss, p.rows(),
                                    p.cols(), t.rows(), t.cols()));
  }
}

double weight(const LossWeighting& w, Eigen::Index j) {
  return w.sample_weights != nullptr ? (*w.sample_weights)[j] : 1.0;
}
bool unmasked(const LossWeighting& w, Eigen::Index i, Eigen::Index j) {
  return w.mask == nullptr || (*w.mask)(i, j) != 0.0;
}

}  // namespace

double mse_loss(const Eigen::Ref<const Eigen::MatrixXd>& prediction,
                const Eigen::Ref<const Eigen::MatrixXd>& target, Eigen::MatrixXd& gradient,
                const LossWeighting& weighting) {
  check_same_shape("mse_loss", prediction, target);
  check_weighting("mse_loss", prediction.rows(), prediction.cols(), weighting);
  const double inv_n = 1.0 / static_cast<double>(prediction.cols());
  gradient.resize(prediction.rows(), prediction.cols());
  double loss = 0.0;
  for (Eigen::Index j = 0; j < prediction.cols(); ++j) {
    const double c = weight(weighting, j) * inv_n;  // w_j / N
    for (Eigen::Index i = 0; i < prediction.rows(); ++i) {
      if (!unmasked(weighting, i, j)) {
        gradient(i, j) = 0.0;
        continue;
      }
      const double e = prediction(i, j) - target(i, j);
      loss += c * e * e;             // ℓ = e²
      gradient(i, j) = c * 2.0 * e;  // dℓ/dp = 2e
    }
  }
  return loss;
}

double huber_loss(const Eigen::Ref<const Eigen::MatrixXd>& prediction,
                  const Eigen::Ref<const Eigen::MatrixXd>& target, Eigen::MatrixXd& gradient,
                  double delta, const LossWeighting& weighting) {
  if (!(delta > 0.0) || !std::isfinite(delta)) {
    throw InvalidOption(fmt::format("huber_loss: delta = {}; allowed (0, ∞)", delta));
  }
  check_same_shape("huber_loss", prediction, target);
  check_weighting("huber_loss", prediction.rows(), prediction.cols(), weighting);
  const double inv_n = 1.0 / static_cast<double>(prediction.cols());
  gradient.resize(prediction.rows(), prediction.cols());
  double loss = 0.0;
  for (Eigen::Index j = 0; j < prediction.cols(); ++j) {
    const double c = weight(weighting, j) * inv_n;
    for (Eigen::Index i = 0; i < prediction.rows(); ++i) {
      if (!unmasked(weighting, i, j)) {
        gradient(i, j) = 0.0;
        continue;
      }
      const double e = prediction(i, j) - target(i, j);
      if (std::abs(e) <= delta) {
        loss += c * 0.5 * e * e;  // ½ e²
        gradient(i, j) = c * e;
      } else {
        loss += c * delta * (std::abs(e) - 0.5 * delta);  // δ (|e| − ½ δ)
        gradient(i, j) = c * (e > 0.0 ? delta : -delta);
      }
    }
  }
  return loss;
}

void log_softmax(const Eigen::Ref<const Eigen::MatrixXd>& logits, Eigen::MatrixXd& log_probs,
                 const Eigen::MatrixXd* mask) {
  if (logits.cols() < 1 || logits.rows() < 1) {
    throw InvalidOption("log_softmax: the logits matrix is empty");
  }
  if (mask != nullptr && (mask->rows() != logits.rows() || mask->cols() != logits.cols())) {
    throw InvalidOption(fmt::format("log_softmax: mask is {}×{}, the logits {}×{}", mask->rows(),
                                    mask->cols(), logits.rows(), logits.cols()));
  }
  constexpr double kMinusInf = -std::numeric_limits<double>::infinity();
  log_probs.resize(logits.rows(), logits.cols());
  for (Eigen::Index j = 0; j < logits.cols(); ++j) {
    auto in = [&](Eigen::Index i) { return mask == nullptr || (*mask)(i, j) != 0.0; };
    double max = kMinusInf;  // subtract the maximum so exp never overflows
    for (Eigen::Index i = 0; i < logits.rows(); ++i) {
      if (in(i)) max = std::max(max, logits(i, j));
    }
    if (max == kMinusInf) {
      throw InvalidOption(fmt::format("log_softmax: column {} has every class masked", j));
    }
    double sum = 0.0;
    for (Eigen::Index i = 0; i < logits.rows(); ++i) {
      if (in(i)) sum += std::exp(logits(i, j) - max);
    }
    // y_i = z_i − log Σ_k exp z_k = (z_i − max) − log Σ_k exp(z_k − max)
    const double log_sum = std::log(sum);
    for (Eigen::Index i = 0; i < logits.rows(); ++i) {
      log_probs(i, j) = in(i) ? (logits(i, j) - max) - log_sum : kMinusInf;
    }
  }
}

void log_softmax_backward(const Eigen::Ref<const Eigen::MatrixXd>& log_probs,
                          const Eigen::Ref<const Eigen::MatrixXd>& output_gradient,
                          Eigen::MatrixXd& input_gradient, const Eigen::MatrixXd* mask) {
  if (log_probs.rows() != output_gradient.rows() || log_probs.cols() != output_gradient.cols()) {
    throw InvalidOption(fmt::format("log_softmax_backward: log_probs is {}×{}, gradient {}×{}",
                                    log_probs.rows(), log_probs.cols(), output_gradient.rows(),
                                    output_gradient.cols()));
  }
  input_gradient.resize(log_probs.rows(), log_probs.cols());
  for (Eigen::Index j = 0; j < log_probs.cols(); ++j) {
    auto in = [&](Eigen::Index i) { return mask == nullptr || (*mask)(i, j) != 0.0; };
    double g_sum = 0.0;
    for (Eigen::Index i = 0; i < log_probs.rows(); ++i) {
      if (in(i)) g_sum += output_gradient(i, j);
    }
    for (Eigen::Index i = 0; i < log_probs.rows(); ++i) {
      // dL/dz_i = G_i − softmax_i Σ_k G_k
      input_gradient(i, j) =
          in(i) ? output_gradient(i, j) - std::exp(log_probs(i, j)) * g_sum : 0.0;
    }
  }
}

double softmax_cross_entropy(const Eigen::Ref<const Eigen::MatrixXd>& logits,
                             const Eigen::Ref<const Eigen::MatrixXd>& target,
                             Eigen::MatrixXd& gradient, const LossWeighting& weighting) {
  check_same_shape("softmax_cross_entropy", logits, target);
  check_weighting("softmax_cross_entropy", logits.rows(), logits.cols(), weighting);
  // gradient holds log softmax(Z) first, then is overwritten column by column.
  log_softmax(logits, gradient, weighting.mask);
  const double inv_n = 1.0 / static_cast<double>(logits.cols());
  double loss = 0.0;
  for (Eigen::Index j = 0; j < logits.cols(); ++j) {
    const double c = weight(weighting, j) * inv_n;
    double t_sum = 0.0;
    for (Eigen::Index i = 0; i < logits.rows(); ++i) {
      if (!unmasked(weighting, i, j)) continue;
      if (target(i, j) != 0.0) loss -= c * target(i, j) * gradient(i, j);  // −Σ t log p
      t_sum += target(i, j);
    }
    for (Eigen::Index i = 0; i < logits.rows(); ++i) {
      // dℓ/dz_i = p_i Σ_k t_k − t_i
      gradient(i, j) =
          unmasked(weighting, i, j) ? c * (std::exp(gradient(i, j)) * t_sum - target(i, j)) : 0.0;
    }
  }
  return loss;
}

double softmax_cross_entropy(const Eigen::Ref<const Eigen::MatrixXd>& logits,
                             const std::vector<int>& labels, Eigen::MatrixXd& gradient,
                             const LossWeighting& weighting) {
  if (static_cast<Eigen::Index>(labels.size()) != logits.cols()) {
    throw InvalidOption(fmt::format("softmax_cross_entropy: {} labels for a batch of {} columns",
                                    labels.size(), logits.cols()));
  }
  check_weighting("softmax_cross_entropy", logits.rows(), logits.cols(), weighting);
  for (size_t j = 0; j < labels.size(); ++j) {
    const int y = labels[j];
    if (y < 0 || y >= logits.rows() || !unmasked(weighting, y, static_cast<Eigen::Index>(j))) {
      throw InvalidOption(fmt::format(
          "softmax_cross_entropy: label {} of column {} is not an unmasked class in [0, {})", y, j,
          logits.rows()));
    }
  }
  log_softmax(logits, gradient, weighting.mask);
  const double inv_n = 1.0 / static_cast<double>(logits.cols());
  double loss = 0.0;
  for (Eigen::Index j = 0; j < logits.cols(); ++j) {
    const double c = weight(weighting, j) * inv_n;
    const Eigen::Index y = labels[static_cast<size_t>(j)];
    loss -= c * gradient(y, j);  // −log p_y
    for (Eigen::Index i = 0; i < logits.rows(); ++i) {
      // dℓ/dz_i = p_i − [i = y]
      gradient(i, j) =
          unmasked(weighting, i, j) ? c * (std::exp(gradient(i, j)) - (i == y ? 1.0 : 0.0)) : 0.0;
    }
  }
  return loss;
}

}  // namespace rl::deep
