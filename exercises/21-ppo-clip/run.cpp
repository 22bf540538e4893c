// `exercise run 21`: lesson-pg's Figure 1 of the PPO paper drawn from your objective, then PPO on
// CartPole-v1 (lesson-pg's CartPole run of PPO) with your surrogate in place, beside the
// toolkit's from the same seed.
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "exercises/21-ppo-clip/ppo_clip.hpp"
#include "exercises/21-ppo-clip/student_surrogate.hpp"
#include "exercises/support/exercise.hpp"
#include "lessons/cli/lesson_app.hpp"
#include "lessons/cli/policy_training.hpp"
#include "lessons/lesson_pg.hpp"

int main(int argc, char** argv) {
  rl::cli::LessonApp app("exercise run 21-ppo-clip",
                         "PPO's clipped objective with your functions, and PPO on CartPole-v1");
  int steps = 20000;
  double epsilon = 0.2;
  app.add_count("--steps", steps, "PPO training steps on CartPole (2000 with --quick)", 1,
                10'000'000);
  app.add_real("--clip-epsilon", epsilon, "PPO's clip range epsilon", 0.01, 0.99);
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;
  rl::cli::Output& out = app.out();
  if (out.quick() && steps == 20000) steps = 2000;
  return rl::exercises::run_section([&] {
    // The table's dL/dr is your ∂L/∂ log π divided by r (every row has r ≥ 0.5).
    const rl::lessons::ClipFigure figure = rl::lessons::clip_figure(
        epsilon, rl::exercises::ppo_clipped_objective, [](double r, double a, double e) {
          return rl::exercises::ppo_clipped_objective_gradient(r, a, e) / r;
        });
    rl::lessons::print_clip_figure(out, figure, epsilon);

    const int every = out.quick() ? 1000 : 5000;
    const int episodes = out.quick() ? 3 : 20;
    rl::lessons::CartPolePpoSettings settings{.steps = steps,
                                              .eval_every = every,
                                              .eval_episodes = episodes,
                                              .gamma = 0.99,
                                              .clip_epsilon = epsilon,
                                              .stop_at = 475.0,
                                              .seed = out.seed(),
                                              .seed_number = 1,
                                              .clip_surrogate = {}};
    settings.clip_surrogate = rl::exercises::student_ppo_surrogate;
    rl::lessons::CartPolePpo yours = rl::lessons::cartpole_ppo(out, settings);
    yours.run.name = "your L^CLIP";
    settings.clip_surrogate = {};
    rl::lessons::CartPolePpo toolkit = rl::lessons::cartpole_ppo(out, settings);
    toolkit.run.name = "the toolkit's";

    out.heading("PPO on CartPole-v1 with your surrogate - Schulman et al. 2017, Algorithm 1",
                fmt::format("8 environments x 128 steps, 4 epochs of 4 minibatches, {} steps from "
                            "the same seed;\n{} greedy test episodes every {} steps",
                            steps, episodes, every));
    out.formula("grad of -L^CLIP reaching the policy: -(1/M) sum_j dL_j/d log pi(a_j|s_j)");
    out.chart({rl::cli::test_curve(yours.run.name, yours.run.result),
               rl::cli::test_curve(toolkit.run.name, toolkit.run.result)},
              {.title = "Greedy test mean against environment steps",
               .x_label = "steps",
               .y_label = "test mean",
               .width = 96,
               .height = 12,
               .y_min = 0.0,
               .y_max = 500.0});
    out.table(
        rl::cli::comparison_table("PPO-clip on CartPole-v1", {yours.run, toolkit.run}, 475.0));
    double largest = 0.0;
    const auto& a = yours.run.result.epochs;
    const auto& b = toolkit.run.result.epochs;
    const bool same_length = a.size() == b.size();
    for (std::size_t k = 0; same_length && k < a.size(); ++k) {
      largest = std::max(largest, std::abs(a[k].test.mean_return - b[k].test.mean_return));
    }
    out.line(same_length
                 ? fmt::format("  largest difference between the two test means: {:g}", largest)
                 : std::string("  the two runs stopped at different checkpoints"));
    out.line();
    out.notice(
        "the same seed and the same surrogate gradient give the same run: your curve should lie "
        "on the toolkit's. The objective's value only enters the printed loss; what trains the "
        "policy is dL/d log pi, which is r A inside the clip range and 0 once the ratio has left "
        "it on the side that improves the objective.");
    return 0;
  });
}
