#include "tabular/sarsa.hpp"

#include <utility>

#include "tabular/learner_registry.hpp"

namespace rl::tabular {
namespace {
const SarsaOptions& checked(const SarsaOptions& o) {
  validate_td_options("SarsaOptions", o.alpha, o.gamma, o.epsilon, o.initial_q);
  return o;
}
}  // namespace

Sarsa::Sarsa(int num_states, int num_actions, SarsaOptions options)
    : Sarsa(LegalActions(num_states, num_actions), options) {}

Sarsa::Sarsa(const mdp::Environment& env, SarsaOptions options)
    : Sarsa(LegalActions(env), options) {}

Sarsa::Sarsa(LegalActions legal, SarsaOptions options)
    : options_(checked(options)),
      legal_(std::move(legal)),
      q_(ActionValues::Constant(legal_.num_states(), legal_.num_actions(), options.initial_q)),
      alpha_(options.alpha, legal_.num_states(), legal_.num_actions()),
      epsilon_(options.epsilon(0)) {}

// In the registry of learners (learner_registry.hpp), for lessons that pick one by name.
namespace {
const LearnerRegistrar registrar{
    {.name = "sarsa",
     .title = "SARSA",
     .formula =
         [](const LearnerSettings&) {
           return std::string("Q(S,A) <- Q(S,A) + alpha [ R + gamma Q(S',A') - Q(S,A) ]   (6.7)");
         },
     .make =
         [](const mdp::Environment& env, const LearnerSettings& s) {
           return AnyLearner(
               Sarsa(env, {.alpha = s.alpha, .gamma = s.gamma, .epsilon = s.epsilon}));
         },
     .order = 10,
     .on_policy = true}};
}  // namespace

}  // namespace rl::tabular
