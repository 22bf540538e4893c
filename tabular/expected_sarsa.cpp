#include "tabular/expected_sarsa.hpp"

#include <utility>

#include "tabular/learner_registry.hpp"

namespace rl::tabular {
namespace {
const ExpectedSarsaOptions& checked(const ExpectedSarsaOptions& o) {
  validate_td_options("ExpectedSarsaOptions", o.alpha, o.gamma, o.epsilon, o.initial_q);
  return o;
}
}  // namespace

ExpectedSarsa::ExpectedSarsa(int num_states, int num_actions, ExpectedSarsaOptions options)
    : ExpectedSarsa(LegalActions(num_states, num_actions), options) {}

ExpectedSarsa::ExpectedSarsa(const mdp::Environment& env, ExpectedSarsaOptions options)
    : ExpectedSarsa(LegalActions(env), options) {}

ExpectedSarsa::ExpectedSarsa(LegalActions legal, ExpectedSarsaOptions options)
    : options_(checked(options)),
      legal_(std::move(legal)),
      q_(ActionValues::Constant(legal_.num_states(), legal_.num_actions(), options.initial_q)),
      alpha_(options.alpha, legal_.num_states(), legal_.num_actions()),
      epsilon_(options.epsilon(0)) {}

// In the registry of learners (learner_registry.hpp), for lessons that pick one by name.
namespace {
const LearnerRegistrar registrar{
    {.name = "expected-sarsa",
     .title = "Expected SARSA",
     .formula =
         [](const LearnerSettings&) {
           return std::string(
               "Q(S,A) <- Q(S,A) + alpha [ R + gamma sum_a pi(a|S') Q(S',a) - Q(S,A) ]   (6.9)");
         },
     .make =
         [](const mdp::Environment& env, const LearnerSettings& s) {
           return AnyLearner(
               ExpectedSarsa(env, {.alpha = s.alpha, .gamma = s.gamma, .epsilon = s.epsilon}));
         },
     .order = 20,
     .on_policy = true}};
}  // namespace

}  // namespace rl::tabular
