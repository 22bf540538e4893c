// lesson-dqn: deep Q-learning on CartPole-v1 (Mnih et al. 2015; van Hasselt et al. 2016; Wang et
// al. 2016; Schaul et al. 2016).
//
// Sections: training a 4-64-64-2 DQN with a progress bar and greedy checkpoints (100 episodes,
// ε = 0, every 5,000 steps, stopping at the first average ≥ 475 unless --keep-training); the
// learning curve; the final greedy evaluation; the overestimation of Q by DQN against Double DQN;
// with --render a few greedy steps drawn; with --compare DQN / Double DQN / Dueling / PER at equal
// steps; --save / --load of the trained network. Each section computes its struct
// (lessons/lesson_dqn.hpp) and a print_ function prints it.
#include "lessons/lesson_dqn.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <fmt/core.h>
#include <fmt/ranges.h>

#include "core/rng.hpp"
#include "deep/cartpole.hpp"
#include "deep/dqn.hpp"
#include "deep/mlp.hpp"
#include "lessons/cli/blocks.hpp"
#include "lessons/cli/lesson_app.hpp"
#include "lessons/cli/policy_training.hpp"
#include "lessons/cli/registry.hpp"
#include "lessons/text/chart.hpp"
#include "lessons/text/progress.hpp"
#include "lessons/text/table.hpp"

namespace rl::lessons {
namespace {

// Random streams of the lesson.
enum Stream : std::uint64_t { kTrain = 0, kEval = 1000, kFinal = 2000, kRender = 3000 };

constexpr double kSolved = 475.0;  // CartPole-v1 is solved at a greedy average of 475

}  // namespace

deep::DqnOptions lesson_dqn_agent(long long total_steps, bool quick) {
  deep::DqnOptions o;
  o.total_steps = total_steps;
  o.learning_starts = quick ? 100 : 1000;
  return o;
}

std::string dqn_variant_name(const deep::DqnOptions& o) {
  std::string name = o.double_dqn ? "Double DQN" : "DQN";
  if (o.dueling) name += " + dueling";
  if (o.prioritized) name += " + PER";
  if (o.n_step > 1) name += fmt::format(" + {}-step", o.n_step);
  return name;
}

CartPoleDqnRun cartpole_dqn(const CartPoleDqnSettings& settings, const DqnWatch& watch) {
  CartPoleDqnRun run;
  run.name = settings.name.empty() ? dqn_variant_name(settings.agent) : settings.name;
  Rng rng = make_rng(settings.seed, kTrain);
  run.agent = std::make_unique<deep::Dqn>(settings.agent, rng);
  deep::CartPole env;
  deep::CartPole eval_env;
  const auto start = std::chrono::steady_clock::now();
  run.result = deep::train_dqn(*run.agent, env, eval_env, rng,
                               {.steps = settings.steps,
                                .eval_every = settings.eval_every,
                                .eval_episodes = settings.eval_episodes,
                                .eval_seed = derive_seed(settings.seed, kEval),
                                .stop_at_return = settings.stop_at},
                               watch ? watch(run.name, settings.steps) : deep::DqnObservers{});
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (const deep::DqnEvaluation& e : run.result.evaluations)
    run.epsilons.push_back(run.agent->epsilon_at(e.step));
  run.first_solved = run.result.first_step_reaching(kSolved);
  return run;
}

deep::DqnOptions with_saved_network(deep::DqnOptions options, const std::string& path) {
  const deep::Mlp net = deep::Mlp::load(path);
  options.layer_sizes = net.layer_sizes();
  options.dueling = net.output_size() == 3;  // V and two advantages
  if (options.dueling) options.layer_sizes.back() = 2;
  return options;
}

CartPoleEvaluation cartpole_final_evaluation(const deep::Dqn& agent, int episodes,
                                             std::uint64_t seed) {
  deep::CartPole env;
  Rng rng = make_rng(seed, kFinal);
  CartPoleEvaluation e;
  e.evaluation = deep::evaluate_greedy(agent, env, episodes, rng);
  for (const double g : e.evaluation.returns) e.full_episodes += g >= 500.0 ? 1 : 0;
  return e;
}

CartPoleGreedySteps cartpole_greedy_steps(const deep::Dqn& agent, int steps, std::uint64_t seed,
                                          bool ascii) {
  deep::CartPole env;
  Rng rng = make_rng(seed, kRender);
  std::span<const double> obs = env.reset(rng);
  CartPoleGreedySteps g;
  for (int t = 0; t <= steps; ++t) {
    const int a = agent.greedy(obs);
    const Eigen::VectorXd& q = agent.q_values(obs);
    g.frames.push_back({.picture = env.render(ascii),
                        .q_left = q(0),
                        .q_right = q(1),
                        .action = a,
                        .action_name = env.action_name(a)});
    if (t == steps) break;
    const deep::ControlStep s = env.step(a, rng);
    if (s.terminated || s.truncated) {
      g.ended = true;
      g.terminated = s.terminated;
      g.length = env.elapsed_steps();
      break;
    }
    obs = s.observation;
  }
  return g;
}

std::vector<OverestimationLearner> overestimation_figure(const OverestimationSettings& settings,
                                                         const DqnWatch& watch) {
  std::vector<OverestimationLearner> learners;
  for (const bool double_dqn : {false, true}) {
    deep::DqnOptions agent = settings.agent;
    agent.double_dqn = double_dqn;
    agent.dueling = false;
    agent.prioritized = false;
    OverestimationLearner l{.run = cartpole_dqn({.name = double_dqn ? "Double DQN" : "DQN",
                                                 .agent = agent,
                                                 .steps = settings.steps,
                                                 .eval_every = settings.eval_every,
                                                 .eval_episodes = settings.eval_episodes,
                                                 .stop_at = std::numeric_limits<double>::infinity(),
                                                 .seed = settings.seed},
                                                watch)};
    double sum_q = 0.0;
    double sum_g = 0.0;
    for (const deep::DqnEvaluation& e : l.run.result.evaluations) {
      if (3 * e.step < settings.steps) continue;  // Q is still climbing from 0
      sum_q += e.mean_start_q;
      sum_g += e.mean_discounted_return;
      ++l.checkpoints;
    }
    if (l.checkpoints > 0) {
      l.mean_start_q = sum_q / l.checkpoints;
      l.mean_return = sum_g / l.checkpoints;
    }
    learners.push_back(std::move(l));
  }
  return learners;
}

std::vector<DqnVariant> dqn_variants(const deep::DqnOptions& base) {
  struct Choice {
    const char* name;
    bool double_dqn, dueling, per;
  };
  std::vector<DqnVariant> variants;
  for (const Choice c :
       {Choice{"DQN", false, false, false}, Choice{"Double DQN", true, false, false},
        Choice{"Dueling DQN", false, true, false}, Choice{"DQN + PER", false, false, true}}) {
    DqnVariant v{.name = c.name, .agent = base};
    v.agent.double_dqn = c.double_dqn;
    v.agent.dueling = c.dueling;
    v.agent.prioritized = c.per;
    variants.push_back(std::move(v));
  }
  return variants;
}

std::vector<DqnComparisonRow> dqn_comparison(const DqnComparisonSettings& settings,
                                             const DqnWatch& watch) {
  std::vector<DqnComparisonRow> rows;
  for (const DqnVariant& v : settings.variants) {
    DqnComparisonRow row{.run = cartpole_dqn({.name = v.name,
                                              .agent = v.agent,
                                              .steps = settings.steps,
                                              .eval_every = settings.eval_every,
                                              .eval_episodes = settings.eval_episodes,
                                              .stop_at = std::numeric_limits<double>::infinity(),
                                              .seed = settings.seed},
                                             watch)};
    for (const deep::DqnEvaluation& e : row.run.result.evaluations)
      row.best = std::max(row.best, e.mean_return);
    if (!row.run.result.evaluations.empty())
      row.last = row.run.result.evaluations.back().mean_return;
    row.final_return =
        cartpole_final_evaluation(*row.run.agent, settings.final_episodes, settings.seed)
            .evaluation.mean_return;
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace rl::lessons

namespace {

using rl::Rng;
using rl::cli::number;
using rl::deep::CartPole;
using rl::deep::DqnEvaluation;
using rl::deep::DqnOptions;
using rl::lessons::CartPoleDqnRun;

struct Settings {
  int steps = 100000;
  double lr = 5e-4;
  double gamma = 0.99;
  int batch = 64;
  int target_update = 500;
  bool double_dqn = false;
  bool dueling = false;
  bool per = false;
  int n_step = 1;
  int eval_every = 5000;
  int eval_episodes = 100;
  bool keep_training = false;
  bool render = false;
  int render_steps = 60;
  bool compare = false;
  int compare_steps = 100000;
  std::string save;
  std::string load;
};

// The agent's options from the flags (the defaults are DqnOptions' own, tuned for CartPole).
DqnOptions agent_options(const Settings& s, long long total_steps, bool quick) {
  DqnOptions o = rl::lessons::lesson_dqn_agent(total_steps, quick);
  o.learning_rate = s.lr;
  o.gamma = s.gamma;
  o.batch_size = s.batch;
  o.target_update_interval = s.target_update;
  o.double_dqn = s.double_dqn;
  o.dueling = s.dueling;
  o.prioritized = s.per;
  o.n_step = s.n_step;
  o.learning_starts = std::max(o.learning_starts, s.batch);
  o.buffer_size = std::max(o.buffer_size, s.batch);
  return o;
}

// Watches each training run: a progress bar on a terminal (not with --quick) and with --trace one
// line per update.
class Watch {
 public:
  explicit Watch(rl::cli::Output& out) : out_(out) {}
  rl::deep::DqnObservers operator()(const std::string& run, long long steps) {
    bar_.reset();  // the previous run's bar ends its line first
    bar_ = std::make_unique<rl::text::ProgressBar>(run, steps, !out_.quick(), out_.style().unicode);
    return {.on_step =
                [this](const rl::deep::DqnStepInfo& i) {
                  if (i.step % 100 == 0) bar_->advance(100);
                  const rl::deep::DqnUpdate& u = *i.update;
                  if (out_.trace() && u.trained) {
                    out_.line(fmt::format(
                        "  step {:>6}  a {}  r {:g}  loss {:.5f}  mean Q {:7.3f}  mean y {:7.3f}"
                        "  |grad| {:.4f}  epsilon {:.3f}{}",
                        i.step, i.action, i.reward, u.loss, u.mean_q, u.mean_target, u.grad_norm,
                        u.epsilon, u.target_updated ? "  target <- online" : ""));
                  }
                },
            .on_episode = {},
            .on_evaluation = {}};
  }
  void finish() { bar_.reset(); }

 private:
  rl::cli::Output& out_;
  std::unique_ptr<rl::text::ProgressBar> bar_;
};

// ---------------------------------------------------------------------------------------------
// Training, learning curve, final evaluation

void print_checkpoints(rl::cli::Output& out, const CartPoleDqnRun& run, int eval_episodes) {
  rl::text::Table t;
  t.title = fmt::format("Greedy checkpoints ({} episodes, epsilon = 0)", eval_episodes);
  t.columns = {"step", "epsilon", "mean return", "min", "max", "max Q(s0)", "disc. return"};
  t.precision = {0, 3, 1, 0, 0, 1, 1};
  for (std::size_t k = 0; k < run.result.evaluations.size(); ++k) {
    const DqnEvaluation& e = run.result.evaluations[k];
    t.add_row({static_cast<double>(e.step), run.epsilons[k], e.mean_return, e.min_return,
               e.max_return, e.mean_start_q, e.mean_discounted_return});
  }
  out.table(t);
}

void print_learning_curve(rl::cli::Output& out, const rl::deep::DqnTrainingResult& r) {
  std::vector<double> x;
  for (const long long end : r.episode_ends) x.push_back(static_cast<double>(end));
  std::vector<double> eval_x;
  std::vector<double> eval_y;
  for (const DqnEvaluation& e : r.evaluations) {
    eval_x.push_back(static_cast<double>(e.step));
    eval_y.push_back(e.mean_return);
  }
  out.chart(
      {{.name = "episode return", .y = r.episode_returns, .x = x},
       {.name = "moving average (20)", .y = rl::cli::moving_average(r.episode_returns, 20), .x = x},
       {.name = "greedy checkpoint", .y = eval_y, .x = eval_x}},
      {.title = "Learning curve: return of each training episode (epsilon-greedy)",
       .x_label = "steps",
       .y_label = "return",
       .width = 96,
       .height = 14,
       .y_min = 0.0,
       .y_max = 500.0});
}

}  // namespace

void rl::lessons::print_dqn_training(rl::cli::Output& out, const CartPoleDqnRun& run,
                                     int eval_episodes) {
  const rl::deep::DqnTrainingResult& r = run.result;
  print_checkpoints(out, run, eval_episodes);
  print_learning_curve(out, r);
  out.line(
      fmt::format("  {} steps, {} episodes in {:.1f} s ({:.0f} steps/s including the "
                  "checkpoints)",
                  r.steps, r.episodes, run.seconds, r.steps / std::max(run.seconds, 1e-9)));
  out.line(
      run.first_solved > 0
          ? fmt::format("  the greedy policy first averaged >= 475 at step {}", run.first_solved)
          : std::string("  no checkpoint averaged >= 475"));
  out.line();
}

namespace {

void print_final(rl::cli::Output& out, const rl::lessons::CartPoleEvaluation& final_evaluation) {
  const DqnEvaluation& e = final_evaluation.evaluation;
  const std::size_t episodes = e.returns.size();
  out.line(
      fmt::format("  final greedy evaluation, {} new episodes (epsilon = 0): mean {:.1f}, "
                  "min {:.0f}, max {:.0f}",
                  episodes, e.mean_return, e.min_return, e.max_return));
  out.line(
      fmt::format("  {} of {} episodes reach the 500-step time limit; solved means a mean "
                  "of at least 475",
                  final_evaluation.full_episodes, episodes));
  out.line();
}

// ---------------------------------------------------------------------------------------------
// --render: a few greedy steps

void print_render(rl::cli::Output& out, const rl::lessons::CartPoleGreedySteps& g, int steps) {
  // On a terminal the frames replace each other; otherwise (a file, a pipe) every 10th frame is
  // printed below the previous one.
  const bool animate = isatty(STDOUT_FILENO) == 1 && !out.quick();
  out.heading("A few greedy steps",
              fmt::format("{} steps of the greedy policy from a random start", steps));
  int lines = 0;
  for (std::size_t t = 0; t < g.frames.size(); ++t) {
    const rl::lessons::CartPoleFrame& f = g.frames[t];
    const std::string frame =
        f.picture + fmt::format("  Q(s, left) = {:.2f}   Q(s, right) = {:.2f}   -> {}\n", f.q_left,
                                f.q_right, f.action_name);
    if (animate) {
      if (lines > 0) out.print(fmt::format("\x1b[{}A", lines));
      out.print(frame);
      lines = static_cast<int>(std::count(frame.begin(), frame.end(), '\n'));
      std::this_thread::sleep_for(std::chrono::milliseconds(40));
    } else if (t % 10 == 0 || t == static_cast<std::size_t>(steps)) {
      out.print(frame);
      out.line();
    }
  }
  if (g.ended)
    out.line(fmt::format("  the episode ended after {} steps{}", g.length,
                         g.terminated ? " (the pole fell or the cart left the track)" : ""));
}

// ---------------------------------------------------------------------------------------------
// Overestimation: DQN against Double DQN

void print_overestimation(rl::cli::Output& out, const Settings& s) {
  const long long steps = out.quick() ? 600 : std::min<long long>(s.steps, 30000);
  const int every = out.quick() ? 200 : 2000;
  const int episodes = out.quick() ? 3 : 10;
  out.heading("Overestimation: DQN against Double DQN - van Hasselt, Guez & Silver 2016, Fig. 3",
              fmt::format("the same seed, {} steps each; every {} steps, {} greedy episodes: the "
                          "estimate max_a Q(s0, a)\nagainst the discounted return the greedy "
                          "policy actually obtains from s0 (gamma = {})",
                          steps, every, episodes, number(s.gamma)));
  out.formula("DQN:    y = r + gamma max_a Q(s', a; theta-)");
  out.formula("Double: y = r + gamma Q(s', argmax_a Q(s', a; theta); theta-)");
  Watch watch(out);
  const std::vector<rl::lessons::OverestimationLearner> learners =
      rl::lessons::overestimation_figure({.agent = agent_options(s, steps, out.quick()),
                                          .steps = steps,
                                          .eval_every = every,
                                          .eval_episodes = episodes,
                                          .seed = out.seed()},
                                         std::ref(watch));
  watch.finish();
  std::vector<rl::text::Series> series;
  rl::text::Table t;
  t.title = "Mean over checkpoints after the first third of training";
  t.columns = {"max Q(s0)", "disc. return", "Q - return"};
  t.precision = {1, 1, 1};
  t.row_label_header = "learner";
  for (const rl::lessons::OverestimationLearner& l : learners) {
    std::vector<double> x, q, g;
    for (const DqnEvaluation& e : l.run.result.evaluations) {
      x.push_back(static_cast<double>(e.step));
      q.push_back(e.mean_start_q);
      g.push_back(e.mean_discounted_return);
    }
    series.push_back({.name = l.run.name + " max Q(s0)", .y = q, .x = x});
    series.push_back({.name = l.run.name + " return", .y = g, .x = x});
    if (l.checkpoints > 0)
      t.add_row(l.run.name, {l.mean_start_q, l.mean_return, l.mean_start_q - l.mean_return});
  }
  const double horizon = 1.0 / (1.0 - std::min(s.gamma, 0.999999));
  out.chart(series, {.title = "Estimated value of the start state against the return obtained",
                     .x_label = "steps",
                     .y_label = "value",
                     .width = 96,
                     .height = 16});
  out.table(t);
  if (learners[0].checkpoints > 0 && learners[1].checkpoints > 0) {
    const rl::lessons::OverestimationLearner& dqn = learners[0];
    const rl::lessons::OverestimationLearner& dbl = learners[1];
    out.line(
        fmt::format("  DQN minus Double DQN: estimate {:+.1f}, return obtained {:+.1f}, "
                    "estimate - return {:+.1f}",
                    dqn.mean_start_q - dbl.mean_start_q, dqn.mean_return - dbl.mean_return,
                    (dqn.mean_start_q - dqn.mean_return) - (dbl.mean_start_q - dbl.mean_return)));
    out.line();
  }
  out.notice(fmt::format(
      "both estimates start near 0 and can only climb towards 1/(1-gamma) = {:.0f} (the value of "
      "a pole kept up forever) as fast as the target network follows, so early on they lie below "
      "the return obtained. The bias to look for is in the last column: max over noisy estimates "
      "is biased upwards (E max >= max E), and DQN's target takes that max over the very values it "
      "learns, so its estimate tends to sit higher relative to what it obtains. Double DQN picks "
      "the action with the online network and evaluates it with the target network, which "
      "removes most of this bias. On CartPole the effect is small and varies with the seed (try "
      "--seed); on Atari van Hasselt et al. found estimates several times the true values.",
      horizon));
}

// ---------------------------------------------------------------------------------------------
// --compare

void print_compare(rl::cli::Output& out, const Settings& s) {
  const long long steps = out.quick() ? 600 : s.compare_steps;
  const int every = out.quick() ? 300 : s.eval_every;
  const int episodes = out.quick() ? 3 : s.eval_episodes;
  out.heading(
      "DQN, Double DQN, Dueling and prioritized replay at equal steps",
      fmt::format("each trained {} steps from the same seed; greedy checkpoints of {} episodes "
                  "every {} steps",
                  steps, episodes, every));
  Watch watch(out);
  const std::vector<rl::lessons::DqnComparisonRow> rows = rl::lessons::dqn_comparison(
      {.variants = rl::lessons::dqn_variants(agent_options(s, steps, out.quick())),
       .steps = steps,
       .eval_every = every,
       .eval_episodes = episodes,
       .final_episodes = out.quick() ? 5 : 100,
       .seed = out.seed()},
      std::ref(watch));
  watch.finish();
  rl::text::Table t;
  t.title = "Comparison (one seed: DQN's results vary a lot between seeds)";
  t.row_label_header = "learner";
  t.columns = {"first >= 475", "best checkpoint", "last checkpoint", "final greedy", "seconds"};
  t.precision = {0, 1, 1, 1, 1};
  for (const rl::lessons::DqnComparisonRow& r : rows) {
    t.add_row(r.run.name,
              {r.run.first_solved > 0 ? rl::text::Cell(static_cast<double>(r.run.first_solved))
                                      : rl::text::Cell(std::string("never")),
               r.best, r.last, r.final_return, r.run.seconds});
  }
  out.table(t);
  out.notice(
      "all four learn CartPole; which one is fastest changes from seed to seed, because a single "
      "run of DQN is noisy (try --seed). A policy that scored 500 can also fall back later (the "
      "last checkpoints): DQN keeps changing its network, which is why one reports the first "
      "checkpoint that solves the task, or keeps the best network seen. The extensions were "
      "designed for Atari, where the "
      "overestimation that Double DQN removes, the state values that the dueling head shares "
      "between actions, and the rare informative transitions that prioritized replay repeats "
      "matter far more than on a four-number control problem.");
}

// ---------------------------------------------------------------------------------------------
int run_lesson_dqn(int argc, char** argv) {
  rl::cli::LessonApp app("lesson-dqn",
                         "Deep Q-networks on CartPole-v1: experience replay, a target network, "
                         "Double DQN, Dueling, prioritized replay");
  Settings s;
  app.add_count("--steps", s.steps,
                "Training steps (stops at the first checkpoint >= 475 unless "
                "--keep-training)",
                1, 10'000'000);
  app.add_real("--lr", s.lr, "Adam learning rate", 1e-7, 1.0);
  app.add_probability("--gamma", s.gamma, "Discount");
  app.add_count("--batch", s.batch, "Mini-batch size", 1, 4096);
  app.add_count("--target-update", s.target_update,
                "Copy the online network to the target network every N steps", 1, 1'000'000);
  app.add_flag("--double", s.double_dqn, "Double DQN targets (van Hasselt et al. 2016)");
  app.add_flag("--dueling", s.dueling, "Dueling head V + A - mean A (Wang et al. 2016)");
  app.add_flag("--per", s.per, "Prioritized replay, alpha 0.6, beta 0.4 -> 1 (Schaul et al. 2016)");
  app.add_count("--n-step", s.n_step, "n-step returns", 1, 100);
  app.add_count("--eval-every", s.eval_every, "Greedy checkpoint every N steps", 1, 10'000'000);
  app.add_count("--eval-episodes", s.eval_episodes, "Episodes per greedy checkpoint", 1, 10000);
  app.add_flag("--keep-training", s.keep_training,
               "Train for all --steps even after a checkpoint reaches 475");
  app.add_flag("--render", s.render, "Draw a few greedy steps of the trained policy");
  app.add_count("--render-steps", s.render_steps, "Steps drawn by --render", 1, 500);
  app.add_flag("--compare", s.compare,
               "Also train DQN, Double DQN, Dueling and PER for --compare-steps each (longer)");
  app.add_count("--compare-steps", s.compare_steps, "Training steps of each --compare run", 1,
                10'000'000);
  app.add_text("--save", s.save, "Save the trained online network to FILE");
  app.add_text("--load", s.load, "Load the network from FILE instead of training");
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;
  rl::cli::Output& out = app.out();

  const long long steps = out.quick() ? 600 : s.steps;
  const int eval_every = out.quick() ? 200 : s.eval_every;
  const int eval_episodes = out.quick() ? 5 : s.eval_episodes;
  DqnOptions options = agent_options(s, steps, out.quick());

  // A loaded network decides the architecture: one output more than actions is a dueling head.
  if (!s.load.empty()) {
    try {
      options = rl::lessons::with_saved_network(options, s.load);
    } catch (const std::exception& e) {
      fmt::print(stderr, "lesson-dqn: --load: {}\n", e.what());
      return 2;
    }
  }
  if (!s.save.empty()) {
    std::ofstream probe(s.save, std::ios::app);  // fail now, not after training
    if (!probe) {
      fmt::print(stderr, "lesson-dqn: --save: cannot write to {}\n", s.save);
      return 2;
    }
  }

  const std::string network =
      options.dueling
          ? fmt::format("{}-(1+{})",
                        fmt::join(options.layer_sizes.begin(), options.layer_sizes.end() - 1, "-"),
                        options.layer_sizes.back())
          : fmt::format("{}", fmt::join(options.layer_sizes, "-"));
  out.heading(
      "Deep Q-network on CartPole-v1 - Mnih et al. 2015 (Nature), Algorithm 1",
      fmt::format("balance a pole on a cart: observation (x, x', theta, theta'), actions left / "
                  "right,\n+1 per step, episodes truncated at 500 steps; solved at a greedy "
                  "average of 475\n{}, network {}, Adam lr {}, gamma {}\nbatch {}, replay {}, "
                  "target network copied every {} steps,\nepsilon {} -> {} over the first {}% of "
                  "{} steps, Huber loss, gradients clipped at norm {}",
                  rl::lessons::dqn_variant_name(options), network, number(options.learning_rate),
                  number(options.gamma), options.batch_size, options.buffer_size,
                  options.target_update_interval, number(options.epsilon_start),
                  number(options.epsilon_end), number(100 * options.exploration_fraction), steps,
                  number(options.max_grad_norm)));
  out.formula(options.double_dqn
                  ? "y = r + gamma^k (1 - terminated) Q(s', argmax_a Q(s', a; theta); theta-)"
                  : "y = r + gamma^k (1 - terminated) max_a Q(s', a; theta-)");
  out.formula(
      "L(theta) = mean_j w_j huber(Q(s_j, a_j; theta) - y_j)      theta- <- theta every C "
      "steps");

  std::unique_ptr<rl::deep::Dqn> agent;
  if (!s.load.empty()) {
    Rng rng = rl::make_rng(out.seed(), rl::lessons::kTrain);
    agent = std::make_unique<rl::deep::Dqn>(options, rng);
    agent->load(s.load);
    out.line(fmt::format("  loaded the network from {} (no training)", s.load));
    out.line();
  } else {
    Watch watch(out);
    CartPoleDqnRun run = rl::lessons::cartpole_dqn(
        {.name = "training",
         .agent = options,
         .steps = steps,
         .eval_every = eval_every,
         .eval_episodes = eval_episodes,
         .stop_at = s.keep_training ? std::numeric_limits<double>::infinity() : 475.0,
         .seed = out.seed()},
        std::ref(watch));
    watch.finish();
    rl::lessons::print_dqn_training(out, run, eval_episodes);
    agent = std::move(run.agent);
    if (!s.save.empty()) {
      agent->save(s.save);
      out.line(fmt::format("  saved the online network to {}", s.save));
      out.line();
    }
  }
  print_final(out,
              rl::lessons::cartpole_final_evaluation(*agent, out.quick() ? 5 : 100, out.seed()));
  out.notice(
      "at first the agent acts at random (epsilon = 1) and episodes last about 20 steps; as "
      "epsilon falls and Q improves they get longer. The greedy checkpoints jump around even late "
      "in training: the network keeps changing, and a small change in Q can flip the action in "
      "states the policy rarely visits. Only terminated stops the bootstrap: an episode cut at "
      "500 steps is truncated, and its last state is still worth about 1/(1-gamma).");
  if (s.render) {
    const int render_steps = out.quick() ? 5 : s.render_steps;
    print_render(
        out,
        rl::lessons::cartpole_greedy_steps(*agent, render_steps, out.seed(), !out.style().unicode),
        render_steps);
  }
  out.pause("training");
  if (s.load.empty()) print_overestimation(out, s);
  if (s.compare) print_compare(out, s);
  return 0;
}

// The tour's picture: CartPole at the end of an episode of the random policy, and how long such
// episodes last, the baseline that the lesson's DQN improves on.
void preview_dqn(rl::cli::Output& out) {
  CartPole env;
  Rng rng = rl::make_rng(out.seed(), rl::lessons::kRender);
  const int episodes = 100;
  long long total = 0;
  std::string last_frame;
  for (int e = 0; e < episodes; ++e) {
    env.reset(rng);
    for (;;) {
      const rl::deep::ControlStep st = env.step(rl::uniform_int(rng, 2), rng);
      if (st.terminated || st.truncated) break;
    }
    total += env.elapsed_steps();
    if (e == 0) last_frame = env.render(!out.style().unicode);
  }
  out.print(last_frame);
  out.line(fmt::format(
      "  A random policy keeps the pole up for {:.1f} steps on average ({} episodes); DQN learns "
      "to\n  hold it for the 500 steps of an episode. The lesson trains it and draws the "
      "learning curve.",
      static_cast<double>(total) / episodes, episodes));
}

const rl::cli::Registrar registrar{
    {.name = "lesson-dqn",
     .summary = "Deep Q-networks on CartPole: replay, target network, Double, Dueling, PER",
     .figure = "Mnih 2015; van Hasselt 2016 Fig 3",
     .run = run_lesson_dqn,
     .order = 55,
     .preview = preview_dqn}};

}  // namespace
