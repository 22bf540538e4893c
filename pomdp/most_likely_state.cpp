#include "pomdp/most_likely_state.hpp"

#include <utility>

#include <fmt/format.h>

#include "core/errors.hpp"

namespace rl::pomdp {

MostLikelyState::MostLikelyState(Eigen::MatrixXd q) : q_(std::move(q)) {
  if (q_.rows() < 1 || q_.cols() < 1 || !q_.allFinite()) {
    throw InvalidModel(
        fmt::format("MostLikelyState: Q_MDP must be a finite S×A matrix with S, A ≥ 1 (got {}×{})",
                    q_.rows(), q_.cols()));
  }
}

State MostLikelyState::most_likely(const Belief& b) const {
  if (b.size() != q_.rows()) {
    throw InvalidModel(
        fmt::format("MostLikelyState: a belief of {} entries for {} states", b.size(), q_.rows()));
  }
  Eigen::Index s = 0;
  b.maxCoeff(&s);
  return static_cast<State>(s);
}

Action MostLikelyState::act(const Belief& b) const {
  Eigen::Index a = 0;
  q_.row(most_likely(b)).maxCoeff(&a);
  return static_cast<Action>(a);
}

}  // namespace rl::pomdp
