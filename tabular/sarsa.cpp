#include "tabular/sarsa.hpp"

#include <utility>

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

}  // namespace rl::tabular
