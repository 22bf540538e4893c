// lesson-bandits: the k-armed bandit problem of Sutton & Barto chapter 2, and the regret view of
// the course notes.
//
// Sections, in order: Fig 2.2 (ε-greedy on the 10-armed testbed), Fig 2.3 (optimistic initial
// values), Fig 2.4 (UCB), Fig 2.5 (the gradient bandit), Fig 2.6 (the parameter study), and the
// growth of the cumulative regret on Bernoulli arms (uniform exploration, explore-first,
// ε-greedy, UCB1). `--agents LIST` instead runs one experiment with the agents you name.
#include "lessons/lesson_bandits.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include "bandits/agent_spec.hpp"
#include "bandits/regret.hpp"
#include "core/errors.hpp"
#include "core/rng.hpp"
#include "lessons/cli/lesson_app.hpp"
#include "lessons/cli/registry.hpp"
#include "lessons/cli/runs.hpp"
#include "lessons/text/chart.hpp"
#include "lessons/text/progress.hpp"
#include "lessons/text/style.hpp"
#include "lessons/text/table.hpp"

namespace rl::lessons {

using namespace rl::bandits;

namespace {

ExperimentOptions options_of(const BanditExperiment& e) {
  return {.runs = e.runs,
          .steps = e.steps,
          .seed = e.seed,
          .threads = e.threads,
          .record_steps = {},
          .progress = e.progress};
}

BanditFigure run_figure(const BanditExperiment& e, const TestbedOptions& testbed,
                        const std::vector<Agent>& agents, std::vector<std::string> labels) {
  return {.labels = std::move(labels),
          .testbed = testbed,
          .result = run_experiment(testbed, agents, options_of(e))};
}

std::vector<rl::text::Series> series_of(const BanditFigure& f, Curve AgentResult::*curve,
                                        double scale = 1.0) {
  std::vector<rl::text::Series> series;
  for (std::size_t i = 0; i < f.result.agents.size(); ++i) {
    std::vector<double> y = (f.result.agents[i].*curve).mean;
    for (double& v : y) v *= scale;
    std::vector<double> x(f.result.steps.begin(), f.result.steps.end());
    series.push_back({.name = f.labels[i], .y = std::move(y), .x = std::move(x)});
  }
  return series;
}

// Mean of a per-step curve over steps from..to (1-based; the curve has every step).
double window(const Curve& curve, int from, int to) {
  return rl::cli::mean_of_range(curve.mean, static_cast<std::size_t>(from - 1),
                                static_cast<std::size_t>(to));
}

// The last tenth of the run, e.g. steps 901–1000.
int window_start(int steps) {
  return steps - std::max(1, steps / 10) + 1;
}

}  // namespace

BanditFigure agents_figure(const BanditExperiment& experiment, const std::vector<Agent>& agents) {
  std::vector<std::string> labels;
  for (const Agent& a : agents) labels.push_back(name(a));
  return run_figure(experiment, experiment.testbed, agents, std::move(labels));
}

BanditFigure epsilon_greedy_figure(const EpsilonGreedySettings& s) {
  const int k = s.experiment.testbed.arms;
  std::vector<Agent> agents;
  std::vector<std::string> labels;
  for (double eps : s.epsilons) {
    agents.push_back(EpsilonGreedy(k, {.epsilon = eps}));
    labels.push_back(eps == 0.0 ? "ε = 0 (greedy)" : fmt::format("ε = {:g}", eps));
  }
  if (s.tracking_alpha > 0.0) {  // Exercise 2.5: a constant step size tracks moving means
    agents.push_back(EpsilonGreedy(k, {.epsilon = 0.1, .alpha = s.tracking_alpha}));
    labels.push_back(fmt::format("ε = 0.1, α = {:g}", s.tracking_alpha));
  }
  return run_figure(s.experiment, s.experiment.testbed, agents, std::move(labels));
}

std::vector<TraceStep> epsilon_greedy_trace(const TestbedOptions& testbed, double epsilon,
                                            std::uint64_t seed, int steps) {
  Rng testbed_rng = make_rng(seed, 1000);
  Testbed bed = make_testbed(testbed, testbed_rng);
  EpsilonGreedy agent(testbed.arms, {.epsilon = epsilon});
  Rng agent_rng = make_rng(seed, 1001);
  Rng reward_rng = make_rng(seed, 1002);
  std::vector<TraceStep> trace;
  for (int t = 1; t <= steps; ++t) {
    const int arm = agent.select(agent_rng);
    const ArmUpdate u = agent.update(arm, bed.pull(arm, reward_rng));
    trace.push_back({.t = t,
                     .update = u,
                     .pulls = agent.counts()[static_cast<std::size_t>(arm)],
                     .optimal = bed.is_optimal(arm)});
  }
  return trace;
}

OptimisticFigure optimistic_figure(const OptimisticSettings& s) {
  const int k = s.experiment.testbed.arms;
  const std::vector<Agent> agents = {
      EpsilonGreedy(k, {.epsilon = 0.0, .alpha = s.alpha, .initial_value = s.initial_value}),
      EpsilonGreedy(k, {.epsilon = s.epsilon, .alpha = s.alpha, .initial_value = 0.0})};
  OptimisticFigure f{.figure =
                         run_figure(s.experiment, s.experiment.testbed, agents,
                                    {fmt::format("optimistic: Q1 = {:g}, ε = 0", s.initial_value),
                                     fmt::format("realistic: Q1 = 0, ε = {:g}", s.epsilon)})};
  // The spike just after every arm has had its turn (step k + 1 in the book).
  const std::vector<double>& optimal = f.figure.result.agents[0].optimal.mean;
  const auto early = optimal.begin() + std::min<std::ptrdiff_t>(3 * k, std::ssize(optimal));
  const auto peak = std::max_element(optimal.begin(), early);
  f.peak_step = static_cast<int>(peak - optimal.begin()) + 1;
  f.peak_optimal = *peak;
  return f;
}

BanditFigure ucb_figure(const UcbSettings& s) {
  const int k = s.experiment.testbed.arms;
  return run_figure(
      s.experiment, s.experiment.testbed,
      {Ucb(k, {.c = s.c}), EpsilonGreedy(k, {.epsilon = s.epsilon})},
      {fmt::format("UCB c = {:g}", s.c), fmt::format("ε-greedy ε = {:g}", s.epsilon)});
}

BanditFigure gradient_figure(const GradientSettings& s) {
  const int k = s.experiment.testbed.arms;
  TestbedOptions shifted = s.experiment.testbed;
  shifted.mean_offset = s.mean_offset;
  std::vector<Agent> agents;
  std::vector<std::string> labels;
  for (bool baseline : {true, false}) {
    for (double alpha : s.alphas) {
      agents.push_back(GradientBandit(k, {.alpha = alpha, .baseline = baseline}));
      labels.push_back(fmt::format("α = {:g}, {}", alpha, baseline ? "baseline" : "no baseline"));
    }
  }
  return run_figure(s.experiment, shifted, agents, std::move(labels));
}

ParameterStudyFigure parameter_study_figure(const BanditExperiment& experiment) {
  const std::vector<AgentFamily> families = figure_2_6_families(experiment.testbed.arms);
  ParameterStudyFigure f;
  for (const AgentFamily& family : families) f.agents += static_cast<int>(family.values.size());
  f.curves = parameter_study(experiment.testbed, families, options_of(experiment));
  for (const StudyCurve& curve : f.curves) {
    const auto best =
        std::max_element(curve.average_reward.begin(), curve.average_reward.end(),
                         [](const Estimate& a, const Estimate& b) { return a.mean < b.mean; });
    f.best.push_back(static_cast<std::size_t>(best - curve.average_reward.begin()));
  }
  return f;
}

TestbedOptions regret_arms(int arms) {
  TestbedOptions coins{.arms = arms, .kind = ArmKind::Bernoulli};
  for (int a = 0; a < arms; ++a)
    coins.fixed_means.push_back(arms == 1 ? 0.9 : 0.9 * (1.0 - a / (arms - 1.0)));
  return coins;
}

RegretFigure regret_figure(const RegretSettings& s) {
  const int k = s.arms;
  const int horizon = s.horizon;
  RegretFigure f;
  f.coins = regret_arms(k);
  // Explore-first tuned to T (course notes): N ≈ (T/K)^(2/3) (ln T)^(1/3).
  const int tuned = std::max(
      1, static_cast<int>(std::lround(std::pow(static_cast<double>(horizon) / k, 2.0 / 3.0) *
                                      std::cbrt(std::log(static_cast<double>(horizon))))));
  f.tuned_pulls = tuned;
  std::vector<int>& ns = f.explore_first_pulls;
  ns = {10, tuned / 10, tuned};
  std::sort(ns.begin(), ns.end());
  ns.erase(std::unique(ns.begin(), ns.end()), ns.end());
  std::erase_if(ns, [&](int n) { return n < 1 || static_cast<long long>(n) * k > horizon; });
  if (ns.empty()) ns.push_back(1);  // so many arms that even N = 1 does not fit in T

  std::vector<Agent> agents;
  const auto add = [&](Agent agent, std::string label, std::string theory) {
    agents.push_back(std::move(agent));
    f.labels.push_back(std::move(label));
    f.theory.push_back(std::move(theory));
  };
  add(EpsilonGreedy(k, {.epsilon = 1.0}), "uniform", "T");
  for (int n : ns) {
    add(ExploreFirst(k, {.pulls_per_arm = n}),
        fmt::format("explore-first N={}{}", n, n == tuned ? " (tuned)" : ""),
        n == tuned ? "O(T^(2/3) (K ln T)^(1/3))" : "T if it commits wrongly");
  }
  add(EpsilonGreedy(k, {.epsilon = 0.1}), "ε = 0.1", "T");
  add(EpsilonGreedy(k, {.epsilon = 1.0, .schedule = EpsilonDecay::CourseNotes}),
      "ε_t = (K ln t / t)^(1/3)", "O(T^(2/3) (K ln T)^(1/3))");
  add(Ucb::ucb1(k), "UCB1", "ln T");

  f.result = run_experiment(f.coins, agents,
                            {.runs = s.runs,
                             .steps = horizon,
                             .seed = s.seed,
                             .threads = s.threads,
                             .record_steps = log_spaced_steps(horizon, 60),
                             .progress = s.progress});
  f.fit_from = std::max(2, horizon / 10);
  for (const AgentResult& a : f.result.agents)
    f.exponents.push_back(
        growth_exponent(f.result.steps, a.pseudo_regret.mean, f.fit_from, horizon));
  return f;
}

void print_reward_chart(cli::Output& out, const BanditFigure& f, const std::string& title) {
  out.chart(series_of(f, &AgentResult::reward),
            {.title = title, .x_label = "steps", .y_label = "", .width = 96, .height = 12});
}

void print_optimal_chart(cli::Output& out, const BanditFigure& f, const std::string& title) {
  out.chart(series_of(f, &AgentResult::optimal, 100.0), {.title = title,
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
void print_summary_table(cli::Output& out, const BanditFigure& f, const std::string& title,
                         const std::string& label_header) {
  const ExperimentResult& r = f.result;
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
    table.add_row(f.labels[i],
                  {window(a.reward, from, steps), a.reward.std_error.back(),
                   100.0 * window(a.optimal, from, steps), 100.0 * a.optimal.std_error.back(),
                   a.regret.mean.back(), a.regret.std_error.back(), a.average_reward.mean});
  }
  out.table(table);
}

}  // namespace rl::lessons

namespace {

using namespace rl::bandits;
using rl::lessons::BanditFigure;
using rl::lessons::window;
using rl::lessons::window_start;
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

// What every section needs: where to print, the settings, the experiment of Figs 2.2–2.6.
struct Context {
  rl::cli::Output& out;
  Settings settings;
  rl::lessons::BanditExperiment experiment;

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

void summary_table(const Context& c, const BanditFigure& f, const std::string& title,
                   const std::string& label_header) {
  rl::lessons::print_summary_table(c.out, f, title, label_header);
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

// A progress bar on stderr while a section's runs are computed (silent with --quick or when
// stderr is not a terminal).
class RunsBar {
 public:
  RunsBar(const Context& c, const std::string& label, int runs)
      : bar_(label, runs, !c.out.quick(), c.out.style().unicode) {}
  // For BanditExperiment::progress and RegretSettings::progress.
  std::function<void(int)> progress() {
    return [this](int done) {
      bar_.advance(done - shown_);
      shown_ = done;
    };
  }
  void finish() { bar_.finish(); }

 private:
  rl::text::ProgressBar bar_;
  int shown_ = 0;
};

// --trace: the first updates of one ε-greedy agent, number by number.
void print_trace(const Context& c, const std::vector<rl::lessons::TraceStep>& trace) {
  c.line("  Trace: the first 12 updates of ε = 0.1 on one testbed");
  for (const rl::lessons::TraceStep& s : trace) {
    const ArmUpdate& u = s.update;
    c.line(
        fmt::format("    t={:<3} A={:<2} R={:>6.3f}   Q({}) {:>6.3f} → {:>6.3f}   "
                    "= Q + (1/{}) (R − Q){}",
                    s.t, u.arm, u.reward, u.arm, u.old_estimate, u.new_estimate, s.pulls,
                    s.optimal ? "   (optimal arm)" : ""));
  }
  c.line();
}

// -----------------------------------------------------------------------------------------------
// Fig 2.2

void print_figure_2_2(const Context& c, const BanditFigure& f, double elapsed) {
  const int k = c.settings.arms;
  c.heading(fmt::format("The {}-armed testbed — Sutton & Barto, Figure 2.2", k),
            setup_line(c, f.testbed, "sample-average estimates"));
  c.formula("A_t = argmax_a Q_t(a) with probability 1 − ε, else a random arm      (§2.2)");
  c.formula("Q_{n+1} = Q_n + (R_n − Q_n) / n                                      (eq. 2.3)");
  if (c.out.trace())
    print_trace(c, rl::lessons::epsilon_greedy_trace(f.testbed, 0.1, c.out.seed()));

  rl::lessons::print_reward_chart(c.out, f, "Figure 2.2: average reward");
  rl::lessons::print_optimal_chart(c.out, f, "Figure 2.2: % optimal action");
  summary_table(c, f, "Figure 2.2", "ε");
  const ExperimentResult& r = f.result;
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

void print_figure_2_3(const Context& c, const rl::lessons::OptimisticFigure& f) {
  c.heading("Optimistic initial values — Sutton & Barto, Figure 2.3",
            setup_line(c, f.figure.testbed, "constant step size α = 0.1"));
  c.formula("Q_1(a) = 5 for every arm;   Q_{n+1} = Q_n + α (R_n − Q_n)               (eq. 2.5)");
  rl::lessons::print_optimal_chart(c.out, f.figure, "Figure 2.3: % optimal action");
  summary_table(c, f.figure, "Figure 2.3", "agent");
  c.notice(fmt::format(
      "optimism makes even a greedy agent explore. Every reward disappoints an estimate of 5, so "
      "the agent moves on to an arm it has not tried; after all {} arms have had a turn, the best "
      "one tends to disappoint least, hence the spike at step {} ({:.0f}% optimal). It beats "
      "ε-greedy later because it stops exploring, which is also why the trick only helps at the "
      "start and is no use on a non-stationary problem.",
      c.settings.arms, f.peak_step, 100.0 * f.peak_optimal));
}

// -----------------------------------------------------------------------------------------------
// Fig 2.4

void print_figure_2_4(const Context& c, const BanditFigure& f) {
  c.heading("Upper-confidence-bound action selection — Sutton & Barto, Figure 2.4",
            setup_line(c, f.testbed, "sample averages"));
  c.formula("A_t = argmax_a [ Q_t(a) + c √( ln t / N_t(a) ) ]                       (eq. 2.10)");
  rl::lessons::print_reward_chart(c.out, f, "Figure 2.4: average reward");
  summary_table(c, f, "Figure 2.4", "agent");
  c.notice(
      "UCB explores where it is uncertain instead of at random: the bonus √(ln t / N) is large "
      "for arms tried rarely and shrinks as they are tried, so bad arms are dropped for good. "
      "The spike at step k + 1: once every arm has been tried, the arm with the best single "
      "reward (often the best arm) is chosen; then its bonus shrinks, the others' grow, and the "
      "agent explores again for a while.");
}

// -----------------------------------------------------------------------------------------------
// Fig 2.5

void print_figure_2_5(const Context& c, const BanditFigure& f) {
  c.heading("The gradient bandit algorithm — Sutton & Barto, Figure 2.5",
            setup_line(c, f.testbed, "soft-max of preferences H(a)"));
  c.formula("π_t(a) = e^{H_t(a)} / Σ_b e^{H_t(b)}                                   (eq. 2.11)");
  c.formula("H_{t+1}(a) = H_t(a) + α (R_t − R̄_t) (1[a = A_t] − π_t(a))            (eq. 2.12)");
  rl::lessons::print_optimal_chart(c.out, f, "Figure 2.5: % optimal action");
  summary_table(c, f, "Figure 2.5", "agent");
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

int log2_of(double value) {
  return static_cast<int>(std::lround(std::log2(value)));
}

void print_figure_2_6_heading(const Context& c) {
  int agents = 0;
  for (const AgentFamily& f : figure_2_6_families(c.settings.arms))
    agents += static_cast<int>(f.values.size());
  c.heading("A parameter study — Sutton & Barto, Figure 2.6",
            setup_line(c, c.experiment.testbed, fmt::format("{} agents", agents)));
  c.formula(
      fmt::format("y = average reward over the first {} steps = (1/T) Σ_t R_t, mean over runs",
                  c.experiment.steps));
}

void print_figure_2_6(const Context& c, const rl::lessons::ParameterStudyFigure& f) {
  const std::vector<std::string> labels = {"ε-greedy (ε)", "gradient bandit (α)", "UCB (c)",
                                           "optimistic greedy (Q1)"};
  const std::vector<std::string> methods = {"ε-greedy", "the gradient bandit", "UCB",
                                            "optimistic greedy (α = 0.1)"};
  const std::vector<std::string> symbols = {"ε", "α", "c", "Q1"};
  const std::vector<StudyCurve>& study = f.curves;
  std::vector<rl::text::Series> series;
  for (std::size_t i = 0; i < study.size(); ++i) {
    rl::text::Series s{.name = labels[i], .y = {}, .x = {}};
    for (std::size_t j = 0; j < study[i].values.size(); ++j) {
      s.x.push_back(std::log2(study[i].values[j]));
      s.y.push_back(study[i].average_reward[j].mean);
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
  for (std::size_t i = 0; i < study.size(); ++i) {
    std::vector<rl::text::Cell> row(10);
    for (std::size_t j = 0; j < study[i].values.size(); ++j)
      row[static_cast<std::size_t>(log2_of(study[i].values[j]) + 7)] =
          study[i].average_reward[j].mean;
    table.add_row(labels[i], row);
    best_text += fmt::format("{}{} at {} = {}",
                             i == 0                  ? ""
                             : i + 1 == study.size() ? " and "
                                                     : ", ",
                             methods[i], symbols[i],
                             power_of_two_label(log2_of(study[i].values[f.best[i]])));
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

void print_regret_heading(const Context& c) {
  const TestbedOptions coins = rl::lessons::regret_arms(c.settings.arms);
  const std::vector<double>& means = coins.fixed_means;
  c.heading(
      "Regret: how fast do the mistakes add up? — course notes, The Multi-Armed Bandit Problem",
      fmt::format("{} runs × T = {} steps · {} Bernoulli arms, means {}", c.settings.regret_runs,
                  with_commas(c.settings.horizon), coins.arms,
                  coins.arms >= 3
                      ? fmt::format("{:g}, {:g}, ..., {:g}", means[0], means[1], means.back())
                      : fmt::format("{:g}, {:g}", means[0], means.back())));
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
}

void print_regret(const Context& c, const rl::lessons::RegretFigure& f) {
  const ExperimentResult& r = f.result;
  const int horizon = r.steps.back();
  std::vector<rl::text::Series> series;
  for (std::size_t i = 0; i < r.agents.size(); ++i) {
    rl::text::Series s{.name = f.labels[i], .y = {}, .x = {}};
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

  rl::text::Table table;
  table.title = fmt::format(
      "Regret: regret at T = {} and its growth exponent b (ρ_T ≈ a T^b, fitted on "
      "T = {}..{})",
      horizon, f.fit_from, horizon);
  table.row_label_header = "agent";
  table.columns = {"regret ρ_T", "± SE", "pseudo-regret", "b", "theory"};
  table.precision = {0, 0, 0, 2, 0};
  for (std::size_t i = 0; i < r.agents.size(); ++i) {
    const AgentResult& a = r.agents[i];
    table.add_row(f.labels[i], {a.regret.mean.back(), a.regret.std_error.back(),
                                a.pseudo_regret.mean.back(), f.exponents[i], f.theory[i]});
  }
  c.out.table(table);
  const std::vector<double>& b = f.exponents;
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
      b[0], b[b.size() - 3], f.explore_first_pulls.front(), b[1], b[b.size() - 2], b.back(),
      1.0 / std::log(static_cast<double>(horizon))));
}

// -----------------------------------------------------------------------------------------------
// --agents LIST

void print_agents(const Context& c, const BanditFigure& f, double elapsed) {
  c.heading("Your agents on the testbed", setup_line(c, f.testbed, ""));
  rl::lessons::print_reward_chart(c.out, f, "Your agents: average reward");
  rl::lessons::print_optimal_chart(c.out, f, "Your agents: % optimal action");
  summary_table(c, f, "Your agents", "agent");
  c.line(fmt::format("  {} pulls in {:.2f} s ({} threads)", with_commas(f.result.pulls), elapsed,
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
                  .experiment = {.testbed = testbed,
                                 .runs = s.runs,
                                 .steps = s.steps,
                                 .seed = out.seed(),
                                 .threads = s.threads}};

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
    const Clock::time_point run_start = Clock::now();
    const BanditFigure f = rl::lessons::agents_figure(c.experiment, agents);
    print_agents(c, f, seconds_since(run_start));
    return 0;
  }
  const auto wanted = [&](const char* name) { return s.section == "all" || s.section == name; };
  if (wanted("2.2")) {
    const Clock::time_point run_start = Clock::now();
    const BanditFigure f = rl::lessons::epsilon_greedy_figure(
        {.experiment = c.experiment, .tracking_alpha = s.nonstationary ? 0.1 : 0.0});
    print_figure_2_2(c, f, seconds_since(run_start));
    out.pause("Figure 2.2");
  }
  if (wanted("2.3")) {
    print_figure_2_3(
        c, rl::lessons::optimistic_figure({.experiment = c.experiment, .epsilon = s.epsilon}));
    out.pause("Figure 2.3");
  }
  if (wanted("2.4")) {
    print_figure_2_4(c,
                     rl::lessons::ucb_figure({.experiment = c.experiment, .epsilon = s.epsilon}));
    out.pause("Figure 2.4");
  }
  if (wanted("2.5")) {
    print_figure_2_5(c, rl::lessons::gradient_figure({.experiment = c.experiment}));
    out.pause("Figure 2.5");
  }
  if (wanted("2.6")) {
    print_figure_2_6_heading(c);
    RunsBar bar(c, "Figure 2.6 runs", s.runs);
    rl::lessons::BanditExperiment experiment = c.experiment;
    experiment.progress = bar.progress();
    const rl::lessons::ParameterStudyFigure f = rl::lessons::parameter_study_figure(experiment);
    bar.finish();
    print_figure_2_6(c, f);
    out.pause("Figure 2.6");
  }
  if (wanted("regret")) {
    print_regret_heading(c);
    RunsBar bar(c, "regret runs", s.regret_runs);
    const rl::lessons::RegretFigure f = rl::lessons::regret_figure({.arms = s.arms,
                                                                    .horizon = s.horizon,
                                                                    .runs = s.regret_runs,
                                                                    .seed = out.seed(),
                                                                    .threads = s.threads,
                                                                    .progress = bar.progress()});
    bar.finish();
    print_regret(c, f);
  }
  out.line();
  out.line(
      fmt::format("  lesson-bandits finished in {:.2f} s of wall time.", seconds_since(start)));
  return 0;
}

// The tour's picture: Fig 2.2's average-reward curves, on 200 runs instead of 2000.
void preview_bandits(rl::cli::Output& out) {
  BanditFigure f =
      rl::lessons::epsilon_greedy_figure({.experiment = {.runs = 200, .seed = out.seed()}});
  f.labels[0] = "greedy";
  out.line(rl::text::render_line_chart(
      rl::lessons::series_of(f, &AgentResult::reward),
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
