#include "tabular/double_q_learning.hpp"

#include <utility>

#include "tabular/learner_registry.hpp"

namespace rl::tabular {
namespace {
const DoubleQLearningOptions& checked(const DoubleQLearningOptions& o) {
  validate_td_options("DoubleQLearningOptions", o.alpha, o.gamma, o.epsilon, o.initial_q);
  return o;
}
}  // namespace

DoubleQLearning::DoubleQLearning(int num_states, int num_actions, DoubleQLearningOptions options)
    : DoubleQLearning(LegalActions(num_states, num_actions), options) {}

DoubleQLearning::DoubleQLearning(const mdp::Environment& env, DoubleQLearningOptions options)
    : DoubleQLearning(LegalActions(env), options) {}

DoubleQLearning::DoubleQLearning(LegalActions legal, DoubleQLearningOptions options)
    : options_(checked(options)),
      legal_(std::move(legal)),
      q1_(ActionValues::Constant(legal_.num_states(), legal_.num_actions(), options.initial_q)),
      q2_(q1_),
      alpha1_(options.alpha, legal_.num_states(), legal_.num_actions()),
      alpha2_(options.alpha, legal_.num_states(), legal_.num_actions()),
      epsilon_(options.epsilon(0)) {}

// In the registry of learners (learner_registry.hpp), for lessons that pick one by name.
namespace {
const LearnerRegistrar registrar{
    {.name = "double-q",
     .title = "Double Q-learning",
     .formula =
         [](const LearnerSettings&) {
           return std::string(
               "Q1(S,A) <- Q1(S,A) + alpha [ R + gamma Q2(S', argmax_a Q1(S',a)) - Q1(S,A) ]   "
               "(6.10)");
         },
     .make =
         [](const mdp::Environment& env, const LearnerSettings& s) {
           return AnyLearner(
               DoubleQLearning(env, {.alpha = s.alpha, .gamma = s.gamma, .epsilon = s.epsilon}));
         },
     .order = 40,
     .on_policy = false}};
}  // namespace

}  // namespace rl::tabular
