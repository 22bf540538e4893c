// `exercise run 08`: Figure 5.1 of lesson-mc with your first-visit returns, checked against the
// toolkit's first-visit MC on the same games.
#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "core/rng.hpp"
#include "exercises/08-first-visit-mc/student_mc.hpp"
#include "exercises/support/exercise.hpp"
#include "lessons/cli/lesson_app.hpp"
#include "lessons/lesson_mc.hpp"
#include "lessons/text/style.hpp"
#include "mdp/blackjack.hpp"
#include "mdp/trajectory.hpp"

namespace {

// 500000 as "500,000".
std::string with_commas(int n) {
  std::string digits = std::to_string(n);
  for (int i = static_cast<int>(digits.size()) - 3; i > 0; i -= 3) {
    digits.insert(static_cast<std::size_t>(i), ",");
  }
  return digits;
}

}  // namespace

int main(int argc, char** argv) {
  rl::cli::LessonApp app("exercise run 08-first-visit-mc",
                         "Figure 5.1 (blackjack) with your first-visit Monte Carlo returns");
  int games = 500'000;
  app.add_count("--episodes", games, "games dealt (500,000 in the book; 20,000 with --quick)", 1,
                100'000'000);
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;
  rl::cli::Output& out = app.out();
  if (out.quick() && games == 500'000) games = 20'000;
  const auto say = [&](const std::string& s) { return rl::text::styled_text(s, out.style()); };
  return rl::exercises::run_section([&] {
    const rl::lessons::BlackjackExact bjk = rl::lessons::blackjack_exact(1.0);

    // The games of lesson-mc's Figure 5.1 (the same stream, 51), learned with your returns.
    rl::lessons::PredictionFigure f;
    f.early_games = std::min(10'000, games);
    rl::mdp::Blackjack env;
    rl::exercises::StudentFirstVisitMc mc(rl::mdp::blackjack::kNumStates);
    rl::Rng rng = rl::make_rng(out.seed(), 51);
    const auto values = [&] {
      rl::mdp::Values v(rl::mdp::blackjack::kNumStates);
      for (int s = 0; s < v.size(); ++s) v(s) = mc.v()[static_cast<std::size_t>(s)];
      return v;
    };
    for (int e = 0; e < games; ++e) {
      const rl::mdp::Episode ep = rl::mdp::run_episode(
          env, [&](rl::State s, rl::Rng& r) { return bjk.stick20.sample(s, r); }, rng, 100);
      mc.learn(ep, 1.0);
      if (e + 1 == f.early_games) f.early = values();
    }
    f.late = values();
    f.early_error = rl::lessons::error_over_hands(f.early, bjk.v_stick20);
    f.late_error = rl::lessons::error_over_hands(f.late, bjk.v_stick20);

    out.heading(say("Figure 5.1 with your first-visit returns"),
                say(fmt::format("  {} games of the policy that sticks only on 20 or 21; V(s) is "
                                "the mean of\n  your first-visit returns of s.",
                                with_commas(games))));
    out.formula(
        say("G ← γ G + R_{t+1}   for t = T−1, ..., 0            (eq. 3.9, backwards)\n"
            "    V(S_t) ← V(S_t) + (1/N(S_t)) [ G − V(S_t) ]   at the first visit of S_t "
            "(Sec. 5.1)"));
    rl::lessons::print_prediction_panels(out, bjk, f, games);

    // The toolkit's first-visit MC (tabular::McPrediction) on the very same games.
    const rl::lessons::PredictionFigure toolkit =
        rl::lessons::figure_5_1(bjk, {.episodes = games, .seed = out.seed()});
    double gap = 0.0;
    for (int s = 0; s < rl::mdp::blackjack::kDecisionStates; ++s) {
      gap = std::max(gap, std::abs(f.late(s) - toolkit.late(s)));
    }
    out.line(
        fmt::format("  The toolkit's first-visit MC on the same games: RMS error {:.3f}; "
                    "largest difference",
                    toolkit.late_error.rms));
    out.line(fmt::format("  from your estimates {:.2g}.", gap));
    out.line();
    out.notice(say(
        "your estimates should be the toolkit's to the last digit (a difference below 1e-12): the "
        "same games and the same averages. With every-visit returns instead, the two would "
        "differ wherever a hand repeats in a game, which in blackjack never happens (the sum only "
        "grows, or an ace turns hard), so the random walk of the checks is where the difference "
        "shows."));
    return 0;
  });
}
