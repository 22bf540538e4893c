// `exercise run 22`: Figure 6.4 of lesson-control (cliff walking) with the Expected SARSA update
// of student.cpp, beside the toolkit's, both from the same optimistic start Q_0, and the values
// they learn next to the goal.
#include <string>
#include <vector>

#include <fmt/format.h>

#include "exercises/22-find-the-bug/student_learner.hpp"
#include "exercises/support/exercise.hpp"
#include "lessons/cli/blocks.hpp"
#include "lessons/cli/lesson_app.hpp"
#include "lessons/lesson_control.hpp"
#include "lessons/text/table.hpp"
#include "mdp/gridworlds.hpp"
#include "tabular/expected_sarsa.hpp"
#include "tabular/learner_registry.hpp"

namespace {

double initial_q = 5.0;  // --q0, read when a learner is made

// Your Expected SARSA and the toolkit's (titled "Expected SARSA"), both from Q_0 = initial_q,
// in the toolkit's registry of learners as lesson-control's --compare would find them.
const rl::tabular::LearnerRegistrar yours{
    {.name = "your-expected-sarsa",
     .title = "your Expected SARSA",
     .formula =
         [](const rl::tabular::LearnerSettings&) {
           return std::string(
               "Q(S,A) <- Q(S,A) + alpha [ R + gamma sum_a pi(a|S') Q(S',a) - Q(S,A) ]   (6.9)");
         },
     .make =
         [](const rl::mdp::Environment& env, const rl::tabular::LearnerSettings& s) {
           return rl::tabular::AnyLearner(
               rl::exercises::StudentExpectedSarsa(env, s.alpha, s.gamma, s.epsilon, initial_q));
         },
     .order = 1000,
     .on_policy = true}};
const rl::tabular::LearnerRegistrar toolkit{
    {.name = "toolkit-expected-sarsa-q0",
     .title = "Expected SARSA",
     .formula =
         [](const rl::tabular::LearnerSettings&) {
           return std::string(
               "Q(S,A) <- Q(S,A) + alpha [ R + gamma sum_a pi(a|S') Q(S',a) - Q(S,A) ]   (6.9)");
         },
     .make =
         [](const rl::mdp::Environment& env, const rl::tabular::LearnerSettings& s) {
           return rl::tabular::AnyLearner(rl::tabular::ExpectedSarsa(
               env,
               {.alpha = s.alpha, .gamma = s.gamma, .epsilon = s.epsilon, .initial_q = initial_q}));
         },
     .order = 1001,
     .on_policy = true}};

// The state at (row, col) of the grid, and the action called `name`.
rl::State state_at(const rl::mdp::FiniteMdp& mdp, int row, int col) {
  const rl::mdp::GridLayout& g = *mdp.grid();
  return g.cell_state[static_cast<std::size_t>(g.cell(row, col))];
}
rl::Action action_named(const rl::mdp::FiniteMdp& mdp, const std::string& name) {
  for (rl::Action a = 0; a < mdp.num_actions(); ++a) {
    if (mdp.action_name(a) == name) return a;
  }
  return 0;
}

// Q(s,a) of each run of a method, averaged.
double mean_q(const rl::lessons::CliffMethod& m, rl::State s, rl::Action a) {
  double sum = 0.0;
  for (const rl::lessons::CliffRun& r : m.runs) sum += r.q(s, a);
  return sum / static_cast<double>(m.runs.size());
}

}  // namespace

int main(int argc, char** argv) {
  rl::cli::LessonApp app("exercise run 22-find-the-bug",
                         "Figure 6.4 (cliff walking) with the Expected SARSA of student.cpp");
  int runs = 100;
  app.add_count("--runs", runs, "runs averaged (100 in lesson-control; 10 with --quick)", 1,
                100'000);
  app.add_real("--q0", initial_q, "Q_0, the initial value of every entry (default 5)", -100.0,
               100.0);
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;
  rl::cli::Output& out = app.out();
  if (out.quick() && runs == 100) runs = 10;
  return rl::exercises::run_section([&] {
    out.heading("Figure 6.4 with your Expected SARSA",
                fmt::format("cliff walking (Example 6.6), -1 per step, -100 for the cliff\n"
                            "alpha = 0.5, epsilon = 0.1, gamma = 1, Q_0 = {} (in every entry), {} "
                            "runs x 500 episodes",
                            rl::cli::number(initial_q), runs));
    out.formula(
        "Q(S,A) <- Q(S,A) + alpha [ R + gamma sum_a pi(a|S') Q(S',a) - Q(S,A) ]      (6.9)");
    const std::vector<rl::lessons::CliffMethod> methods =
        rl::lessons::cliff_figure({.learners = {"your-expected-sarsa", "toolkit-expected-sarsa-q0"},
                                   .learning = {.alpha = 0.5, .gamma = 1.0, .epsilon = 0.1},
                                   .runs = runs,
                                   .episodes = 500,
                                   .seed = out.seed()});
    rl::lessons::print_cliff_figure(out, methods, runs);

    const rl::mdp::FiniteMdp mdp = rl::mdp::cliff_walking();
    struct Pair {
      std::string label;
      rl::State s;
      rl::Action a;
    };
    const std::vector<Pair> pairs = {
        {"S (bottom left), up", state_at(mdp, 3, 0), action_named(mdp, "up")},
        {"two above G, down", state_at(mdp, 1, 11), action_named(mdp, "down")},
        {"just above G, down", state_at(mdp, 2, 11), action_named(mdp, "down")}};
    rl::text::Table table;
    table.title = "Q(s,a) after 500 episodes (mean over runs)";
    table.row_label_header = "state, action";
    for (const rl::lessons::CliffMethod& m : methods) table.columns.push_back(m.name);
    table.precision = {2, 2};
    for (const Pair& p : pairs) {
      table.add_row(p.label, {mean_q(methods[0], p.s, p.a), mean_q(methods[1], p.s, p.a)});
    }
    out.table(table);
    out.notice(
        "from just above G, down reaches G in one step for a reward of -1, and the episode ends "
        "there: that entry is worth exactly -1, whatever Q_0 was. With the same update the two "
        "columns agree to a few hundredths (each method draws its own random numbers). Try "
        "--q0 0 too: does the difference survive?");
    return 0;
  });
}
