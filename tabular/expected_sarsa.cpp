#include "tabular/expected_sarsa.hpp"

#include <utility>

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

}  // namespace rl::tabular
