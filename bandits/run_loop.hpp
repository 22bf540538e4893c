// One run of one bandit agent on one testbed: the loop of Sutton & Barto's "simple bandit
// algorithm" box (§2.4), with the sums the experiment runner turns into curves.
//
//   for t = 1 .. T:  A_t = agent.select(rng);  R_t = testbed.pull(A_t);  agent.update(A_t, R_t)
//
// It is a template on the concrete agent, so the whole loop compiles for each agent type: a pull
// makes no virtual call and allocates nothing. rl::bandits::Agent (agents.hpp) calls it once per
// run for whatever agent it holds, built-in or a student's own.
#pragma once

#include <algorithm>
#include <span>
#include <vector>

#include "bandits/agent.hpp"
#include "bandits/testbed.hpp"

namespace rl::bandits {

// Sums over runs at one recorded step (means and standard errors come from these at the end).
struct StepSums {
  double reward = 0.0;
  double reward_sq = 0.0;
  double optimal = 0.0;
  double regret = 0.0;
  double regret_sq = 0.0;
  double pseudo = 0.0;
  double pseudo_sq = 0.0;
};

// What the runs of one agent added up to: one StepSums per recorded step, and the sums of each
// run's average reward (1/T) Σ_t R_t.
struct RunSums {
  std::vector<StepSums> at;
  double average = 0.0;
  double average_sq = 0.0;

  void clear() {
    std::fill(at.begin(), at.end(), StepSums{});
    average = 0.0;
    average_sq = 0.0;
  }
  void add(const RunSums& other) {
    for (std::size_t i = 0; i < at.size(); ++i) {
      StepSums& m = at[i];
      const StepSums& o = other.at[i];
      m.reward += o.reward;
      m.reward_sq += o.reward_sq;
      m.optimal += o.optimal;
      m.regret += o.regret;
      m.regret_sq += o.regret_sq;
      m.pseudo += o.pseudo;
      m.pseudo_sq += o.pseudo_sq;
    }
    average += other.average;
    average_sq += other.average_sq;
  }
};

// Plays `steps` pulls of `agent` (already reset) and adds them to `sums` at the recorded steps
// `record` (1-based, strictly increasing, not empty, the last ≤ steps).
template <BanditAgent A>
void play_run(A& agent, Testbed& testbed, Rng& agent_rng, Rng& reward_rng, int steps,
              std::span<const int> record, RunSums& sums) {
  double regret = 0.0;  // Σ μ* − R
  double pseudo = 0.0;  // Σ μ* − q*(A)
  double total = 0.0;   // Σ R
  std::size_t next = 0;
  for (int t = 1; t <= steps; ++t) {
    const int arm = agent.select(agent_rng);
    const double reward = testbed.pull(arm, reward_rng);
    agent.update(arm, reward);
    const double best = testbed.optimal_mean();
    regret += best - reward;
    pseudo += best - testbed.mean(arm);
    total += reward;
    if (record[next] == t) {
      StepSums& m = sums.at[next];
      m.reward += reward;
      m.reward_sq += reward * reward;
      m.optimal += testbed.is_optimal(arm) ? 1.0 : 0.0;
      m.regret += regret;
      m.regret_sq += regret * regret;
      m.pseudo += pseudo;
      m.pseudo_sq += pseudo * pseudo;
      if (next + 1 < record.size()) ++next;
    }
    testbed.advance(reward_rng);
  }
  const double average = total / steps;
  sums.average += average;
  sums.average_sq += average * average;
}

}  // namespace rl::bandits
