// lesson-pg: policy gradients (Sutton & Barto ch. 13; Williams 1992; Mnih et al. 2016; Schulman
// et al. 2017).
//
// Sections: 1. the short corridor with switched actions (Example 13.1): the exact value of the
// start state against π(right), REINFORCE (Fig 13.1) and REINFORCE with a baseline (Fig 13.2);
// 2. REINFORCE with and without a baseline, A2C and PPO on CartPole-v1, their learning curves in
// one chart and the comparison table (steps to 475, best test score ± std, steps/s), with
// --seeds N the per-seed steps to 475; the trained policy's π(right) over (θ, θ̇) as a grid;
// 3. PPO's clipped objective L^CLIP against the ratio for A > 0 and A < 0 (the PPO paper's Fig 1).
//
// The corridor, the clipped objective and the summaries of the CartPole runs are computed apart
// from their printing (lessons/lesson_pg.hpp) and tested in tests/lessons/lesson_pg_test.cpp.
#include "lessons/lesson_pg.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <numeric>
#include <span>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "deep/a2c.hpp"
#include "deep/cartpole.hpp"
#include "deep/policy_heads.hpp"
#include "deep/policy_trainer.hpp"
#include "deep/ppo.hpp"
#include "deep/reinforce.hpp"
#include "deep/short_corridor.hpp"
#include "lessons/cli/blocks.hpp"
#include "lessons/cli/lesson_app.hpp"
#include "lessons/cli/policy_training.hpp"
#include "lessons/cli/registry.hpp"
#include "lessons/text/chart.hpp"
#include "lessons/text/surface.hpp"
#include "lessons/text/table.hpp"

namespace rl::lessons {

CorridorFigure corridor_figure(int episodes, int runs, std::uint64_t seed) {
  CorridorFigure f;
  f.episodes = episodes;
  f.runs = runs;
  for (int i = 1; i <= 99; ++i) {
    f.p.push_back(i / 100.0);
    f.v.push_back(deep::short_corridor_start_value(f.p.back()));
  }
  const double p_star = deep::short_corridor_optimal_probability();
  for (const auto& [name, p] : {std::pair{"epsilon-greedy left (epsilon 0.1)", 0.05},
                                std::pair{"epsilon-greedy right (epsilon 0.1)", 0.95},
                                std::pair{"optimal stochastic, p* = 2 - sqrt 2", p_star}}) {
    f.policies.push_back({name, p, deep::short_corridor_start_value(p)});
  }
  const auto start = std::chrono::steady_clock::now();
  f.figure_13_1 = deep::short_corridor_figure_13_1(episodes, runs, seed);
  f.figure_13_2 = deep::short_corridor_figure_13_2(episodes, runs, seed);
  f.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  f.optimum.assign(static_cast<std::size_t>(episodes), deep::short_corridor_start_value(p_star));
  return f;
}

ClipFigure clip_figure(double epsilon, const ClipFunction& objective,
                       const ClipFunction& gradient) {
  ClipFigure f;
  for (int i = 0; i <= 200; ++i) {
    const double ratio = i / 100.0;
    f.ratio.push_back(ratio);
    f.plus.push_back(objective(ratio, 1.0, epsilon));
    f.minus.push_back(objective(ratio, -1.0, epsilon));
  }
  for (const auto& [ratio, a] :
       {std::pair{1.5, 1.0}, std::pair{1.1, 1.0}, std::pair{0.5, 1.0}, std::pair{0.5, -1.0},
        std::pair{0.9, -1.0}, std::pair{1.5, -1.0}}) {
    f.rows.push_back({ratio, a, objective(ratio, a, epsilon), gradient(ratio, a, epsilon)});
  }
  return f;
}

int episodes_to_solve(const cli::PolicyRun& run, double threshold) {
  int episodes = 0;
  for (const deep::EpochRecord& e : run.result.epochs) {
    episodes += e.train_episodes;
    if (e.test.mean_return >= threshold) return episodes;
  }
  return -1;
}

double recent_spread(const std::vector<double>& returns, int n) {
  const std::size_t k = std::min(returns.size(), static_cast<std::size_t>(n));
  if (k == 0) return std::numeric_limits<double>::quiet_NaN();
  const auto first = returns.end() - static_cast<std::ptrdiff_t>(k);
  const double mean = std::accumulate(first, returns.end(), 0.0) / static_cast<double>(k);
  double squares = 0.0;
  for (auto it = first; it != returns.end(); ++it) squares += (*it - mean) * (*it - mean);
  return std::sqrt(squares / static_cast<double>(k));
}

BaselineRow baseline_row(const cli::PolicyRun& run, double threshold, int last) {
  const std::vector<double>& g = run.result.episode_returns;
  const std::size_t k = std::min(g.size(), static_cast<std::size_t>(last));
  const double sum = std::accumulate(g.end() - static_cast<std::ptrdiff_t>(k), g.end(), 0.0);
  return {.name = run.name,
          .episodes_to_solve = episodes_to_solve(run, threshold),
          .spread = recent_spread(g, last),
          .mean = k == 0 ? 0.0 : sum / static_cast<double>(k)};
}

SeedSummary summary_over_seeds(const std::vector<std::vector<cli::PolicyRun>>& per_seed,
                               std::size_t learner, double threshold, int last) {
  SeedSummary summary;
  summary.name = per_seed.front()[learner].name;
  for (const std::vector<cli::PolicyRun>& seed_runs : per_seed) {
    const cli::PolicyRun& r = seed_runs[learner];
    const bool solved_once = episodes_to_solve(r, threshold) > 0;
    summary.solved += solved_once ? 1 : 0;
    summary.fell_back += solved_once && r.result.epochs.back().test.mean_return < threshold;
    summary.mean_spread +=
        recent_spread(r.result.episode_returns, last) / static_cast<double>(per_seed.size());
  }
  return summary;
}

}  // namespace rl::lessons

namespace {

using rl::Rng;
using rl::cli::PolicyRun;
using rl::deep::CartPole;

constexpr double kSolved = 475.0;  // CartPole-v1's threshold: a test mean of at least 475

struct Settings {
  std::string section = "all";
  int episodes = 1000;  // REINFORCE training episodes on CartPole
  int a2c_steps = 500000;
  int ppo_steps = 200000;
  int eval_every_episodes = 50;
  int eval_every_steps = 10000;
  int eval_episodes = 100;
  int seeds = 1;
  bool keep_training = false;
  double gamma = 0.99;
  double clip_epsilon = 0.2;
  int corridor_runs = 100;
  int corridor_episodes = 1000;
};

// Random streams of the lesson.
enum Stream : std::uint64_t { kReinforce = 0, kBaseline = 1, kA2c = 2, kPpo = 3, kTest = 1000 };

using rl::cli::number;

}  // namespace

rl::lessons::CartPolePpo rl::lessons::cartpole_ppo(rl::cli::Output& out,
                                                   const CartPolePpoSettings& settings) {
  const std::uint64_t seed =
      rl::derive_seed(settings.seed, static_cast<std::uint64_t>(settings.seed_number - 1));
  rl::deep::PpoOptions o;
  o.gamma = settings.gamma;
  o.clip_epsilon = settings.clip_epsilon;
  o.total_steps = settings.steps;
  o.clip_surrogate = settings.clip_surrogate;
  Rng rng = rl::make_rng(seed, kPpo);
  CartPolePpo result;
  result.ppo = std::make_unique<rl::deep::Ppo>(o, rng);
  CartPole test_env;
  const int every = settings.eval_every;
  result.run = rl::cli::run_policy_training(out, *result.ppo, test_env, rng,
                                            {.epochs = (settings.steps + every - 1) / every,
                                             .steps_per_epoch = every,
                                             .test_episodes = settings.eval_episodes,
                                             .test_seed = rl::derive_seed(seed, kTest),
                                             .stop_at_score = settings.stop_at,
                                             .csv_path = {}},
                                            "CartPole-v1", true,
                                            fmt::format("ppo-seed{}", settings.seed_number));
  return result;
}

namespace {

// ---------------------------------------------------------------------------------------------
// 1. The short corridor

void print_corridor(rl::cli::Output& out, const Settings& s) {
  out.heading("The short corridor with switched actions - Sutton & Barto, Example 13.1",
              "three states that look alike, reward -1 per step; in the middle state the actions "
              "are reversed.\nThe features x(s, right) = [1, 0], x(s, left) = [0, 1] allow only "
              "one probability p = pi(right) everywhere");
  out.formula("v(start) = (2p - 4) / (p (1 - p))     (from the three Bellman equations)");
  const int episodes = out.quick() ? 100 : s.corridor_episodes;
  const int runs = out.quick() ? 10 : s.corridor_runs;
  const rl::lessons::CorridorFigure f = rl::lessons::corridor_figure(episodes, runs, out.seed());
  out.chart({{.name = "v(start)", .y = f.v, .x = f.p}},
            {.title = "Value of the start state against the probability of right",
             .x_label = "p = pi(right)",
             .y_label = "v",
             .width = 80,
             .height = 12,
             .y_min = -100.0,
             .y_max = 0.0});
  rl::text::Table t;
  t.title = "Three policies";
  t.row_label_header = "policy";
  t.columns = {"p = pi(right)", "v(start)"};
  t.precision = {4, 2};
  for (const rl::lessons::CorridorPolicy& policy : f.policies) {
    t.add_row(policy.name, {policy.p, policy.v});
  }
  out.table(t);
  out.notice(
      "an action-value method with epsilon-greedy choice can only pick p = 0.05 or 0.95 here, "
      "because all states look alike; the best policy is stochastic, and a policy-gradient "
      "method can learn it directly. A deterministic policy never reaches the goal at all.");

  for (const auto& [figure, curves, formula] :
       {std::tuple{"REINFORCE on the short corridor - Figure 13.1", &f.figure_13_1,
                   "theta <- theta + alpha gamma^t G_t grad ln pi(A_t | S_t, theta)      (13.8)"},
        std::tuple{"REINFORCE with a baseline - Figure 13.2", &f.figure_13_2,
                   "delta = G_t - v(S_t, w);   w <- w + alpha_w delta grad v(S_t, w);\n"
                   "theta <- theta + alpha_theta gamma^t delta grad ln pi(A_t | S_t, theta)   "
                   "(13.11)"}}) {
    out.heading(figure, fmt::format("total reward per episode, mean of {} runs of {} episodes, "
                                    "starting from pi(right) = 0.05",
                                    runs, episodes));
    for (const std::string& line : rl::text::split_lines(formula)) out.formula(line);
    std::vector<rl::text::Series> series;
    std::vector<rl::text::Series> unsmoothed;  // for the CSV
    for (const rl::deep::LearningCurve& c : *curves) {
      series.push_back({.name = c.label, .y = rl::cli::moving_average(c.mean_return, 10), .x = {}});
      unsmoothed.push_back({.name = c.label, .y = c.mean_return, .x = {}});
    }
    series.push_back({.name = "v* = -11.66", .y = f.optimum, .x = {}});
    out.chart(series,
              {.title = "Total reward per episode (moving average of 10)",
               .x_label = "episode",
               .y_label = "G0",
               .width = 96,
               .height = 14,
               .y_min = -90.0,
               .y_max = -10.0},
              unsmoothed);
  }
  out.line(fmt::format("  both figures: {} episodes in {:.2f} s", 5 * episodes * runs, f.seconds));
  out.line();
  out.notice(
      "with alpha = 2^-12 REINFORCE climbs fastest, with 2^-14 slowest, and all approach the "
      "optimum from below. The baseline changes nothing in expectation (it does not depend on "
      "the action) but it centres G_t, so the updates vary less and a much larger step size "
      "(2^-9) stays stable: REINFORCE with a baseline learns far faster.");
  out.pause("short corridor");
}

// ---------------------------------------------------------------------------------------------
// 2. CartPole: REINFORCE ± baseline, A2C, PPO

// REINFORCE counts in episodes. This adapter lets the trainer count them: its train(k) runs k
// whole episodes (Reinforce::train(1) runs one episode and its update), at most `budget` in all,
// and with --trace prints each update.
class EpisodeCounted final : public rl::deep::PolicyLearner {
 public:
  EpisodeCounted(rl::deep::Reinforce& agent, int budget, rl::cli::Output& out)
      : agent_(agent), budget_(budget), out_(out) {}
  std::string name() const override { return agent_.name(); }
  rl::deep::TrainingChunk train(long long episodes, Rng& rng) override {
    rl::deep::TrainingChunk all;
    for (long long k = 0; k < episodes && done_ < budget_; ++k) {
      const rl::deep::TrainingChunk c = agent_.train(1, rng);
      ++done_;
      all.steps += c.steps;
      all.episode_returns.insert(all.episode_returns.end(), c.episode_returns.begin(),
                                 c.episode_returns.end());
      all.episode_ends.insert(all.episode_ends.end(), c.episode_ends.begin(), c.episode_ends.end());
      all.stats = c.stats;  // of the last update
      if (out_.trace())
        out_.line(rl::cli::trace_line(fmt::format("{} episode {}", agent_.name(), done_),
                                      agent_.steps_done(), c.stats,
                                      std::numeric_limits<double>::quiet_NaN()));
    }
    return all;
  }
  long long steps_done() const override { return agent_.steps_done(); }
  bool continuous_actions() const override { return false; }
  int test_action(std::span<const double> obs, std::span<double> action) override {
    return agent_.test_action(obs, action);
  }

 private:
  rl::deep::Reinforce& agent_;
  int budget_;
  int done_ = 0;
  rl::cli::Output& out_;
};

// `episodes` training episodes, the greedy policy tested every `every` episodes.
PolicyRun train_reinforce(rl::cli::Output& out, rl::deep::Reinforce& agent, Rng& rng, int episodes,
                          int every, int test_episodes, std::uint64_t test_seed, int seed_number) {
  EpisodeCounted learner(agent, episodes, out);
  CartPole test_env;
  std::string stem = agent.name() == "REINFORCE" ? "reinforce" : "reinforce-baseline";
  return rl::cli::run_policy_training(out, learner, test_env, rng,
                                      {.epochs = (episodes + every - 1) / every,
                                       .steps_per_epoch = every,
                                       .test_episodes = test_episodes,
                                       .test_seed = test_seed,
                                       .stop_at_score = std::numeric_limits<double>::infinity(),
                                       .csv_path = {}},
                                      "CartPole-v1", true,
                                      fmt::format("{}-seed{}", stem, seed_number));
}

struct CartPoleRuns {
  std::vector<PolicyRun> runs;
  std::unique_ptr<rl::deep::Ppo> ppo;  // the trained PPO learner, for the policy grid
  std::unique_ptr<rl::deep::Reinforce> reinforce;
};

// One seed of all four learners.
// Seed number k (1, 2, ...) trains from derive_seed(--seed, k − 1).
CartPoleRuns train_cartpole(rl::cli::Output& out, const Settings& s, int seed_number) {
  const std::uint64_t seed =
      rl::derive_seed(out.seed(), static_cast<std::uint64_t>(seed_number - 1));
  CartPoleRuns all;
  const bool quick = out.quick();
  const int episodes = quick ? 20 : s.episodes;
  const int every_episodes = quick ? 10 : s.eval_every_episodes;
  const int test_episodes = quick ? 3 : s.eval_episodes;
  const std::uint64_t test_seed = rl::derive_seed(seed, kTest);

  for (const bool baseline : {false, true}) {
    rl::deep::ReinforceOptions o;
    o.baseline = baseline;
    o.gamma = s.gamma;
    Rng rng = rl::make_rng(seed, baseline ? kBaseline : kReinforce);
    auto agent = std::make_unique<rl::deep::Reinforce>(o, rng);
    all.runs.push_back(train_reinforce(out, *agent, rng, episodes, every_episodes, test_episodes,
                                       test_seed, seed_number));
    if (baseline) all.reinforce = std::move(agent);
  }

  const double stop_at = s.keep_training ? std::numeric_limits<double>::infinity() : kSolved;
  const int every_steps = quick ? 1000 : s.eval_every_steps;
  {
    rl::deep::A2cOptions o;
    o.gamma = s.gamma;
    Rng rng = rl::make_rng(seed, kA2c);
    rl::deep::A2c a2c(o, rng);
    CartPole test_env;
    const int steps = quick ? 2000 : s.a2c_steps;
    all.runs.push_back(
        rl::cli::run_policy_training(out, a2c, test_env, rng,
                                     {.epochs = (steps + every_steps - 1) / every_steps,
                                      .steps_per_epoch = every_steps,
                                      .test_episodes = test_episodes,
                                      .test_seed = test_seed,
                                      .stop_at_score = stop_at,
                                      .csv_path = {}},
                                     "CartPole-v1", true, fmt::format("a2c-seed{}", seed_number)));
  }
  {
    rl::lessons::CartPolePpo ppo =
        rl::lessons::cartpole_ppo(out, {.steps = quick ? 2000 : s.ppo_steps,
                                        .eval_every = every_steps,
                                        .eval_episodes = test_episodes,
                                        .gamma = s.gamma,
                                        .clip_epsilon = s.clip_epsilon,
                                        .stop_at = stop_at,
                                        .seed = out.seed(),
                                        .seed_number = seed_number,
                                        .clip_surrogate = {}});
    all.runs.push_back(std::move(ppo.run));
    all.ppo = std::move(ppo.ppo);
  }
  return all;
}

// π(right | x = 0, ẋ = 0, θ, θ̇) of a categorical policy network over a slice of the state space.
template <typename Probability>
void print_policy_slice(rl::cli::Output& out, const std::string& name, Probability p_right) {
  const rl::text::SurfaceAxis rows{
      .name = "theta' (rad/s)", .low = -1.0, .high = 1.0, .cells = 9, .precision = 2};
  const rl::text::SurfaceAxis cols{
      .name = "theta (rad)", .low = -0.2, .high = 0.2, .cells = 9, .precision = 3};
  std::vector<double> values;
  const std::vector<double> thetas = rl::text::axis_centres(cols);
  std::vector<double> omegas = rl::text::axis_centres(rows);
  std::reverse(omegas.begin(), omegas.end());  // the top row holds the largest θ̇
  for (const double omega : omegas)
    for (const double theta : thetas)
      values.push_back(p_right(std::vector<double>{0.0, 0.0, theta, omega}));
  const std::string title = fmt::format("pi(right | x = 0, x' = 0, theta, theta') of {}", name);
  out.line();
  out.print(rl::text::render_surface(rows, cols, values,
                                     {.title = title, .precision = 2, .heat = true}, out.style()) +
            "\n\n");
  out.csv(title, rl::text::surface_csv(rows, cols, values, "p_right"));
  // The middle row holds θ̇ ≈ 0 and the middle column θ ≈ 0 (odd cell counts).
  const auto at = [&](int r, int c) {
    return values[static_cast<std::size_t>(r * cols.cells + c)];
  };
  const int mid_row = rows.cells / 2, mid_col = cols.cells / 2;
  out.line(
      fmt::format("  at theta' = 0, theta from {:.2f} to {:.2f} moves pi(right) from {:.2f} "
                  "to {:.2f};",
                  thetas.front(), thetas.back(), at(mid_row, 0), at(mid_row, cols.cells - 1)));
  out.line(
      fmt::format("  at theta = 0, theta' from {:.2f} to {:.2f} moves it from {:.2f} to "
                  "{:.2f}",
                  omegas.back(), omegas.front(), at(rows.cells - 1, mid_col), at(0, mid_col)));
  out.line();
  out.notice(
      "a good policy pushes right when the pole leans right (theta > 0) or falls to the right "
      "(theta' > 0), so that the cart moves under the pole: pi(right) grows from the bottom left "
      "to the top right. The two lines above say which of the two the policy weighs more over "
      "this slice; a pole already falling fast needs a push even while it still leans the other "
      "way. Try --seed: different runs find different, equally good boundaries.");
}

void print_cartpole(rl::cli::Output& out, const Settings& s) {
  out.heading(
      "Policy gradients on CartPole-v1: REINFORCE, REINFORCE with a baseline, A2C, PPO",
      fmt::format("each learner tests its greedy policy on {} episodes at checkpoints:\nevery "
                  "{} episodes for REINFORCE, every {} steps for A2C and PPO; solved is a test "
                  "mean of at least 475",
                  out.quick() ? 3 : s.eval_episodes, s.eval_every_episodes, s.eval_every_steps));
  out.formula(
      "REINFORCE: grad J = E[ sum_t G_t grad ln pi(a_t|s_t) ],  with a baseline: G_t - v(s_t)");
  out.formula("A2C:  L = -mean(A_t ln pi(a_t|s_t)) + c_v mean((V(s_t) - R_t)^2) - c_e mean(H)");
  out.formula(
      "PPO:  L^CLIP = mean( min(r_t A_t, clip(r_t, 1 - eps, 1 + eps) A_t) ),  r_t = "
      "pi / pi_old");

  const int seeds = out.quick() ? 1 : s.seeds;
  std::vector<std::vector<PolicyRun>> per_seed;
  CartPoleRuns first;
  for (int k = 0; k < seeds; ++k) {
    CartPoleRuns runs = train_cartpole(out, s, k + 1);
    per_seed.push_back(runs.runs);
    if (k == 0) first = std::move(runs);
  }
  const std::vector<PolicyRun>& runs = first.runs;

  std::vector<rl::text::Series> curves;
  std::vector<rl::text::Series> unsmoothed;  // for the CSV
  for (const PolicyRun& r : runs) {
    curves.push_back(rl::cli::training_curve(r.name, r.result, 20));
    unsmoothed.push_back(rl::cli::training_curve(r.name, r.result, 1));
  }
  out.chart(curves,
            {.title = "Learning curves: return of the training episodes (moving average "
                      "of 20) against environment steps",
             .x_label = "steps (log scale)",
             .y_label = "return",
             .width = 96,
             .height = 16,
             .log_x = true,
             .y_min = 0.0,
             .y_max = 500.0},
            unsmoothed);
  out.table(rl::cli::comparison_table(seeds > 1
                                          ? "On-policy methods on CartPole-v1 (the first seed)"
                                          : "On-policy methods on CartPole-v1",
                                      runs, kSolved));

  rl::text::Table noise;
  noise.title = "REINFORCE with and without a baseline";
  noise.row_label_header = "method";
  noise.columns = {"episodes to 475", "std of the last 200 returns", "mean of the last 200"};
  noise.precision = {0, 1, 1};
  for (std::size_t i = 0; i < 2 && i < runs.size(); ++i) {
    const rl::lessons::BaselineRow row = rl::lessons::baseline_row(runs[i], kSolved, 200);
    noise.add_row(row.name, {row.episodes_to_solve > 0
                                 ? rl::text::Cell(static_cast<double>(row.episodes_to_solve))
                                 : rl::text::Cell(std::string("never")),
                             row.spread, row.mean});
  }
  out.table(noise);
  if (out.writes_csv()) {  // every learner of every seed, one row each
    std::vector<rl::text::Table> each;
    std::vector<std::string> keys;
    for (std::size_t k = 0; k < per_seed.size(); ++k) {
      each.push_back(rl::cli::comparison_table("", per_seed[k], kSolved));
      keys.push_back(std::to_string(k + 1));
    }
    out.csv("On-policy methods on CartPole-v1, each seed",
            rl::text::to_csv(rl::text::stack_tables("", "seed", keys, each)));
  }
  const PolicyRun* fastest = nullptr;
  for (const PolicyRun& r : runs) {
    const long long at = r.result.first_step_reaching(kSolved);
    if (at > 0 && (!fastest || at < fastest->result.first_step_reaching(kSolved))) fastest = &r;
  }
  if (fastest) {
    out.line(fmt::format("  fewest steps to 475 in this run: {} ({} steps)", fastest->name,
                         fastest->result.first_step_reaching(kSolved)));
    out.line();
  }
  out.notice(
      "REINFORCE weights every action of an episode by its normalised reward-to-go; subtracting "
      "the baseline v(s), what the state was expected to give, leaves the expected gradient as "
      "it is but lowers its variance. On CartPole one run shows little of it: with --seeds 5 "
      "compare the spread of the last 200 returns and how many seeds solve the task or fall "
      "back. A2C bootstraps from V after 5 steps in 8 environments and updates every 40 steps; "
      "PPO reuses each 1024-step rollout for 4 epochs of minibatches while the clip keeps the "
      "new policy near the old one. Which learner gets there first changes from seed to seed.");

  if (seeds > 1) {
    // REINFORCE (the first two columns) counts episodes, A2C and PPO steps.
    out.table(rl::cli::per_seed_table(
        fmt::format("Steps to 475 (REINFORCE: episodes) for {} seeds", seeds), per_seed,
        [](std::size_t learner, const PolicyRun& r) -> long long {
          return learner < 2 ? rl::lessons::episodes_to_solve(r, kSolved)
                             : r.result.first_step_reaching(kSolved);
        },
        "solved"));
    rl::text::Table t;
    t.title = fmt::format("REINFORCE with and without a baseline over {} seeds", seeds);
    t.row_label_header = "method";
    t.columns = {"seeds solving", "mean std of the last 200", "seeds falling back"};
    t.precision = {0, 1, 0};
    for (std::size_t i = 0; i < 2; ++i) {
      const rl::lessons::SeedSummary summary =
          rl::lessons::summary_over_seeds(per_seed, i, kSolved, 200);
      t.add_row(summary.name, {fmt::format("{} of {}", summary.solved, seeds), summary.mean_spread,
                               static_cast<double>(summary.fell_back)});
    }
    out.table(t);
    out.line(
        "  falling back: a test mean of 475 or more at some checkpoint, below 475 at the last");
    out.line();
  }

  if (first.ppo) {
    rl::deep::StochasticPolicy& policy = first.ppo->policy();
    print_policy_slice(out, first.ppo->name(), [&](const std::vector<double>& obs) {
      const Eigen::VectorXd logits =
          policy.network().predict(Eigen::Map<const Eigen::VectorXd>(obs.data(), 4));
      return 1.0 / (1.0 + std::exp(logits(0) - logits(1)));
    });
  }
  out.pause("CartPole");
}

// ---------------------------------------------------------------------------------------------
// 3. PPO's clipped objective

}  // namespace

void rl::lessons::print_clip_figure(rl::cli::Output& out, const ClipFigure& f, double eps) {
  using rl::cli::number;
  out.heading("PPO's clipped surrogate objective - Schulman et al. 2017, Figure 1",
              fmt::format("one sample's term of L^CLIP against the probability ratio r, for a "
                          "positive and a negative advantage, epsilon = {}",
                          number(eps)));
  out.formula("L^CLIP(r) = min( r A, clip(r, 1 - eps, 1 + eps) A )      (PPO paper, eq. 7)");
  out.chart({{.name = "A = +1", .y = f.plus, .x = f.ratio},
             {.name = "A = -1", .y = f.minus, .x = f.ratio}},
            {.title = "L^CLIP against r = pi(a|s) / pi_old(a|s)",
             .x_label = "r",
             .y_label = "L^CLIP",
             .width = 80,
             .height = 14,
             .y_min = -2.0,
             .y_max = 1.5});
  rl::text::Table t;
  t.title = "Some values, and the gradient that reaches the policy";
  t.columns = {"r", "A", "L^CLIP", "dL/dr"};
  t.precision = {2, 0, 2, 2};
  for (const rl::lessons::ClipRow& row : f.rows) {
    t.add_row({row.ratio, row.advantage, row.objective, row.gradient});
  }
  out.table(t);
  out.notice(fmt::format(
      "for A > 0 the objective stops growing once r passes 1 + eps = {0}, and for A < 0 once r "
      "falls below 1 - eps = {1}: beyond those points the gradient is 0, so one batch cannot "
      "push the policy further from the old one on the side that would improve the objective. "
      "On the other side (r < {1} with A > 0, r > {0} with A < 0) the min keeps the unclipped "
      "term, so a step that made things worse is still corrected.",
      number(1 + eps), number(1 - eps)));
}

namespace {

void print_clip(rl::cli::Output& out, const Settings& s) {
  rl::lessons::print_clip_figure(out, rl::lessons::clip_figure(s.clip_epsilon), s.clip_epsilon);
}

// ---------------------------------------------------------------------------------------------

int run_lesson_pg(int argc, char** argv) {
  rl::cli::LessonApp app("lesson-pg",
                         "Policy gradients: REINFORCE with and without a baseline on the short "
                         "corridor and CartPole-v1, A2C, PPO's clipped objective");
  Settings s;
  app.add_choice("--section", s.section, "Only this section",
                 {"all", "corridor", "cartpole", "clip"});
  app.add_count("--episodes", s.episodes, "REINFORCE training episodes on CartPole", 1, 100000);
  app.add_count("--a2c-steps", s.a2c_steps,
                "A2C training steps on CartPole (rounded up to whole --eval-every intervals)", 1,
                100'000'000);
  app.add_count("--ppo-steps", s.ppo_steps,
                "PPO training steps on CartPole (rounded up to whole --eval-every intervals)", 1,
                100'000'000);
  app.add_count("--eval-every-episodes", s.eval_every_episodes,
                "REINFORCE: test the greedy policy every N episodes", 1, 100000);
  app.add_count("--eval-every", s.eval_every_steps, "A2C, PPO: test every N steps", 1, 10'000'000);
  app.add_count("--eval-episodes", s.eval_episodes, "Test episodes per checkpoint", 1, 10000);
  app.add_count("--seeds", s.seeds, "Train every CartPole learner with this many seeds", 1, 100);
  app.add_flag("--keep-training", s.keep_training,
               "A2C, PPO: train all steps even after a test mean reaches 475");
  app.add_probability("--gamma", s.gamma, "Discount of the CartPole learners");
  app.add_real("--clip-epsilon", s.clip_epsilon, "PPO's clip range epsilon", 0.01, 0.99);
  app.add_count("--runs", s.corridor_runs, "Short corridor: runs per curve", 1, 100000);
  app.add_count("--corridor-episodes", s.corridor_episodes, "Short corridor: episodes per run", 1,
                100000);
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;
  rl::cli::Output& out = app.out();
  if (s.section == "all" || s.section == "corridor") print_corridor(out, s);
  if (s.section == "all" || s.section == "cartpole") print_cartpole(out, s);
  if (s.section == "all" || s.section == "clip") print_clip(out, s);
  return 0;
}

// The tour's picture: Example 13.1's exact v(start) against p = π(right); its peak is the
// stochastic optimum p* = 2 − √2 that no ε-greedy policy reaches.
void preview_pg(rl::cli::Output& out) {
  std::vector<double> x, y;
  for (int i = 1; i <= 99; ++i) {
    x.push_back(i / 100.0);
    y.push_back(rl::deep::short_corridor_start_value(i / 100.0));
  }
  const double p_star = rl::deep::short_corridor_optimal_probability();
  out.line(rl::text::render_line_chart(
      {{.name = "v(start)", .y = y, .x = x}},
      {.title = fmt::format("Short corridor (Example 13.1): the best policy is stochastic, "
                            "p* = {:.3f}, v = {:.2f}",
                            p_star, rl::deep::short_corridor_start_value(p_star)),
       .x_label = "p = pi(right)",
       .y_label = "",
       .width = 80,
       .height = 5,
       .y_min = -60.0,
       .y_max = 0.0},
      out.style()));
}

const rl::cli::Registrar registrar{
    {.name = "lesson-pg",
     .summary = "policy gradients: REINFORCE (with a baseline), A2C, PPO; short corridor, CartPole",
     .figure = "S&B Ex. 13.1, Fig 13.1, 13.2; PPO paper Fig 1",
     .run = run_lesson_pg,
     .order = 57,
     .preview = preview_pg}};

}  // namespace
