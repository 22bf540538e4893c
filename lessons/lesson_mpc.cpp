// lesson-mpc: model-predictive control on Pendulum-v1, with the true dynamics and with learned
// ones. Random shooting and the cross-entropy method (Rubinstein 1999; as a planner in PETS, Chua
// et al. 2018) plan through Pendulum's own equations at several horizons; CEM's distribution
// over the first torque shrinks over its iterations; and model-based RL (Nagabandi, Kahn, Fearing
// & Levine 2018) learns an ensemble of dynamics models from a few thousand steps and plans
// through it, beside SAC (Haarnoja et al. 2018) on the same budget, with the model's k-step
// prediction error. Each section computes its struct (lessons/lesson_mpc.hpp) and a print_
// function prints it; the times per control step are measured here, by the printing code.
#include "lessons/lesson_mpc.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "deep/flush_denormals.hpp"
#include "deep/pendulum_model.hpp"
#include "deep/random_shooting.hpp"
#include "deep/sac.hpp"
#include "lessons/cli/blocks.hpp"
#include "lessons/cli/lesson_app.hpp"
#include "lessons/cli/registry.hpp"
#include "lessons/text/chart.hpp"
#include "lessons/text/table.hpp"

namespace rl::lessons {
namespace {

enum Stream : std::uint64_t { kPlanner = 10, kStarts = 100, kModelBased = 20, kSac = 12 };

}  // namespace

TrueModelEpisodes true_model_episodes(const TrueModelSettings& s) {
  if (s.planner != "cem" && s.planner != "random")
    throw InvalidOption(fmt::format("unknown planner '{}' (known: cem, random)", s.planner));
  deep::Pendulum env({.time_limit = s.episode_steps});
  deep::PendulumModel model;
  deep::CemPlanner cem(
      {.horizon = s.horizon, .population = s.population, .iterations = s.iterations},
      model.action_box());
  deep::RandomShootingPlanner random(
      {.horizon = s.horizon, .population = s.population * s.iterations}, model.action_box());
  deep::MpcPlanner& planner = s.planner == "cem" ? static_cast<deep::MpcPlanner&>(cem)
                                                 : static_cast<deep::MpcPlanner&>(random);
  Rng rng = make_rng(s.seed, kPlanner);
  TrueModelEpisodes out;
  Eigen::VectorXd state(2);
  for (int e = 0; e < s.episodes; ++e) {
    Rng start = make_rng(s.seed, kStarts + static_cast<std::uint64_t>(e));
    env.reset(start);
    out.starts.push_back(env.state());
    planner.reset();
    double total = 0.0;
    for (;;) {
      state << env.state()[0], env.state()[1];
      const deep::ControlStep step = env.step_torque(planner.act(model, state, rng)[0]);
      total += step.reward;
      ++out.control_steps;
      if (step.truncated) break;
    }
    out.returns.push_back(total);
  }
  double sum = 0.0, square = 0.0;
  for (const double r : out.returns) sum += r;
  out.mean = sum / s.episodes;
  for (const double r : out.returns) square += (r - out.mean) * (r - out.mean);
  out.stddev = std::sqrt(square / s.episodes);
  out.min = *std::min_element(out.returns.begin(), out.returns.end());
  return out;
}

CemShrinking cem_shrinking(const deep::CemOptions& options, const deep::Pendulum::State& state,
                           std::uint64_t seed) {
  deep::PendulumModel model;
  deep::CemPlanner cem(options, model.action_box());
  Rng rng = make_rng(seed, kPlanner);
  const deep::CemPlan& plan = cem.plan(model, Eigen::Vector2d(state[0], state[1]), rng);
  CemShrinking out;
  out.state = state;
  for (const deep::CemIteration& it : plan.iterations) {
    out.elite_return.push_back(it.elite_mean_return);
    out.first_mean.push_back(it.elite_first_mean(0));
    out.first_std.push_back(it.elite_first_std(0));
  }
  out.action = plan.action(0);
  return out;
}

ModelBasedRun model_based_run(const ModelBasedSettings& s) {
  const deep::FlushDenormals flush;
  Rng rng =
      make_rng(derive_seed(s.seed, static_cast<std::uint64_t>(s.seed_number - 1)), kModelBased);
  deep::ModelBasedRl learner(std::make_unique<deep::Pendulum>(),
                             deep::pendulum_observation_reward(), s.options, rng);
  ModelBasedRun out;
  out.iterations = learner.run(s.budget, rng);
  std::vector<double> mpc;
  for (const deep::ModelBasedIteration& it : out.iterations) {
    for (std::size_t e = 0; e < it.episode_returns.size(); ++e) {
      out.returns.push_back(it.episode_returns[e]);
      out.ends.push_back(it.episode_ends[e]);
      if (it.iteration == 0) continue;
      mpc.push_back(it.episode_returns[e]);
      const std::size_t from = mpc.size() > static_cast<std::size_t>(s.average_over)
                                   ? mpc.size() - static_cast<std::size_t>(s.average_over)
                                   : 0;
      double sum = 0.0;
      for (std::size_t i = from; i < mpc.size(); ++i) sum += mpc[i];
      out.score.push_back(sum / static_cast<double>(mpc.size() - from));
      out.score_at.push_back(it.episode_ends[e]);
      if (out.steps_to_threshold < 0 && out.score.back() >= kModelBasedThreshold)
        out.steps_to_threshold = it.episode_ends[e];
    }
  }
  out.final_score = out.score.empty() ? std::numeric_limits<double>::quiet_NaN() : out.score.back();
  return out;
}

SacRun sac_run(const SacSettings& s) {
  const std::uint64_t seed = derive_seed(s.seed, static_cast<std::uint64_t>(s.seed_number - 1));
  deep::SacOptions o;
  o.start_steps = o.update_after = std::max<long long>(s.warmup, o.batch_size);
  Rng rng = make_rng(seed, kSac);
  deep::Sac sac(o, rng);
  deep::Pendulum test_env;
  SacRun out;
  out.run.name = "SAC";
  out.run.task = "Pendulum-v1";
  out.run.on_policy = false;
  const auto start = std::chrono::steady_clock::now();
  out.run.result =
      deep::train_policy(sac, test_env, rng,
                         {.epochs = static_cast<int>((s.budget + s.eval_every - 1) / s.eval_every),
                          .steps_per_epoch = s.eval_every,
                          .test_episodes = s.eval_episodes,
                          .test_seed = derive_seed(seed, 1000),
                          .stop_at_score = std::numeric_limits<double>::infinity(),
                          .csv_path = {}});
  out.run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.final_score = out.run.result.epochs.back().test.mean_return;
  out.steps_to_threshold = out.run.result.first_step_reaching(kModelBasedThreshold);
  return out;
}

}  // namespace rl::lessons

namespace {

using rl::cli::number;
using rl::lessons::kModelBasedThreshold;

struct Settings {
  int horizon = 30;
  int population = 300;
  int iterations = 5;
  double elite_fraction = 0.1;
  int episodes = 5;
  int budget = 5000;
  int members = 3;
  int seeds = 1;
  bool no_sac = false;
};

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The horizons of the comparison: a third, two thirds and all of --horizon (distinct, ≥ 1).
std::vector<int> horizons_of(int longest) {
  std::vector<int> h;
  for (const int x : {std::max(1, longest / 3), std::max(1, 2 * longest / 3), longest})
    if (h.empty() || x != h.back()) h.push_back(x);
  return h;
}

void print_true_model(rl::cli::Output& out, const Settings& s, int episode_steps) {
  rl::text::Table t{.title = fmt::format("Planning with Pendulum-v1's own dynamics: {} episode{} "
                                         "each, the same start states",
                                         s.episodes, s.episodes == 1 ? "" : "s"),
                    .columns = {"H", "candidates", "mean return", "std", "worst", "ms / step"},
                    .row_label_header = "planner",
                    .row_labels = {},
                    .rows = {},
                    .precision = {0, 0, 1, 1, 1, 2}};
  for (const int h : horizons_of(s.horizon)) {
    for (const std::string planner : {"random", "cem"}) {
      const rl::lessons::TrueModelSettings ts{.planner = planner,
                                              .horizon = h,
                                              .population = s.population,
                                              .iterations = s.iterations,
                                              .episodes = s.episodes,
                                              .episode_steps = episode_steps,
                                              .seed = out.seed()};
      const auto start = std::chrono::steady_clock::now();
      const rl::lessons::TrueModelEpisodes r = rl::lessons::true_model_episodes(ts);
      const double ms = 1000.0 * seconds_since(start) / static_cast<double>(r.control_steps);
      const std::string label = planner == "cem"
                                    ? fmt::format("CEM ({} x {})", s.iterations, s.population)
                                    : "random shooting";
      t.add_row(label, {static_cast<double>(h), static_cast<double>(s.population * s.iterations),
                        r.mean, r.stddev, r.min, ms});
    }
  }
  out.table(t);
  out.notice(fmt::format(
      "both planners evaluate the same number of candidate sequences per step (the candidates "
      "column), so the difference is in where they look. Random shooting draws every sequence "
      "afresh and keeps the best; as H grows the space of sequences grows exponentially and a "
      "uniform draw is rarely good. CEM spends its budget in {} rounds, each centred on the "
      "elites of the last, and starts from the previous step's plan shifted by one step, so at the "
      "longer horizons it finds better plans. A short horizon is myopic: when no plan within it "
      "sees the pendulum reach the top, CEM, which settles on one plan and keeps it, "
      "can stay hanging for a whole episode (look at the worst column), where random shooting's "
      "fresh noise sometimes kicks it loose. A return above -200 is what a trained policy "
      "reaches (the best known policies score about -150). The time is that of one plan on one "
      "core, against Pendulum's 50 ms step; with few episodes the means are noisy (try "
      "--episodes 20).",
      s.iterations));
}

// The elites' first torque as an interval on [-2, 2]: mean +- std, the mean marked.
std::string interval_strip(double mean, double stddev, const rl::cli::Output& out) {
  constexpr int kWidth = 41;
  const auto column = [](double u) {
    return std::clamp(static_cast<int>(std::lround((u + 2.0) / 4.0 * (kWidth - 1))), 0, kWidth - 1);
  };
  const int lo = column(mean - stddev), hi = column(mean + stddev), at = column(mean);
  std::string strip;
  for (int c = 0; c < kWidth; ++c) {
    if (c == at) {
      strip += out.glyph("●", "O");
    } else if (c >= lo && c <= hi) {
      strip += out.glyph("━", "=");
    } else {
      strip += c == kWidth / 2 ? out.glyph("┊", ":") : out.glyph("·", ".");
    }
  }
  return strip;
}

void print_shrinking(rl::cli::Output& out, const rl::lessons::CemShrinking& c,
                     const rl::deep::CemOptions& o) {
  rl::text::Table t{
      .title = fmt::format(
          "One CEM plan at theta = {:.2f} rad, theta' = {:.2f} rad/s (H {}, P {}, "
          "{} elites): the first torque",
          c.state[0], c.state[1], o.horizon, o.population,
          std::max(1, static_cast<int>(std::ceil(o.elite_fraction * o.population - 1e-9)))),
      .columns = {"elite return", "mean u0", "std u0", "mean +- std on [-2, 2]"},
      .row_label_header = "iteration",
      .row_labels = {},
      .rows = {},
      .precision = {1, 3, 3, 0}};
  for (std::size_t i = 0; i < c.first_mean.size(); ++i)
    t.add_row(std::to_string(i + 1), {c.elite_return[i], c.first_mean[i], c.first_std[i],
                                      interval_strip(c.first_mean[i], c.first_std[i], out)});
  out.table(t);
  out.line(fmt::format("  applied torque u0 = {:.3f}; the initial std is the box's half-width, 2",
                       c.action));
  out.line();
  out.notice(
      "each iteration refits the Gaussian to the best candidates, so the spread of the first "
      "torque collapses within a few iterations while the elites' predicted return rises. The "
      "torque it settles on is often at a bound (+-2): the motor is too weak to lift the "
      "pendulum directly, and the best plans push with the swing as hard as they can.");
}

void print_model_based(rl::cli::Output& out, const std::vector<rl::lessons::ModelBasedRun>& mb,
                       const std::vector<rl::lessons::SacRun>& sac,
                       const std::vector<double>& mb_seconds, long long budget,
                       const rl::deep::ModelBasedOptions& o) {
  const rl::lessons::ModelBasedRun& first = mb.front();
  std::vector<rl::text::Series> curves;
  std::vector<rl::text::Series> raw;
  curves.push_back({.name = "model-based", .y = first.score, .x = {}});
  for (const long long x : first.score_at) curves.back().x.push_back(static_cast<double>(x));
  raw.push_back({.name = curves.back().name, .y = {}, .x = {}});
  for (std::size_t i = 0; i < first.returns.size(); ++i) {
    raw.back().y.push_back(first.returns[i]);
    raw.back().x.push_back(static_cast<double>(first.ends[i]));
  }
  if (!sac.empty()) curves.push_back(rl::cli::test_curve("SAC", sac.front().run.result));
  out.chart(curves,
            {.title = "Return against environment steps (model-based: mean of its last 5 episodes; "
                      "SAC: test mean)",
             .x_label = "steps",
             .y_label = "return",
             .width = 96,
             .height = 14,
             .y_min = -1600.0,
             .y_max = 0.0},
            raw);

  rl::text::Table t{.title = fmt::format("Pendulum-v1 within {} steps, seed 1 (the bar: {:.0f})",
                                         budget, kModelBasedThreshold),
                    .columns = {"return at the end", "steps to -300", "seconds"},
                    .row_label_header = "learner",
                    .row_labels = {},
                    .rows = {},
                    .precision = {1, 0, 1}};
  const auto reached = [](long long steps) -> rl::text::Cell {
    if (steps < 0) return std::string("never");
    return static_cast<double>(steps);
  };
  t.add_row("model-based (CEM + ensemble)",
            {first.final_score, reached(first.steps_to_threshold), mb_seconds.front()});
  if (!sac.empty())
    t.add_row("SAC", {sac.front().final_score, reached(sac.front().steps_to_threshold),
                      sac.front().run.seconds});
  out.table(t);

  if (mb.size() > 1) {
    rl::text::Table seeds;
    seeds.title = fmt::format("Return at {} steps and steps to {:.0f}, {} seeds", budget,
                              kModelBasedThreshold, mb.size());
    seeds.columns = {"model-based", "steps to -300", "SAC", "steps to -300"};
    seeds.row_label_header = "seed";
    seeds.precision = {1, 0, 1, 0};
    int mb_ok = 0, sac_ok = 0;
    for (std::size_t k = 0; k < mb.size(); ++k) {
      mb_ok += mb[k].final_score >= kModelBasedThreshold ? 1 : 0;
      std::vector<rl::text::Cell> row = {mb[k].final_score, reached(mb[k].steps_to_threshold)};
      if (k < sac.size()) {
        row.emplace_back(sac[k].final_score);
        row.push_back(reached(sac[k].steps_to_threshold));
        sac_ok += sac[k].final_score >= kModelBasedThreshold ? 1 : 0;
      } else {
        row.resize(4);
      }
      seeds.add_row(std::to_string(k + 1), row);
    }
    const auto tally = [&](int ok, std::size_t n) -> rl::text::Cell {
      if (n == 0) return {};
      return fmt::format("{} of {}", ok, n);
    };
    seeds.add_row("end >= -300", {tally(mb_ok, mb.size()), {}, tally(sac_ok, sac.size()), {}});
    out.table(seeds);
  }

  // The k-step error at a few iterations, on episodes the model had not trained on yet.
  std::vector<const rl::deep::ModelBasedIteration*> shown;
  const std::vector<rl::deep::ModelBasedIteration>& its = first.iterations;
  if (its.size() > 1) {
    const std::size_t last = its.size() - 1;
    for (const std::size_t i : {std::size_t{1}, std::max<std::size_t>(1, last / 4),
                                std::max<std::size_t>(1, last / 2), last})
      if (shown.empty() || shown.back() != &its[i]) shown.push_back(&its[i]);
  }
  if (!shown.empty() && !shown.front()->prediction_rmse.empty()) {
    rl::text::Table err{
        .title =
            "k-step open-loop error (RMS over cos, sin, theta') on the next episode, "
            "before training on it",
        .columns = {},
        .row_label_header = "k",
        .row_labels = {},
        .rows = {},
        .precision = {},
        .default_precision = 3};
    for (const auto* it : shown) {
      const long long before = (it - 1)->steps;  // the data the model was trained on
      err.columns.push_back(fmt::format("trained on {}", before));
    }
    const int k_max = static_cast<int>(shown.front()->prediction_rmse.size());
    for (const int k : {1, 2, 3, 5, 8, 10, 15, 20, 30}) {
      if (k > k_max) break;
      std::vector<rl::text::Cell> row;
      for (const auto* it : shown)
        row.emplace_back(it->prediction_rmse[static_cast<std::size_t>(k - 1)]);
      err.add_row(std::to_string(k), row);
    }
    out.table(err);
  }
  out.notice(fmt::format(
      "the model-based learner collects {} steps of random torques, fits {} networks to predict "
      "the change of (cos theta, sin theta, theta'), and from then on every episode is planned "
      "through them by CEM (H {}, P {}, {} iterations; a candidate scores its return averaged "
      "over the networks), after which the networks are refitted on everything. Its first "
      "planned episode is often already far better than random, because physics is easier to "
      "learn than a value function: each transition is a supervised example. SAC needs several "
      "thousand steps to pass -300. The price is computation: every control step of the "
      "model-based learner runs {} forward passes of {} candidates. The error grows with k as "
      "the prediction is fed back into the model; it is what limits the useful horizon.",
      o.random_steps, o.ensemble.members, o.cem.horizon, o.cem.population, o.cem.iterations,
      o.ensemble.members * o.cem.horizon * o.cem.iterations, o.cem.population));
}

int run_lesson_mpc(int argc, char** argv) {
  rl::cli::LessonApp app("lesson-mpc",
                         "Model-predictive control on Pendulum-v1: random shooting, CEM, and "
                         "model-based RL with a learned ensemble, against SAC");
  Settings s;
  app.add_count("--horizon", s.horizon,
                "Longest planning horizon H of the true-model table (also H/3 and 2H/3)", 1, 200);
  app.add_count("--population", s.population, "CEM's candidates per iteration", 2, 100000);
  app.add_count("--iterations", s.iterations, "CEM's iterations per control step", 1, 100);
  app.add_real("--elite-fraction", s.elite_fraction, "CEM's fraction of elites", 0.001, 1.0);
  app.add_count("--episodes", s.episodes, "Episodes per row of the true-model table", 1, 1000);
  app.add_count("--budget", s.budget, "Environment steps of model-based RL and of SAC", 400,
                10'000'000);
  app.add_count("--members", s.members, "Networks in the dynamics ensemble", 1, 20);
  app.add_count("--seeds", s.seeds, "Seeds of model-based RL and SAC", 1, 20);
  app.add_flag("--no-sac", s.no_sac, "Skip the SAC comparison");
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;
  rl::cli::Output& out = app.out();
  const bool quick = out.quick();
  if (quick) {
    s.horizon = std::min(s.horizon, 10);
    s.population = std::min(s.population, 40);
    s.iterations = std::min(s.iterations, 3);
    s.episodes = 1;
    s.seeds = 1;
  }
  const int episode_steps = quick ? 40 : 200;

  out.heading("Model-predictive control on Pendulum-v1",
              fmt::format("swing the pendulum up and hold it: state (theta, theta'), torque u in "
                          "[-2, 2], reward -(theta^2 + 0.1 theta'^2 + 0.001 u^2), {} steps an "
                          "episode. At every step the controller plans H steps ahead through a "
                          "model, applies the first torque and plans again from the next state.",
                          episode_steps));
  out.formula(
      "receding horizon:  max over a_0..a_H-1 of  sum_t<H r(s_t, a_t),  s_t+1 = f(s_t, a_t);"
      "  apply a_0");
  out.formula("random shooting:   N sequences drawn from U[-2, 2]^H, keep the best");
  out.formula(
      "CEM:  a = clip(mu + sigma eps);  mu, sigma <- mean, std of the elites;  warm start: "
      "shift mu");
  print_true_model(out, s, episode_steps);
  out.pause("the true model");

  out.heading("How CEM narrows its search",
              "the elites' distribution of the first torque, iteration by iteration, at one state "
              "on the way up");
  const rl::deep::CemOptions cem{.horizon = s.horizon,
                                 .population = s.population,
                                 .elite_fraction = s.elite_fraction,
                                 .iterations = std::max(s.iterations, quick ? 3 : 8)};
  print_shrinking(out, rl::lessons::cem_shrinking(cem, {2.0, 1.5}, out.seed()), cem);
  out.pause("CEM");

  rl::deep::ModelBasedOptions mbo;
  mbo.ensemble.members = s.members;
  if (quick) {
    mbo.ensemble.hidden = {16};
    mbo.cem.horizon = 5;
    mbo.cem.population = 20;
    mbo.cem.iterations = 2;
    mbo.random_steps = 200;
    mbo.first_gradient_steps = 100;
    mbo.gradient_steps = 50;
    mbo.error_horizon = 5;
  }
  const long long budget = quick ? 400 : s.budget;
  out.heading("Model-based RL: learn the dynamics, plan through them",
              fmt::format("{} networks of {} ReLU units predict delta s from normalised (s, a); "
                          "Adam on all data after every episode",
                          mbo.ensemble.members, mbo.ensemble.hidden.front()));
  out.formula(
      "s' = s + mu_d + sigma_d * f_k((s - mu_s) / sigma_s, (a - mu_a) / sigma_a),   "
      "k = 1..K");
  out.formula(
      "score of a candidate = (1/K) sum_k  sum_t<H r(s_t^k, a_t)   (member k predicts "
      "particle k)");
  std::vector<rl::lessons::ModelBasedRun> mb;
  std::vector<rl::lessons::SacRun> sac;
  std::vector<double> mb_seconds;
  for (int k = 1; k <= s.seeds; ++k) {
    const auto start = std::chrono::steady_clock::now();
    mb.push_back(rl::lessons::model_based_run(
        {.budget = budget, .options = mbo, .seed = out.seed(), .seed_number = k}));
    mb_seconds.push_back(seconds_since(start));
    if (!s.no_sac)
      sac.push_back(rl::lessons::sac_run({.budget = budget,
                                          .eval_every = quick ? 200 : 500,
                                          .eval_episodes = quick ? 2 : 10,
                                          .warmup = quick ? 200 : 1000,
                                          .seed = out.seed(),
                                          .seed_number = k}));
  }
  print_model_based(out, mb, sac, mb_seconds, budget, mbo);
  return 0;
}

// The tour's picture: CEM with the true model swinging the pendulum up from hanging at rest.
void preview_mpc(rl::cli::Output& out) {
  rl::deep::PendulumModel model;
  rl::deep::Pendulum env({.time_limit = 100});
  rl::deep::CemPlanner cem({.horizon = 20, .population = 60, .iterations = 3}, model.action_box());
  rl::Rng rng = rl::make_rng(out.seed(), rl::lessons::kPlanner);
  env.set_state({std::numbers::pi, 0.0});
  std::vector<double> height;
  double total = 0.0;
  for (;;) {
    height.push_back(std::cos(env.state()[0]));
    const rl::deep::ControlStep st =
        env.step_torque(cem.act(model, Eigen::Vector2d(env.state()[0], env.state()[1]), rng)[0]);
    total += st.reward;
    if (st.truncated) break;
  }
  std::vector<double> shown;
  for (std::size_t t = 0; t < height.size(); t += 3) shown.push_back(height[t]);
  out.line(fmt::format("  height of the tip, CEM through Pendulum's own dynamics: {}",
                       rl::text::sparkline(shown, out.style())));
  out.line(
      fmt::format("  {} steps from hanging at rest, return {:.0f}: it swings up and holds "
                  "it without any learning;",
                  height.size(), total));
  out.line("  the lesson then learns the dynamics from data and plans through the learned model.");
}

const rl::cli::Registrar registrar{
    {.name = "lesson-mpc",
     .summary = "model-predictive control: random shooting, CEM, model-based RL vs SAC",
     .figure = "Nagabandi 2018; Chua 2018 (PETS); Rubinstein 1999",
     .run = run_lesson_mpc,
     .order = 59,
     .preview = preview_mpc}};

}  // namespace
