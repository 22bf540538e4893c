// lesson-bandits: the k-armed bandit problem of Sutton & Barto chapter 2, and the regret view of
// the course notes.
//
// Sections, in order: Fig 2.2 (ε-greedy on the 10-armed testbed), Fig 2.3 (optimistic initial
// values), Fig 2.4 (UCB), Fig 2.5 (the gradient bandit), Fig 2.6 (the parameter study), and the
// growth of the cumulative regret on Bernoulli arms (uniform exploration, explore-first,
// ε-greedy, UCB1). `--agents LIST` instead runs one experiment with the agents you name.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include "bandits/agent_spec.hpp"
#include "bandits/agents.hpp"
#include "bandits/experiment.hpp"
#include "bandits/parameter_study.hpp"
#include "bandits/regret.hpp"
#include "bandits/testbed.hpp"
#include "core/errors.hpp"
#include "core/rng.hpp"
#include "lessons/cli/lesson_app.hpp"
#include "lessons/cli/registry.hpp"
#include "lessons/text/chart.hpp"
#include "lessons/text/progress.hpp"
#include "lessons/text/style.hpp"
#include "lessons/text/table.hpp"

namespace {

using namespace rl::bandits;
using Clock = std::chrono::steady_clock;

struct Settings {
  int arms = 10;
  int runs = 2000;
  int steps = 1000;
  int threads = 2;
  double epsilon = 0.1;
  std::string agents;
  std::string section = "all";
  bool bernoulli = false;
  bool nonstationary = false;
  int horizon = 100000;
  int regret_runs = 50;
};

// What every section needs: where to print, the settings, the testbed of Figs 2.2–2.4 and 2.6.
struct Context {
  rl::cli::Output& out;
  Settings settings;
  TestbedOptions testbed;
  ExperimentOptions experiment;

  // Unicode as is; with --ascii every symbol spelled out (R̄ has a combining bar: "Rbar").
  std::string t(std::string text) const {
    if (!out.style().unicode) {
      for (std::size_t at; (at = text.find("R̄")) != std::string::npos;) text.replace(at, 3, "Rbar");
    }
    return rl::text::styled_text(text, out.style());
  }
  void line(const std::string& text = "") const { out.line(t(text)); }
  void formula(const std::string& text) const { out.formula(t(text)); }
  void notice(const std::string& text) const { out.notice(t(text)); }
  void heading(const std::string& title, const std::string& subtitle) const {
    out.heading(t(title), t(subtitle));
  }
};

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string with_commas(long long n) {
  std::string digits = std::to_string(n);
  std::string out;
  const int first = static_cast<int>(digits.size()) % 3;
  for (int i = 0; i < static_cast<int>(digits.size()); ++i) {
    if (i > 0 && (i - first) % 3 == 0) out += ',';
    out += digits[static_cast<std::size_t>(i)];
  }
  return out;
}

// Mean of a per-step curve over steps from..to (1-based; the curve has every step).
double window(const Curve& curve, int from, int to) {
  double sum = 0.0;
  for (int s = from; s <= to; ++s) sum += curve.mean[static_cast<std::size_t>(s - 1)];
  return sum / (to - from + 1);
}

// The last tenth of the run, e.g. steps 901–1000.
int window_start(int steps) {
  return steps - std::max(1, steps / 10) + 1;
}

std::vector<rl::text::Series> series_of(const ExperimentResult& result,
                                        const std::vector<std::string>& labels,
                                        Curve AgentResult::*curve, double scale = 1.0) {
  std::vector<rl::text::Series> series;
  for (std::size_t i = 0; i < result.agents.size(); ++i) {
    std::vector<double> y = (result.agents[i].*curve).mean;
    for (double& v : y) v *= scale;
    std::vector<double> x(result.steps.begin(), result.steps.end());
    series.push_back({.name = labels[i], .y = std::move(y), .x = std::move(x)});
  }
  return series;
}

void reward_chart(const Context& c, const ExperimentResult& r,
                  const std::vector<std::string>& labels, const std::string& title) {
  c.out.chart(series_of(r, labels, &AgentResult::reward),
              {.title = title, .x_label = "steps", .y_label = "", .width = 96, .height = 12});
}

void optimal_chart(const Context& c, const ExperimentResult& r,
                   const std::vector<std::string>& labels, const std::string& title) {
  c.out.chart(series_of(r, labels, &AgentResult::optimal, 100.0), {.title = title,
                                                                   .x_label = "steps",
                                                                   .y_label = "",
                                                                   .width = 96,
                                                                   .height = 12,
                                                                   .y_min = 0.0,
                                                                   .y_max = 100.0});
}

// One row per agent: reward and % optimal averaged over the last tenth of the steps, the regret
// at T and the average reward of the whole run. The ± columns are standard errors (of the last
// step; the window's are smaller).
void summary_table(const Context& c, const ExperimentResult& r,
                   const std::vector<std::string>& labels, const std::string& title,
                   const std::string& label_header) {
  const int steps = r.steps.back();
  const int from = window_start(steps);
  rl::text::Table table;
  table.title = fmt::format("{}: reward and % optimal over steps {}–{}, regret at T = {}", title,
                            from, steps, steps);
  table.row_label_header = label_header;
  table.columns = {"reward", "±", "% optimal", "±", "regret", "±", "avg reward 1–T"};
  table.precision = {3, 3, 1, 1, 1, 1, 3};
  for (std::size_t i = 0; i < r.agents.size(); ++i) {
    const AgentResult& a = r.agents[i];
    table.add_row(labels[i],
                  {window(a.reward, from, steps), a.reward.std_error.back(),
                   100.0 * window(a.optimal, from, steps), 100.0 * a.optimal.std_error.back(),
                   a.regret.mean.back(), a.regret.std_error.back(), a.average_reward.mean});
  }
  c.out.table(table);
}

ExperimentResult run(const Context& c, const TestbedOptions& testbed,
                     const std::vector<Agent>& agents) {
  return run_experiment(testbed, agents, c.experiment);
}

// "2000 runs × 1000 steps · <testbed> · <extra>", broken into lines of at most 100 columns.
std::string setup_line(const Context& c, const TestbedOptions& testbed, const std::string& extra) {
  std::vector<std::string> parts = {
      fmt::format("{} runs × {} steps", c.experiment.runs, c.experiment.steps), describe(testbed)};
  if (!extra.empty()) parts.push_back(extra);
  std::string text;
  int width = 0;
  for (const std::string& part : parts) {
    const int w = rl::text::display_width(part);
    if (width > 0 && width + 3 + w > 100) {
      text += "\n";
      width = 0;
    } else if (width > 0) {
      text += " · ";
      width += 3;
    }
    text += part;
    width += w;
  }
  return text;
}

// --trace: the first updates of one ε-greedy agent, number by number.
void trace_updates(const Context& c) {
  rl::Rng testbed_rng = rl::make_rng(c.out.seed(), 1000);
  Testbed bed = make_testbed(c.testbed, testbed_rng);
  EpsilonGreedy agent(c.settings.arms, {.epsilon = 0.1});
  rl::Rng agent_rng = rl::make_rng(c.out.seed(), 1001);
  rl::Rng reward_rng = rl::make_rng(c.out.seed(), 1002);
  c.line("  Trace: the first 12 updates of ε = 0.1 on one testbed");
  for (int t = 1; t <= 12; ++t) {
    const int arm = agent.select(agent_rng);
    const double reward = bed.pull(arm, reward_rng);
    const ArmUpdate u = agent.update(arm, reward);
    c.line(
        fmt::format("    t={:<3} A={:<2} R={:>6.3f}   Q({}) {:>6.3f} → {:>6.3f}   "
                    "= Q + (1/{}) (R − Q){}",
                    t, arm, reward, arm, u.old_estimate, u.new_estimate,
                    agent.counts()[static_cast<std::size_t>(arm)],
                    bed.is_optimal(arm) ? "   (optimal arm)" : ""));
  }
  c.line();
}

// -----------------------------------------------------------------------------------------------
// Fig 2.2

void figure_2_2(const Context& c) {
  const int k = c.settings.arms;
  std::vector<Agent> agents = {EpsilonGreedy(k, {.epsilon = 0.0}),
                               EpsilonGreedy(k, {.epsilon = 0.01}),
                               EpsilonGreedy(k, {.epsilon = 0.1})};
  std::vector<std::string> labels = {"ε = 0 (greedy)", "ε = 0.01", "ε = 0.1"};
  if (c.settings.nonstationary) {  // Exercise 2.5: a constant step size tracks moving means
    agents.push_back(EpsilonGreedy(k, {.epsilon = 0.1, .alpha = 0.1}));
    labels.push_back("ε = 0.1, α = 0.1");
  }
  c.heading(fmt::format("The {}-armed testbed — Sutton & Barto, Figure 2.2", k),
            setup_line(c, c.testbed, "sample-average estimates"));
  c.formula("A_t = argmax_a Q_t(a) with probability 1 − ε, else a random arm      (§2.2)");
  c.formula("Q_{n+1} = Q_n + (R_n − Q_n) / n                                      (eq. 2.3)");
  if (c.out.trace()) trace_updates(c);

  const Clock::time_point start = Clock::now();
  const ExperimentResult r = run(c, c.testbed, agents);
  const double elapsed = seconds_since(start);

  reward_chart(c, r, labels, "Figure 2.2: average reward");
  optimal_chart(c, r, labels, "Figure 2.2: % optimal action");
  summary_table(c, r, labels, "Figure 2.2", "ε");
  const int steps = r.steps.back();
  const double greedy_optimal = 100.0 * window(r.agents[0].optimal, window_start(steps), steps);
  c.notice(fmt::format(
      "the greedy agent locks onto the first arm that looks good and picks the best arm in only "
      "{:.0f}% of the runs; it never learns more. ε = 0.1 explores and finds the best arm soonest, "
      "but can pick it at most 1 − ε + ε/k = {:.0f}% of the time; ε = 0.01 learns slowly and would "
      "overtake it in the long run.{}",
      greedy_optimal, 100.0 * (0.9 + 0.1 / k),
      c.settings.nonstationary
          ? " On moving means (Exercise 2.5) the sample averages lag behind; the constant step "
            "size α = 0.1 weights recent rewards more and tracks them."
          : ""));
  c.line(fmt::format("{:>80}", fmt::format("{} pulls in {:.2f} s ({} threads): {:.1f} M pulls/s",
                                           with_commas(r.pulls), elapsed, c.experiment.threads,
                                           static_cast<double>(r.pulls) / elapsed / 1e6)));
}

// -----------------------------------------------------------------------------------------------
// Fig 2.3

void figure_2_3(const Context& c) {
  const int k = c.settings.arms;
  const double eps = c.settings.epsilon;
  const std::vector<Agent> agents = {
      EpsilonGreedy(k, {.epsilon = 0.0, .alpha = 0.1, .initial_value = 5.0}),
      EpsilonGreedy(k, {.epsilon = eps, .alpha = 0.1, .initial_value = 0.0})};
  const std::vector<std::string> labels = {"optimistic: Q1 = 5, ε = 0",
                                           fmt::format("realistic: Q1 = 0, ε = {:g}", eps)};
  c.heading("Optimistic initial values — Sutton & Barto, Figure 2.3",
            setup_line(c, c.testbed, "constant step size α = 0.1"));
  c.formula("Q_1(a) = 5 for every arm;   Q_{n+1} = Q_n + α (R_n − Q_n)               (eq. 2.5)");
  const ExperimentResult r = run(c, c.testbed, agents);
  optimal_chart(c, r, labels, "Figure 2.3: % optimal action");

  // Where the optimistic curve peaks early on (the book's spike just after step k).
  const Curve& optimistic = r.agents[0].optimal;
  const int early = std::min<int>(3 * k, static_cast<int>(optimistic.mean.size()));
  int peak = 0;
  for (int s = 1; s < early; ++s) {
    if (optimistic.mean[static_cast<std::size_t>(s)] >
        optimistic.mean[static_cast<std::size_t>(peak)]) {
      peak = s;
    }
  }
  summary_table(c, r, labels, "Figure 2.3", "agent");
  c.notice(fmt::format(
      "optimism makes even a greedy agent explore. Every reward disappoints an estimate of 5, so "
      "the agent moves on to an arm it has not tried; after all {} arms have had a turn, the best "
      "one tends to disappoint least, hence the spike at step {} ({:.0f}% optimal). It beats "
      "ε-greedy later because it stops exploring, which is also why the trick only helps at the "
      "start and is no use on a non-stationary problem.",
      k, peak + 1, 100.0 * optimistic.mean[static_cast<std::size_t>(peak)]));
}

// -----------------------------------------------------------------------------------------------
// Fig 2.4

void figure_2_4(const Context& c) {
  const int k = c.settings.arms;
  const double eps = c.settings.epsilon;
  const std::vector<Agent> agents = {Ucb(k, {.c = 2.0}), EpsilonGreedy(k, {.epsilon = eps})};
  const std::vector<std::string> labels = {"UCB c = 2", fmt::format("ε-greedy ε = {:g}", eps)};
  c.heading("Upper-confidence-bound action selection — Sutton & Barto, Figure 2.4",
            setup_line(c, c.testbed, "sample averages"));
  c.formula("A_t = argmax_a [ Q_t(a) + c √( ln t / N_t(a) ) ]                       (eq. 2.10)");
  const ExperimentResult r = run(c, c.testbed, agents);
  reward_chart(c, r, labels, "Figure 2.4: average reward");
  summary_table(c, r, labels, "Figure 2.4", "agent");
  c.notice(
      "UCB explores where it is uncertain instead of at random: the bonus √(ln t / N) is large "
      "for arms tried rarely and shrinks as they are tried, so bad arms are dropped for good. "
      "The spike at step k + 1: once every arm has been tried, the arm with the best single "
      "reward (often the best arm) is chosen; then its bonus shrinks, the others' grow, and the "
      "agent explores again for a while.");
}

// -----------------------------------------------------------------------------------------------
// Fig 2.5

void figure_2_5(const Context& c) {
  const int k = c.settings.arms;
  TestbedOptions shifted = c.testbed;
  shifted.mean_offset = 4.0;
  const std::vector<Agent> agents = {GradientBandit(k, {.alpha = 0.1, .baseline = true}),
                                     GradientBandit(k, {.alpha = 0.4, .baseline = true}),
                                     GradientBandit(k, {.alpha = 0.1, .baseline = false}),
                                     GradientBandit(k, {.alpha = 0.4, .baseline = false})};
  const std::vector<std::string> labels = {"α = 0.1, baseline", "α = 0.4, baseline",
                                           "α = 0.1, no baseline", "α = 0.4, no baseline"};
  c.heading("The gradient bandit algorithm — Sutton & Barto, Figure 2.5",
            setup_line(c, shifted, "soft-max of preferences H(a)"));
  c.formula("π_t(a) = e^{H_t(a)} / Σ_b e^{H_t(b)}                                   (eq. 2.11)");
  c.formula("H_{t+1}(a) = H_t(a) + α (R_t − R̄_t) (1[a = A_t] − π_t(a))            (eq. 2.12)");
  const ExperimentResult r = run(c, shifted, agents);
  optimal_chart(c, r, labels, "Figure 2.5: % optimal action");
  summary_table(c, r, labels, "Figure 2.5", "agent");
  c.notice(
      "with q*(a) near +4 every reward is positive. Without a baseline each reward pushes up the "
      "arm just pulled, whatever it is, and learning is slow and noisy. The baseline R̄_t (the "
      "average reward so far) turns the update into a comparison: an arm better than average "
      "gains preference, a worse one loses it. The baseline changes nothing in expectation (the "
      "gradient is the same) but removes most of the variance.");
}

// -----------------------------------------------------------------------------------------------
// Fig 2.6

std::string power_of_two_label(int e) {
  return e >= 0 ? std::to_string(1 << e) : fmt::format("1/{}", 1 << -e);
}

void figure_2_6(const Context& c) {
  const int k = c.settings.arms;
  const std::vector<AgentFamily> families = figure_2_6_families(k);
  const std::vector<std::string> labels = {"ε-greedy (ε)", "gradient bandit (α)", "UCB (c)",
                                           "optimistic greedy (Q1)"};
  const std::vector<std::string> methods = {"ε-greedy", "the gradient bandit", "UCB",
                                            "optimistic greedy (α = 0.1)"};
  const std::vector<std::string> symbols = {"ε", "α", "c", "Q1"};
  int agents = 0;
  for (const AgentFamily& f : families) agents += static_cast<int>(f.values.size());
  c.heading("A parameter study — Sutton & Barto, Figure 2.6",
            setup_line(c, c.testbed, fmt::format("{} agents", agents)));
  c.formula(
      fmt::format("y = average reward over the first {} steps = (1/T) Σ_t R_t, mean over runs",
                  c.experiment.steps));
  ExperimentOptions options = c.experiment;
  rl::text::ProgressBar bar("Figure 2.6 runs", options.runs, !c.out.quick(), c.out.style().unicode);
  int shown = 0;
  options.progress = [&](int done) {
    bar.advance(done - shown);
    shown = done;
  };
  const std::vector<StudyCurve> study = parameter_study(c.testbed, families, options);
  bar.finish();

  std::vector<rl::text::Series> series;
  for (std::size_t f = 0; f < study.size(); ++f) {
    rl::text::Series s{.name = labels[f], .y = {}, .x = {}};
    for (std::size_t i = 0; i < study[f].values.size(); ++i) {
      s.x.push_back(std::log2(study[f].values[i]));
      s.y.push_back(study[f].average_reward[i].mean);
    }
    series.push_back(std::move(s));
  }
  c.out.chart(series,
              {.title = "Figure 2.6: average reward over the first steps, against the parameter",
               .x_label = "log2 of ε, α, c or Q1 (-7 = 1/128, 0 = 1, 2 = 4)",
               .y_label = "",
               .width = 96,
               .height = 12});

  rl::text::Table table;
  table.title = "Figure 2.6: average reward by parameter value";
  table.row_label_header = "method (parameter)";
  for (int e = -7; e <= 2; ++e) table.columns.push_back(power_of_two_label(e));
  table.default_precision = 2;
  std::string best_text;
  for (std::size_t f = 0; f < study.size(); ++f) {
    std::vector<rl::text::Cell> row(10);
    std::size_t best = 0;
    for (std::size_t i = 0; i < study[f].values.size(); ++i) {
      const int e = static_cast<int>(std::lround(std::log2(study[f].values[i])));
      row[static_cast<std::size_t>(e + 7)] = study[f].average_reward[i].mean;
      if (study[f].average_reward[i].mean > study[f].average_reward[best].mean) best = i;
    }
    table.add_row(labels[f], row);
    best_text += fmt::format(
        "{}{} at {} = {}",
        f == 0                  ? ""
        : f + 1 == study.size() ? " and "
                                : ", ",
        methods[f], symbols[f],
        power_of_two_label(static_cast<int>(std::lround(std::log2(study[f].values[best])))));
  }
  c.out.table(table);
  c.notice(fmt::format(
      "every method is best at an intermediate value of its parameter (here {}): too little "
      "exploration locks in a bad arm, too much wastes pulls. The curves are flat near their "
      "peaks, so none of the methods is very sensitive to its parameter, and on this testbed UCB "
      "does best.",
      best_text));
}

// -----------------------------------------------------------------------------------------------
// The regret view of the course notes

void regret_section(const Context& c) {
  const int k = c.settings.arms;
  const int horizon = c.settings.horizon;
  // Bernoulli arms with evenly spaced means 0.9 ... 0 (for k = 10: 0.9, 0.8, ..., 0).
  TestbedOptions coins{.arms = k, .kind = ArmKind::Bernoulli};
  for (int a = 0; a < k; ++a)
    coins.fixed_means.push_back(k == 1 ? 0.9 : 0.9 * (1.0 - a / (k - 1.0)));
  // Explore-first tuned to T (course notes): N ≈ (T/K)^(2/3) (ln T)^(1/3).
  const int tuned = std::max(
      1, static_cast<int>(std::lround(std::pow(static_cast<double>(horizon) / k, 2.0 / 3.0) *
                                      std::cbrt(std::log(static_cast<double>(horizon))))));
  std::vector<int> ns = {10, tuned / 10, tuned};
  std::sort(ns.begin(), ns.end());
  ns.erase(std::unique(ns.begin(), ns.end()), ns.end());
  ns.erase(std::remove_if(ns.begin(), ns.end(),
                          [&](int n) { return n < 1 || static_cast<long long>(n) * k > horizon; }),
           ns.end());
  if (ns.empty()) ns.push_back(1);  // so many arms that even N = 1 does not fit in T

  std::vector<Agent> agents = {EpsilonGreedy(k, {.epsilon = 1.0})};
  std::vector<std::string> labels = {"uniform"};
  std::vector<std::string> theory = {"T"};
  for (int n : ns) {
    agents.push_back(ExploreFirst(k, {.pulls_per_arm = n}));
    labels.push_back(fmt::format("explore-first N={}{}", n, n == tuned ? " (tuned)" : ""));
    theory.push_back(n == tuned ? "O(T^(2/3) (K ln T)^(1/3))" : "T if it commits wrongly");
  }
  agents.push_back(EpsilonGreedy(k, {.epsilon = 0.1}));
  labels.push_back("ε = 0.1");
  theory.push_back("T");
  agents.push_back(EpsilonGreedy(k, {.epsilon = 1.0, .schedule = EpsilonDecay::CourseNotes}));
  labels.push_back("ε_t = (K ln t / t)^(1/3)");
  theory.push_back("O(T^(2/3) (K ln T)^(1/3))");
  agents.push_back(Ucb::ucb1(k));
  labels.push_back("UCB1");
  theory.push_back("ln T");

  ExperimentOptions options = c.experiment;
  options.runs = c.settings.regret_runs;
  options.steps = horizon;
  options.record_steps = log_spaced_steps(horizon, 60);

  c.heading(
      "Regret: how fast do the mistakes add up? — course notes, The Multi-Armed Bandit Problem",
      fmt::format("{} runs × T = {} steps · {} Bernoulli arms, means {}", options.runs,
                  with_commas(horizon), k,
                  k >= 3
                      ? fmt::format("{:g}, {:g}, ..., {:g}", coins.fixed_means[0],
                                    coins.fixed_means[1], coins.fixed_means.back())
                      : fmt::format("{:g}, {:g}", coins.fixed_means[0], coins.fixed_means.back())));
  c.formula("ρ_T = T μ* − Σ_t E[R_t]   (cumulative regret; charted: Σ_t μ* − q*(A_t))");
  c.formula("Hoeffding, rewards in [0,1]:  P( |Q(a) − μ(a)| ≤ √(2 ln T / N_a) ) ≥ 1 − 2/T²");
  c.line("  uniform        every arm equally often: ρ_T = T (μ* − mean of μ), linear in T");
  c.line("  explore-first  N pulls per arm, then commit: ρ_T ≤ N·K + T·2√(2 ln T / N), and");
  c.line(
      "                 N = (T/K)^(2/3) (ln T)^(1/3) balances them: ρ_T = O(T^(2/3) (K ln "
      "T)^(1/3))");
  c.line("  ε-greedy       ε_t = (K ln t / t)^(1/3) reaches the same rate; a constant ε is linear");
  c.line("  UCB1           optimism: Q(a) + √(2 ln t / N(a)) ≥ μ(a) with high probability, so");
  c.line("                 a bad arm (gap Δ) is pulled O(ln T/Δ²) times: ρ_T = O(Σ ln T/Δ)");
  c.line();

  rl::text::ProgressBar bar("regret runs", options.runs, !c.out.quick(), c.out.style().unicode);
  int shown = 0;
  options.progress = [&](int done) {
    bar.advance(done - shown);
    shown = done;
  };
  const ExperimentResult r = run_experiment(coins, agents, options);
  bar.finish();
  std::vector<rl::text::Series> series;
  for (std::size_t i = 0; i < r.agents.size(); ++i) {
    rl::text::Series s{.name = labels[i], .y = {}, .x = {}};
    for (std::size_t j = 0; j < r.steps.size(); ++j) {
      s.x.push_back(r.steps[j]);
      const double v = r.agents[i].pseudo_regret.mean[j];
      s.y.push_back(v > 0.0 ? std::log10(v) : std::nan(""));
    }
    series.push_back(std::move(s));
  }
  c.out.chart(series,
              {.title = "Regret: log10 of the cumulative regret against T (log-log: the slope "
                        "is the growth exponent)",
               .x_label = "T (log scale)",
               .y_label = "",
               .width = 96,
               .height = 14,
               .log_x = true});

  const int from = std::max(2, horizon / 10);
  rl::text::Table table;
  table.title = fmt::format(
      "Regret: regret at T = {} and its growth exponent b (ρ_T ≈ a T^b, fitted on "
      "T = {}..{})",
      horizon, from, horizon);
  table.row_label_header = "agent";
  table.columns = {"regret ρ_T", "± SE", "pseudo-regret", "b", "theory"};
  table.precision = {0, 0, 0, 2, 0};
  std::vector<double> exponents;
  for (std::size_t i = 0; i < r.agents.size(); ++i) {
    const AgentResult& a = r.agents[i];
    const double b = growth_exponent(r.steps, a.pseudo_regret.mean, from, horizon);
    exponents.push_back(b);
    table.add_row(labels[i], {a.regret.mean.back(), a.regret.std_error.back(),
                              a.pseudo_regret.mean.back(), b, theory[i]});
  }
  c.out.table(table);
  c.notice(fmt::format(
      "uniform exploration and a constant ε pay a fixed price every step, so their regret grows "
      "linearly (b ≈ {:.2f} and {:.2f}). Explore-first pays N·K pulls up front and is then flat "
      "if it committed to the best arm; with N = {} it commits wrongly in some runs and keeps "
      "growing (b ≈ {:.2f}). The notes' N guarantees O(T^(2/3)) on every instance, so on an easy "
      "one like this it explores longer than needed: a bound is a worst case, not a forecast. "
      "Decaying ε_t = (K ln t/t)^(1/3) bends the curve towards T^(2/3) (b ≈ {:.2f}), with a large "
      "constant at this T. UCB1's optimism, built on the same Hoeffding bound, tries a bad arm "
      "only about ln T / Δ² times and adapts to the instance without knowing T: its regret grows "
      "like ln T, the flattest curve (b ≈ {:.2f}; ln T itself has b = 1/ln T ≈ {:.2f}).",
      exponents[0], exponents[exponents.size() - 3], ns.front(), exponents[1],
      exponents[exponents.size() - 2], exponents.back(),
      1.0 / std::log(static_cast<double>(horizon))));
}

// -----------------------------------------------------------------------------------------------
// --agents LIST

void custom_agents(const Context& c, const std::vector<Agent>& agents) {
  std::vector<std::string> labels;
  for (const Agent& a : agents) labels.push_back(name(a));
  c.heading("Your agents on the testbed", setup_line(c, c.testbed, ""));
  const Clock::time_point start = Clock::now();
  const ExperimentResult r = run(c, c.testbed, agents);
  const double elapsed = seconds_since(start);
  reward_chart(c, r, labels, "Your agents: average reward");
  optimal_chart(c, r, labels, "Your agents: % optimal action");
  summary_table(c, r, labels, "Your agents", "agent");
  c.line(fmt::format("  {} pulls in {:.2f} s ({} threads)", with_commas(r.pulls), elapsed,
                     c.experiment.threads));
}

int run_lesson_bandits(int argc, char** argv) {
  rl::cli::LessonApp app(
      "lesson-bandits",
      "Multi-armed bandits: Sutton & Barto Figs 2.2-2.6 on the 10-armed testbed, "
      "and the regret of explore-first, eps-greedy and UCB (course notes)");
  Settings s;
  app.add_count("--arms", s.arms, "Number of arms K", 2, 1000);
  app.add_count("--runs", s.runs, "Independent runs per experiment (default 2000; --quick 200)", 1,
                1000000);
  app.add_count("--steps", s.steps, "Steps per run (default 1000; --quick 500)", 10, 100000);
  app.add_probability("--epsilon", s.epsilon,
                      "The eps of the eps-greedy comparator in Figs 2.3, 2.4");
  app.add_text("--agents", s.agents,
               "Run these agents instead of the walk-through, e.g. \"eps:0.1,ucb:2,etc:50\"; "
               "forms: " +
                   agent_spec_forms());
  app.add_flag("--bernoulli", s.bernoulli, "Bernoulli arms (q*(a) ~ U(0,1)) for Figs 2.2-2.6");
  app.add_flag("--nonstationary", s.nonstationary,
               "Random-walk means (Exercise 2.5: equal starts, N(0, 0.01^2) steps)");
  app.add_count("--threads", s.threads, "Worker threads (the results do not depend on it)", 1, 256);
  app.add_count("--horizon", s.horizon, "T of the regret section (default 100000; --quick 10000)",
                100, 100000000);
  app.add_count("--regret-runs", s.regret_runs,
                "Runs of the regret section (default 50; --quick 20)", 1, 1000000);
  app.add_choice("--section", s.section, "Only this section",
                 {"all", "2.2", "2.3", "2.4", "2.5", "2.6", "regret"});
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;
  const Clock::time_point start = Clock::now();
  rl::cli::Output& out = app.out();
  if (out.quick()) {
    if (app.app().count("--runs") == 0) s.runs = 200;
    if (app.app().count("--steps") == 0) s.steps = 500;
    if (app.app().count("--horizon") == 0) s.horizon = 10000;
    if (app.app().count("--regret-runs") == 0) s.regret_runs = 20;
  }

  TestbedOptions testbed{.arms = s.arms};
  if (s.bernoulli) testbed.kind = ArmKind::Bernoulli;
  if (s.nonstationary) {
    testbed.means_sd = 0.0;
    testbed.walk_sd = 0.01;
  }
  const Context c{.out = out,
                  .settings = s,
                  .testbed = testbed,
                  .experiment = {.runs = s.runs,
                                 .steps = s.steps,
                                 .seed = out.seed(),
                                 .threads = s.threads,
                                 .record_steps = {}}};

  if (!s.agents.empty()) {
    std::vector<Agent> agents;
    try {
      agents = parse_agents(s.agents, s.arms, s.steps);
    } catch (const rl::InvalidOption& e) {
      throw rl::InvalidOption(std::string("--agents: ") + e.what());
    }
    for (const Agent& a : agents) {
      if (needs_unit_rewards(a) && !s.bernoulli) {
        throw rl::InvalidOption(fmt::format(
            "--agents: '{}' needs rewards in [0, 1]; add --bernoulli for Bernoulli arms", name(a)));
      }
    }
    custom_agents(c, agents);
    return 0;
  }
  const auto wanted = [&](const char* name) { return s.section == "all" || s.section == name; };
  if (wanted("2.2")) {
    figure_2_2(c);
    out.pause("Figure 2.2");
  }
  if (wanted("2.3")) {
    figure_2_3(c);
    out.pause("Figure 2.3");
  }
  if (wanted("2.4")) {
    figure_2_4(c);
    out.pause("Figure 2.4");
  }
  if (wanted("2.5")) {
    figure_2_5(c);
    out.pause("Figure 2.5");
  }
  if (wanted("2.6")) {
    figure_2_6(c);
    out.pause("Figure 2.6");
  }
  if (wanted("regret")) regret_section(c);
  out.line();
  out.line(
      fmt::format("  lesson-bandits finished in {:.2f} s of wall time.", seconds_since(start)));
  return 0;
}

// The tour's picture: Fig 2.2's average-reward curves, on 200 runs instead of 2000.
void preview_bandits(rl::cli::Output& out) {
  const std::vector<Agent> agents = {EpsilonGreedy(10, {.epsilon = 0.0}),
                                     EpsilonGreedy(10, {.epsilon = 0.01}),
                                     EpsilonGreedy(10, {.epsilon = 0.1})};
  const ExperimentResult r =
      run_experiment(TestbedOptions{}, agents, {.runs = 200, .steps = 1000, .seed = out.seed()});
  const std::vector<std::string> labels = {"greedy", "ε = 0.01", "ε = 0.1"};
  out.line(rl::text::render_line_chart(
      series_of(r, labels, &AgentResult::reward),
      {.title = "Average reward on the 10-armed testbed (Fig 2.2, 200 runs)",
       .x_label = "steps",
       .y_label = "",
       .width = 96,
       .height = 5,
       .y_min = 0.0,
       .y_max = 1.6},
      out.style()));
}

const rl::cli::Registrar registrar{{.name = "lesson-bandits",
                                    .summary =
                                        "k-armed bandits: eps-greedy, optimism, UCB, gradient, "
                                        "parameter study, regret",
                                    .figure = "S&B Fig 2.2-2.6; course notes regret",
                                    .run = run_lesson_bandits,
                                    .order = 10,
                                    .preview = preview_bandits}};

}  // namespace
