// lesson-irl: inverse reinforcement learning, learning a reward from an expert's demonstrations
// (Ziebart, Maas, Bagnell & Dey 2008, "Maximum Entropy Inverse Reinforcement Learning"; Abbeel &
// Ng 2004, "Apprenticeship Learning via Inverse Reinforcement Learning").
//
// Sections: the feature gridworld, its hidden reward and the expert's demonstrations; the reward
// MaxEnt IRL recovers and its optimal policy; the feature-expectation gap of MaxEnt against its
// iterations, and the projection method's margin t; behaviour cloning against the IRL policy from
// start states the demonstrations never visited.
//
// Each section is a function that computes (declared in lesson_irl.hpp, tested in
// tests/lessons/lesson_irl_test.cpp) and one that prints.
#include "lessons/lesson_irl.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <fmt/core.h>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "lessons/cli/blocks.hpp"
#include "lessons/cli/grid_csv.hpp"
#include "lessons/cli/lesson_app.hpp"
#include "lessons/cli/mdp_view.hpp"
#include "lessons/cli/registry.hpp"
#include "lessons/text/chart.hpp"
#include "lessons/text/csv.hpp"
#include "lessons/text/grid.hpp"
#include "lessons/text/style.hpp"
#include "lessons/text/table.hpp"
#include "tabular/value_iteration.hpp"

namespace {

using rl::Action;
using rl::State;
using rl::mdp::FiniteMdp;

// The lower-right cells of the table: where the demonstrations start, and where they never go.
constexpr State kShownStarts[] = {90, 58, 99, 69, 86, 95, 77};

std::vector<std::vector<Action>> to_lists(const rl::tabular::ActionSets& sets) {
  std::vector<std::vector<Action>> lists(static_cast<std::size_t>(sets.num_states()));
  for (State s = 0; s < sets.num_states(); ++s) {
    lists[static_cast<std::size_t>(s)].assign(sets[s].begin(), sets[s].end());
  }
  return lists;
}

// The lesson's notation in ASCII (--ascii): θ̂ as theta^, f̃ as f~, μ̄ as mu_bar, ᵀ as ', ‖ as |,
// superscript (i) as (i); the rest as text::to_ascii spells it.
std::string tx(const rl::cli::Output& out, std::string s) {
  if (out.style().unicode) return s;
  static const std::pair<const char*, const char*> kSpellings[] = {{"θ̂", "theta^"},
                                                                   {"f̃", "f~"},
                                                                   {"μ̄", "mu_bar"},
                                                                   {"ᵀ", "'"},
                                                                   {"‖", "|"},
                                                                   {"∝", "~"},
                                                                   {"Σ_{s∈ζ}", "sum_{s in zeta}"},
                                                                   {"Σ", "sum"},
                                                                   {"∈", " in "},
                                                                   {"⁽ⁱ⁾", "(i)"},
                                                                   {"⁽ⁱ⁻¹⁾", "(i-1)"},
                                                                   {"∇", "grad "},
                                                                   {"−", "-"},
                                                                   {"≥", ">="}};
  for (const auto& [from, to] : kSpellings) {
    const std::string f = from;
    for (std::size_t at = s.find(f); at != std::string::npos; at = s.find(f, at)) {
      s.replace(at, f.size(), to);
      at += std::string(to).size();
    }
  }
  return rl::text::to_ascii(s);
}

void say(rl::cli::Output& out, const std::string& text) {
  out.line(tx(out, text));
}

// Reward and arrows in one grid (heat on), at the largest precision up to `precision` that fits
// 100 columns.
std::string reward_policy_block(rl::cli::Output& out, const FiniteMdp& mdp,
                                const Eigen::VectorXd& reward,
                                const rl::tabular::ActionSets& actions, const std::string& title,
                                int precision, const std::vector<State>& starts = {}) {
  rl::text::GridShape shape = rl::cli::grid_shape(mdp);
  if (!starts.empty()) {  // mark the demonstrations' start cells "S"
    shape.labels.resize(static_cast<std::size_t>(shape.rows * shape.cols));
    for (const State s : starts) {
      shape.labels[static_cast<std::size_t>(mdp.grid()->state_cell[static_cast<std::size_t>(s)])] =
          "S";
    }
  }
  const std::vector<std::uint16_t> arrows = rl::cli::arrows_on_grid(mdp, to_lists(actions));
  std::string block;
  for (int p = precision; p >= 0; --p) {
    block = out.value_policy_grid_block(shape, rl::cli::values_on_grid(mdp, reward), arrows,
                                        {.title = tx(out, title), .precision = p, .heat = true},
                                        rl::cli::value_policy_cells(mdp, reward, arrows));
    if (rl::cli::block_width(block) <= 100) break;
  }
  return block;
}

std::string arrow_block(rl::cli::Output& out, const FiniteMdp& mdp,
                        const std::vector<std::uint16_t>& arrows, const std::string& title) {
  return out.policy_grid_block(rl::cli::grid_shape(mdp), arrows, tx(out, title),
                               rl::cli::policy_cells(mdp, arrows));
}

std::string cell_name(const FiniteMdp& mdp, State s) {
  return mdp.state_name(s);
}

}  // namespace

namespace rl::lessons {

IrlProblem make_irl_problem(const IrlSettings& settings) {
  IrlProblem p{.world = tabular::feature_gridworld(),
               .expert_values = {},
               .expert_actions = {},
               .expert_policy = mdp::TabularPolicy(0, 0),
               .demos = {},
               .visits = {}};
  const mdp::FiniteMdp expert_mdp =
      tabular::state_reward_mdp(p.world.mdp, p.world.features * p.world.true_theta);
  tabular::ValueIterationResult vi = tabular::value_iteration(expert_mdp, {.gamma = 1.0});
  p.expert_values = std::move(vi.values);
  p.expert_actions = std::move(vi.optimal_actions);
  p.expert_policy = std::move(vi.policy);
  Rng rng = make_rng(settings.seed, 1);
  p.demos = tabular::sample_demonstrations(p.world.mdp, p.expert_policy, p.world.demo_starts,
                                           settings.demos, settings.horizon, rng);
  p.visits = tabular::state_visit_counts(p.world.mdp.num_states(), p.demos);
  return p;
}

RecoveredReward recover_reward(const IrlProblem& problem, const IrlSettings& settings) {
  const tabular::FeatureGridworld& w = problem.world;
  tabular::MaxEntIrlResult r = tabular::maxent_irl(w.mdp, w.features, problem.demos,
                                                   {.horizon = settings.horizon,
                                                    .learning_rate = settings.learning_rate,
                                                    .iterations = settings.iterations});
  RecoveredReward out;
  out.true_reward = w.features * w.true_theta;
  out.theta = r.theta;
  out.reward = r.reward;
  out.scaled = r.theta[0] < -1e-9;
  out.reward_in_steps = out.scaled ? Eigen::VectorXd(r.reward / -r.theta[0]) : r.reward;
  out.mud_ratio = out.scaled ? r.theta[1] / r.theta[0] : std::numeric_limits<double>::quiet_NaN();
  tabular::ValueIterationResult learned = tabular::value_iteration(
      tabular::state_reward_mdp(w.mdp, r.reward), {.gamma = 1.0, .max_sweeps = 10000});
  out.solved = learned.converged && learned.optimal_actions.num_states() == w.mdp.num_states();
  if (out.solved) {
    out.learned_actions = std::move(learned.optimal_actions);
    out.learned_policy = std::move(learned.policy);
  } else {
    out.learned_actions.clear();
    for (State s = 0; s < w.mdp.num_states(); ++s) out.learned_actions.close_state();
    out.learned_policy = mdp::TabularPolicy::uniform(w.mdp);
  }
  for (State s = 0; s < w.mdp.num_states(); ++s) {
    if (w.mdp.is_terminal(s)) continue;
    ++out.states;
    if (!out.solved) continue;
    bool all = true;
    for (const Action a : out.learned_actions[s]) all &= problem.expert_actions.contains(s, a);
    out.agreeing_states += all ? 1 : 0;
  }
  out.history = std::move(r.history);
  return out;
}

FeatureMatching feature_matching(const IrlProblem& problem, const RecoveredReward& recovered,
                                 const IrlSettings& settings) {
  FeatureMatching m;
  for (const tabular::MaxEntIrlIteration& it : recovered.history) {
    m.maxent_gap.push_back(it.gap);
    m.maxent_log_likelihood.push_back(it.log_likelihood);
  }
  m.projection = tabular::apprenticeship_projection(
      problem.world.mdp, problem.world.features, problem.demos,
      {.gamma = settings.gamma, .epsilon = settings.epsilon, .max_iterations = 100});
  return m;
}

FiniteHorizonEvaluation evaluate_finite_horizon(const mdp::FiniteMdp& mdp,
                                                const mdp::TabularPolicy& policy,
                                                const Eigen::VectorXd& reward, int steps) {
  const int n = mdp.num_states();
  FiniteHorizonEvaluation e{.value = Eigen::VectorXd::Zero(n), .success = Eigen::VectorXd::Zero(n)};
  for (const State t : mdp.terminal_states()) e.success[t] = 1.0;
  Eigen::VectorXd value(n), success(n);
  for (int k = 0; k < steps; ++k) {
    value = e.value;
    success = e.success;
    for (State s = 0; s < n; ++s) {
      if (mdp.is_terminal(s)) continue;
      double v = 0.0, p_goal = 0.0;
      for (int pair = mdp.pair_begin(s); pair < mdp.pair_end(s); ++pair) {
        const double pi = policy.prob(s, mdp.pair_action(pair));
        if (pi == 0.0) continue;
        for (const mdp::Outcome& o : mdp.pair_outcomes(pair)) {
          v += pi * o.prob * (reward[s] + (o.terminal ? 0.0 : value[o.next]));
          p_goal += pi * o.prob * (o.terminal ? 1.0 : success[o.next]);
        }
      }
      e.value[s] = v;
      e.success[s] = p_goal;
    }
  }
  return e;
}

CloningComparison compare_cloning(const IrlProblem& problem, const RecoveredReward& recovered,
                                  const IrlSettings& settings) {
  const mdp::FiniteMdp& mdp = problem.world.mdp;
  CloningComparison c;
  c.cloning = tabular::behaviour_cloning(mdp, problem.demos);
  const Eigen::VectorXd& r = recovered.true_reward;  // every return is under the hidden reward
  const FiniteHorizonEvaluation expert =
      evaluate_finite_horizon(mdp, problem.expert_policy, r, settings.horizon);
  const FiniteHorizonEvaluation cloned =
      evaluate_finite_horizon(mdp, c.cloning.policy, r, settings.horizon);
  const FiniteHorizonEvaluation irl =
      evaluate_finite_horizon(mdp, recovered.learned_policy, r, settings.horizon);
  auto row = [&](State s) {
    return StartComparison{.start = s,
                           .demonstrated = problem.visits[s] > 0.0,
                           .expert_return = expert.value[s],
                           .cloning_return = cloned.value[s],
                           .cloning_success = cloned.success[s],
                           .irl_return = irl.value[s],
                           .irl_success = irl.success[s]};
  };
  for (const State s : kShownStarts) c.starts.push_back(row(s));
  for (State s = 0; s < mdp.num_states(); ++s) {
    if (mdp.is_terminal(s) || problem.visits[s] > 0.0) continue;
    ++c.undemonstrated_states;
    c.mean_expert_return += expert.value[s];
    c.mean_cloning_return += cloned.value[s];
    c.mean_cloning_success += cloned.success[s];
    c.mean_irl_return += irl.value[s];
    c.mean_irl_success += irl.success[s];
  }
  if (c.undemonstrated_states > 0) {
    const double n = c.undemonstrated_states;
    c.mean_expert_return /= n;
    c.mean_cloning_return /= n;
    c.mean_cloning_success /= n;
    c.mean_irl_return /= n;
    c.mean_irl_success /= n;
  }
  return c;
}

// ---------------------------------------------------------------------------------------------
// Printing

void print_recovered_reward(cli::Output& out, const IrlProblem& problem,
                            const RecoveredReward& recovered, const IrlSettings& settings) {
  const tabular::FeatureGridworld& w = problem.world;
  const mdp::FiniteMdp& mdp = w.mdp;
  out.heading(
      tx(out, "The expert and its demonstrations"),
      tx(out, "A 10×10 grid, G at the top left; the reward is hidden from every learner below"));
  say(out, fmt::format("  Features φ(s) = (step, mud): step = 1 on every cell but G, mud = 1 on "
                       "the {} mud cells.",
                       static_cast<int>(w.features.col(1).sum())));
  say(out, fmt::format("  Hidden reward r(s) = θ*ᵀφ(s) with θ* = ({}, {}): a step costs 1, a step "
                       "out of mud 4.",
                       cli::number(w.true_theta[0]), cli::number(w.true_theta[1])));
  say(out, fmt::format("  The expert is optimal for it (value iteration, γ = 1, ties at random); "
                       "{} demonstrations start",
                       problem.demos.size()));
  int visited = 0;
  for (State s = 0; s < mdp.num_states(); ++s) visited += problem.visits[s] > 0.0 ? 1 : 0;
  say(out, fmt::format("  in turn from the {} cells marked S in the lower left and visit {} of the "
                       "{} states.",
                       w.demo_starts.size(), visited, mdp.num_states()));
  out.line();
  out.line(reward_policy_block(out, mdp, recovered.true_reward, problem.expert_actions,
                               "hidden reward θ*ᵀφ(s) and the expert's optimal actions "
                               "(S: where demonstrations start)",
                               0, w.demo_starts));
  out.heading(
      tx(out, "Maximum-entropy IRL (Ziebart et al. 2008)"),
      tx(out, "Fit θ so that paths are exponentially more likely the more reward they collect"));
  out.formula(
      tx(out,
         "P(ζ | θ) ∝ exp(θᵀf_ζ),   f_ζ = Σ_{s∈ζ} φ(s)   (ζ: ≤ T states)\n"
         "    backward:  Q_t(s,a) = log Σ_s' p(s'|s,a) exp V_{t+1}(s'),   V_{T−1}(s) = r(s)\n"
         "               V_t(s) = r(s) + log Σ_a exp Q_t(s,a)\n"
         "               π_t(a|s) = exp(Q_t(s,a) − V_t(s) + r(s))\n"
         "    forward:   D_{t+1}(s') = Σ_s,a D_t(s) π_t(a|s) p(s'|s,a),   D(s) = Σ_t D_t(s)\n"
         "    gradient:  ∇L(θ) = f̃ − Σ_s D(s) φ(s),   θ ← θ + η ∇L"));
  say(out, fmt::format("  T = {}, η = {}, {} gradient steps from θ = 0; D_0 is the demonstrations' "
                       "start distribution.",
                       settings.horizon, cli::number(settings.learning_rate), settings.iterations));
  if (recovered.scaled) {
    say(out, fmt::format("  Recovered θ̂ = ({:.2f}, {:.2f}): a step out of mud costs {:.2f} steps "
                         "more (θ*: 3).",
                         recovered.theta[0], recovered.theta[1], recovered.mud_ratio));
    say(out, "  IRL recovers a reward only up to its scale; below it is divided by |θ̂_step|.");
  } else {
    say(out,
        fmt::format("  Recovered θ̂ = ({:.2f}, {:.2f}).", recovered.theta[0], recovered.theta[1]));
  }
  if (!recovered.solved) {
    say(out,
        "  With θ̂_step ≥ 0 or so close to 0, wandering pays as well as reaching G: value "
        "iteration (γ = 1)");
    say(out,
        "  does not converge, and below the IRL policy is the uniform one. Try a longer "
        "--horizon.");
  }
  out.line();
  out.line(reward_policy_block(out, mdp, recovered.reward_in_steps, recovered.learned_actions,
                               recovered.scaled
                                   ? "recovered reward θ̂ᵀφ(s) / |θ̂_step| and its optimal actions"
                                   : "recovered reward θ̂ᵀφ(s) and its optimal actions",
                               2));
  std::string differ;
  int differing = 0;
  for (State s = 0; s < mdp.num_states(); ++s) {
    if (mdp.is_terminal(s)) continue;
    bool all = true;
    for (const Action a : recovered.learned_actions[s])
      all &= problem.expert_actions.contains(s, a);
    if (all) continue;
    if (++differing <= 8) differ += " " + cell_name(mdp, s);
  }
  say(out, fmt::format("  The optimal actions for θ̂ are optimal for θ* in {} of the {} states "
                       "({:.0f} %).",
                       recovered.agreeing_states, recovered.states,
                       100.0 * recovered.agreeing_states / std::max(1, recovered.states)));
  if (differing > 0) {
    say(out, fmt::format("  They differ in{}{}.", differ, differing > 8 ? " ..." : ""));
  }
  out.pause("the recovered reward");
}

void print_feature_matching(cli::Output& out, const IrlProblem& problem,
                            const FeatureMatching& matching, const IrlSettings& settings) {
  (void)problem;  // the table and chart need only the results
  out.heading(tx(out, "Matching the expert's feature expectations"),
              tx(out, "Both methods end when the learner's features match the demonstrations'"));
  out.formula(tx(
      out,
      "MaxEnt:      gap = ‖f̃ − E_θ[f]‖,   f̃ = the demonstrations' mean of Σ_{s∈ζ} φ(s)\n"
      "    projection:  w⁽ⁱ⁾ = μ_E − μ̄⁽ⁱ⁻¹⁾,  t⁽ⁱ⁾ = ‖w⁽ⁱ⁾‖,  π⁽ⁱ⁾ optimal for the reward w⁽ⁱ⁾ᵀφ,\n"
      "                 μ̄⁽ⁱ⁾ = the point nearest μ_E on the segment from μ̄⁽ⁱ⁻¹⁾ to μ(π⁽ⁱ⁾),\n"
      "                 μ(π) = E[Σ_t γ^t φ(s_t)]                          (Abbeel & Ng 2004)"));
  const tabular::ApprenticeshipResult& r = matching.projection;
  rl::text::Series maxent{.name = "MaxEnt", .y = {}, .x = {}};
  for (std::size_t i = 0; i < matching.maxent_gap.size(); ++i) {
    maxent.x.push_back(static_cast<double>(i + 1));
    maxent.y.push_back(std::log10(matching.maxent_gap[i]));
  }
  out.chart({maxent},
            {.title = tx(out, fmt::format("MaxEnt IRL: log10 of the gap ‖f̃ − E_θ[f]‖ against "
                                          "the iteration (η = {})",
                                          cli::number(settings.learning_rate))),
             .x_label = "iteration",
             .y_label = "log10 gap",
             .width = 96,
             .height = 10,
             .log_x = false});
  rl::text::Table table;
  table.title = fmt::format("The projection method (γ = {}, ε = {}), policies found",
                            cli::number(settings.gamma), cli::number(settings.epsilon));
  table.row_label_header = "i";
  table.columns = {"w_step", "w_mud", "margin t", "μ(π) step", "μ(π) mud", "distance", "λ"};
  for (std::string& column : table.columns) column = tx(out, column);
  table.precision = {3, 3, 4, 3, 3, 4, 3};
  for (std::size_t j = 0; j < r.iterations.size(); ++j) {
    const tabular::ApprenticeshipIteration& it = r.iterations[j];
    const bool first = it.iteration == 0;
    table.add_row(std::to_string(it.iteration),
                  {first ? rl::text::Cell{std::string("(uniform)")} : rl::text::Cell{it.weights[0]},
                   first ? rl::text::Cell{} : rl::text::Cell{it.weights[1]}, it.margin, it.mu[0],
                   it.mu[1], it.distance, r.mixture[j]});
  }
  table.title = tx(out, table.title);
  out.table(table);
  say(out, fmt::format("  μ_E = ({:.3f}, {:.3f}): the expert's discounted features. {} after {} "
                       "policies;",
                       r.expert_mu[0], r.expert_mu[1], r.converged ? "Converged" : "Not converged",
                       r.iterations.size()));
  say(out, fmt::format("  mixed with the weights λ they have the features μ̄; policy {} alone comes "
                       "nearest μ_E.",
                       r.closest));
  say(out, "  distance = ‖μ_E − μ̄⁽ⁱ⁾‖; the margin t of iteration i is the distance after i − 1.");
  // Policies whose reward pays for a mud cell (w_step + w_mud > 0) stay in the mud band for ever.
  std::string mud_loving;
  for (const tabular::ApprenticeshipIteration& it : r.iterations) {
    if (it.iteration > 0 && it.weights[0] + it.weights[1] > 0.0) {
      mud_loving += (mud_loving.empty() ? "" : ", ") + std::to_string(it.iteration);
    }
  }
  if (!mud_loving.empty()) {
    say(out, fmt::format("  The reward of policies {} pays for a mud cell (w_step + w_mud > 0), so "
                         "they stay in the",
                         mud_loving));
    say(out, "  mud for ever (μ(π) step = 1/(1 − γ)); they only correct the mixture.");
  }
  out.pause("feature matching");
}

void print_cloning_comparison(cli::Output& out, const IrlProblem& problem,
                              const CloningComparison& c, const IrlSettings& settings) {
  const mdp::FiniteMdp& mdp = problem.world.mdp;
  out.heading(
      tx(out, "Behaviour cloning against IRL, away from the demonstrations"),
      tx(out, "Copying actions works where the expert acted; a reward carries over to new states"));
  out.formula(tx(out, "π_BC(a|s) = n(s,a) / n(s), uniform over the legal actions where n(s) = 0"));
  std::vector<std::uint16_t> arrows(static_cast<std::size_t>(mdp.grid()->rows * mdp.grid()->cols),
                                    0);
  const std::vector<std::uint16_t> all = cli::policy_arrows(mdp, c.cloning.policy);
  for (State s = 0; s < mdp.num_states(); ++s) {
    const int cell = mdp.grid()->state_cell[static_cast<std::size_t>(s)];
    if (cell >= 0 && c.cloning.acted[static_cast<std::size_t>(s)]) {
      arrows[static_cast<std::size_t>(cell)] = all[static_cast<std::size_t>(cell)];
    }
  }
  rl::text::Table table;
  table.title =
      fmt::format("Returns of the first {} steps under the hidden reward, exact", settings.horizon);
  table.row_label_header = "start";
  table.columns = {"demonstrated", "expert", "cloning", "cloning: P(G)", "IRL", "IRL: P(G)"};
  table.precision = {0, 1, 1, 2, 1, 2};
  table.title = tx(out, table.title);
  for (const StartComparison& s : c.starts) {
    table.add_row(cell_name(mdp, s.start),
                  {std::string(s.demonstrated ? "yes" : "no"), s.expert_return, s.cloning_return,
                   s.cloning_success, s.irl_return, s.irl_success});
  }
  table.add_row(fmt::format("mean of {} unseen", c.undemonstrated_states),
                {std::string("no"), c.mean_expert_return, c.mean_cloning_return,
                 c.mean_cloning_success, c.mean_irl_return, c.mean_irl_success});
  cli::print_blocks(out,
                    {arrow_block(out, mdp, arrows, "cloned actions (none: no demonstration)"),
                     rl::text::render(table, out.style())},
                    {.gap = 3, .width = 100, .blank_between = true, .blank_after = true});
  if (out.writes_csv()) out.csv(table.title, rl::text::to_csv(table));
  say(out, fmt::format("  The clone acts in the {} states where the demonstrations did; in the "
                       "other {} it walks at",
                       c.cloning.acted_states,
                       mdp.num_states() - static_cast<int>(mdp.terminal_states().size()) -
                           c.cloning.acted_states));
  say(out, fmt::format("  random until it stumbles onto a demonstrated cell. P(G): the "
                       "probability of reaching G within {}",
                       settings.horizon));
  say(out, "  steps. IRL: the policy optimal for the recovered reward (ties at random).");
}

}  // namespace rl::lessons

namespace {

int run_lesson_irl(int argc, char** argv) {
  rl::cli::LessonApp app("lesson-irl",
                         "Inverse reinforcement learning: maximum-entropy IRL, the projection "
                         "method and behaviour cloning on a gridworld with features");
  rl::lessons::IrlSettings s;
  app.add_count("--iterations", s.iterations, "MaxEnt gradient steps", 1, 100000);
  app.add_count("--demos", s.demos, "Expert demonstrations", 1, 100000);
  app.add_count("--horizon", s.horizon,
                "T: the most states of a demonstration and of a MaxEnt path", 2, 1000);
  app.add_real("--learning-rate", s.learning_rate, "eta, the MaxEnt gradient step size", 1e-4,
               100.0);
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;
  rl::cli::Output& out = app.out();
  if (out.quick()) {
    s.iterations = std::min(s.iterations, 100);
    s.demos = std::min(s.demos, 28);
  }
  s.seed = out.seed();

  const rl::lessons::IrlProblem problem = rl::lessons::make_irl_problem(s);
  const rl::lessons::RecoveredReward recovered = rl::lessons::recover_reward(problem, s);
  const rl::lessons::FeatureMatching matching =
      rl::lessons::feature_matching(problem, recovered, s);
  const rl::lessons::CloningComparison cloning =
      rl::lessons::compare_cloning(problem, recovered, s);

  out.heading(tx(out, "Inverse reinforcement learning (Ziebart et al. 2008; Abbeel & Ng 2004)"),
              tx(out, "From an expert's demonstrations back to the reward that explains them"));
  rl::lessons::print_recovered_reward(out, problem, recovered, s);
  rl::lessons::print_feature_matching(out, problem, matching, s);
  rl::lessons::print_cloning_comparison(out, problem, cloning, s);
  out.notice(
      tx(out,
         "the demonstrations never say what a mud cell costs, only what the expert did: it waded "
         "through where going round was 4 or more steps longer, and went round where it was 2. "
         "MaxEnt IRL turns that into a reward with a mud cost between 2 and 4 steps, whose optimal "
         "policy is the expert's almost everywhere, also where no demonstration went. The gap "
         "falls in two stages: the first step, from θ = 0 where paths wander, overshoots the step "
         "cost so far that every path is a shortest one; the gap then sits near 0.09, the extra "
         "steps of the expert's walks round the mud, while θ̂_mud grows, and falls again once a "
         "mud step costs more than 2 steps. The scale of θ̂ is not identified: the more "
         "deterministic the expert looks, the larger it grows. The projection method matches the "
         "discounted feature expectations with a mixture of a few optimal policies instead of a "
         "single reward. "
         "Behaviour cloning copies the expert exactly where it acted and knows nothing elsewhere: "
         "from the lower right it wanders until it happens onto a demonstrated cell, and often "
         "runs out of time, while the IRL policy, planning with the recovered reward, is as good "
         "as the expert's there too."));
  return 0;
}

// The tour's picture: the gap of MaxEnt IRL shrinking, and the policy agreement it reaches.
void preview_irl(rl::cli::Output& out) {
  const rl::lessons::IrlSettings s{.seed = out.seed()};
  const rl::lessons::IrlProblem problem = rl::lessons::make_irl_problem(s);
  const rl::lessons::RecoveredReward r = rl::lessons::recover_reward(problem, s);
  std::vector<double> gap;  // one mark per 6 steps
  for (std::size_t i = 0; i < r.history.size(); i += 6) gap.push_back(std::log10(r.history[i].gap));
  out.line(tx(out, fmt::format("  MaxEnt IRL, log10 of the gap, {} steps: {}", s.iterations,
                               rl::text::sparkline(gap, out.style()))));
  out.line(tx(out, fmt::format("  recovered mud cost {:.2f} steps (hidden: 3); its optimal policy "
                               "is the expert's in {} of {} states",
                               r.mud_ratio, r.agreeing_states, r.states)));
}

const rl::cli::Registrar registrar{
    {.name = "lesson-irl",
     .summary = "inverse RL: maximum-entropy IRL, apprenticeship by projection, behaviour cloning",
     .figure = "Ziebart et al. 2008; Abbeel & Ng 2004",
     .run = run_lesson_irl,
     .order = 47,
     .preview = preview_irl}};

}  // namespace
