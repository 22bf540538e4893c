// What lesson-mc computes before it prints, for its tests: Sutton & Barto chapter 5 on blackjack
// (Figures 5.1, 5.2, 5.3 and the three control methods), and MC control on a gridworld map.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/types.hpp"
#include "mdp/finite_mdp.hpp"
#include "mdp/policy.hpp"
#include "tabular/off_policy_mc.hpp"
#include "tabular/td_common.hpp"
#include "tabular/update_trace.hpp"
#include "tabular/value_iteration.hpp"

namespace rl::cli {
class Output;
}

namespace rl::lessons {

// The exact answers every blackjack section is compared with: dynamic programming on
// mdp::blackjack_model().
struct BlackjackExact {
  mdp::FiniteMdp model;
  double gamma = 1.0;
  mdp::TabularPolicy stick20{0, 0};       // π(s) = stick only on 20 or 21 (Figure 5.1)
  mdp::Values v_stick20;                  // its exact v_π (a linear solve)
  tabular::ValueIterationResult optimal;  // v*, q*, π*
  double j_star = 0.0;                    // J(π*) = Σ_s d0(s) v*(s)
  double j_random = 0.0;                  // J of uniformly random play
};
BlackjackExact blackjack_exact(double gamma);

// π(s) = stick only on 20 or 21, over every state of the blackjack model.
std::vector<Action> stick_on_20();

// J(π) = Σ_s d0(s) v_π(s): the expected return of one game dealt as in the casino.
double expected_return(const mdp::FiniteMdp& model, const mdp::TabularPolicy& pi, double gamma);

// The error of V against exact values over the 200 decision states.
struct HandError {
  double rms = 0.0;
  double max = 0.0;
};
HandError error_over_hands(const mdp::Values& v, const mdp::Values& exact);

struct McSettings {
  int episodes = 500'000;    // the long runs: Figure 5.1, MC ES, the control methods
  int runs = 100;            // Figure 5.3
  int is_episodes = 10'000;  // Figure 5.3: episodes per run
  double epsilon = 0.1;      // the on-policy ε-soft policy; the off-policy behaviour policy
  std::uint64_t seed = 1;    // each section draws from its own stream of it
  int threads = 2;           // Figure 5.3's runs; the result does not depend on it
  int traced_games = 0;      // record the updates of this many first games (--trace)
};

// Figure 5.1: first-visit MC prediction of the stick-on-20 policy.
struct PredictionFigure {
  int early_games = 0;  // min(10,000, episodes)
  mdp::Values early;    // V after early_games
  mdp::Values late;     // V after all the games
  HandError early_error, late_error;
  double seconds = 0.0;
  std::vector<std::vector<tabular::Update>> traced;  // the updates of each traced game
};
PredictionFigure figure_5_1(const BlackjackExact& exact, const McSettings& settings);
// Prints Figure 5.1's panels as lesson-mc does: the estimates after f.early_games and after
// `episodes` games (f.late), each beside the exact v_π, with their RMS and largest errors.
void print_prediction_panels(cli::Output& out, const BlackjackExact& exact,
                             const PredictionFigure& f, int episodes);

// Figure 5.2: Monte Carlo ES from the stick-on-20 policy.
struct EsUpdate {
  tabular::Update update;
  Action policy = tabular::kNoAction;  // π(S_t) after the game
};
struct EsFigure {
  std::vector<Action> policy;  // π learned (terminal entries: stick)
  mdp::Values v;               // max_a Q(s,a)
  int agree = 0;               // decision states where π is an optimal action
  double worst_gap = 0.0;      // where not, the largest |q*(s,stick) − q*(s,hit)|
  HandError error;             // max_a Q against v*
  double seconds = 0.0;
  std::vector<std::vector<EsUpdate>> traced;
};
EsFigure figure_5_2(const BlackjackExact& exact, const McSettings& settings);

// MC ES, on-policy ε-soft and off-policy MC control, each judged exactly.
struct ControlRow {
  std::string name;
  int agree = 0;          // optimal actions (of the 200 states' sets) that the greedy π takes
  double j_greedy = 0.0;  // J of the greedy policy
  double j_played = 0.0;  // J of the policy the games were played with (NaN: MC ES)
  double seconds = 0.0;
};
struct ControlComparison {
  std::vector<ControlRow> rows;  // MC ES, on-policy, off-policy
  std::vector<std::vector<tabular::Update>> traced_on;
  std::vector<std::vector<tabular::ImportanceSampledUpdate>> traced_off;
};
ControlComparison control_comparison(const BlackjackExact& exact, const EsFigure& es,
                                     const McSettings& settings);

// Figure 5.3 (Example 5.4): ordinary against weighted importance sampling of v_π(start), start =
// sum 13 with a usable ace against a 2, behaviour b uniformly random, target π stick-on-20.
struct IsGame {
  std::vector<std::pair<State, Action>> moves;
  State end = 0;
  double reward = 0.0;
  std::vector<tabular::ImportanceSampledUpdate> ordinary, weighted;
};
struct IsFigure {
  State start = 0;
  double exact = 0.0;            // v_π(start)
  std::vector<double> ordinary;  // mean over runs of (V_n(start) − v_π(start))² after game n
  std::vector<double> weighted;
  double seconds = 0.0;
  std::vector<IsGame> traced;  // the first games of run 1
};
IsFigure figure_5_3(const BlackjackExact& exact, const McSettings& settings);

// --map: on-policy MC control and MC ES on a gridworld, beside v* and π* from value iteration.
struct MapAgent {
  mdp::ActionValues q;
  mdp::Values v;               // max_a Q
  std::vector<bool> tried;     // some action of the state was tried
  std::vector<Action> greedy;  // the greedy action (MC ES: π(s)); kNoAction at a terminal
  int optimal = 0;             // non-terminal states whose greedy action is optimal
  int truncated = 0;           // episodes stopped by the time limit
  double seconds = 0.0;
};
struct MapComparison {
  MapAgent on_policy, exploring_starts;
  tabular::ValueIterationResult exact;
  int decision_states = 0;  // states with legal actions
};
// The map needs a terminal state (Monte Carlo methods learn from complete episodes).
MapComparison mc_on_map(const mdp::FiniteMdp& mdp, int time_limit, double gamma,
                        const McSettings& settings);

}  // namespace rl::lessons
