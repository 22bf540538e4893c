// `exercise run 12`: Figure 6.5 of lesson-control (maximization bias) with your double_q_update,
// beside the toolkit's Q-learning and Double Q-learning.
#include <string>
#include <vector>

#include <fmt/format.h>

#include "exercises/12-double-q/student_learner.hpp"
#include "exercises/support/exercise.hpp"
#include "lessons/cli/lesson_app.hpp"
#include "lessons/lesson_control.hpp"
#include "tabular/learner_registry.hpp"

namespace {

// Your Double Q-learning in the toolkit's registry of learners, as lesson-control's --compare
// would find it.
const rl::tabular::LearnerRegistrar registrar{
    {.name = "your-double-q",
     .title = "your Double Q",
     .formula =
         [](const rl::tabular::LearnerSettings&) {
           return std::string(
               "Q1(S,A) <- Q1(S,A) + alpha [ R + gamma Q2(S', argmax_a Q1(S',a)) - Q1(S,A) ]   "
               "(6.10)");
         },
     .make =
         [](const rl::mdp::Environment& env, const rl::tabular::LearnerSettings& s) {
           return rl::tabular::AnyLearner(
               rl::exercises::StudentDoubleQ(env, s.alpha, s.gamma, s.epsilon));
         },
     .order = 1000}};

}  // namespace

int main(int argc, char** argv) {
  rl::cli::LessonApp app("exercise run 12-double-q",
                         "Figure 6.5 (maximization bias) with your double_q_update");
  int runs = 10'000;
  app.add_count("--runs", runs, "runs averaged (10000 in lesson-control; 1000 with --quick)", 1,
                1'000'000);
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;
  rl::cli::Output& out = app.out();
  if (out.quick() && runs == 10'000) runs = 1000;
  return rl::exercises::run_section([&] {
    const double epsilon = 0.1;
    out.heading("Figure 6.5 with your Double Q-learning",
                fmt::format("maximization bias (Example 6.7): from A, right ends with 0, left "
                            "leads to B, whose 10 actions end with N(-0.1, 1)\nalpha = 0.1, "
                            "epsilon = 0.1, gamma = 1, Q_0 = 0, {} runs x 300 episodes",
                            runs));
    out.formula(
        "Q1(S,A) <- Q1(S,A) + alpha [ R + gamma Q2(S', argmax_a Q1(S',a)) - Q1(S,A) ]  (6.10)\n"
        "    (or the same with 1 and 2 swapped, on a fair coin; act epsilon-greedily on Q1 + Q2)");
    const std::vector<rl::lessons::BiasCurve> curves =
        rl::lessons::bias_figure({.learners = {"q-learning", "double-q", "your-double-q"},
                                  .learning = {.alpha = 0.1, .gamma = 1.0, .epsilon = epsilon},
                                  .runs = runs,
                                  .episodes = 300,
                                  .seed = out.seed()});
    rl::lessons::print_bias_figure(out, curves, epsilon);
    out.notice(
        "your Double Q should follow the toolkit's (each draws its own random numbers, so the "
        "curves differ by noise): near 50% in episode 1, then down towards the optimal 5% "
        "(epsilon/2: left only when exploring) within a few dozen episodes, while Q-learning "
        "goes left most of the time for dozens of episodes, misled by the largest of B's noisy "
        "estimates.");
    return 0;
  });
}
