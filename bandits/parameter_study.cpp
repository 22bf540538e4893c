#include "bandits/parameter_study.hpp"

#include <cmath>

#include "core/errors.hpp"

namespace rl::bandits {

std::vector<StudyCurve> parameter_study(const TestbedOptions& testbed,
                                        const std::vector<AgentFamily>& families,
                                        const ExperimentOptions& options) {
  std::vector<Agent> agents;
  for (const AgentFamily& family : families) {
    if (!family.make)
      throw InvalidOption("parameter_study: family '" + family.name + "' has no make");
    for (double value : family.values) agents.push_back(family.make(value));
  }
  ExperimentOptions run_options = options;
  run_options.record_steps = {options.steps};  // only the per-run averages are needed
  const ExperimentResult result = run_experiment(testbed, agents, run_options);

  std::vector<StudyCurve> curves;
  std::size_t index = 0;
  for (const AgentFamily& family : families) {
    StudyCurve curve{.name = family.name,
                     .parameter = family.parameter,
                     .values = family.values,
                     .average_reward = {}};
    for (std::size_t v = 0; v < family.values.size(); ++v) {
      curve.average_reward.push_back(result.agents[index++].average_reward);
    }
    curves.push_back(std::move(curve));
  }
  return curves;
}

namespace {

std::vector<double> powers_of_two(int from, int to) {
  std::vector<double> values;
  for (int e = from; e <= to; ++e) values.push_back(std::ldexp(1.0, e));
  return values;
}

}  // namespace

std::vector<AgentFamily> figure_2_6_families(int arms) {
  return {
      {.name = "eps-greedy",
       .parameter = "epsilon",
       .values = powers_of_two(-7, -2),
       .make = [arms](double e) { return Agent(EpsilonGreedy(arms, {.epsilon = e})); }},
      {.name = "gradient bandit",
       .parameter = "alpha",
       .values = powers_of_two(-5, 1),
       .make = [arms](double a) { return Agent(GradientBandit(arms, {.alpha = a})); }},
      {.name = "UCB",
       .parameter = "c",
       .values = powers_of_two(-4, 2),
       .make = [arms](double c) { return Agent(Ucb(arms, {.c = c})); }},
      {.name = "greedy, optimistic, alpha=0.1",
       .parameter = "Q1",
       .values = powers_of_two(-2, 2),
       .make =
           [arms](double q) {
             return Agent(EpsilonGreedy(arms, {.epsilon = 0.0, .alpha = 0.1, .initial_value = q}));
           }},
  };
}

}  // namespace rl::bandits
