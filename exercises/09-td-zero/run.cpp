// `exercise run 09`: Example 6.2 of lesson-td with your TD(0) update: the estimates after 0, 1,
// 10 and 100 episodes (left) and the RMS error curves (right), beside constant-α MC.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/rng.hpp"
#include "exercises/09-td-zero/student_td.hpp"
#include "exercises/support/exercise.hpp"
#include "lessons/cli/lesson_app.hpp"
#include "lessons/cli/runs.hpp"
#include "lessons/lesson_td.hpp"
#include "mdp/mdp_environment.hpp"
#include "mdp/random_walk.hpp"
#include "mdp/trajectory.hpp"
#include "tabular/episode_loop.hpp"

namespace {

// The transition of step t of an episode, as the episode loop would pass it to update().
rl::mdp::Transition step_of(const rl::mdp::Episode& ep, int t) {
  const std::size_t i = static_cast<std::size_t>(t);
  const bool last = t == ep.length() - 1;
  return {ep.states[i],          ep.actions[i],
          ep.rewards[i],         last ? ep.final_state : ep.states[i + 1],
          last && ep.terminated, last && ep.truncated};
}

double largest_gap(const rl::mdp::Values& a, const rl::mdp::Values& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

}  // namespace

int main(int argc, char** argv) {
  rl::cli::LessonApp app("exercise run 09-td-zero",
                         "Example 6.2 (the random walk) with your TD(0) update");
  int runs = 100;
  app.add_count("--runs", runs, "runs of every RMS curve (100 in the book; 10 with --quick)", 1,
                100'000);
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;
  rl::cli::Output& out = app.out();
  if (out.quick() && runs == 100) runs = 10;
  return rl::exercises::run_section([&] {
    const double alpha = 0.1;
    const int episodes = 100;
    const rl::mdp::FiniteMdp walk = rl::mdp::random_walk();
    const int n = walk.num_states();

    // Example 6.2 (left): the lesson's episodes (its stream 1), learned by your update.
    const rl::lessons::WalkSnapshots toolkit = rl::lessons::walk_snapshots(
        {.alpha = alpha, .gamma = 1.0, .episodes = episodes, .seed = out.seed()});
    rl::lessons::WalkSnapshots w = toolkit;
    w.td.clear();
    {
      rl::exercises::StudentTdZero td(n, alpha, 1.0, 0.5);
      rl::mdp::MdpEnvironment env(walk);
      rl::Rng rng = rl::make_rng(rl::derive_seed(out.seed(), 1));
      w.td.push_back(td.v());
      for (int e = 1; e <= episodes; ++e) {
        const rl::mdp::Episode ep = rl::mdp::run_episode(
            env, [](rl::State, rl::Rng&) { return rl::Action{0}; }, rng, 1'000'000);
        for (int t = 0; t < ep.length(); ++t) td.update(step_of(ep, t));
        if (std::find(w.episodes.begin(), w.episodes.end(), e) != w.episodes.end()) {
          w.td.push_back(td.v());
        }
      }
    }
    out.heading("Example 6.2 with your TD(0): the random walk",
                fmt::format("States A-E in a row, start in C, left or right with probability "
                            "1/2; +1 for leaving on the right,\n0 otherwise, gamma = 1. Both "
                            "start from V = 0.5 and learn from the same {} episodes, alpha = "
                            "{}.\nTD columns: your update; MC columns: the toolkit's "
                            "constant-alpha MC.",
                            episodes, alpha));
    out.formula(
        "TD(0):  V(S_t) <- V(S_t) + alpha [ R_{t+1} + gamma V(S_{t+1}) - V(S_t) ]   after each "
        "step (6.2)");
    rl::lessons::print_walk_estimates(out, w);
    double gap = 0.0;
    for (std::size_t k = 0; k < w.td.size(); ++k) {
      gap = std::max(gap, largest_gap(w.td[k], toolkit.td[k]));
    }
    out.line(
        fmt::format("  The toolkit's TD(0) on the same episodes differs from yours by at most "
                    "{:.2g}.",
                    gap));
    out.line();

    // Example 6.2 (right): your TD(0) at the book's three step sizes, the toolkit's MC curves.
    std::vector<rl::lessons::RmsCurve> curves =
        rl::lessons::rms_curves({.runs = runs, .episodes = episodes, .seed = out.seed()});
    double curve_gap = 0.0;
    for (std::size_t i = 0; i < curves.size(); ++i) {
      rl::lessons::RmsCurve& c = curves[i];
      if (c.learner.method != rl::lessons::WalkMethod::Td) continue;
      // The stream of the lesson's curve i, so that the runs see the same walks.
      const std::uint64_t stream = rl::derive_seed(out.seed(), 100 + i);
      const std::vector<double> yours =
          rl::cli::mean_of_runs(runs, episodes + 1, 2, [&](int r, std::vector<double>& rms) {
            rl::mdp::MdpEnvironment env(walk);
            rl::Rng rng = rl::make_rng(stream, static_cast<std::uint64_t>(r));
            rl::exercises::StudentTdZero td(n, c.learner.alpha, 1.0, 0.5);
            rms[0] = rl::lessons::rms_error(walk, td.v(), toolkit.truth);
            for (int e = 1; e <= episodes; ++e) {
              rl::tabular::run_episode(env, td, rng);
              rms[static_cast<std::size_t>(e)] =
                  rl::lessons::rms_error(walk, td.v(), toolkit.truth);
            }
          });
      for (std::size_t e = 0; e < yours.size(); ++e) {
        curve_gap = std::max(curve_gap, std::abs(yours[e] - c.rms[e]));
      }
      c.rms = yours;
      c.name = "yours, " + c.name;
    }
    out.heading("Example 6.2 (right) with your TD(0): RMS error by episode",
                fmt::format("The same walk; RMS over the 5 states, averaged over {} runs, V_0 = "
                            "0.5. TD: yours; MC: the toolkit's.",
                            runs));
    rl::lessons::print_rms_curve_chart(out, curves, runs, episodes);
    out.line(fmt::format("  The toolkit's TD(0) curves differ from yours by at most {:.2g}.",
                         curve_gap));
    out.line();
    out.notice(
        "after the first episode your TD(0) should have changed one value only, the state next "
        "to the exit (by alpha times 0.5); after 100 episodes it is close to 1/6 ... 5/6. On the "
        "right, averaged over the full 100 runs, each of your TD curves lies below every MC curve "
        "by episode 100 (over --quick's 10 runs the curves are noisier), and the larger alpha "
        "learns faster at first and then levels off higher.");
    return 0;
  });
}
