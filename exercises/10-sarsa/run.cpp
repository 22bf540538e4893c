// `exercise run 10`: Figure 6.3 of lesson-control (SARSA on the windy gridworld) with your
// sarsa_update, beside the toolkit's SARSA on the same random numbers.
#include <string>
#include <vector>

#include <fmt/format.h>

#include "exercises/10-sarsa/student_learner.hpp"
#include "exercises/support/exercise.hpp"
#include "lessons/cli/blocks.hpp"
#include "lessons/cli/lesson_app.hpp"
#include "lessons/lesson_control.hpp"
#include "mdp/gridworlds.hpp"
#include "tabular/learner_registry.hpp"

namespace {

// Your SARSA in the toolkit's registry of learners, as lesson-control's --method would find it.
const rl::tabular::LearnerRegistrar registrar{
    {.name = "your-sarsa",
     .title = "your SARSA",
     .formula =
         [](const rl::tabular::LearnerSettings&) {
           return std::string("Q(S,A) <- Q(S,A) + alpha [ R + gamma Q(S',A') - Q(S,A) ]   (6.7)");
         },
     .make =
         [](const rl::mdp::Environment& env, const rl::tabular::LearnerSettings& s) {
           return rl::tabular::AnyLearner(
               rl::exercises::StudentSarsa(env, s.alpha, s.gamma, s.epsilon));
         },
     .order = 1000,
     .on_policy = true}};

std::string summary(const rl::lessons::WindyRun& run) {
  const rl::lessons::GreedyPath& p = run.path;
  std::string text = p.reached_terminal ? fmt::format("{} steps, return {}", p.states.size(),
                                                      rl::cli::number(p.total_reward))
                                        : std::string("does not reach G within 1000 steps");
  if (run.more_episodes > 0) {
    text += fmt::format(" (after {} more episode{})", run.more_episodes,
                        run.more_episodes == 1 ? "" : "s");
  }
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  rl::cli::LessonApp app("exercise run 10-sarsa",
                         "Figure 6.3 (SARSA on the windy gridworld) with your sarsa_update");
  int episodes = 170;
  app.add_count("--episodes", episodes, "episodes of the run (170 in the book)", 1, 100'000);
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;
  rl::cli::Output& out = app.out();
  return rl::exercises::run_section([&] {
    const rl::tabular::LearnerSettings learning{.alpha = 0.5, .gamma = 1.0, .epsilon = 0.1};
    rl::lessons::WindyRun yours = rl::lessons::windy_run(
        {.learner = "your-sarsa", .learning = learning, .episodes = episodes, .seed = out.seed()});
    rl::lessons::WindyRun toolkit = rl::lessons::windy_run(
        {.learner = "sarsa", .learning = learning, .episodes = episodes, .seed = out.seed()});
    toolkit.name = "toolkit's SARSA";

    out.heading("Figure 6.3 with your SARSA",
                fmt::format("windy gridworld (Example 6.5), alpha = 0.5, epsilon = 0.1, gamma = 1, "
                            "Q_0 = 0, one run of {} episodes",
                            episodes));
    out.formula("Q(S,A) <- Q(S,A) + alpha [ R + gamma Q(S',A') - Q(S,A) ]      (6.7)");
    rl::lessons::print_windy_chart(out, {yours, toolkit});

    const rl::mdp::FiniteMdp mdp = rl::mdp::windy_gridworld();
    rl::cli::print_blocks(out,
                          {rl::lessons::render_path(mdp, yours.path, "your greedy path", out),
                           rl::lessons::render_path(mdp, toolkit.path, "the toolkit's", out)},
                          {.blank_between = true, .blank_after = true});
    out.line(fmt::format("  your greedy path:       {}", summary(yours)));
    out.line(fmt::format("  the toolkit's:          {}", summary(toolkit)));
    out.line(
        fmt::format("  time steps for {} episodes: yours {}, the toolkit's {} (the book: about "
                    "8000 for 170)",
                    episodes, rl::cli::number(yours.time_steps.back()),
                    rl::cli::number(toolkit.time_steps.back())));
    out.notice(
        "both learners act with the toolkit's epsilon-greedy choice on the same random numbers, "
        "so with the same update the two curves lie on top of each other. After a first episode "
        "of thousands of steps the slope steepens towards the book's one episode per 17 steps, "
        "and the greedy path comes close to the shortest one (15 steps).");
    return 0;
  });
}
