#include "deep/mpc_model.hpp"

#include <cmath>

#include <fmt/format.h>

#include "core/errors.hpp"

namespace rl::deep {

void validate_action_box(const ActionBox& box, const std::string& who) {
  if (box.low.size() == 0 || box.low.size() != box.high.size())
    throw_invalid_option(who + ".low/high",
                         fmt::format("{}/{} entries", box.low.size(), box.high.size()),
                         "the same number (>= 1) of entries");
  for (Eigen::Index i = 0; i < box.low.size(); ++i) {
    if (!std::isfinite(box.low(i)) || !std::isfinite(box.high(i)) || !(box.low(i) < box.high(i)))
      throw_invalid_option(fmt::format("{}.low/high[{}]", who, i),
                           fmt::format("[{}, {}]", box.low(i), box.high(i)),
                           "finite bounds with low < high");
  }
}

void SequenceEvaluator::evaluate(BatchModel& model, const Eigen::Ref<const Eigen::VectorXd>& start,
                                 const Eigen::Ref<const Eigen::MatrixXd>& sequences,
                                 Eigen::Ref<Eigen::VectorXd> returns) {
  const Eigen::Index n = model.state_size();
  const Eigen::Index d = model.action_size();
  const Eigen::Index k_particles = model.particles();
  const Eigen::Index p = sequences.cols();
  if (start.size() != n || d < 1 || sequences.rows() % d != 0 || sequences.rows() == 0 ||
      returns.size() != p || p < 1) {
    throw InvalidOption(fmt::format(
        "SequenceEvaluator: start has {} entries (model: {}), sequences are {}x{} (rows: a "
        "multiple of the action size {}), returns has {} entries",
        start.size(), n, sequences.rows(), sequences.cols(), d, returns.size()));
  }
  const Eigen::Index horizon = sequences.rows() / d;
  const Eigen::Index b = k_particles * p;
  if (states_.rows() != n || states_.cols() < b) {  // grow only
    states_.resize(n, b);
    next_.resize(n, b);
    actions_.resize(d, b);
    rewards_.resize(b);
    totals_.resize(b);
  }
  auto states = states_.leftCols(b);
  states.colwise() = start;
  auto totals = totals_.head(b);
  totals.setZero();
  for (Eigen::Index t = 0; t < horizon; ++t) {
    for (Eigen::Index k = 0; k < k_particles; ++k)
      actions_.middleCols(k * p, p) = sequences.middleRows(t * d, d);
    model.step(states_.leftCols(b), actions_.leftCols(b), next_.leftCols(b), rewards_.head(b));
    totals += rewards_.head(b);
    states_.swap(next_);  // pointers only
  }
  returns.setZero();
  for (Eigen::Index k = 0; k < k_particles; ++k) returns += totals.segment(k * p, p);
  returns /= static_cast<double>(k_particles);
}

}  // namespace rl::deep
