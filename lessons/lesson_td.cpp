// lesson-td: temporal-difference prediction (Sutton & Barto chapters 6, 7 and 12).
//
// Sections: TD(0) and constant-α MC estimates on the random walk after 0, 1, 10 and 100 episodes
// (Example 6.2, left); their RMS error curves for the book's step sizes (Example 6.2, right);
// batch TD(0) against batch MC (Figure 6.2); n-step TD on the 19-state walk, RMS against α for
// n = 1 ... 512 (Figure 7.2); TD(λ) on the same walk (Figure 12.6); TD(0) and MC on the 4×4
// gridworld of Example 4.1, or on any map with --map, beside the exact v_π.
//
// Each section computes its numbers (the functions of lessons/lesson_td.hpp, at the end of this
// file) and then prints them. Averaged experiments run on --threads threads. Run r of an
// experiment draws from its own stream derive_seed(seed, experiment), r, and the runs are summed
// in run order, so the numbers do not depend on the thread count.
#include "lessons/lesson_td.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "lessons/cli/blocks.hpp"
#include "lessons/cli/grid_csv.hpp"
#include "lessons/cli/lesson_app.hpp"
#include "lessons/cli/mdp_view.hpp"
#include "lessons/cli/registry.hpp"
#include "lessons/cli/runs.hpp"
#include "lessons/text/chart.hpp"
#include "lessons/text/grid.hpp"
#include "lessons/text/table.hpp"
#include "mdp/gridworld_map.hpp"
#include "mdp/gridworlds.hpp"
#include "mdp/mdp_environment.hpp"
#include "mdp/policy.hpp"
#include "mdp/random_walk.hpp"
#include "mdp/trajectory.hpp"
#include "tabular/batch_prediction.hpp"
#include "tabular/episode_loop.hpp"
#include "tabular/mc_prediction.hpp"
#include "tabular/n_step_td.hpp"
#include "tabular/policy_evaluation.hpp"
#include "tabular/q_value_iteration.hpp"
#include "tabular/td_lambda.hpp"
#include "tabular/td_zero.hpp"
#include "tabular/update_trace.hpp"

namespace {

using rl::Action;
using rl::Rng;
using rl::State;
using rl::cli::mean_of_runs;
using rl::cli::number;
using rl::lessons::AlphaSweep;
using rl::lessons::rms_error;
using rl::lessons::WalkMethod;
using rl::mdp::FiniteMdp;
using rl::mdp::Values;
using rl::tabular::Update;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Settings {
  int episodes = 100;        // Example 6.2 and Figure 6.2
  int runs = 100;            // runs of every averaged curve
  double alpha = 0.1;        // step size of the Example 6.2 estimates (left figure)
  double epsilon = 1.0;      // --map: ε-greedy on q* (1: the equiprobable random policy)
  double gamma = kNaN;       // NaN: each problem's own γ
  std::string map_file;      // --map FILE: the gridworld section on this map
  int grid_episodes = 5000;  // episodes of the gridworld section
  double grid_alpha = 0.01;  // TD(0) step size of the gridworld section
  int threads = 2;
};

// Experiments, numbered for their random streams.
enum Experiment : std::uint64_t {
  kSnapshots = 1,
  kRmsCurves = 100,
  kBatch = 200,
  kNStep = 1000,
  kLambda = 100000,
  kGrid = 900000,
};

// ---------------------------------------------------------------------------------------------
// Helpers of the experiments

// The transition of step t of an episode, as the episode loop would pass it to update().
rl::mdp::Transition step_of(const rl::mdp::Episode& ep, int t) {
  const std::size_t i = static_cast<std::size_t>(t);
  const bool last = t == ep.length() - 1;
  return {ep.states[i],          ep.actions[i],
          ep.rewards[i],         last ? ep.final_state : ep.states[i + 1],
          last && ep.terminated, last && ep.truncated};
}

// One episode of the walk's single action.
rl::mdp::Episode walk_episode(rl::mdp::MdpEnvironment& env, Rng& rng) {
  return rl::mdp::run_episode(
      env, [](State, Rng&) { return Action{0}; }, rng, 1'000'000);
}

// v_π of a random walk (its one action, or the equiprobable policy), by the exact solve.
Values walk_values(const FiniteMdp& walk, double gamma) {
  return rl::tabular::evaluate_policy_exact(walk, rl::mdp::TabularPolicy::uniform(walk), gamma);
}

// The mean RMS error after 0, 1, ..., episodes walks of one learner of Example 6.2 (right),
// V_0 = 0.5, over `runs` runs drawn from `stream`.
std::vector<double> rms_curve(const FiniteMdp& walk, const Values& truth, double gamma,
                              rl::lessons::WalkLearner learner, int runs, int episodes, int threads,
                              std::uint64_t stream) {
  const bool td = learner.method == WalkMethod::Td;
  const int n = walk.num_states();
  const int points = episodes + 1;
  return mean_of_runs(runs, points, threads, [&](int r, std::vector<double>& rms) {
    rl::mdp::MdpEnvironment env(walk);
    Rng rng = rl::make_rng(stream, static_cast<std::uint64_t>(r));
    rl::tabular::TdZero td0(n, {.alpha = learner.alpha, .gamma = gamma, .initial_value = 0.5});
    rl::tabular::McPrediction mc(n, {.visits = rl::tabular::Visits::Every,
                                     .alpha = learner.alpha,
                                     .gamma = gamma,
                                     .initial_value = 0.5});
    rms[0] = rms_error(walk, td ? td0.v() : mc.v(), truth);
    for (int e = 1; e < points; ++e) {
      if (td) {
        rl::tabular::run_episode(env, td0, rng);
      } else {
        rl::tabular::run_episode(env, mc, rng);
      }
      rms[static_cast<std::size_t>(e)] = rms_error(walk, td ? td0.v() : mc.v(), truth);
    }
  });
}

// Mean over the first `episodes` episodes of the RMS at the end of each, for a learner.
template <class Learner>
double mean_rms_over_episodes(Learner& learner, rl::mdp::MdpEnvironment& env, Rng& rng,
                              const FiniteMdp& walk, const Values& truth, int episodes) {
  double sum = 0.0;
  for (int e = 0; e < episodes; ++e) {
    rl::tabular::run_episode(env, learner, rng);
    sum += rms_error(walk, learner.v(), truth);
  }
  return sum / episodes;
}

// Figures 7.2 and 12.6 on the 19-state walk: for each α of `alphas`, the mean over `runs` runs
// of the mean RMS over the first `episodes` episodes of make(states, α), against v_π for γ.
// Run r at alphas[a] draws from derive_seed(stream, a), r.
template <class Learner>
std::vector<double> mean_rms_at_each_alpha(
    const std::vector<double>& alphas, double gamma, int episodes, int runs, int threads,
    std::uint64_t stream, const std::function<Learner(int states, double alpha)>& make) {
  const FiniteMdp walk19 = rl::mdp::random_walk_19();
  const Values truth = walk_values(walk19, gamma);
  const int num_alphas = static_cast<int>(alphas.size());
  return mean_of_runs(runs, num_alphas, threads, [&](int r, std::vector<double>& res) {
    rl::mdp::MdpEnvironment env(walk19);
    for (int a = 0; a < num_alphas; ++a) {
      Rng rng = rl::make_rng(rl::derive_seed(stream, static_cast<std::uint64_t>(a)),
                             static_cast<std::uint64_t>(r));
      Learner learner = make(walk19.num_states(), alphas[static_cast<std::size_t>(a)]);
      res[static_cast<std::size_t>(a)] =
          mean_rms_over_episodes(learner, env, rng, walk19, truth, episodes);
    }
  });
}

// ε-greedy with respect to q*: ε/|A(s)| on every legal action, 1 − ε shared by the optimal ones.
rl::mdp::TabularPolicy epsilon_greedy_on_optimal(const FiniteMdp& mdp, double gamma,
                                                 double epsilon) {
  const rl::tabular::QValueIterationResult vi =
      rl::tabular::q_value_iteration(mdp, {.gamma = gamma, .theta = 1e-10});
  if (!vi.converged) {
    throw rl::InvalidOption(fmt::format(
        "--epsilon {}: value iteration on {} did not converge with gamma = {}, so there is no "
        "optimal policy to be epsilon-greedy about; use --epsilon 1 (the random policy) or a "
        "gamma below 1",
        epsilon, mdp.name(), gamma));
  }
  rl::mdp::TabularPolicy pi(mdp.num_states(), mdp.num_actions());
  for (State s = 0; s < mdp.num_states(); ++s) {
    const std::span<const Action> legal = mdp.legal_actions(s);
    const std::span<const Action> best = vi.optimal_actions[s];
    for (const Action a : legal) pi.set(s, a, epsilon / static_cast<double>(legal.size()));
    for (const Action a : best) {
      pi.set(s, a, pi.prob(s, a) + (1.0 - epsilon) / static_cast<double>(best.size()));
    }
  }
  return pi;
}

// The marks k of a table or chart: those of `marks` below `last`, then `last`.
std::vector<int> marks_up_to(std::initializer_list<int> marks, int last) {
  std::vector<int> shown;
  for (const int k : marks) {
    if (k < last) shown.push_back(k);
  }
  shown.push_back(last);
  return shown;
}

// ---------------------------------------------------------------------------------------------
// Example 6.2 (left): estimates after 0, 1, 10 and 100 episodes

void print_snapshots(rl::cli::Output& out, const Settings& s, double gamma) {
  out.heading("Example 6.2: TD(0) and constant-alpha MC on the random walk",
              fmt::format("States A-E in a row, start in C, left or right with probability "
                          "1/2; +1 for leaving on the right,\n0 otherwise, gamma = {}. Both start "
                          "from V = 0.5 and learn from the same {} episodes, alpha = {}.",
                          number(gamma), s.episodes, number(s.alpha)));
  out.formula(
      "TD(0):  V(S_t) <- V(S_t) + alpha [ R_{t+1} + gamma V(S_{t+1}) - V(S_t) ]   after each step "
      "(6.2)\n    MC:     V(S_t) <- V(S_t) + alpha [ G_t - V(S_t) ]   for every t, at the end of "
      "the "
      "episode (6.1)");

  const FiniteMdp walk = rl::mdp::random_walk();
  const int n = walk.num_states();
  const rl::tabular::TraceLabels labels{.state = [&](State x) { return walk.state_name(x); },
                                        .unicode = out.style().unicode,
                                        .precision = 3};
  rl::lessons::WalkSnapshotObservers observers;
  if (out.trace()) {
    observers.on_episode = [&](int e, const rl::mdp::Episode& ep, std::span<const Update> td,
                               std::span<const Update> mc) {
      out.line(fmt::format("episode {} ({} steps)", e, ep.length()));
      for (const Update& u : td) out.line("  TD(0) " + rl::tabular::format_update(u, labels));
      for (const Update& u : mc) out.line("  MC    " + rl::tabular::format_update(u, labels));
    };
  }
  if (out.options().step) {
    observers.on_snapshot = [&](int k, const Values& td, const Values& mc) {
      std::string row = fmt::format("  after k = {:>3}   TD:", k);
      for (State x = 1; x + 1 < n; ++x) row += fmt::format(" {:.3f}", td(x));
      row += "   MC:";
      for (State x = 1; x + 1 < n; ++x) row += fmt::format(" {:.3f}", mc(x));
      out.line(row);
      out.pause(fmt::format("episode {}", k));
    };
  }
  const rl::lessons::WalkSnapshots w = rl::lessons::walk_snapshots(
      {.alpha = s.alpha, .gamma = gamma, .episodes = s.episodes, .seed = out.seed()}, observers);
  rl::lessons::print_walk_estimates(out, w);
  out.notice(
      "after the first episode TD(0) has changed one value only: its TD error R + V(S') - V(S) "
      "is 0 while both estimates are 0.5, so only the state next to the exit moves (by alpha "
      "times 0.5: 0.05 with alpha = 0.1), whereas MC moves every state of the episode towards "
      "the episode's return. After 100 episodes TD is close to the true 1/6 ... 5/6, and it "
      "keeps fluctuating around them because alpha is constant (S&B Exercise 6.3).");
}

// ---------------------------------------------------------------------------------------------
// Example 6.2 (right): RMS error curves

void print_rms_curves(rl::cli::Output& out, const Settings& s, double gamma) {
  out.heading("Example 6.2 (right): RMS error of TD(0) and constant-alpha MC, by episode",
              fmt::format("The same walk; RMS over the 5 states, averaged over {} runs, V_0 = 0.5.",
                          s.runs));
  out.formula(
      "RMS(V) = sqrt( (1/5) sum_s (V(s) - v_pi(s))^2 ),   v_pi from the exact solve (1/6 ... 5/6)");

  const std::vector<rl::lessons::RmsCurve> curves = rl::lessons::rms_curves({.runs = s.runs,
                                                                             .episodes = s.episodes,
                                                                             .gamma = gamma,
                                                                             .seed = out.seed(),
                                                                             .threads = s.threads});
  rl::lessons::print_rms_curve_chart(out, curves, s.runs, s.episodes);
  out.pause("Example 6.2");
  out.notice(
      "TD is below MC at every step size here: TD(0) uses the estimate of the next state, which "
      "on this Markov chain is information MC ignores. Larger alpha learns faster and then "
      "levels off higher (the noise of a constant step size); the TD curve for alpha = 0.15 even "
      "rises again slightly after its early minimum.");
}

// ---------------------------------------------------------------------------------------------
// Figure 6.2: batch training

void print_batch(rl::cli::Output& out, const Settings& s, double gamma) {
  const rl::lessons::BatchFigure b = rl::lessons::batch_figure({.runs = s.runs,
                                                                .episodes = s.episodes,
                                                                .gamma = gamma,
                                                                .seed = out.seed(),
                                                                .threads = s.threads});
  const int points = static_cast<int>(b.td_rms.size());
  out.heading("Figure 6.2: batch TD(0) and batch MC on the random walk",
              fmt::format("After each episode, all episodes so far are presented again and again "
                          "(alpha = {}) until no value\nchanges by {} or more in a sweep. RMS over "
                          "the 5 states, {} episodes, mean of {} runs.",
                          number(b.alpha), number(b.theta), points, s.runs));
  out.formula(
      "Delta V(S_t) += alpha [ target_t - V(S_t) ] for every step t of the batch, then "
      "V <- V + Delta V\n    target_t = R_{t+1} + gamma V(S_{t+1}) (batch TD)  or  G_t (batch MC)");

  rl::text::Series td_line{.name = "batch TD", .y = b.td_rms, .x = {}};
  rl::text::Series mc_line{.name = "batch MC", .y = b.mc_rms, .x = {}};
  for (int e = 0; e < points; ++e) {
    td_line.x.push_back(e + 1);
    mc_line.x.push_back(e + 1);
  }
  out.chart({td_line, mc_line},
            {.title = "Batch training: RMS error averaged over states and runs (S&B Figure 6.2)",
             .x_label = "walks / episodes",
             .y_label = "RMS error",
             .height = 12});
  rl::text::Table table;
  table.title = "Batch training: RMS error after k episodes";
  table.row_label_header = "method";
  const std::vector<int> shown = marks_up_to({1, 10, 25, 50, 75}, points);
  for (const int k : shown) table.columns.push_back(fmt::format("k = {}", k));
  table.columns.push_back("sweeps/episode");
  table.precision.assign(shown.size(), 3);
  table.precision.push_back(0);
  for (const bool is_td : {true, false}) {
    std::vector<rl::text::Cell> row;
    for (const int k : shown) {
      row.emplace_back((is_td ? b.td_rms : b.mc_rms)[static_cast<std::size_t>(k - 1)]);
    }
    row.emplace_back(is_td ? b.td_sweeps : b.mc_sweeps);
    table.add_row(is_td ? "batch TD" : "batch MC", std::move(row));
  }
  out.table(table);
  out.pause("Figure 6.2");
  out.notice(
      "with the same episodes and unlimited replay, TD is still better. Batch MC converges to "
      "the average return seen from each state, which minimizes the error on the batch; batch "
      "TD converges to the value of the maximum-likelihood Markov model of the batch (the "
      "certainty-equivalence estimate), which is the better guess of the future on a Markov "
      "process (S&B Example 6.4).");
}

// ---------------------------------------------------------------------------------------------
// Figures 7.2 and 12.6 on the 19-state walk

// An RMS error for a table; estimates that blew up (a step size too large for the method) are
// shown as "> 10" rather than as 30-digit numbers.
rl::text::Cell rms_cell(double rms) {
  if (rms < 10.0) return rms;
  return std::string("> 10");  // NaN too: inf − inf after an overflow
}

}  // namespace

// Example 6.2 (left): the TD(0) estimates after each snapshot as a chart, and both methods' in a
// table with their RMS errors.
void rl::lessons::print_walk_estimates(rl::cli::Output& out, const WalkSnapshots& w) {
  const FiniteMdp walk = rl::mdp::random_walk();
  const int n = walk.num_states();
  const std::vector<int>& marks = w.episodes;

  std::vector<rl::text::Series> series;
  auto line_of = [&](const std::string& name, const Values& v) {
    rl::text::Series line{.name = name, .y = {}, .x = {}};
    for (State x = 1; x + 1 < n; ++x) {
      line.x.push_back(x);
      line.y.push_back(v(x));
    }
    return line;
  };
  for (std::size_t m = 0; m < marks.size(); ++m) {
    series.push_back(line_of(
        marks[m] == 1 ? "after 1 episode" : fmt::format("after {} episodes", marks[m]), w.td[m]));
  }
  series.push_back(line_of("true values", w.truth));
  std::string after;
  for (std::size_t m = 0; m < marks.size(); ++m) {
    after += fmt::format("{}{}", m == 0 ? "" : (m + 1 == marks.size() ? " and " : ", "), marks[m]);
  }
  out.chart(series, {.title = fmt::format("TD(0) estimates after {} episodes (S&B Example 6.2, "
                                          "left)",
                                          after),
                     .x_label = "state (1 = A ... 5 = E)",
                     .y_label = "estimated value",
                     .height = 12});

  rl::text::Table table;
  table.title = "Estimated values of the random walk (Example 6.2)";
  table.row_label_header = "state";
  table.columns = {"true"};
  for (const int k : marks) table.columns.push_back(fmt::format("TD {}", k));
  for (const int k : marks) table.columns.push_back(fmt::format("MC {}", k));
  for (State x = 1; x + 1 < n; ++x) {
    std::vector<rl::text::Cell> row = {w.truth(x)};
    for (const Values& v : w.td) row.emplace_back(v(x));
    for (const Values& v : w.mc) row.emplace_back(v(x));
    table.add_row(walk.state_name(x), std::move(row));
  }
  std::vector<rl::text::Cell> rms = {0.0};
  for (const Values& v : w.td) rms.emplace_back(rms_error(walk, v, w.truth));
  for (const Values& v : w.mc) rms.emplace_back(rms_error(walk, v, w.truth));
  table.add_row("RMS", std::move(rms));
  out.table(table);
}

// Example 6.2 (right): the RMS curves as a chart, and a table of them at a few episodes.
void rl::lessons::print_rms_curve_chart(rl::cli::Output& out, const std::vector<RmsCurve>& curves,
                                        int runs, int episodes) {
  std::vector<rl::text::Series> series;
  rl::text::Table table;
  table.title = fmt::format("RMS error after k episodes, mean of {} runs", runs);
  table.row_label_header = "method";
  const std::vector<int> shown = marks_up_to({0, 1, 10, 25, 50, 75, 100}, episodes);
  for (const int k : shown) table.columns.push_back(fmt::format("k = {}", k));
  for (const rl::lessons::RmsCurve& curve : curves) {
    rl::text::Series line{.name = curve.name, .y = curve.rms, .x = {}};
    for (std::size_t e = 0; e < curve.rms.size(); ++e) line.x.push_back(static_cast<double>(e));
    series.push_back(std::move(line));
    std::vector<rl::text::Cell> row;
    for (const int k : shown) row.emplace_back(curve.rms[static_cast<std::size_t>(k)]);
    table.add_row(curve.name, std::move(row));
  }
  out.chart(series, {.title = "Empirical RMS error, averaged over states and runs (S&B Example "
                              "6.2, right)",
                     .x_label = "walks / episodes",
                     .y_label = "RMS error"});
  out.table(table);
}

void rl::lessons::print_parameter_chart(rl::cli::Output& out, const AlphaSweep& sweep,
                                        const std::string& title, const std::string& table_title) {
  std::vector<rl::text::Series> series;
  for (std::size_t p = 0; p < sweep.names.size(); ++p) {
    series.push_back({.name = sweep.names[p], .y = sweep.rms[p], .x = sweep.alphas});
  }
  out.chart(series, {.title = title,
                     .x_label = "alpha",
                     .y_label = "RMS, first 10 episodes",
                     .height = 18,
                     .y_min = 0.25,
                     .y_max = 0.55});
  rl::text::Table table;
  table.title = table_title + " (> 10: the estimates blew up)";
  table.row_label_header = "alpha";
  table.columns = sweep.names;
  for (std::size_t a = 0; a < sweep.alphas.size(); ++a) {
    std::vector<rl::text::Cell> row;
    for (std::size_t p = 0; p < sweep.names.size(); ++p) row.push_back(rms_cell(sweep.rms[p][a]));
    table.add_row(number(sweep.alphas[a]), std::move(row));
  }
  out.table(table);
}

namespace {

// α = 0.05, 0.10, ..., 1 (0.1, 0.2, ..., 1 with --quick).
std::vector<double> lesson_alphas(const rl::cli::Output& out) {
  return rl::lessons::alpha_grid(out.quick() ? 10 : 20);
}

void print_n_step(rl::cli::Output& out, const Settings& s, double gamma) {
  const rl::lessons::NStepSettings settings{.alphas = lesson_alphas(out),
                                            .runs = s.runs,
                                            .gamma = gamma,
                                            .seed = out.seed(),
                                            .threads = s.threads};
  out.heading("Figure 7.2: n-step TD on the 19-state random walk",
              fmt::format("19 states, start in the middle, -1 for leaving on the left, +1 on the "
                          "right: v(i) = i/10 - 1.\nV_0 = 0. RMS over the states after each of "
                          "the first {} episodes, averaged over them and {} runs.",
                          settings.episodes, s.runs));
  out.formula(
      "G_{t:t+n} = R_{t+1} + gamma R_{t+2} + ... + gamma^{n-1} R_{t+n} + gamma^n V(S_{t+n})   "
      "(7.1)\n    V(S_t) <- V(S_t) + alpha [ G_{t:t+n} - V(S_t) ]   (7.2)");
  rl::lessons::print_parameter_chart(
      out, rl::lessons::n_step_figure(settings),
      "n-step TD: average RMS error over the first 10 episodes (S&B Figure 7.2)",
      "n-step TD: mean RMS, first 10 episodes");
  out.pause("Figure 7.2");
  out.notice(
      "an intermediate n is best: n = 1 (TD(0)) propagates the final reward back one state per "
      "episode, while large n approach Monte Carlo and its noisy returns, which only tolerate "
      "small step sizes (their curves leave the chart at large alpha). Here n = 4 with alpha "
      "around 0.4 gives about the lowest error, as in the book.");
}

void print_td_lambda(rl::cli::Output& out, const Settings& s, double gamma) {
  out.heading("Figure 12.6: TD(lambda) on the 19-state random walk",
              "The same walk and measure as Figure 7.2, with eligibility traces instead of "
              "n-step returns.");
  out.formula(
      "z <- gamma lambda z, then z(S_t) <- z(S_t) + 1 (accumulating) or 1 (replacing)   (12.5)\n"
      "    delta = R_{t+1} + gamma V(S_{t+1}) - V(S_t)   (12.6)\n"
      "    V(s) <- V(s) + alpha delta z(s)   for every state s   (12.7)");
  const rl::lessons::LambdaSettings settings{.alphas = lesson_alphas(out),
                                             .runs = s.runs,
                                             .gamma = gamma,
                                             .seed = out.seed(),
                                             .threads = s.threads};
  const rl::lessons::LambdaFigure f = rl::lessons::td_lambda_figure(settings);
  rl::lessons::print_parameter_chart(
      out, f.accumulating,
      "TD(lambda), accumulating traces: average RMS error over the first 10 "
      "episodes (S&B Figure 12.6)",
      "TD(lambda), accumulating traces: mean RMS, first 10 episodes");

  rl::text::Table best;
  best.title = "The best alpha for each lambda, by trace kind";
  best.row_label_header = "lambda";
  best.columns = {"accumulating: alpha", "RMS", "replacing: alpha", "RMS"};
  best.precision = {2, 3, 2, 3};
  const std::vector<double>& lambdas = settings.lambdas;
  for (std::size_t i = 0; i < lambdas.size(); ++i) {
    std::vector<rl::text::Cell> row;
    for (const AlphaSweep* sweep : {&f.accumulating, &f.replacing}) {
      const auto [alpha, rms] = sweep->best(i);
      row.emplace_back(alpha);
      row.emplace_back(rms);
    }
    best.add_row(number(lambdas[i]), std::move(row));
  }
  out.table(best);
  out.pause("Figure 12.6");
  out.notice(
      "lambda plays the part of n: lambda = 0 is TD(0) (the n = 1 curve of Figure 7.2), lambda "
      "near 1 approaches Monte Carlo, and intermediate values do best, like intermediate n. With "
      "accumulating traces and lambda near 1, a state revisited often gets a trace above 1, and "
      "a large alpha makes the estimates blow up; replacing traces cap each trace at 1, "
      "tolerate larger alpha and do better at every lambda near 1.");
}

// ---------------------------------------------------------------------------------------------
// TD(0) and MC on a gridworld (Example 4.1, or --map)

void print_grid(rl::cli::Output& out, const rl::lessons::GridProblem& p, const Settings& s) {
  const rl::lessons::GridSettings settings{
      .episodes = s.grid_episodes, .alpha = s.grid_alpha, .seed = out.seed()};
  out.heading(
      fmt::format("TD(0) and Monte Carlo on {}", p.mdp.name()),
      fmt::format("{}, gamma = {}: {} episodes of at most {} steps each, V_0 = 0.\nTD(0) "
                  "with alpha = {}, first-visit MC with sample averages (alpha = 1/N), and the "
                  "exact v_pi.",
                  p.policy_name, number(p.gamma), settings.episodes, settings.max_steps,
                  number(settings.alpha)));
  out.formula(
      "exact:  v_pi = (I - gamma P_pi)^{-1} r_pi   (eq. 4.4 as a linear system)\n"
      "    TD(0):  V(S) <- V(S) + alpha [ R + gamma V(S') - V(S) ]   (6.2)");
  const rl::lessons::GridPrediction g = rl::lessons::grid_prediction(p, settings);

  // A wide map drops decimals, then shows the values in units of 10, 100, ... until a row fits
  // 100 columns.
  const rl::text::GridShape shape = rl::cli::grid_shape(p.mdp);
  const double largest = p.truth.cwiseAbs().maxCoeff();
  int precision = largest >= 10.0 ? 1 : 2;
  double unit = 1.0;
  auto render = [&](const Values& v, const std::string& title) {
    return rl::text::render_value_grid(shape, rl::cli::values_on_grid(p.mdp, v / unit),
                                       {.title = title, .precision = precision}, out.style());
  };
  while (rl::cli::block_width(render(p.truth, "")) > 100 &&
         (precision > 0 || largest / unit >= 10.0)) {
    if (precision > 0) {
      --precision;
    } else {
      unit *= 10.0;
    }
  }
  const std::string in_units = unit > 1.0 ? fmt::format(" (in units of {:g})", unit) : "";
  // With --csv each grid is also written, v(s) at full precision (not in units), as
  // "<name> on <map>.csv".
  auto grid = [&](const Values& v, const std::string& name, const std::string& note) {
    out.grid_csv(name + " on " + p.mdp.name(), rl::cli::value_cells(p.mdp, v));
    return render(v, name + in_units + note);
  };
  // The largest error over the states the episodes visited (the others were never updated).
  auto max_error = [&](const Values& v) {
    double worst = 0.0;
    for (State x = 0; x < p.mdp.num_states(); ++x) {
      if (g.visited[static_cast<std::size_t>(x)]) {
        worst = std::max(worst, std::abs(v(x) - p.truth(x)));
      }
    }
    return worst;
  };
  rl::cli::print_blocks(out,
                        {grid(p.truth, "exact v_pi", ""),
                         grid(g.td, "TD(0)", fmt::format(", max error {:.2f}", max_error(g.td))),
                         grid(g.mc, "MC", fmt::format(", max error {:.2f}", max_error(g.mc)))},
                        {.gap = 4});
  int unvisited = 0;
  for (State x = 0; x < p.mdp.num_states(); ++x) {
    if (!p.mdp.is_terminal(x) && !g.visited[static_cast<std::size_t>(x)]) ++unvisited;
  }
  if (unvisited > 0) {
    out.line(fmt::format(
        "  {} states were never visited: their estimates stay 0 and are left out of the "
        "max errors.",
        unvisited));
  }
  if (g.truncated > 0) {
    out.line(
        fmt::format("  {} episodes hit the {}-step limit: MC drops them (no complete "
                    "return); TD(0) uses them.",
                    g.truncated, settings.max_steps));
  }
  out.line();
  out.notice(
      "both approach the exact values of the linear solve. MC averages complete returns, "
      "so each estimate is unbiased and its error shrinks like 1/sqrt(visits); TD(0) with a "
      "constant alpha keeps some noise, and from V = 0 it needs many episodes before the "
      "terminal's information has spread to the far cells. Try --grid-alpha 0.1 (faster, "
      "noisier) or --grid-alpha 0.001 (slower, smoother).");
}

int run_lesson_td(int argc, char** argv) {
  rl::cli::LessonApp app("lesson-td",
                         "TD prediction: TD(0) against Monte Carlo on the random walk, batch "
                         "training, n-step TD, TD(lambda)");
  Settings s;
  app.add_count("--episodes", s.episodes,
                "Episodes of Example 6.2 and Figure 6.2 (there at most 250)", 1, 100000);
  app.add_count("--runs", s.runs, "Runs averaged in every curve", 1, 100000);
  app.add_real("--alpha", s.alpha, "Step size of TD(0) and MC in the Example 6.2 estimates", 1e-6,
               1.0);
  app.add_probability("--epsilon", s.epsilon,
                      "Gridworld section: evaluate the epsilon-greedy policy on q* (1: random)");
  app.add_probability("--gamma", s.gamma, "Discount (default: each problem's own, 1 here)");
  app.add_text("--map", s.map_file, "Gridworld section on this map file (see README)");
  app.add_count("--grid-episodes", s.grid_episodes, "Episodes of the gridworld section", 1,
                10'000'000);
  app.add_real("--grid-alpha", s.grid_alpha, "TD(0) step size of the gridworld section", 1e-6, 1.0);
  app.add_count("--threads", s.threads, "Worker threads (the results do not depend on it)", 1, 256);
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;
  rl::cli::Output& out = app.out();
  if (out.quick()) s.runs = std::min(s.runs, 10);

  // Build and check everything before printing anything.
  const double gamma = std::isnan(s.gamma) ? rl::mdp::random_walk().gamma() : s.gamma;
  const FiniteMdp grid_mdp =
      s.map_file.empty() ? rl::mdp::small_gridworld_4_1()
                         : rl::mdp::build_gridworld(rl::mdp::load_gridworld_map(s.map_file));
  const rl::lessons::GridProblem grid = rl::lessons::grid_problem(
      grid_mdp, std::isnan(s.gamma) ? grid_mdp.gamma() : s.gamma, s.epsilon);

  out.heading("Temporal-difference prediction (Sutton & Barto, chapters 6, 7 and 12)",
              "Learning v_pi from sampled episodes: bootstrapping (TD) against complete returns "
              "(Monte Carlo)");
  print_snapshots(out, s, gamma);
  print_rms_curves(out, s, gamma);
  print_batch(out, s, gamma);
  print_n_step(out, s, gamma);
  print_td_lambda(out, s, gamma);
  print_grid(out, grid, s);
  return 0;
}

// The tour's picture: Example 6.2's RMS error curves of TD(0) and constant-α MC, 100 runs (the
// same numbers as the lesson's TD alpha=0.1 and MC alpha=0.02 curves).
void preview_td(rl::cli::Output& out) {
  const FiniteMdp walk = rl::mdp::random_walk();
  const Values truth = walk_values(walk, 1.0);
  std::vector<rl::text::Series> series;
  for (const bool td : {true, false}) {
    const rl::lessons::WalkLearner learner{.method = td ? WalkMethod::Td : WalkMethod::Mc,
                                           .alpha = td ? 0.1 : 0.02};
    rl::text::Series line{
        .name = fmt::format("{} alpha={}", td ? "TD(0)" : "MC", number(learner.alpha)),
        .y = rms_curve(walk, truth, 1.0, learner, 100, 100, 2,
                       rl::derive_seed(out.seed(), kRmsCurves + (td ? 1 : 4))),
        .x = {}};
    for (std::size_t e = 0; e < line.y.size(); ++e) line.x.push_back(static_cast<double>(e));
    series.push_back(std::move(line));
  }
  out.line(rl::text::render_line_chart(
      series,
      {.title = "RMS error on the random walk (Example 6.2, 100 runs): TD learns faster than MC",
       .x_label = "episodes",
       .y_label = "",
       .width = 96,
       .height = 5},
      out.style()));
}

const rl::cli::Registrar registrar{
    {.name = "lesson-td",
     .summary = "TD prediction: TD(0) vs MC, batch training, n-step TD, TD(lambda)",
     .figure = "S&B Ex. 6.2, Fig 6.2, 7.2, 12.6, Ex. 4.1",
     .run = run_lesson_td,
     .order = 30,
     .preview = preview_td}};

}  // namespace

namespace rl::lessons {

double rms_error(const FiniteMdp& mdp, const Values& v, const Values& truth) {
  double sum = 0.0;
  int count = 0;
  for (State s = 0; s < mdp.num_states(); ++s) {
    if (mdp.is_terminal(s)) continue;
    const double e = v(s) - truth(s);
    sum += e * e;
    ++count;
  }
  return std::sqrt(sum / count);
}

WalkSnapshots walk_snapshots(const WalkSnapshotSettings& settings,
                             const WalkSnapshotObservers& observers) {
  const FiniteMdp walk = rl::mdp::random_walk();
  const int n = walk.num_states();
  WalkSnapshots w;
  w.truth = walk_values(walk, settings.gamma);
  w.episodes = marks_up_to({0, 1, 10, 100}, settings.episodes);
  // Both start from V = 0.5, as in the book.
  rl::tabular::TdZero td(n,
                         {.alpha = settings.alpha, .gamma = settings.gamma, .initial_value = 0.5});
  rl::tabular::McPrediction mc(n, {.visits = rl::tabular::Visits::Every,
                                   .alpha = settings.alpha,
                                   .gamma = settings.gamma,
                                   .initial_value = 0.5});
  rl::mdp::MdpEnvironment env(walk);
  Rng rng = rl::make_rng(rl::derive_seed(settings.seed, kSnapshots));
  auto snapshot = [&](int k) {
    w.td.push_back(td.v());
    w.mc.push_back(mc.v());
    if (observers.on_snapshot) observers.on_snapshot(k, td.v(), mc.v());
  };
  snapshot(0);
  std::vector<Update> td_updates;
  for (int e = 1; e <= settings.episodes; ++e) {
    const rl::mdp::Episode ep = walk_episode(env, rng);
    // TD(0) after each step (6.2), MC at the end of the episode (6.1).
    td_updates.clear();
    for (int t = 0; t < ep.length(); ++t) td_updates.push_back(td.update(step_of(ep, t)));
    const std::span<const Update> mc_updates = mc.update_episode(ep);
    if (observers.on_episode) observers.on_episode(e, ep, td_updates, mc_updates);
    if (std::find(w.episodes.begin(), w.episodes.end(), e) != w.episodes.end()) snapshot(e);
  }
  return w;
}

std::vector<RmsCurve> rms_curves(const RmsCurveSettings& settings) {
  const FiniteMdp walk = rl::mdp::random_walk();
  const Values truth = walk_values(walk, settings.gamma);
  std::vector<RmsCurve> curves;
  for (std::size_t i = 0; i < settings.learners.size(); ++i) {
    const WalkLearner learner = settings.learners[i];
    curves.push_back(
        {.name = fmt::format("{} alpha={}", learner.method == WalkMethod::Td ? "TD" : "MC",
                             number(learner.alpha)),
         .learner = learner,
         .rms = rms_curve(walk, truth, settings.gamma, learner, settings.runs, settings.episodes,
                          settings.threads, rl::derive_seed(settings.seed, kRmsCurves + i))});
  }
  return curves;
}

BatchFigure batch_figure(const BatchSettings& settings) {
  const FiniteMdp walk = rl::mdp::random_walk();
  const Values truth = walk_values(walk, settings.gamma);
  const int n = walk.num_states();
  // The cost of batch training grows with the square of the number of episodes (each solve
  // takes about 1/α sweeps, and α must shrink as the batch grows), so the figure stops at 250.
  const int points = std::min(settings.episodes, kMaxBatchEpisodes);
  BatchFigure b;
  // α·N(s) must stay below 1 for the sweeps to converge; C is visited about 3 times an episode.
  b.alpha = std::min(0.001, 1.0 / (10.0 * points));
  const std::uint64_t stream = rl::derive_seed(settings.seed, kBatch);
  // Per run: RMS of batch TD after each episode, then RMS of batch MC, then the sweeps made.
  const std::vector<double> result = mean_of_runs(
      settings.runs, 2 * points + 2, settings.threads, [&](int r, std::vector<double>& res) {
        rl::mdp::MdpEnvironment env(walk);
        Rng rng = rl::make_rng(stream, static_cast<std::uint64_t>(r));
        rl::tabular::BatchPrediction td(n, {.method = rl::tabular::BatchMethod::Td,
                                            .alpha = b.alpha,
                                            .gamma = settings.gamma,
                                            .theta = b.theta,
                                            .initial_value = 0.5});
        rl::tabular::BatchPrediction mc(n, {.method = rl::tabular::BatchMethod::MonteCarlo,
                                            .alpha = b.alpha,
                                            .gamma = settings.gamma,
                                            .theta = b.theta,
                                            .initial_value = 0.5});
        for (int e = 0; e < points; ++e) {
          const rl::mdp::Episode ep = walk_episode(env, rng);
          td.add_episode(ep);
          mc.add_episode(ep);
          res[2 * static_cast<std::size_t>(points)] += td.solve().sweeps;
          res[2 * static_cast<std::size_t>(points) + 1] += mc.solve().sweeps;
          res[static_cast<std::size_t>(e)] = rms_error(walk, td.v(), truth);
          res[static_cast<std::size_t>(points + e)] = rms_error(walk, mc.v(), truth);
        }
      });
  const auto at = [&](int i) { return result.begin() + i; };
  b.td_rms.assign(at(0), at(points));
  b.mc_rms.assign(at(points), at(2 * points));
  b.td_sweeps = result[2 * static_cast<std::size_t>(points)] / points;
  b.mc_sweeps = result[2 * static_cast<std::size_t>(points) + 1] / points;
  return b;
}

std::vector<double> alpha_grid(int steps) {
  std::vector<double> alphas;
  for (int k = 1; k <= steps; ++k) alphas.push_back(static_cast<double>(k) / steps);
  return alphas;
}

std::pair<double, double> AlphaSweep::best(std::size_t c) const {
  std::size_t arg = 0;
  for (std::size_t a = 1; a < alphas.size(); ++a) {
    if (rms[c][a] < rms[c][arg]) arg = a;
  }
  return {alphas[arg], rms[c][arg]};
}

AlphaSweep n_step_figure(const NStepSettings& settings) {
  AlphaSweep sweep{.names = {}, .alphas = settings.alphas, .rms = {}};
  for (std::size_t i = 0; i < settings.ns.size(); ++i) {
    const int n = settings.ns[i];
    sweep.rms.push_back(mean_rms_at_each_alpha<rl::tabular::NStepTd>(
        settings.alphas, settings.gamma, settings.episodes, settings.runs, settings.threads,
        rl::derive_seed(settings.seed, kNStep + i), [&](int states, double alpha) {
          return rl::tabular::NStepTd(states, {.n = n, .alpha = alpha, .gamma = settings.gamma});
        }));
    sweep.names.push_back(fmt::format("n={}", n));
  }
  return sweep;
}

LambdaFigure td_lambda_figure(const LambdaSettings& settings) {
  LambdaFigure f;
  for (AlphaSweep* sweep : {&f.accumulating, &f.replacing}) {
    const rl::tabular::TraceKind traces = sweep == &f.accumulating
                                              ? rl::tabular::TraceKind::Accumulating
                                              : rl::tabular::TraceKind::Replacing;
    sweep->alphas = settings.alphas;
    for (std::size_t i = 0; i < settings.lambdas.size(); ++i) {
      const double lambda = settings.lambdas[i];
      // The stream does not depend on the trace kind: both kinds see the same episodes.
      sweep->rms.push_back(mean_rms_at_each_alpha<rl::tabular::TdLambda>(
          settings.alphas, settings.gamma, settings.episodes, settings.runs, settings.threads,
          rl::derive_seed(settings.seed, kLambda + i), [&](int states, double alpha) {
            return rl::tabular::TdLambda(
                states,
                {.lambda = lambda, .alpha = alpha, .gamma = settings.gamma, .traces = traces});
          }));
      sweep->names.push_back(fmt::format("l={}", number(lambda)));
    }
  }
  return f;
}

GridProblem grid_problem(mdp::FiniteMdp mdp, double gamma, double epsilon) {
  GridProblem p{
      .mdp = std::move(mdp), .policy = {0, 0}, .truth = {}, .gamma = gamma, .policy_name = {}};
  if (epsilon >= 1.0) {
    p.policy = rl::mdp::TabularPolicy::uniform(p.mdp);
    p.policy_name = "The equiprobable random policy";
  } else {
    p.policy = epsilon_greedy_on_optimal(p.mdp, p.gamma, epsilon);
    p.policy_name = fmt::format("The {}-greedy policy on q*", number(epsilon));
  }
  // Throws InvalidModel (exit 2) when the policy never terminates from some state with γ = 1.
  p.truth = rl::tabular::evaluate_policy_exact(p.mdp, p.policy, p.gamma);
  return p;
}

GridPrediction grid_prediction(const GridProblem& p, const GridSettings& settings) {
  rl::tabular::TdZero td(p.policy, {.alpha = settings.alpha, .gamma = p.gamma});
  rl::tabular::McPrediction mc(p.policy, {.visits = rl::tabular::Visits::First,
                                          .alpha = rl::tabular::StepSize::inverse_count(),
                                          .gamma = p.gamma});
  rl::mdp::MdpEnvironment env(p.mdp);
  Rng rng = rl::make_rng(rl::derive_seed(settings.seed, kGrid));
  GridPrediction g;
  g.visited.assign(static_cast<std::size_t>(p.mdp.num_states()), false);
  for (int e = 0; e < settings.episodes; ++e) {
    const rl::mdp::Episode ep = rl::mdp::run_episode(
        env, [&](State x, Rng& r) { return p.policy.sample(x, r); }, rng, settings.max_steps);
    for (int t = 0; t < ep.length(); ++t) {
      td.update(step_of(ep, t));
      g.visited[static_cast<std::size_t>(ep.states[static_cast<std::size_t>(t)])] = true;
    }
    mc.update_episode(ep);
    if (!ep.terminated) ++g.truncated;
  }
  g.td = td.v();
  g.mc = mc.v();
  return g;
}

}  // namespace rl::lessons
