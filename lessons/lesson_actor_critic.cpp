// lesson-actor-critic: off-policy actor-critic methods for continuous actions on Pendulum-v1
// (Lillicrap et al. 2016, DDPG; Fujimoto et al. 2018, TD3; Haarnoja et al. 2018, SAC), and the
// comparison of on- and off-policy methods in the thesis "Deep Reinforcement Learning in
// Physics-Based Simulations" (§3.6).
//
// Sections: training DDPG, TD3 and SAC with test checkpoints (mean action, no noise); their test
// curves in one chart; the learned value V(s) = Q(s, μ(s)) over (θ, θ̇) as a heat grid and the
// policy's torque as a grid; PPO (on-policy) on the same task and budget; the comparison table
// in the thesis's format (steps to −200, best test score ± std, steps/s); with --seeds N the
// per-seed steps to −200. Each section computes its struct (lessons/lesson_actor_critic.hpp) and
// a print_ function prints it.
#include "lessons/lesson_actor_critic.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "deep/ddpg.hpp"
#include "deep/pendulum.hpp"
#include "deep/policy_trainer.hpp"
#include "deep/ppo.hpp"
#include "deep/sac.hpp"
#include "deep/td3.hpp"
#include "lessons/cli/blocks.hpp"
#include "lessons/cli/lesson_app.hpp"
#include "lessons/cli/policy_training.hpp"
#include "lessons/cli/registry.hpp"
#include "lessons/text/chart.hpp"
#include "lessons/text/surface.hpp"
#include "lessons/text/table.hpp"

namespace rl::lessons {
namespace {

enum Stream : std::uint64_t { kDdpg = 10, kTd3 = 11, kSac = 12, kPpo = 13, kTest = 1000 };

// The grid of the value and torque pictures: θ̇ (rows) and θ (columns, upright at 0).
const text::SurfaceAxis kOmegaAxis{
    .name = "theta' (rad/s)", .low = -8.0, .high = 8.0, .cells = 9, .precision = 1};
const text::SurfaceAxis kThetaAxis{.name = "theta (rad, 0 = upright)",
                                   .low = -std::numbers::pi,
                                   .high = std::numbers::pi,
                                   .cells = 13,
                                   .precision = 2};

cli::PolicyRun train_quietly(deep::PolicyLearner& learner, deep::ControlEnvironment& test_env,
                             Rng& rng, const deep::TrainerOptions& options, bool on_policy) {
  cli::PolicyRun run{
      .name = learner.name(), .task = "Pendulum-v1", .on_policy = on_policy, .result = {}};
  const auto start = std::chrono::steady_clock::now();
  run.result = deep::train_policy(learner, test_env, rng, options);
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

cli::PolicyRun train(const PendulumTrainer& trainer, deep::PolicyLearner& learner,
                     deep::ControlEnvironment& test_env, Rng& rng,
                     const deep::TrainerOptions& options, bool on_policy,
                     const std::string& file_stem) {
  return trainer ? trainer(learner, test_env, rng, options, on_policy, file_stem)
                 : train_quietly(learner, test_env, rng, options, on_policy);
}

// Trains one off-policy learner with the lesson's shared options (everything else keeps the
// learner's defaults).
template <class Learner, class Options>
OffPolicyLearner train_learner(const OffPolicySettings& s, Options options, std::uint64_t seed,
                               int seed_number, Stream stream,
                               const deep::TrainerOptions& trainer_options,
                               deep::ControlEnvironment& test_env, const PendulumTrainer& trainer) {
  options.gamma = s.gamma;
  options.tau = s.tau;
  options.batch_size = s.batch;
  options.start_steps = options.update_after = s.warmup;
  Rng rng = make_rng(seed, stream);
  auto learner = std::make_shared<Learner>(options, rng);
  std::string stem = learner->name();
  std::transform(stem.begin(), stem.end(), stem.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  OffPolicyLearner l{
      .run = train(trainer, *learner, test_env, rng, trainer_options, false,
                   fmt::format("{}-seed{}", stem, seed_number)),
      .learner = learner,
      .mean_action = [learner](std::span<const double> obs,
                               std::span<double> action) { learner->mean_action(obs, action); },
      .q_value = [learner](
                     std::span<const double> obs,
                     std::span<const double> action) { return learner->q_value(obs, action); }};
  return l;
}

}  // namespace

std::vector<std::vector<OffPolicyLearner>> off_policy_runs(const OffPolicySettings& s,
                                                           const PendulumTrainer& trainer) {
  for (const std::string& name : s.learners)
    if (name != "ddpg" && name != "td3" && name != "sac")
      throw InvalidOption(
          fmt::format("unknown off-policy learner '{}' (known: ddpg, td3, sac)", name));
  std::vector<std::vector<OffPolicyLearner>> per_seed;
  for (int seed_number = 1; seed_number <= s.seeds; ++seed_number) {
    const std::uint64_t seed = derive_seed(s.seed, static_cast<std::uint64_t>(seed_number - 1));
    const deep::TrainerOptions options{.epochs = (s.steps + s.eval_every - 1) / s.eval_every,
                                       .steps_per_epoch = s.eval_every,
                                       .test_episodes = s.eval_episodes,
                                       .test_seed = derive_seed(seed, kTest),
                                       .stop_at_score = std::numeric_limits<double>::infinity(),
                                       .csv_path = {}};
    deep::Pendulum test_env;
    std::vector<OffPolicyLearner> learners;
    for (const std::string& name : s.learners) {
      if (name == "ddpg")
        learners.push_back(train_learner<deep::Ddpg>(s, deep::DdpgOptions{}, seed, seed_number,
                                                     kDdpg, options, test_env, trainer));
      if (name == "td3")
        learners.push_back(train_learner<deep::Td3>(s, deep::Td3Options{}, seed, seed_number, kTd3,
                                                    options, test_env, trainer));
      if (name == "sac")
        learners.push_back(train_learner<deep::Sac>(s, deep::SacOptions{}, seed, seed_number, kSac,
                                                    options, test_env, trainer));
    }
    per_seed.push_back(std::move(learners));
  }
  return per_seed;
}

cli::PolicyRun ppo_pendulum(const PpoPendulumSettings& s, const PendulumTrainer& trainer) {
  const std::uint64_t seed = derive_seed(s.seed, 0);  // as seed number 1
  // The RL Zoo's Pendulum settings (deep/ppo.hpp): with the CartPole defaults the critic's
  // large gradients swamp the joint clipping and the policy hardly moves.
  deep::PpoOptions o;
  o.environment = "Pendulum-v1";
  o.continuous_actions = true;
  o.num_envs = 4;
  o.num_steps = s.rollout;
  o.num_minibatches = o.num_envs * o.num_steps / 64;
  o.epochs = 10;
  o.gamma = 0.9;
  o.learning_rate = 1e-3;
  o.entropy_coefficient = 0.0;
  o.max_grad_norm = 0.0;
  o.total_steps = s.steps;
  Rng rng = make_rng(seed, kPpo);
  deep::Ppo ppo(o, rng);
  deep::Pendulum test_env;
  return train(trainer, ppo, test_env, rng,
               {.epochs = (s.steps + s.eval_every - 1) / s.eval_every,
                .steps_per_epoch = s.eval_every,
                .test_episodes = s.eval_episodes,
                .test_seed = derive_seed(seed, kTest),
                .stop_at_score = std::numeric_limits<double>::infinity(),
                .csv_path = {}},
               true, "ppo-pendulum-seed1");
}

PendulumComparison pendulum_comparison(const std::vector<OffPolicyLearner>& off_policy,
                                       const std::optional<cli::PolicyRun>& ppo) {
  PendulumComparison c;
  for (const OffPolicyLearner& l : off_policy) c.runs.push_back(l.run);
  if (ppo) c.runs.push_back(*ppo);
  for (const cli::PolicyRun& r : c.runs)
    c.steps_to_200.push_back(r.result.first_step_reaching(kPendulumThreshold));
  return c;
}

PendulumGrid pendulum_grid(const OffPolicyLearner& learner) {
  PendulumGrid g{.omegas = text::axis_centres(kOmegaAxis),
                 .thetas = text::axis_centres(kThetaAxis),
                 .values = {},
                 .torques = {}};
  std::reverse(g.omegas.begin(), g.omegas.end());  // the top row holds the largest θ̇
  for (const double omega : g.omegas) {
    for (const double theta : g.thetas) {
      const double obs[3] = {std::cos(theta), std::sin(theta), omega};
      double torque[1] = {0.0};
      learner.mean_action(obs, torque);
      g.torques.push_back(torque[0]);
      g.values.push_back(learner.q_value(obs, torque));
    }
  }
  return g;
}

}  // namespace rl::lessons

namespace {

using rl::Rng;
using rl::cli::PolicyRun;
using rl::deep::Pendulum;
using rl::lessons::kPendulumThreshold;

struct Settings {
  int steps = 12000;
  int eval_every = 1000;
  int eval_episodes = 100;
  std::string show = "sac";
  bool on_policy = true;
  int ppo_steps = 0;  // 0: the same as steps
  int seeds = 1;
  double gamma = 0.99;
  double tau = 0.005;
  int batch = 64;
};

using rl::cli::number;

// Training with a progress bar on a terminal, --trace lines and with --csv the training logs.
rl::lessons::PendulumTrainer trainer_for(rl::cli::Output& out) {
  return [&out](rl::deep::PolicyLearner& learner, rl::deep::ControlEnvironment& test_env, Rng& rng,
                const rl::deep::TrainerOptions& options, bool on_policy,
                const std::string& file_stem) {
    return rl::cli::run_policy_training(out, learner, test_env, rng, options, "Pendulum-v1",
                                        on_policy, file_stem);
  };
}

// V(s) = Q(s, μ(s)) and μ(s) over θ (columns, upright at 0) and θ̇ (rows) for one learner.
void print_surfaces(rl::cli::Output& out, const rl::lessons::PendulumGrid& grid,
                    const std::string& name) {
  const rl::text::SurfaceAxis& rows = rl::lessons::kOmegaAxis;
  const rl::text::SurfaceAxis& cols = rl::lessons::kThetaAxis;
  const std::string value_title = fmt::format("V(s) = Q(s, mu(s)) of {}", name);
  out.print(rl::text::render_surface(rows, cols, grid.values,
                                     {.title = value_title, .precision = 0, .heat = true},
                                     out.style()) +
            "\n\n");
  out.csv(value_title, rl::text::surface_csv(rows, cols, grid.values, "value"));
  const std::string torque_title = fmt::format("The torque mu(s) of {} (N m, in [-2, 2])", name);
  out.print(rl::text::render_surface(rows, cols, grid.torques,
                                     {.title = torque_title, .precision = 1, .heat = true},
                                     out.style()) +
            "\n\n");
  out.csv(torque_title, rl::text::surface_csv(rows, cols, grid.torques, "torque"));
  out.notice(
      "the value is highest at the top (theta = 0, theta' = 0) and along a diagonal band: the "
      "states from which the swing itself carries the pendulum up, moving towards theta = 0. "
      "Hanging still at theta = +-pi is among the worst: it takes the longest pumping. The torque "
      "is mostly at its bounds (+-2, bang-bang): the motor is too weak to lift the pendulum "
      "directly, so the policy pushes with the swing to pump energy and brakes near the top. "
      "Pendulum-v1 is symmetric (mu(-theta, -theta') = -mu(theta, theta') would be as good), but "
      "a learned policy is only roughly so.");
}

void print_comparison(rl::cli::Output& out, const rl::lessons::PendulumComparison& c,
                      bool with_ppo) {
  const std::vector<PolicyRun>& runs = c.runs;
  std::vector<rl::text::Series> curves;
  for (const PolicyRun& r : runs) curves.push_back(rl::cli::test_curve(r.name, r.result));
  out.chart(curves, {.title = "Test mean return (mean action) against training steps",
                     .x_label = "steps",
                     .y_label = "return",
                     .width = 96,
                     .height = 16,
                     .y_min = -1600.0,
                     .y_max = 0.0});
  out.table(rl::cli::comparison_table(
      "On- and off-policy methods on Pendulum-v1 (the thesis's Tables 3-3 to 3-8 in one)", runs,
      kPendulumThreshold));
  if (with_ppo) {
    const PolicyRun& ppo = runs.back();
    double fastest_off = 0.0;
    for (std::size_t i = 0; i + 1 < runs.size(); ++i)
      fastest_off = std::max(fastest_off, runs[i].result.steps_per_second);
    out.line(fmt::format(
        "  PPO: {} steps at {:.0f} steps/s ({:.0f}x the fastest off-policy "
        "learner), best test mean {:.0f}",
        ppo.result.epochs.empty() ? 0 : ppo.result.epochs.back().steps, ppo.result.steps_per_second,
        ppo.result.steps_per_second / std::max(fastest_off, 1e-9), ppo.result.best_mean));
    out.line();
  }
  out.notice(
      "the off-policy learners update on a replay batch after every environment step, so each "
      "transition is reused in many updates, and they pass -200 within a few thousand steps. PPO "
      "uses each rollout for 10 epochs and then throws it away: with the same budget it is still "
      "far from -200 (with the RL Zoo's settings it needs about 60,000 steps), although each of "
      "its steps costs far less. This is the thesis's finding: off-policy methods are more "
      "sample-efficient, on-policy ones cheaper per step. TD3 and SAC bootstrap from the minimum "
      "of two critics, against the overestimation a single critic (DDPG's) is prone to; on this "
      "small task all three get there (--seeds 5 shows the spread).");
}

void print_seeds(rl::cli::Output& out,
                 const std::vector<std::vector<rl::lessons::OffPolicyLearner>>& learners) {
  std::vector<std::vector<PolicyRun>> per_seed;
  for (const std::vector<rl::lessons::OffPolicyLearner>& seed : learners) {
    per_seed.emplace_back();
    for (const rl::lessons::OffPolicyLearner& l : seed) per_seed.back().push_back(l.run);
  }
  if (out.writes_csv()) {  // every off-policy learner of every seed, one row each
    std::vector<rl::text::Table> each;
    std::vector<std::string> keys;
    for (std::size_t k = 0; k < per_seed.size(); ++k) {
      each.push_back(rl::cli::comparison_table("", per_seed[k], kPendulumThreshold));
      keys.push_back(std::to_string(k + 1));
    }
    out.csv("Off-policy methods on Pendulum-v1, each seed",
            rl::text::to_csv(rl::text::stack_tables("", "seed", keys, each)));
  }
  if (per_seed.size() > 1)
    out.table(rl::cli::per_seed_table(
        fmt::format("Steps to {} for {} seeds", kPendulumThreshold, per_seed.size()), per_seed,
        [](std::size_t, const PolicyRun& r) {
          return r.result.first_step_reaching(kPendulumThreshold);
        },
        "reached"));
}

int run_lesson_actor_critic(int argc, char** argv) {
  rl::cli::LessonApp app("lesson-actor-critic",
                         "Off-policy actor-critic on Pendulum-v1: DDPG, TD3 and SAC, against "
                         "on-policy PPO");
  Settings s;
  app.add_count("--steps", s.steps,
                "Training steps of DDPG, TD3 and SAC (rounded up to whole --eval-every intervals)",
                1, 10'000'000);
  app.add_count("--eval-every", s.eval_every, "Test the mean action every N steps", 1, 10'000'000);
  app.add_count("--eval-episodes", s.eval_episodes, "Test episodes per checkpoint", 1, 10000);
  app.add_choice("--show", s.show, "Learner whose value and torque are drawn",
                 {"ddpg", "td3", "sac"});
  app.add_count("--ppo-steps", s.ppo_steps,
                "Training steps of the on-policy PPO comparison (0: as many as --steps)", 0,
                10'000'000);
  bool no_ppo = false;
  app.add_flag("--no-ppo", no_ppo, "Skip the on-policy PPO run");
  app.add_count("--seeds", s.seeds, "Train DDPG, TD3 and SAC with this many seeds", 1, 100);
  app.add_probability("--gamma", s.gamma,
                      "Discount of DDPG, TD3 and SAC (PPO keeps the RL Zoo's 0.9)");
  app.add_probability("--tau", s.tau, "Polyak step of the target networks");
  app.add_count("--batch", s.batch, "Mini-batch size", 1, 4096);
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;
  s.on_policy = !no_ppo;
  rl::cli::Output& out = app.out();

  const bool quick = out.quick();
  const rl::lessons::OffPolicySettings off{
      .steps = quick ? 400 : s.steps,
      .eval_every = quick ? 200 : s.eval_every,
      .eval_episodes = quick ? 2 : s.eval_episodes,
      .gamma = s.gamma,
      .tau = s.tau,
      .batch = s.batch,
      .warmup = std::max<long long>(quick ? 200 : 1000, s.batch),  // a few updates with --quick
      .seed = out.seed(),
      .seeds = quick ? 1 : s.seeds};
  out.heading(
      "DDPG, TD3 and SAC on Pendulum-v1 (continuous torque)",
      fmt::format("swing a pendulum up and hold it: observation (cos theta, sin theta, theta'), "
                  "torque u in [-2, 2],\nreward -(theta^2 + 0.1 theta'^2 + 0.001 u^2), 200 steps "
                  "an episode; the bar is a test mean of -200.\nEach learner: {} steps, tested "
                  "every {} steps on {} episodes with its mean action; gamma {}, tau {}, batch {}",
                  off.steps, off.eval_every, off.eval_episodes, number(s.gamma), number(s.tau),
                  s.batch));
  out.formula("DDPG: y = r + gamma (1 - d) Q'(s', mu'(s'));   actor: ascend Q(s, mu(s))");
  out.formula(
      "TD3:  y = r + gamma (1 - d) min_i Q_i'(s', mu'(s') + clip(eps, -c, c));   actor "
      "every 2nd update");
  out.formula(
      "SAC:  y = r + gamma (1 - d) (min_i Q_i'(s', a') - alpha log pi(a'|s')),  a' ~ "
      "pi(.|s')");

  const std::vector<std::vector<rl::lessons::OffPolicyLearner>> learners =
      rl::lessons::off_policy_runs(off, trainer_for(out));
  std::optional<PolicyRun> ppo;
  if (s.on_policy)
    ppo = rl::lessons::ppo_pendulum(
        {.steps = quick ? 1024 : (s.ppo_steps > 0 ? s.ppo_steps : s.steps),
         .eval_every = quick ? 512 : s.eval_every,
         .eval_episodes = quick ? 2 : s.eval_episodes,
         .rollout = quick ? 256 : 1024,
         .seed = out.seed()},
        trainer_for(out));
  print_comparison(out, rl::lessons::pendulum_comparison(learners.front(), ppo), s.on_policy);
  print_seeds(out, learners);
  out.pause("training");

  out.heading("What the critic and the actor learned",
              "over the angle theta (columns; 0 is upright, +-pi hanging down) and the angular "
              "velocity theta' (rows)");
  const std::size_t shown = static_cast<std::size_t>(
      std::find(off.learners.begin(), off.learners.end(), s.show) - off.learners.begin());
  const rl::lessons::OffPolicyLearner& learner = learners.front()[shown];
  print_surfaces(out, rl::lessons::pendulum_grid(learner), learner.run.name);
  return 0;
}

// The tour's picture: the pendulum's angle during an episode of random torques, and the return
// of such episodes, which the lesson's learners raise above -200 by swinging it up and holding it.
void preview_actor_critic(rl::cli::Output& out) {
  Pendulum env;
  Rng rng = rl::make_rng(out.seed(), rl::lessons::kTest);
  const int episodes = 20;
  double total = 0.0;
  std::vector<double> height;  // cos θ of the first episode: 1 upright, −1 hanging down
  for (int e = 0; e < episodes; ++e) {
    std::span<const double> obs = env.reset(rng);
    for (;;) {
      if (e == 0) height.push_back(obs[0]);
      const double torque =
          env.action_low(0) + (env.action_high(0) - env.action_low(0)) * rl::uniform01(rng);
      const rl::deep::ControlStep st = env.step_torque(torque);
      total += st.reward;
      obs = st.observation;
      if (st.terminated || st.truncated) break;
    }
  }
  std::vector<double> shown;  // every 5th step, so that the line fits
  for (std::size_t t = 0; t < height.size(); t += 5) shown.push_back(height[t]);
  out.line(fmt::format("  height of the tip under random torques, {} steps: {}", height.size(),
                       rl::text::sparkline(shown, out.style())));
  out.line(fmt::format(
      "  Random torques earn a mean return of {:.0f} per episode ({} episodes); DDPG, TD3 and SAC",
      total / episodes, episodes));
  out.line(fmt::format("  learn to swing the pendulum up and hold it there, above {:.0f}.",
                       kPendulumThreshold));
}

const rl::cli::Registrar registrar{
    {.name = "lesson-actor-critic",
     .summary = "off-policy actor-critic on Pendulum: DDPG, TD3, SAC; on- vs off-policy",
     .figure = "Lillicrap 2016; Fujimoto 2018; Haarnoja 2018; thesis 3.6",
     .run = run_lesson_actor_critic,
     .order = 58,
     .preview = preview_actor_critic}};

}  // namespace
