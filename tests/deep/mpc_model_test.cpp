// The rollout of a population (deep/mpc_model.hpp): returns summed over the horizon and averaged
// over a model's particles, each particle in its own block of columns; shapes checked.
#include "deep/mpc_model.hpp"

#include <gtest/gtest.h>

#include "core/errors.hpp"

namespace rl::deep {
namespace {

// Two particles per candidate: particle k adds (k + 1)·u to its state and earns the new state.
class CountingModel final : public BatchModel {
 public:
  int state_size() const override { return 1; }
  int action_size() const override { return 1; }
  int particles() const override { return 2; }
  void step(const Eigen::Ref<const Eigen::MatrixXd>& s, const Eigen::Ref<const Eigen::MatrixXd>& u,
            Eigen::Ref<Eigen::MatrixXd> next, Eigen::Ref<Eigen::VectorXd> r) override {
    const Eigen::Index p = s.cols() / 2;
    for (Eigen::Index j = 0; j < s.cols(); ++j) {
      next(0, j) = s(0, j) + static_cast<double>(j / p + 1) * u(0, j);
      r(j) = next(0, j);
    }
  }
};

TEST(SequenceEvaluator, SumsOverTheHorizonAndAveragesOverParticles) {
  CountingModel model;
  SequenceEvaluator evaluator;
  Eigen::MatrixXd seq(3, 2);  // H = 3, P = 2
  seq << 1, -1,               //
      2, 0,                   //
      0, 4;
  Eigen::VectorXd start(1), returns(2);
  start << 10.0;
  evaluator.evaluate(model, start, seq, returns);
  // Candidate 0, particle 1 (×1): states 11, 13, 13 → 37; particle 2 (×2): 12, 16, 16 → 44.
  EXPECT_DOUBLE_EQ(returns(0), (37.0 + 44.0) / 2.0);
  // Candidate 1: ×1: 9, 9, 13 → 31; ×2: 8, 8, 16 → 32.
  EXPECT_DOUBLE_EQ(returns(1), (31.0 + 32.0) / 2.0);
  // A smaller population afterwards reuses the buffers.
  Eigen::VectorXd one(1);
  evaluator.evaluate(model, start, seq.col(1), one);
  EXPECT_DOUBLE_EQ(one(0), 31.5);
  Eigen::VectorXd wrong(3);
  EXPECT_THROW(evaluator.evaluate(model, start, seq, wrong), InvalidOption);
}

TEST(ActionBox, IsValidated) {
  EXPECT_NO_THROW(validate_action_box(
      {.low = Eigen::VectorXd::Constant(1, -1.0), .high = Eigen::VectorXd::Constant(1, 1.0)},
      "box"));
  EXPECT_THROW(validate_action_box({.low = Eigen::VectorXd(0), .high = Eigen::VectorXd(0)}, "box"),
               InvalidOption);
  EXPECT_THROW(validate_action_box({.low = Eigen::VectorXd::Constant(1, 2.0),
                                    .high = Eigen::VectorXd::Constant(1, 1.0)},
                                   "box"),
               InvalidOption);
}

}  // namespace
}  // namespace rl::deep
