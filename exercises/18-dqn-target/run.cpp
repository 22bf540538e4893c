// `exercise run 18`: lesson-dqn's training section with your targets in the toolkit's DQN, and
// the toolkit's own run from the same seed beside it.
#include <limits>
#include <string>

#include <fmt/format.h>

#include "exercises/18-dqn-target/student_targets.hpp"
#include "exercises/support/exercise.hpp"
#include "lessons/cli/lesson_app.hpp"
#include "lessons/lesson_dqn.hpp"
#include "lessons/text/table.hpp"

int main(int argc, char** argv) {
  rl::cli::LessonApp app("exercise run 18-dqn-target",
                         "DQN on CartPole-v1 with your TD targets, beside the toolkit's");
  int steps = 100000;
  app.add_count("--steps", steps,
                "training steps (stops at the first checkpoint >= 475; 600 with --quick)", 1,
                10'000'000);
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;
  rl::cli::Output& out = app.out();
  if (out.quick()) steps = 600;
  return rl::exercises::run_section([&] {
    // lesson-dqn's settings with its default flags.
    const int eval_every = out.quick() ? 200 : 5000;
    const int eval_episodes = out.quick() ? 5 : 100;
    const rl::deep::DqnOptions options = rl::lessons::lesson_dqn_agent(steps, out.quick());
    rl::lessons::CartPoleDqnSettings settings{.name = "your targets",
                                              .agent = rl::exercises::with_student_targets(options),
                                              .steps = steps,
                                              .eval_every = eval_every,
                                              .eval_episodes = eval_episodes,
                                              .stop_at = 475.0,
                                              .seed = out.seed()};
    const rl::lessons::CartPoleDqnRun yours = rl::lessons::cartpole_dqn(settings);
    settings.name = "the toolkit's";
    settings.agent = options;
    const rl::lessons::CartPoleDqnRun toolkit = rl::lessons::cartpole_dqn(settings);

    out.heading(
        "Deep Q-network on CartPole-v1 with your targets - Mnih et al. 2015, Algorithm 1",
        fmt::format("lesson-dqn's network {}-{}-{}-{}, Adam, replay and target network "
                    "copied every {} steps;\n{} steps from --seed {}",
                    options.layer_sizes[0], options.layer_sizes[1], options.layer_sizes[2],
                    options.layer_sizes[3], options.target_update_interval, steps, out.seed()));
    out.formula("y = r + gamma (1 - terminated) max_a Q(s', a; theta-)      (your dqn_td_targets)");
    out.formula("L(theta) = mean_j huber(Q(s_j, a_j; theta) - y_j)");
    rl::lessons::print_dqn_training(out, yours, eval_episodes);

    rl::text::Table t;
    t.title = "Greedy checkpoints: your targets and the toolkit's, the same seed";
    t.columns = {"step", "yours", "toolkit's", "difference"};
    t.precision = {0, 1, 1, 1};
    const std::size_t n =
        std::min(yours.result.evaluations.size(), toolkit.result.evaluations.size());
    for (std::size_t k = 0; k < n; ++k) {
      const double a = yours.result.evaluations[k].mean_return;
      const double b = toolkit.result.evaluations[k].mean_return;
      t.add_row({static_cast<double>(toolkit.result.evaluations[k].step), a, b, a - b});
    }
    out.table(t);
    const bool same = yours.result.episode_returns == toolkit.result.episode_returns &&
                      yours.agent->online().parameters() == toolkit.agent->online().parameters();
    out.line(same ? "  the two runs are identical: the same episodes and the same final network"
                  : "  the two runs differ: your targets are not the toolkit's somewhere");
    out.line();
    out.notice(
        "the same seed and the same targets give the same run, step for step. Only terminated "
        "stops the bootstrap: an episode cut at 500 steps is truncated, and its last state is "
        "still worth about 1/(1-gamma) = 100; treating it as terminal teaches the network that "
        "balancing for long leads to a value of 0.");
    return 0;
  });
}
