// Your agent on the toolkit's testbed, next to two built-in agents.
#include <fmt/format.h>

#include "bandits/epsilon_greedy.hpp"
#include "bandits/experiment.hpp"
#include "bandits/ucb.hpp"
#include "my_agent.hpp"

int main() {
  using namespace rl::bandits;
  const int k = 10;
  const ExperimentResult r = run_experiment(
      {.arms = k, .kind = ArmKind::Bernoulli},
      {DecayingEpsilonGreedy(k, 0.5, 0.5), EpsilonGreedy(k, {.epsilon = 0.1}), Ucb::ucb1(k)},
      {.runs = 200, .steps = 5000, .seed = 1, .record_steps = log_spaced_steps(5000, 20)});
  fmt::print("{:<28} {:>8} {:>10}\n", "agent", "regret", "% optimal");
  for (const AgentResult& a : r.agents) {
    fmt::print("{:<28} {:>8.1f} {:>9.0f}%\n", a.name, a.regret.mean.back(),
               100 * a.optimal.mean.back());
  }
  return 0;
}
