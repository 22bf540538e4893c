// lesson-mc: Monte Carlo methods on blackjack (Sutton & Barto chapter 5).
//
// Sections: first-visit MC prediction of the stick-on-20 policy after 10,000 and 500,000 games,
// beside the exact v_π (Figure 5.1); the policy found by Monte Carlo ES beside π* and v* from value
// iteration (Figure 5.2); MC ES, on-policy ε-soft and off-policy MC control compared by the exact
// value of what each learned; ordinary against weighted importance sampling on the state of
// Example 5.4 (Figure 5.3). With --map FILE: on-policy MC control and MC ES on a gridworld map.
//
// Every exact number comes from the blackjack model (mdp/blackjack.hpp) by dynamic programming.
// Each section is computed first (lessons/lesson_mc.hpp, tested against the book in
// tests/lessons/lesson_mc_test.cpp), then printed.
// The runs of Figure 5.3 are spread over --threads threads; run r draws from its own stream
// derive_seed(derive_seed(seed, 53), r) and the runs are summed in run order, so the numbers do not
// depend on the thread count.
#include "lessons/lesson_mc.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <fmt/core.h>
#include <CLI/CLI.hpp>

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
#include "lessons/text/style.hpp"
#include "lessons/text/table.hpp"
#include "mdp/blackjack.hpp"
#include "mdp/gridworld_map.hpp"
#include "mdp/mdp_environment.hpp"
#include "tabular/episode_loop.hpp"
#include "tabular/mc_exploring_starts.hpp"
#include "tabular/mc_prediction.hpp"
#include "tabular/on_policy_mc_control.hpp"
#include "tabular/policy_evaluation.hpp"

namespace rl::lessons {
namespace {

namespace bj = mdp::blackjack;
using Clock = std::chrono::steady_clock;

// Random streams, one per section.
enum Stream : std::uint64_t {
  kFig51 = 51,
  kFig52 = 52,
  kFig53 = 53,
  kOnPolicy = 54,
  kOffPolicy = 57,
  kMap = 60
};

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The updates of a game, kept when it is one of the first `traced` games.
template <class U>
void keep_if_traced(std::vector<std::vector<U>>& traced, int game, int traced_games,
                    std::span<const U> updates) {
  if (game < traced_games) traced.emplace_back(updates.begin(), updates.end());
}

}  // namespace

std::vector<Action> stick_on_20() {
  std::vector<Action> actions(bj::kNumStates, bj::kStick);
  for (State s = 0; s < bj::kDecisionStates; ++s) {
    actions[static_cast<std::size_t>(s)] = bj::decode(s).player_sum >= 20 ? bj::kStick : bj::kHit;
  }
  return actions;
}

double expected_return(const mdp::FiniteMdp& model, const mdp::TabularPolicy& pi, double gamma) {
  return model.start_distribution().dot(tabular::evaluate_policy_exact(model, pi, gamma));
}

HandError error_over_hands(const mdp::Values& v, const mdp::Values& exact) {
  HandError e;
  for (State s = 0; s < bj::kDecisionStates; ++s) {
    const double d = std::abs(v(s) - exact(s));
    e.rms += d * d;
    e.max = std::max(e.max, d);
  }
  e.rms = std::sqrt(e.rms / bj::kDecisionStates);
  return e;
}

BlackjackExact blackjack_exact(double gamma) {
  mdp::FiniteMdp model = mdp::blackjack_model();
  mdp::TabularPolicy stick20 = mdp::TabularPolicy::deterministic(model, stick_on_20());
  mdp::Values v_stick20 = tabular::evaluate_policy_exact(model, stick20, gamma);
  tabular::ValueIterationResult optimal =
      tabular::value_iteration(model, {.gamma = gamma, .theta = 1e-12});
  const double j_star = model.start_distribution().dot(optimal.values);
  const double j_random = expected_return(model, mdp::TabularPolicy::uniform(model), gamma);
  return {.model = std::move(model),
          .gamma = gamma,
          .stick20 = std::move(stick20),
          .v_stick20 = std::move(v_stick20),
          .optimal = std::move(optimal),
          .j_star = j_star,
          .j_random = j_random};
}

// Figure 5.1: V(s) is the mean of the returns that follow the first visit of s in a game.
PredictionFigure figure_5_1(const BlackjackExact& exact, const McSettings& s) {
  PredictionFigure f;
  f.early_games = std::min(10'000, s.episodes);
  mdp::Blackjack env;
  tabular::McPrediction mc(exact.stick20, {.visits = tabular::Visits::First,
                                           .alpha = tabular::StepSize::inverse_count(),
                                           .gamma = exact.gamma});
  Rng rng = make_rng(s.seed, kFig51);
  const Clock::time_point start = Clock::now();
  for (int e = 0; e < s.episodes; ++e) {
    tabular::run_episode(env, mc, rng);
    keep_if_traced(f.traced, e, s.traced_games, mc.last_updates());
    if (e + 1 == f.early_games) f.early = mc.v();
  }
  f.seconds = seconds_since(start);
  f.late = mc.v();
  f.early_error = error_over_hands(f.early, exact.v_stick20);
  f.late_error = error_over_hands(f.late, exact.v_stick20);
  return f;
}

// Figure 5.2: Monte Carlo ES, from the policy that sticks only on 20 or 21.
EsFigure figure_5_2(const BlackjackExact& exact, const McSettings& s) {
  // The exploring start: every game starts at a uniformly random (state, action). The Blackjack
  // environment cannot deal a chosen hand, so the games are played on the exact model.
  const mdp::FiniteMdp starts = tabular::exploring_starts_model(exact.model);
  mdp::MdpEnvironment env(starts);
  tabular::MonteCarloES agent(env, {.gamma = exact.gamma});
  const std::vector<Action> initial = stick_on_20();
  for (State x = 0; x < bj::kDecisionStates; ++x) {
    agent.set_policy(x, initial[static_cast<std::size_t>(x)]);
  }
  Rng rng = make_rng(s.seed, kFig52);
  EsFigure f;
  const Clock::time_point start = Clock::now();
  for (int e = 0; e < s.episodes; ++e) {
    tabular::run_episode(env, agent, rng);
    if (e < s.traced_games) {
      std::vector<EsUpdate>& game = f.traced.emplace_back();
      for (const tabular::Update& u : agent.last_updates()) {
        game.push_back({u, agent.policy(u.state)});
      }
    }
  }
  f.seconds = seconds_since(start);
  f.policy.assign(bj::kNumStates, bj::kStick);
  f.v = mdp::Values::Zero(bj::kNumStates);
  for (State x = 0; x < bj::kDecisionStates; ++x) {
    f.policy[static_cast<std::size_t>(x)] = agent.policy(x);
    f.v(x) = agent.q().row(x).maxCoeff();
    if (exact.optimal.optimal_actions.contains(x, agent.policy(x))) {
      ++f.agree;
    } else {
      const mdp::ActionValues& q = exact.optimal.q;
      f.worst_gap = std::max(f.worst_gap, std::abs(q(x, bj::kStick) - q(x, bj::kHit)));
    }
  }
  f.error = error_over_hands(f.v, exact.optimal.values);
  return f;
}

// MC ES (Sec. 5.3), on-policy ε-soft control (Sec. 5.4) and off-policy control (Sec. 5.7).
ControlComparison control_comparison(const BlackjackExact& exact, const EsFigure& es,
                                     const McSettings& s) {
  ControlComparison c;
  // On-policy, on the Blackjack environment (the cards as dealt).
  mdp::Blackjack env;
  tabular::OnPolicyMcControl on(env, {.gamma = exact.gamma, .epsilon = s.epsilon});
  Rng rng_on = make_rng(s.seed, kOnPolicy);
  Clock::time_point start = Clock::now();
  for (int e = 0; e < s.episodes; ++e) {
    tabular::run_episode(env, on, rng_on);
    keep_if_traced(c.traced_on, e, s.traced_games, on.last_updates());
  }
  const double on_seconds = seconds_since(start);

  // Off-policy, b ε-greedy w.r.t. π.
  tabular::OffPolicyMcControl off(env, {.gamma = exact.gamma, .epsilon = s.epsilon});
  Rng rng_off = make_rng(s.seed, kOffPolicy);
  start = Clock::now();
  for (int e = 0; e < s.episodes; ++e) {
    tabular::run_episode(env, off, rng_off);
    keep_if_traced(c.traced_off, e, s.traced_games, off.last_updates());
  }
  const double off_seconds = seconds_since(start);

  const mdp::FiniteMdp& m = exact.model;
  std::vector<Action> off_policy(bj::kNumStates, bj::kStick);
  mdp::TabularPolicy behaviour(m.num_states(), m.num_actions());
  for (State x = 0; x < bj::kDecisionStates; ++x) {
    off_policy[static_cast<std::size_t>(x)] = off.policy(x);
    for (const Action a : m.legal_actions(x)) behaviour.set(x, a, off.behaviour_probability(x, a));
  }
  const mdp::TabularPolicy on_greedy = on.greedy_policy();
  // The optimal actions (ties count each) that a policy takes.
  auto agreement = [&](const std::function<bool(State, Action)>& chooses) {
    int n = 0;
    for (State x = 0; x < bj::kDecisionStates; ++x) {
      for (const Action a : exact.optimal.optimal_actions[x]) n += chooses(x, a) ? 1 : 0;
    }
    return n;
  };
  const double none = std::numeric_limits<double>::quiet_NaN();
  c.rows.push_back(
      {.name = "MC ES (exploring starts)",
       .agree = agreement(
           [&](State x, Action a) { return es.policy[static_cast<std::size_t>(x)] == a; }),
       .j_greedy = expected_return(m, mdp::TabularPolicy::deterministic(m, es.policy), exact.gamma),
       .j_played = none,
       .seconds = es.seconds});
  c.rows.push_back(
      {.name = fmt::format("on-policy, ε = {}", s.epsilon),
       .agree = agreement([&](State x, Action a) { return on_greedy.prob(x, a) > 0.5; }),
       .j_greedy = expected_return(m, on_greedy, exact.gamma),
       .j_played = expected_return(m, on.policy(), exact.gamma),
       .seconds = on_seconds});
  c.rows.push_back({.name = fmt::format("off-policy, b: ε = {}", s.epsilon),
                    .agree = agreement([&](State x, Action a) {
                      return off_policy[static_cast<std::size_t>(x)] == a;
                    }),
                    .j_greedy = expected_return(m, mdp::TabularPolicy::deterministic(m, off_policy),
                                                exact.gamma),
                    .j_played = expected_return(m, behaviour, exact.gamma),
                    .seconds = off_seconds});
  return c;
}

// Figure 5.3: both estimators learn v_π(start) from the same games of b.
IsFigure figure_5_3(const BlackjackExact& exact, const McSettings& s) {
  IsFigure f;
  f.start = bj::encode(13, 2, true);
  f.exact = exact.v_stick20(f.start);
  const mdp::FiniteMdp from_start = tabular::with_start_state(exact.model, f.start);
  const mdp::TabularPolicy behaviour = mdp::TabularPolicy::uniform(exact.model);
  const std::size_t n = static_cast<std::size_t>(s.is_episodes);
  const std::uint64_t seed = derive_seed(s.seed, kFig53);
  // Each run's squared errors: the ordinary estimator's n, then the weighted one's n.
  auto run = [&](int r, std::vector<double>& errors) {
    mdp::MdpEnvironment env(from_start);
    tabular::OffPolicyMcPrediction ordinary(
        exact.stick20, behaviour,
        {.sampling = tabular::ImportanceSampling::Ordinary, .gamma = exact.gamma});
    tabular::OffPolicyMcPrediction weighted(
        exact.stick20, behaviour,
        {.sampling = tabular::ImportanceSampling::Weighted, .gamma = exact.gamma});
    Rng rng = make_rng(seed, static_cast<std::uint64_t>(r));
    const bool traced_run = r == 0 && s.traced_games > 0;  // run 1 is traced on its own thread
    for (std::size_t e = 0; e < n; ++e) {
      IsGame* game = traced_run && e < static_cast<std::size_t>(s.traced_games)
                         ? &f.traced.emplace_back()
                         : nullptr;
      // The ordinary estimator plays b's moves; the weighted one learns from each transition.
      weighted.begin_episode();
      tabular::run_episode_with(env, ordinary, rng, [&](const tabular::StepInfo& step) {
        const mdp::Transition& t = step.transition;
        weighted.update(t);
        if (game != nullptr) {
          game->moves.emplace_back(t.state, t.action);
          game->end = t.next;
          game->reward = t.reward;
        }
      });
      if (game != nullptr) {
        game->ordinary.assign(ordinary.last_updates().begin(), ordinary.last_updates().end());
        game->weighted.assign(weighted.last_updates().begin(), weighted.last_updates().end());
      }
      const double eo = ordinary.v()(f.start) - f.exact;
      const double ew = weighted.v()(f.start) - f.exact;
      errors[e] = eo * eo;
      errors[n + e] = ew * ew;
    }
  };
  const Clock::time_point begin = Clock::now();
  const std::vector<std::vector<double>> per_run =
      cli::fill_each_run(s.runs, static_cast<int>(2 * n), s.threads, run);
  f.ordinary.assign(n, 0.0);
  f.weighted.assign(n, 0.0);
  for (const std::vector<double>& errors : per_run) {  // in run order: any thread count
    for (std::size_t e = 0; e < n; ++e) {
      f.ordinary[e] += errors[e] / s.runs;
      f.weighted[e] += errors[n + e] / s.runs;
    }
  }
  f.seconds = seconds_since(begin);
  return f;
}

// --map: Q(s,a) is the mean of the returns after the visits of (s,a) (Sec. 5.3, 5.4).
MapComparison mc_on_map(const mdp::FiniteMdp& mdp, int time_limit, double gamma,
                        const McSettings& s) {
  MapComparison c;
  c.exact = tabular::value_iteration(mdp, {.gamma = gamma, .theta = 1e-10});
  const auto optimal = [&](State x, Action a) { return c.exact.optimal_actions.contains(x, a); };
  // The agent's Q, V = max Q, which states it tried, and its greedy actions against π*.
  const auto summarize = [&](MapAgent& agent, const mdp::ActionValues& q, const auto& learner,
                             const std::function<Action(State)>& greedy) {
    agent.q = q;
    agent.v = cli::state_values(mdp, q);
    agent.tried.assign(static_cast<std::size_t>(mdp.num_states()), false);
    agent.greedy.assign(static_cast<std::size_t>(mdp.num_states()), tabular::kNoAction);
    for (State x = 0; x < mdp.num_states(); ++x) {
      if (mdp.legal_actions(x).empty()) continue;
      int visits = 0;
      for (const Action a : mdp.legal_actions(x)) visits += learner.visits(x, a);
      agent.tried[static_cast<std::size_t>(x)] = visits > 0;
      agent.greedy[static_cast<std::size_t>(x)] = greedy(x);
      agent.optimal += optimal(x, greedy(x)) ? 1 : 0;
    }
  };
  for (State x = 0; x < mdp.num_states(); ++x) c.decision_states += !mdp.legal_actions(x).empty();

  mdp::MdpEnvironment env(mdp, {.time_limit = time_limit});
  tabular::OnPolicyMcControl on(env, {.gamma = gamma, .epsilon = s.epsilon});
  Rng rng = make_rng(s.seed, kMap);
  Clock::time_point start = Clock::now();
  for (int e = 0; e < s.episodes; ++e) {
    c.on_policy.truncated += tabular::run_episode(env, on, rng).truncated;
  }
  c.on_policy.seconds = seconds_since(start);
  summarize(c.on_policy, on.q(), on, [&](State x) {
    Action best = mdp.legal_actions(x).front();  // the first of the largest Q
    for (const Action a : mdp.legal_actions(x)) {
      if (on.q()(x, a) > on.q()(x, best)) best = a;
    }
    return best;
  });

  const mdp::FiniteMdp starts = tabular::exploring_starts_model(mdp);
  mdp::MdpEnvironment es_env(starts, {.time_limit = time_limit});
  tabular::MonteCarloES es(es_env, {.gamma = gamma});
  Rng es_rng = make_rng(s.seed, kMap + 1);
  start = Clock::now();
  for (int e = 0; e < s.episodes; ++e) {
    c.exploring_starts.truncated += tabular::run_episode(es_env, es, es_rng).truncated;
  }
  c.exploring_starts.seconds = seconds_since(start);
  summarize(c.exploring_starts, es.q(), es, [&](State x) { return es.policy(x); });
  return c;
}

}  // namespace rl::lessons

namespace {

using rl::Action;
using rl::State;
using rl::lessons::BlackjackExact;
using rl::lessons::McSettings;
using rl::mdp::FiniteMdp;
using rl::mdp::Values;
namespace bj = rl::mdp::blackjack;
using rl::cli::print_blocks;

// Pictures side by side, a blank line between rows and after the last.
constexpr rl::cli::BlockLayout kBlocks{.gap = 4, .blank_between = true, .blank_after = true};

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kBookValue = -0.27726;  // Example 5.4: the book's value of the state
constexpr double kPythonSeconds = 5.4;   // the public Python reproduction: 500,000 games here
constexpr int kTraced = 3;               // --trace: every update of the first episodes of a method

struct Settings {
  McSettings mc;
  double alpha = kNaN;   // ignored: every estimate here is a sample average
  double gamma = kNaN;   // NaN: the problem's own (1 for blackjack)
  std::string map_file;  // --map: MC control on a gridworld instead
};

// ---------------------------------------------------------------------------------------------
// Helpers

// Prints text as the style allows (Greek letters and arrows spelled out with --ascii).
struct Say {
  rl::cli::Output& out;
  std::string operator()(const std::string& s) const {
    return rl::text::styled_text(s, out.style());
  }
  void line(const std::string& s = "") const { out.line((*this)(s)); }
  void formula(const std::string& s) const { out.formula((*this)(s)); }
  // Several formula lines kept together (one blank line after the last).
  void formulas(const std::vector<std::string>& lines) const {
    std::string text;
    for (const std::string& l : lines) text += (text.empty() ? "" : "\n    ") + (*this)(l);
    out.formula(text);
  }
  void heading(const std::string& t, const std::string& sub = "") const {
    out.heading((*this)(t), (*this)(sub));
  }
  void notice(const std::string& s) const {
    out.line();
    out.notice((*this)(s));
  }
};

std::string with_commas(long long n) {
  const std::string digits = std::to_string(n);
  std::string text;
  const int first = static_cast<int>(digits.size()) % 3;
  for (int i = 0; i < static_cast<int>(digits.size()); ++i) {
    if (i > 0 && (i - first) % 3 == 0) text += ',';
    text += digits[static_cast<std::size_t>(i)];
  }
  return text;
}

// "0.081 s, 6.2 M games/s"
std::string speed(long long games, double seconds) {
  const double per_second = static_cast<double>(games) / std::max(seconds, 1e-9);
  return fmt::format("{:.3f} s, {:.1f} M games/s", seconds, per_second / 1e6);
}

std::string card(int c) {
  return c == 1 ? "A" : std::to_string(c);
}

// Short state names for traces: "soft 13 v 2" (a usable ace), "hard 20 v A", "win".
std::string hand_name(State s) {
  if (s < 0 || s >= bj::kDecisionStates) return bj::state_name(s);
  const bj::Hand h = bj::decode(s);
  return fmt::format("{} {} v {}", h.usable_ace ? "soft" : "hard", h.player_sum,
                     card(h.dealer_showing));
}

std::string move_name(Action a) {
  return a == bj::kStick ? "stick" : "hit";
}

rl::tabular::TraceLabels trace_labels(const rl::cli::Output& out) {
  return {.state = hand_name, .action = move_name, .unicode = out.style().unicode, .precision = 3};
}

// --trace: each traced game's updates, one line each, with what `extra` adds to the line.
template <class U>
void print_traced(const Say& say, const std::string& what, const std::vector<std::vector<U>>& games,
                  const std::function<std::string(const U&)>& line) {
  if (games.empty()) return;
  say.line(fmt::format("  --trace: {}the first {} games", what, games.size()));
  for (std::size_t e = 0; e < games.size(); ++e) {
    for (const U& u : games[e]) say.line(fmt::format("  game {}: {}", e + 1, line(u)));
  }
}

// One panel of the book's figures: player sum 21 (top) .. 12 as rows, the dealer's card A..10
// as columns, a short text per cell (4 columns each).
std::string hand_grid(const std::string& title, bool usable,
                      const std::function<std::string(State)>& cell) {
  std::string text = title + "\n sum";
  for (int d = 1; d <= 10; ++d) text += fmt::format("{:>4}", card(d));
  text += "\n";
  for (int sum = 21; sum >= 12; --sum) {
    text += fmt::format("{:>4}", sum);
    for (int d = 1; d <= 10; ++d) text += fmt::format("{:>4}", cell(bj::encode(sum, d, usable)));
    text += "\n";
  }
  text += "     dealer showing";
  return text;
}

// A panel's cells for the CSV: row 0 is the player's sum 21, row 9 the sum 12; column 0 the
// dealer's ace, column 9 a ten; the state is the hand's state number.
rl::text::GridCsv hand_cells(bool usable) {
  rl::text::GridCsv grid{.rows = 10,
                         .cols = 10,
                         .states = {},
                         .values = {},
                         .actions = {},
                         .probabilities = {},
                         .arrows = {}};
  for (int sum = 21; sum >= 12; --sum) {
    for (int d = 1; d <= 10; ++d) grid.states.push_back(bj::encode(sum, d, usable));
  }
  return grid;
}

// With --csv, the panel's policy as <title>.csv: π(stick), π(hit) and the action shown.
void hand_policy_csv(rl::cli::Output& out, const std::string& title, bool usable,
                     const std::function<Action(State)>& action) {
  rl::text::GridCsv grid = hand_cells(usable);
  grid.actions = {"stick", "hit"};
  for (const State x : grid.states) {
    const Action a = action(x);
    grid.probabilities.push_back({a == bj::kStick ? 1.0 : 0.0, a == bj::kHit ? 1.0 : 0.0});
    grid.arrows.emplace_back(move_name(a));
  }
  out.grid_csv(title, grid);
}

// Values in hundredths, so that two panels fit in 100 columns: −27 is −0.27. ±1.00 (only a
// noisy estimate gets there) is shown as ±99 to keep a space between the columns. With --csv,
// the values are also written as <title>.csv at full precision (see hand_cells).
std::string value_grid(rl::cli::Output& out, const std::string& title, bool usable,
                       const Values& v) {
  rl::text::GridCsv grid = hand_cells(usable);
  for (const State x : grid.states) grid.values.push_back(v(x));
  out.grid_csv(title, grid);
  return hand_grid(title, usable, [&](State s) {
    return std::to_string(std::clamp(std::lround(v(s) * 100.0), -99L, 99L));
  });
}

constexpr const char* kHundredths =
    "  Values in hundredths: −27 means −0.27 (±99: ±0.99 or beyond). Rows: the player's sum;";

std::string panel_name(bool usable) {
  return usable ? "usable ace" : "no usable ace";
}

// The CSV of a figure's panels: one row per decision state.
std::string hands_csv(const std::vector<std::string>& names, const std::vector<const Values*>& v) {
  std::string text = "player_sum,dealer_showing,usable_ace";
  for (const std::string& name : names) text += "," + name;
  text += "\n";
  for (State s = 0; s < bj::kDecisionStates; ++s) {
    const bj::Hand h = bj::decode(s);
    text += fmt::format("{},{},{}", h.player_sum, h.dealer_showing, h.usable_ace ? 1 : 0);
    for (const Values* values : v) text += fmt::format(",{:.6f}", (*values)(s));
    text += "\n";
  }
  return text;
}

}  // namespace

// Figure 5.1's panels: the estimates after f.early_games and after `episodes` games, each beside
// the exact v_π, with their errors.
void rl::lessons::print_prediction_panels(rl::cli::Output& out, const BlackjackExact& bjk,
                                          const PredictionFigure& f, int episodes) {
  const Say say{out};
  say.line(kHundredths);
  say.line("  columns: the dealer's card. Left: the MC estimate; right: the exact v_π (a linear");
  say.line("  solve on blackjack_model()).");
  say.line();
  for (const bool early : {true, false}) {
    const int games = early ? f.early_games : episodes;
    const Values& v = early ? f.early : f.late;
    for (const bool usable : {true, false}) {
      print_blocks(
          out,
          {value_grid(out, fmt::format("{}: MC after {}", panel_name(usable), with_commas(games)),
                      usable, v),
           value_grid(out, say(fmt::format("{}: exact v_π", panel_name(usable))), usable,
                      bjk.v_stick20)},
          kBlocks);
    }
    const rl::lessons::HandError& err = early ? f.early_error : f.late_error;
    say.line(fmt::format("  after {} games: RMS error {:.3f}, largest {:.3f} (over the 200 states)",
                         with_commas(games), err.rms, err.max));
    say.line();
    if (f.early_games == episodes) break;
    if (early) out.pause(fmt::format("after {} games", with_commas(games)));
  }
}

namespace {

// ---------------------------------------------------------------------------------------------
// Figure 5.1: first-visit MC prediction of the stick-on-20 policy

void print_figure_5_1(rl::cli::Output& out, const BlackjackExact& bjk, const Settings& s) {
  const Say say{out};
  const int episodes = s.mc.episodes;
  say.heading("Figure 5.1: first-visit MC prediction of the policy that sticks only on 20 or 21");
  say.line(
      fmt::format("  {} games dealt by the Blackjack environment; V(s) is the mean of the "
                  "returns that",
                  with_commas(episodes)));
  say.line("  follow the first visit of s in a game.");
  say.line();
  say.formula(
      "V(S_t) ← V(S_t) + (1/N(S_t)) [ G_t − V(S_t) ]      (the mean of the returns, Sec. 5.1)");

  const rl::lessons::PredictionFigure f = rl::lessons::figure_5_1(bjk, s.mc);
  const rl::tabular::TraceLabels labels = trace_labels(out);
  print_traced<rl::tabular::Update>(say, "the updates of ", f.traced, [&](const auto& u) {
    return rl::tabular::format_update(u, labels);
  });
  if (out.trace()) say.line();

  rl::lessons::print_prediction_panels(out, bjk, f, episodes);
  say.line(fmt::format("  {} games in {} (one thread).", with_commas(episodes),
                       speed(episodes, f.seconds)));
  say.line(fmt::format(
      "  The public Python reproduction takes {:.1f} s for 500,000 games: {:.0f} "
      "times slower.",
      kPythonSeconds, kPythonSeconds / 500'000.0 / (std::max(f.seconds, 1e-9) / episodes)));
  out.csv("Figure 5.1 state values of the stick-on-20 policy",
          hands_csv({"mc_early", "mc_late", "exact"}, {&f.early, &f.late, &bjk.v_stick20}));
  say.notice(
      "after 10,000 games the estimates are noisy, most of all with a usable ace, which is dealt "
      "in about one game in twelve; after 500,000 they lie within a few hundredths of the exact "
      "values. The value jumps at 20 and 21, where the policy sticks: below, it hits and often "
      "busts. A usable ace is worth more: it counts 1 again instead of busting.");
  out.pause("Figure 5.1");
}

// ---------------------------------------------------------------------------------------------
// Figure 5.2: Monte Carlo ES

void print_figure_5_2(rl::cli::Output& out, const BlackjackExact& bjk, const Settings& s,
                      const rl::lessons::EsFigure& es) {
  const Say say{out};
  const rl::tabular::TraceLabels labels = trace_labels(out);
  print_traced<rl::lessons::EsUpdate>(say, "the updates of ", es.traced, [&](const auto& e) {
    return fmt::format("{}  π(s) = {}", rl::tabular::format_update(e.update, labels),
                       move_name(e.policy));
  });
  if (out.trace()) say.line();
  const auto& optimal = bjk.optimal.optimal_actions;
  auto letter = [](Action a) { return std::string(a == bj::kStick ? "S" : "H"); };
  say.line("  S: stick, H: hit; * marks a state where MC ES differs from π*.");
  say.line(kHundredths);
  say.line("  columns: the dealer's card.");
  say.line();
  for (const bool usable : {true, false}) {
    const std::string name = panel_name(usable);
    hand_policy_csv(out, say(fmt::format("{}: π from MC ES", name)), usable,
                    [&](State x) { return es.policy[static_cast<std::size_t>(x)]; });
    hand_policy_csv(out, say(fmt::format("{}: π* (value iteration)", name)), usable,
                    [&](State x) { return optimal[x].front(); });
    print_blocks(
        out,
        {hand_grid(say(fmt::format("{}: π from MC ES", name)), usable,
                   [&](State x) {
                     const Action a = es.policy[static_cast<std::size_t>(x)];
                     return letter(a) + (optimal.contains(x, a) ? " " : "*");
                   }),
         hand_grid(say(fmt::format("{}: π* (value iteration)", name)), usable,
                   [&](State x) { return letter(optimal[x].front()) + " "; }),
         value_grid(out, say(fmt::format("{}: max_a Q, MC ES", name)), usable, es.v),
         value_grid(out, say(fmt::format("{}: exact v*", name)), usable, bjk.optimal.values)},
        kBlocks);
  }
  say.line(fmt::format("  MC ES chose the optimal action in {} of the 200 states.", es.agree));
  if (es.agree < 200) {
    say.line(
        fmt::format("  Where it did not, the exact values of stick and hit differ by at most "
                    "{:.3f}.",
                    es.worst_gap));
  }
  say.line(fmt::format("  max_a Q against v*: RMS error {:.3f}, largest {:.3f}.", es.error.rms,
                       es.error.max));
  say.line(fmt::format("  {} games in {} (one thread).", with_commas(s.mc.episodes),
                       speed(s.mc.episodes, es.seconds)));
  out.csv("Figure 5.2 optimal policy and values",
          hands_csv({"max_q_mc_es", "v_star"}, {&es.v, &bjk.optimal.values}));
  say.notice(
      "MC ES finds the policy of Figure 5.2 (Thorp's basic strategy for these rules) from "
      "nothing but games: without a usable ace, stick on 17 or more, and on 13 to 16 against a "
      "dealer's 2 to 6, who then often busts; with a usable ace hit more boldly, up to 18 against "
      "a 9, 10 or ace, since the ace can fall back to 1. The few differences are near-ties, "
      "where 500,000 games cannot tell the two actions apart.");
  out.pause("Figure 5.2");
}

// ---------------------------------------------------------------------------------------------
// MC ES, on-policy and off-policy control compared

void print_control_comparison(rl::cli::Output& out, const BlackjackExact& bjk, const Settings& s,
                              const rl::lessons::EsFigure& es) {
  const Say say{out};
  say.heading("Three Monte Carlo control methods on blackjack");
  say.line(
      fmt::format("  {} games each. Every learned policy is judged exactly, by its expected "
                  "return",
                  with_commas(s.mc.episodes)));
  say.line("  J(π) = Σ_s d0(s) v_π(s) from policy evaluation on blackjack_model().");
  say.line();
  say.formulas(
      {"ES:          Q(S_t,A_t) ← mean of Returns(S_t,A_t);  π(S_t) ← argmax_a Q   (Sec. 5.3)",
       "on-policy:   the same means; π ε-greedy w.r.t. Q, no exploring starts  (Sec. 5.4)",
       "off-policy:  C ← C + W;  Q ← Q + (W/C)[G − Q];  π(S_t) ← argmax_a Q  (Sec. 5.7)",
       "             stop if A_t ≠ π(S_t), else W ← W / b(A_t|S_t)"});

  const rl::lessons::ControlComparison c = rl::lessons::control_comparison(bjk, es, s.mc);
  const rl::tabular::TraceLabels labels = trace_labels(out);
  print_traced<rl::tabular::Update>(say, "on-policy, ", c.traced_on, [&](const auto& u) {
    return rl::tabular::format_update(u, labels);
  });
  print_traced<rl::tabular::ImportanceSampledUpdate>(
      say, "off-policy, ", c.traced_off, [&](const auto& r) {
        return fmt::format("{}  W = {:.3f}, C = {:.3f}",
                           rl::tabular::format_update(r.update, labels), r.ratio, r.weight_sum);
      });
  if (out.trace()) say.line();

  rl::text::Table table;
  table.title = say("Monte Carlo control on blackjack: what was learned, judged exactly");
  table.row_label_header = "method";
  table.columns = {"states = π*", "J(greedy π)", "J(policy played)", "seconds", "M games/s"};
  table.precision = {0, 4, 4, 3, 1};
  for (std::string& col : table.columns) col = say(col);
  const double games = static_cast<double>(s.mc.episodes);
  const std::string none = "-";
  for (const rl::lessons::ControlRow& row : c.rows) {
    const rl::text::Cell played =
        std::isnan(row.j_played) ? rl::text::Cell{none} : rl::text::Cell{row.j_played};
    table.add_row(say(row.name), {static_cast<double>(row.agree), row.j_greedy, played, row.seconds,
                                  games / std::max(row.seconds, 1e-9) / 1e6});
  }
  table.add_row(say("optimal π* (value iteration)"), {200.0, bjk.j_star, bjk.j_star, none, none});
  out.table(table);
  say.line(
      fmt::format("  J(uniformly random play) = {:.4f}. MC ES plays on the exact model (it "
                  "needs chosen starts),",
                  bjk.j_random));
  say.line("  the other two on the Blackjack environment. Speeds: one thread per method.");
  say.notice(
      "all three greedy policies come close to J(π*), yet they get there differently. MC ES "
      "needs starts the casino never deals (a soft 12 as often as a hard 20). The on-policy "
      "method plays the games as dealt, but must keep exploring, so the policy it plays "
      "(ε-soft) loses more than its greedy part. Off-policy control learns the greedy policy "
      "from ε-greedy games, but only from the end of each game after its last exploratory "
      "action.");
  out.pause("the control methods");
}

// ---------------------------------------------------------------------------------------------
// Figure 5.3: ordinary and weighted importance sampling (Example 5.4)

// --trace: run 1's first games, and the V(s) of every state visited.
void print_traced_games(const Say& say, const std::vector<rl::lessons::IsGame>& games) {
  say.line(fmt::format("  --trace: run 1, the first {} games (V(s) of every state visited)",
                       games.size()));
  for (std::size_t e = 0; e < games.size(); ++e) {
    const rl::lessons::IsGame& game = games[e];
    std::string moves;
    for (const auto& [x, a] : game.moves) {
      moves += fmt::format("{}{} → {}", moves.empty() ? "" : ", ", hand_name(x), move_name(a));
    }
    moves += fmt::format(": {} ({:+g})", hand_name(game.end), game.reward);
    say.line(fmt::format("  game {}: {}", e + 1, moves));
    const auto show = [&](const char* name,
                          const std::vector<rl::tabular::ImportanceSampledUpdate>& updates) {
      for (const rl::tabular::ImportanceSampledUpdate& r : updates) {
        const rl::tabular::Update& u = r.update;
        say.line(
            fmt::format("    {} V({}) {:.3f} → {:.3f}  G = {:g}, ρ = {:g}, target {:.3f}, "
                        "step {:.3f}",
                        name, hand_name(u.state), u.old_value, u.new_value, r.g, r.ratio,
                        u.target + 0.0, u.alpha));
      }
    };
    show("ordinary", game.ordinary);
    show("weighted", game.weighted);
  }
  say.line();
}

void print_figure_5_3(rl::cli::Output& out, const BlackjackExact& bjk, const Settings& s) {
  const Say say{out};
  const rl::lessons::IsFigure c = rl::lessons::figure_5_3(bjk, s.mc);
  say.heading("Figure 5.3: ordinary against weighted importance sampling (Example 5.4)");
  say.line(
      "  Every game starts at sum 13 with a usable ace, dealer showing 2. Behaviour b: hit or");
  say.line(
      "  stick with 1/2 each; target π: stick only on 20 or 21. Both estimators learn v_π(start)");
  say.line("  from the same games of b.");
  say.line();
  say.formulas({"ρ_{t:T−1} = Π_{k=t..T−1} π(A_k|S_k) / b(A_k|S_k)                        (5.3)",
                "ordinary:  V(s) = Σ_t ρ_{t:T−1} G_t / |T(s)|                                (5.5)",
                "weighted:  V(s) = Σ_t ρ_{t:T−1} G_t / Σ_t ρ_{t:T−1}                        (5.6)",
                "weighted, incrementally:  C ← C + W;  V ← V + (W / C) [ G − V ]     (5.7, 5.8)"});
  say.line(
      fmt::format("  Exact v_π(start) = {:.5f} (a linear solve on blackjack_model()).", c.exact));
  say.line(
      fmt::format("  The book, for γ = 1: {:.5f}, the mean of 100 million games (standard "
                  "error ~0.0001).",
                  kBookValue));
  say.line();
  if (out.trace()) print_traced_games(say, c.traced);

  // Log-spaced points for the chart (about 40 per decade).
  const int n = s.mc.is_episodes;
  rl::text::Series ordinary{.name = "ordinary IS", .y = {}, .x = {}};
  rl::text::Series weighted{.name = "weighted IS", .y = {}, .x = {}};
  int last = 0;
  for (int k = 0;; ++k) {
    const int e = static_cast<int>(std::lround(std::pow(10.0, k / 40.0)));
    if (e > n) break;
    if (e == last) continue;
    last = e;
    ordinary.x.push_back(e);
    ordinary.y.push_back(c.ordinary[static_cast<std::size_t>(e - 1)]);
    weighted.x.push_back(e);
    weighted.y.push_back(c.weighted[static_cast<std::size_t>(e - 1)]);
  }
  out.chart(
      {ordinary, weighted},
      {.title = say(fmt::format("Mean squared error of V(start), average over {} runs", s.mc.runs)),
       .x_label = "episodes (log scale)",
       .y_label = "MSE",
       .log_x = true,
       .y_min = 0.0,
       .y_max = 2.0});

  rl::text::Table table;
  table.title = "Mean squared error after n episodes";
  table.row_label_header = "n";
  table.columns = {"ordinary IS", "weighted IS"};
  table.precision = {4, 4};
  for (int e = 1; e <= n; e *= 10) {
    table.add_row(with_commas(e), {c.ordinary[static_cast<std::size_t>(e - 1)],
                                   c.weighted[static_cast<std::size_t>(e - 1)]});
    if (e > n / 10 && e != n) table.add_row(with_commas(n), {c.ordinary.back(), c.weighted.back()});
  }
  out.table(table);
  const long long games = static_cast<long long>(s.mc.runs) * n;
  const int threads = std::max(1, std::min(s.mc.threads, s.mc.runs));
  say.line(fmt::format("  {} runs × {} games in {} ({} thread{}).", s.mc.runs, with_commas(n),
                       speed(games, c.seconds), threads, threads == 1 ? "" : "s"));
  say.notice(
      "ordinary IS starts with a much larger error: a return is multiplied by ρ = 2^k "
      "when b happened to play like π for its k actions, and by 0 otherwise, so single "
      "estimates are 0 or several times too large. Weighted IS divides by the sum of the "
      "ratios: its first estimate is a plain return from a game that followed π. Both errors "
      "then fall like 1/n (a straight line on the log scale); weighted IS is far lower early "
      "on, and the two meet once n is in the hundreds.");
  out.pause("Figure 5.3");
}

// ---------------------------------------------------------------------------------------------
// --map: MC control on a gridworld

struct MapProblem {
  FiniteMdp mdp;
  std::vector<std::string> warnings;
  int time_limit = 0;
  double gamma = 1.0;
};

MapProblem load_map(const Settings& s) {
  const rl::mdp::GridworldMap map = rl::mdp::load_gridworld_map(s.map_file);
  std::vector<std::string> warnings = rl::mdp::validate_gridworld(map);
  FiniteMdp mdp = rl::mdp::build_gridworld(map);
  if (mdp.terminal_states().empty()) {
    throw rl::InvalidOption(fmt::format(
        "--map {}: the map has no terminal state, but Monte Carlo methods learn from complete "
        "episodes; allowed: a map with a goal or another terminal cell",
        s.map_file));
  }
  const int limit = map.time_limit > 0 ? map.time_limit : std::max(100, 10 * mdp.num_states());
  const double gamma = std::isnan(s.gamma) ? mdp.gamma() : s.gamma;
  return MapProblem{std::move(mdp), std::move(warnings), limit, gamma};
}

// The values of a grid as plain right-aligned rows ("." where no value: walls, terminals).
std::string plain_values(const rl::text::GridShape& shape, const std::vector<double>& cells,
                         int precision) {
  std::vector<std::string> texts;
  std::size_t width = 1;
  for (const double v : cells) {
    texts.push_back(std::isfinite(v) ? fmt::format("{:.{}f}", v + 0.0, precision) : ".");
    width = std::max(width, texts.back().size());
  }
  std::string text;
  for (int row = 0; row < shape.rows; ++row) {
    if (row > 0) text += "\n";
    for (int col = 0; col < shape.cols; ++col) {
      text +=
          fmt::format(" {:>{}}", texts[static_cast<std::size_t>(row * shape.cols + col)], width);
    }
  }
  return text;
}

void print_map(rl::cli::Output& out, const MapProblem& p, const Settings& s) {
  const Say say{out};
  const FiniteMdp& mdp = p.mdp;
  say.heading("Monte Carlo control on a gridworld map (Sutton & Barto Sec. 5.3, 5.4)");
  say.line("  " + mdp.name());
  say.line(
      fmt::format("  Q(s,a) is the mean of the returns after the visits of (s,a); {} episodes "
                  "each, γ = {},",
                  with_commas(s.mc.episodes), p.gamma));
  say.line(fmt::format("  at most {} steps each (a truncated episode is averaged as it is).",
                       p.time_limit));
  say.line();
  for (const std::string& w : p.warnings) say.line("  warning: " + w);
  say.formula(
      "Q(S_t,A_t) ← mean of Returns(S_t,A_t);  π(S_t) ← argmax_a Q(S_t,a)  (Sec. 5.3, 5.4)");

  const rl::lessons::MapComparison c = rl::lessons::mc_on_map(mdp, p.time_limit, p.gamma, s.mc);
  const rl::lessons::MapAgent& on = c.on_policy;
  const rl::lessons::MapAgent& es = c.exploring_starts;
  // MC ES's π(s) as the only "greedy" action of each state.
  rl::mdp::ActionValues es_q =
      rl::mdp::ActionValues::Constant(mdp.num_states(), mdp.num_actions(), -1e300);
  for (State x = 0; x < mdp.num_states(); ++x) {
    const Action a = es.greedy[static_cast<std::size_t>(x)];
    if (a != rl::tabular::kNoAction) es_q(x, a) = es.q(x, a);
  }
  const std::vector<bool> all(static_cast<std::size_t>(mdp.num_states()), true);

  const rl::text::GridShape shape = rl::cli::grid_shape(mdp);
  const int precision = c.exact.values.cwiseAbs().maxCoeff() >= 10.0 ? 1 : 2;
  // Arrows of the greedy actions; none in a state whose actions were never tried (all ties).
  auto grid = [&](const Values& v, const rl::mdp::ActionValues& q, const std::string& title,
                  const std::vector<bool>& tried) {
    const std::vector<double> cells = rl::cli::values_on_grid(mdp, v);
    std::vector<std::uint16_t> arrows = rl::cli::greedy_arrows(mdp, q);
    for (State x = 0; x < mdp.num_states(); ++x) {
      const int cell = mdp.grid()->state_cell[static_cast<std::size_t>(x)];
      if (cell >= 0 && !tried[static_cast<std::size_t>(x)]) {
        arrows[static_cast<std::size_t>(cell)] = 0;
      }
    }
    out.grid_csv(say(title), rl::cli::value_policy_cells(mdp, v, arrows));
    std::string both = rl::text::render_value_policy_grid(
        shape, cells, arrows, {.title = say(title), .precision = precision}, out.style());
    if (rl::cli::block_width(both) <= 100) return both;
    // Too wide for a box per value: the arrows in boxes, the values as plain rows below.
    return rl::text::render_policy_grid(shape, arrows, say(title), out.style()) + "\n" +
           plain_values(shape, cells, precision);
  };
  const auto optimal = [&](const rl::lessons::MapAgent& agent) {
    return fmt::format("{}/{}", agent.optimal, c.decision_states);
  };
  print_blocks(
      out,
      {grid(on.v, on.q,
            fmt::format("on-policy, ε = {}: max Q, greedy ({} optimal)", s.mc.epsilon, optimal(on)),
            on.tried),
       grid(es.v, es_q, fmt::format("MC ES: max Q, π ({} optimal)", optimal(es)), es.tried),
       grid(c.exact.values, c.exact.q, "exact v*, π* (value iteration)", all)},
      kBlocks);
  say.line("  No arrow: a state where no action was ever tried (its values are still 0).");
  say.line(fmt::format("  on-policy: {} episodes truncated, {:.3f} s; MC ES: {} truncated.",
                       on.truncated, on.seconds, es.truncated));
  if (!c.exact.converged) say.line("  value iteration did not converge: v* above is unreliable.");
  say.notice(
      "the on-policy method learns the best ε-soft policy, so near a cliff or a hole its greedy "
      "path keeps a safety margin; MC ES starts everywhere, so it also learns the states the "
      "start never leads to. Every estimate is a plain mean of returns, so with a large map "
      "many episodes are needed before the values settle.");
}

// ---------------------------------------------------------------------------------------------

int run_lesson_mc(int argc, char** argv) {
  rl::cli::LessonApp app(
      "lesson-mc",
      "Monte Carlo prediction and control on blackjack: MC state values (Fig 5.1), MC ES "
      "(Fig 5.2), on- and off-policy control, importance sampling (Fig 5.3)");
  Settings s;
  app.add_count("--episodes", s.mc.episodes,
                "Games of the long runs: Fig 5.1, MC ES, the control methods (default 500,000; "
                "--quick 20,000; with --map 20,000)",
                1, 100'000'000);
  app.add_count("--runs", s.mc.runs, "Runs averaged in Fig 5.3 (default 100; --quick 10)", 1,
                100'000);
  app.add_count("--is-episodes", s.mc.is_episodes,
                "Episodes per run in Fig 5.3 (default 10,000; --quick 1,000)", 1, 10'000'000);
  app.add_real("--alpha", s.alpha,
               "Ignored: every estimate here is a sample average (step 1/N, or W/C for weighted "
               "IS); accepted so that all lessons share the flag",
               0.0, 1.0);
  app.add_probability("--epsilon", s.mc.epsilon,
                      "epsilon of the on-policy epsilon-soft policy and of the off-policy "
                      "behaviour policy (default 0.1)");
  app.add_probability("--gamma", s.gamma,
                      "Discount (default: the problem's own, 1 for blackjack); the exact values "
                      "use the same gamma");
  app.add_text("--map", s.map_file,
               "Run on-policy MC control and MC ES on this gridworld map file instead of "
               "blackjack (it needs a terminal state; see README)");
  app.add_count("--threads", s.mc.threads,
                "Worker threads of Fig 5.3 (the results do not depend "
                "on it)",
                1, 256);
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;
  rl::cli::Output& out = app.out();
  s.mc.seed = out.seed();
  s.mc.traced_games = out.trace() ? kTraced : 0;
  const bool episodes_given = app.app().count("--episodes") > 0;
  if (out.quick()) {
    if (!episodes_given) s.mc.episodes = 20'000;
    if (app.app().count("--runs") == 0) s.mc.runs = 10;
    if (app.app().count("--is-episodes") == 0) s.mc.is_episodes = 1000;
  }
  if (!s.map_file.empty() && !episodes_given) s.mc.episodes = out.quick() ? 2000 : 20'000;

  // Load and check everything before printing anything.
  std::optional<MapProblem> map;
  if (!s.map_file.empty()) map = load_map(s);
  const Say say{out};
  if (map) {
    print_map(out, *map, s);
    if (app.app().count("--alpha") > 0) say.line("  --alpha is ignored: every estimate is a mean.");
    return 0;
  }
  const BlackjackExact bjk = rl::lessons::blackjack_exact(std::isnan(s.gamma) ? 1.0 : s.gamma);

  say.heading("Monte Carlo methods on blackjack (Sutton & Barto chapter 5: Fig 5.1, 5.2, 5.3)");
  say.line(
      "  Blackjack (Example 5.1): hit or stick against a dealer who sticks on 17; +1 win, 0 "
      "draw,");
  say.line(
      fmt::format("  −1 loss. A state: player sum 12..21, dealer's card A..10, usable ace "
                  "(200 states), γ = {}.",
                  bjk.gamma));
  say.line("  Exact values to compare with: dynamic programming on blackjack_model().");
  if (app.app().count("--alpha") > 0) {
    say.line("  --alpha is ignored: every estimate here is a sample average (1/N or W/C).");
  }
  print_figure_5_1(out, bjk, s);

  say.heading("Figure 5.2: the optimal policy by Monte Carlo ES (Example 5.3)");
  say.line(
      fmt::format("  {} games, each from a uniformly random (state, action), then greedy "
                  "w.r.t. Q;",
                  with_commas(s.mc.episodes)));
  say.line("  the first policy π₀ sticks only on 20 or 21, as in the book.");
  say.line();
  say.formulas({"G ← γ G + R_{t+1}  backwards over the game, t = T−1, ..., 0; at a first visit:",
                "Q(S_t,A_t) ← Q + (G − Q) / N(S_t,A_t);  π(S_t) ← argmax_a Q(S_t,a)   (Sec. 5.3)"});
  const rl::lessons::EsFigure es = rl::lessons::figure_5_2(bjk, s.mc);
  print_figure_5_2(out, bjk, s, es);
  print_control_comparison(out, bjk, s, es);
  print_figure_5_3(out, bjk, s);
  return 0;
}

// The tour's picture: the optimal policy of Fig 5.2 as one number per dealer card (the lowest
// sum from which π* sticks), and how first-visit MC's estimate of the stick-on-20 policy
// approaches the exact values (Fig 5.1).
void preview_mc(rl::cli::Output& out) {
  const BlackjackExact bjk = rl::lessons::blackjack_exact(1.0);
  const rl::mdp::ActionValues& q = bjk.optimal.q;
  std::string header = fmt::format("  {:<34}", "dealer showing");
  for (int d = 1; d <= 10; ++d) header += fmt::format("{:>4}", card(d));
  out.line("  pi*, exact (value iteration on the model): it sticks from this sum on (Fig 5.2)");
  out.line(header);
  for (const bool usable : {false, true}) {
    std::string row = fmt::format("  {:<34}", panel_name(usable));
    for (int d = 1; d <= 10; ++d) {
      int from = 22;  // the lowest sum from which it sticks on every higher sum
      for (int sum = 21; sum >= 12; --sum) {
        const State st = bj::encode(sum, d, usable);
        if (q(st, bj::kStick) < q(st, bj::kHit)) break;
        from = sum;
      }
      row += fmt::format("{:>4}", from == 22 ? "-" : std::to_string(from));
    }
    out.line(row);
  }
  std::string errors;
  for (const int games : {1'000, 10'000, 100'000}) {  // the same games, the first 1,000 first
    const rl::lessons::PredictionFigure f =
        rl::lessons::figure_5_1(bjk, {.episodes = games, .seed = out.seed()});
    errors += fmt::format("{}{:.3f} after {}", errors.empty() ? "" : ", ", f.late_error.rms,
                          with_commas(games));
  }
  out.line("  first-visit MC of \"stick on 20\" against the exact v_pi (Fig 5.1), RMS error:");
  out.line(fmt::format("  {} games", errors));
}

const rl::cli::Registrar registrar{
    {.name = "lesson-mc",
     .summary = "Monte Carlo on blackjack: prediction, MC ES, on/off-policy control, IS",
     .figure = "S&B Ex. 5.1, 5.3, 5.4, Fig 5.1, 5.2, 5.3",
     .run = run_lesson_mc,
     .order = 35,
     .preview = preview_mc}};

}  // namespace
