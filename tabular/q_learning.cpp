#include "tabular/q_learning.hpp"

#include <utility>

#include "tabular/learner_registry.hpp"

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

// In the registry of learners (learner_registry.hpp), for lessons that pick one by name.
namespace {
const LearnerRegistrar registrar{
    {.name = "q-learning",
     .title = "Q-learning",
     .formula =
         [](const LearnerSettings&) {
           return std::string(
               "Q(S,A) <- Q(S,A) + alpha [ R + gamma max_a Q(S',a) - Q(S,A) ]   (6.8)");
         },
     .make =
         [](const mdp::Environment& env, const LearnerSettings& s) {
           return AnyLearner(
               QLearning(env, {.alpha = s.alpha, .gamma = s.gamma, .epsilon = s.epsilon}));
         },
     .order = 30,
     .on_policy = false}};
}  // namespace

}  // namespace rl::tabular
