// What lesson-bandits computes before it prints, for its tests.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "bandits/agents.hpp"
#include "bandits/experiment.hpp"
#include "bandits/parameter_study.hpp"
#include "bandits/testbed.hpp"

namespace rl::cli {
class Output;
}

namespace rl::lessons {

// How the figures on the testbed are run: which testbed, how many runs of how many steps.
struct BanditExperiment {
  bandits::TestbedOptions testbed = {};  // S&B's 10-armed testbed (§2.3)
  int runs = 2000;
  int steps = 1000;
  std::uint64_t seed = 1;
  int threads = 2;  // the result does not depend on it
  // Called with the number of runs finished so far (for a progress bar; no effect on results).
  std::function<void(int runs_done)> progress = {};
};

// Agents run side by side on the same testbeds, each with the label the lesson prints for it.
struct BanditFigure {
  std::vector<std::string> labels;  // labels[i] names result.agents[i]
  bandits::TestbedOptions testbed;  // the testbed they ran on
  bandits::ExperimentResult result;
};

// Any agents (a student's own too) on the experiment's testbed, labelled by their names.
BanditFigure agents_figure(const BanditExperiment& experiment,
                           const std::vector<bandits::Agent>& agents);

// The figures' two charts against steps: the average reward, and the % of runs that pulled an
// optimal arm.
void print_reward_chart(cli::Output& out, const BanditFigure& figure, const std::string& title);
void print_optimal_chart(cli::Output& out, const BanditFigure& figure, const std::string& title);
// One row per agent: reward and % optimal over the last tenth of the steps, the regret at T and
// the average reward of the whole run (the table under each of the lesson's figures).
void print_summary_table(cli::Output& out, const BanditFigure& figure, const std::string& title,
                         const std::string& label_header);

// S&B Figure 2.2: ε-greedy with sample averages, one agent per ε.
struct EpsilonGreedySettings {
  BanditExperiment experiment = {};
  std::vector<double> epsilons = {0.0, 0.01, 0.1};
  // > 0: one more agent, ε = 0.1 with this constant step size (Exercise 2.5, moving means).
  double tracking_alpha = 0.0;
};
BanditFigure epsilon_greedy_figure(const EpsilonGreedySettings& settings);

// One step of --trace: ε-greedy's sample-average update (eq. 2.3) with the numbers it used.
struct TraceStep {
  int t = 0;
  bandits::ArmUpdate update;  // arm, reward, Q before and after
  int pulls = 0;              // N(A) after this pull: the n of eq. 2.3
  bool optimal = false;       // the arm pulled is an optimal one
};
// The first `steps` pulls of one ε-greedy agent on one testbed drawn from `testbed`.
std::vector<TraceStep> epsilon_greedy_trace(const bandits::TestbedOptions& testbed, double epsilon,
                                            std::uint64_t seed, int steps = 12);

// S&B Figure 2.3: greedy with optimistic initial values against realistic ε-greedy, both with a
// constant step size α.
struct OptimisticSettings {
  BanditExperiment experiment = {};
  double initial_value = 5.0;  // Q_1 of the optimistic agent
  double epsilon = 0.1;        // ε of the realistic one (Q_1 = 0)
  double alpha = 0.1;
};
struct OptimisticFigure {
  BanditFigure figure;  // agent 0 optimistic, agent 1 realistic
  // The optimistic agent's early spike: the step (1-based) among the first 3k steps at which it
  // picks the optimal arm most often, and how often.
  int peak_step = 0;
  double peak_optimal = 0.0;
};
OptimisticFigure optimistic_figure(const OptimisticSettings& settings);

// S&B Figure 2.4: UCB (eq. 2.10) against ε-greedy, both with sample averages.
struct UcbSettings {
  BanditExperiment experiment = {};
  double c = 2.0;
  double epsilon = 0.1;
};
BanditFigure ucb_figure(const UcbSettings& settings);

// S&B Figure 2.5: the gradient bandit (eq. 2.12) with and without the baseline R̄_t, on a
// testbed whose q*(a) are shifted by `mean_offset`. Agents: every α with the baseline, then every
// α without.
struct GradientSettings {
  BanditExperiment experiment = {};
  std::vector<double> alphas = {0.1, 0.4};
  double mean_offset = 4.0;
};
BanditFigure gradient_figure(const GradientSettings& settings);

// S&B Figure 2.6: the average reward over the first `steps` steps of the four families of
// figure_2_6_families (ε-greedy, gradient bandit, UCB, optimistic greedy) against their parameter.
struct ParameterStudyFigure {
  std::vector<bandits::StudyCurve> curves;  // one per family, in that order
  std::vector<std::size_t> best;            // per family: the index of its best value
  int agents = 0;                           // (family, value) pairs
};
ParameterStudyFigure parameter_study_figure(const BanditExperiment& experiment);

// The regret section (course notes): uniform exploration, explore-first with several N (the
// largest tuned to T), constant ε = 0.1, the notes' decaying ε_t and UCB1 on Bernoulli arms with
// means 0.9 ... 0 evenly spaced, for T = horizon steps.
// The Bernoulli arms of the regret section: means 0.9, ..., 0 evenly spaced (0.9 for one arm).
bandits::TestbedOptions regret_arms(int arms);

struct RegretSettings {
  int arms = 10;
  int horizon = 100000;
  int runs = 50;
  std::uint64_t seed = 1;
  int threads = 2;  // the result does not depend on it
  std::function<void(int runs_done)> progress = {};
};
struct RegretFigure {
  bandits::TestbedOptions coins;         // the Bernoulli arms
  std::vector<int> explore_first_pulls;  // N of each explore-first agent, increasing
  int tuned_pulls = 0;                   // N = (T/K)^(2/3) (ln T)^(1/3)
  std::vector<std::string> labels;       // per agent
  std::vector<std::string> theory;       // per agent: the growth the notes predict
  bandits::ExperimentResult result;      // recorded at log-spaced steps
  int fit_from = 0;                      // the exponents are fitted on T = fit_from .. horizon
  std::vector<double> exponents;         // per agent: b of pseudo-regret ≈ a T^b
};
RegretFigure regret_figure(const RegretSettings& settings);

}  // namespace rl::lessons
