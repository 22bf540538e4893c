// Models and planners for model-predictive control (MPC).
//
// Receding-horizon control (e.g. Camacho & Bordons, "Model Predictive Control"; for RL, Nagabandi
// et al. 2018 and Chua et al. 2018): at every step, from the current state s_0, search for the
// action sequence a_0, …, a_{H−1} with the largest predicted return
//
//   R(a_0:H) = Σ_{t<H} r(s_t, a_t, s_{t+1}),   s_{t+1} = f(s_t, a_t)   (f: the model)
//
// apply only a_0, observe the next state, and plan again. The planners (deep/cem.hpp,
// deep/random_shooting.hpp) score a whole POPULATION of P candidate sequences per search step, so
// the model steps all of them at once: states are an n×B matrix and actions d×B, one column per
// candidate (the column-per-sample layout of deep/mlp.hpp). A model makes ONE virtual call per
// horizon step for the whole population; a learned model then runs as matrix products, a true
// model as a plain loop over the columns.
//
// A model may carry several particles per candidate (particles() = K, e.g. one per member of an
// ensemble, deep/dynamics_ensemble.hpp): the batch then has B = K·P columns, particle k of
// candidate i in column k·P + i, and the candidate's score is the mean of its K particles'
// returns (PETS's "TS∞" propagation with one particle per member, Chua et al. 2018 §5).
#pragma once

#include <Eigen/Core>
#include <span>
#include <string>

#include "core/types.hpp"

namespace rl::deep {

class BatchModel {
 public:
  virtual ~BatchModel() = default;
  virtual int state_size() const = 0;          // n
  virtual int action_size() const = 0;         // d
  virtual int particles() const { return 1; }  // K columns per candidate
  // One step of every column j: next(:, j) = f(states(:, j), actions(:, j)) and
  // rewards(j) = r(states(:, j), actions(:, j), next(:, j)). Shapes: states and next n×B,
  // actions d×B, rewards B, where B is a multiple of particles() (particle k of candidate i in
  // column k·P + i). `next` never aliases `states`. Allocates nothing once its buffers have
  // grown to B columns.
  virtual void step(const Eigen::Ref<const Eigen::MatrixXd>& states,
                    const Eigen::Ref<const Eigen::MatrixXd>& actions,
                    Eigen::Ref<Eigen::MatrixXd> next, Eigen::Ref<Eigen::VectorXd> rewards) = 0;
};

// The box the actions live in: low(i) < high(i), both finite, one entry per action component.
struct ActionBox {
  Eigen::VectorXd low;
  Eigen::VectorXd high;
  int size() const { return static_cast<int>(low.size()); }
};
// Throws rl::InvalidOption ("<who>.low/high ...") unless the box is non-empty, finite, low < high.
void validate_action_box(const ActionBox& box, const std::string& who);

// The predicted returns of a population of action sequences from one start state.
// `sequences` is (d·H)×P: column i holds candidate i's a_0, …, a_{H−1}, action t in rows
// [t·d, (t+1)·d). The buffers grow to the largest population seen; after that, evaluate()
// allocates nothing.
class SequenceEvaluator {
 public:
  // returns(i) = (1/K) Σ_k Σ_{t<H} r_t of particle k of candidate i (undiscounted). Throws
  // rl::InvalidOption if the shapes do not match the model.
  void evaluate(BatchModel& model, const Eigen::Ref<const Eigen::VectorXd>& start,
                const Eigen::Ref<const Eigen::MatrixXd>& sequences,
                Eigen::Ref<Eigen::VectorXd> returns);

 private:
  Eigen::MatrixXd states_, next_, actions_;
  Eigen::VectorXd rewards_, totals_;
};

// A receding-horizon planner: act() plans from `state` and returns the first action of the plan,
// action_size() numbers valid until the next act(). Successive calls warm-start from the
// previous plan; reset() forgets it (call it at the start of an episode).
class MpcPlanner {
 public:
  virtual ~MpcPlanner() = default;
  virtual std::string name() const = 0;
  virtual int horizon() const = 0;
  virtual std::span<const double> act(BatchModel& model,
                                      const Eigen::Ref<const Eigen::VectorXd>& state, Rng& rng) = 0;
  virtual void reset() = 0;
};

}  // namespace rl::deep
