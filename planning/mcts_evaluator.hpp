// What MCTS asks at a leaf: its value and, for PUCT, prior probabilities of its moves.
//
// An evaluator is any object with
//   double evaluate(const G& game, const State& s, std::span<const Action> legal,
//                   std::span<double> priors, Rng& rng);
// returning the value of s in [-1, 1] for the player to move at s. When the search wants priors
// (PUCT), `legal` lists the moves of s and the evaluator writes one probability per move into
// `priors`; otherwise (UCT) both spans are empty. A random rollout is the classic evaluator; a
// neural network (AlphaZero's f_θ(s) = (p, v)) plugs in the same way.
#pragma once

#include <fmt/format.h>

#include <functional>
#include <span>
#include <vector>

#include "core/errors.hpp"
#include "planning/game.hpp"
#include "planning/rollout.hpp"

namespace rl::planning {

template <class E, class G>
concept MctsEvaluator = Game<G> &&
    requires(E& e, const G& game, const typename G::State& s, std::span<const Action> legal,
             std::span<double> priors, Rng& rng) {
  { e.evaluate(game, s, legal, priors, rng) } -> std::convertible_to<double>;
};

// Uniform priors; the value is the mean outcome of `rollouts` playouts with the rollout policy
// (uniformly random by default), for the player to move at the leaf.
template <class Policy = UniformRolloutPolicy>
class RolloutEvaluator {
 public:
  RolloutEvaluator() : RolloutEvaluator(1) {}
  explicit RolloutEvaluator(int rollouts, Policy policy = {})
      : rollouts_(rollouts), policy_(std::move(policy)) {
    if (rollouts < 1) {
      throw InvalidOption(fmt::format("RolloutEvaluator rollouts = {}: allowed >= 1", rollouts));
    }
  }

  template <Game G>
  double evaluate(const G& game, const typename G::State& s, std::span<const Action> legal,
                  std::span<double> priors, Rng& rng) {
    for (double& p : priors) p = 1.0 / static_cast<double>(legal.size());
    const int player = game.current_player(s);
    double total = 0.0;
    if (recording_) last_rollout_.clear();
    for (int i = 0; i < rollouts_; ++i) {
      std::vector<Action>* record = recording_ && i == 0 ? &last_rollout_ : nullptr;
      total += game.returns(rollout(game, s, rng, buffer_, policy_, record), player);
    }
    return total / rollouts_;
  }

  // With recording on, the moves of the first rollout of the last evaluation are kept (lessons).
  void set_recording(bool on) { recording_ = on; }
  const std::vector<Action>& last_rollout() const { return last_rollout_; }

 private:
  int rollouts_;
  Policy policy_;
  std::vector<Action> buffer_;
  bool recording_ = false;
  std::vector<Action> last_rollout_;
};

// Value 0 and uniform priors: PUCT with it is guided by its priors and terminal results only.
struct UniformEvaluator {
  template <Game G>
  double evaluate(const G&, const typename G::State&, std::span<const Action> legal,
                  std::span<double> priors, Rng&) const {
    for (double& p : priors) p = 1.0 / static_cast<double>(legal.size());
    return 0.0;
  }
};

// Any callable (a neural network, a table) as an evaluator, behind one std::function call per
// leaf: f(state, legal, priors) -> value for the player to move.
template <Game G>
class FunctionEvaluator {
 public:
  using Function =
      std::function<double(const typename G::State&, std::span<const Action>, std::span<double>)>;
  explicit FunctionEvaluator(Function f) : f_(std::move(f)) {}
  double evaluate(const G&, const typename G::State& s, std::span<const Action> legal,
                  std::span<double> priors, Rng&) {
    return f_(s, legal, priors);
  }

 private:
  Function f_;
};

}  // namespace rl::planning
