// `exercise run 11`: Figure 6.4 of lesson-control (cliff walking) with your q_learning_update,
// beside the toolkit's Q-learning and SARSA.
#include <string>
#include <vector>

#include <fmt/format.h>

#include "exercises/11-q-learning/student_learner.hpp"
#include "exercises/support/exercise.hpp"
#include "lessons/cli/lesson_app.hpp"
#include "lessons/lesson_control.hpp"
#include "tabular/learner_registry.hpp"

namespace {

// Your Q-learning in the toolkit's registry of learners, as lesson-control's --compare would
// find it.
const rl::tabular::LearnerRegistrar registrar{
    {.name = "your-q-learning",
     .title = "your Q-learning",
     .formula =
         [](const rl::tabular::LearnerSettings&) {
           return std::string(
               "Q(S,A) <- Q(S,A) + alpha [ R + gamma max_a Q(S',a) - Q(S,A) ]   (6.8)");
         },
     .make =
         [](const rl::mdp::Environment& env, const rl::tabular::LearnerSettings& s) {
           return rl::tabular::AnyLearner(
               rl::exercises::StudentQLearning(env, s.alpha, s.gamma, s.epsilon));
         },
     .order = 1000}};

}  // namespace

int main(int argc, char** argv) {
  rl::cli::LessonApp app("exercise run 11-q-learning",
                         "Figure 6.4 (cliff walking) with your q_learning_update");
  int runs = 100;
  app.add_count("--runs", runs, "runs averaged (100 in lesson-control; 10 with --quick)", 1,
                100'000);
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;
  rl::cli::Output& out = app.out();
  if (out.quick() && runs == 100) runs = 10;
  return rl::exercises::run_section([&] {
    out.heading("Figure 6.4 with your Q-learning",
                fmt::format("cliff walking (Example 6.6), -1 per step, -100 for the cliff\n"
                            "alpha = 0.5, epsilon = 0.1, gamma = 1, Q_0 = 0, {} runs x 500 "
                            "episodes",
                            runs));
    out.formula("Q(S,A) <- Q(S,A) + alpha [ R + gamma max_a Q(S',a) - Q(S,A) ]      (6.8)");
    const std::vector<rl::lessons::CliffMethod> methods =
        rl::lessons::cliff_figure({.learners = {"your-q-learning", "q-learning", "sarsa"},
                                   .learning = {.alpha = 0.5, .gamma = 1.0, .epsilon = 0.1},
                                   .runs = runs,
                                   .episodes = 500,
                                   .seed = out.seed()});
    rl::lessons::print_cliff_figure(out, methods, runs);
    out.notice(
        "your Q-learning should follow the toolkit's (each draws its own random numbers, so "
        "the curves differ by noise): it learns the optimal path right along the cliff (13 "
        "steps), and because it keeps exploring epsilon-greedily next to the edge, its online "
        "sum of rewards stays near -50, below SARSA's near -25 on its safer path.");
    return 0;
  });
}
