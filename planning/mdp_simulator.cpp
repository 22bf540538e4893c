#include "planning/mdp_simulator.hpp"

#include <fmt/format.h>

#include "core/errors.hpp"
#include "core/rng.hpp"

namespace rl::planning {

FiniteMdpSimulator::FiniteMdpSimulator(const mdp::FiniteMdp& mdp, State state)
    : mdp_(&mdp), state_(state) {
  if (state < 0 || state >= mdp.num_states()) {
    throw InvalidModel(fmt::format("FiniteMdpSimulator: state {} is out of range [0, {})", state,
                                   mdp.num_states()));
  }
}

mdp::StepResult FiniteMdpSimulator::step(Action action, Rng& rng) {
  const std::span<const mdp::Outcome> outcomes = mdp_->outcomes(state_, action);  // checks a
  const double u = rl::uniform01(rng);
  double cdf = 0.0;
  const mdp::Outcome* chosen = &outcomes.back();
  for (const mdp::Outcome& o : outcomes) {
    cdf += o.prob;
    if (u < cdf) {
      chosen = &o;
      break;
    }
  }
  state_ = chosen->next;
  return {chosen->next, chosen->reward, chosen->terminal, false};
}

}  // namespace rl::planning
