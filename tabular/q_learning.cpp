#include "tabular/q_learning.hpp"

#include <utility>

namespace rl::tabular {
namespace {
const QLearningOptions& checked(const QLearningOptions& o) {
  validate_td_options("QLearningOptions", o.alpha, o.gamma, o.epsilon, o.initial_q);
  return o;
}
}  // namespace

QLearning::QLearning(int num_states, int num_actions, QLearningOptions options)
    : QLearning(LegalActions(num_states, num_actions), options) {}

QLearning::QLearning(const mdp::Environment& env, QLearningOptions options)
    : QLearning(LegalActions(env), options) {}

QLearning::QLearning(LegalActions legal, QLearningOptions options)
    : options_(checked(options)),
      legal_(std::move(legal)),
      q_(ActionValues::Constant(legal_.num_states(), legal_.num_actions(), options.initial_q)),
      alpha_(options.alpha, legal_.num_states(), legal_.num_actions()),
      epsilon_(options.epsilon(0)) {}

}  // namespace rl::tabular
