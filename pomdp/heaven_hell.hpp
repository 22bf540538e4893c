// Heaven and hell (Bonet & Geffner 1998, "Solving large POMDPs using real time dynamic
// programming"; the maze of Thrun 2000, "Monte Carlo POMDPs", Fig. 3): two exits, one is heaven
// and the other hell, and the agent does not know which. A priest next to the start knows: asking
// him (the action `sense`, in his cell) tells which exit is heaven, at a cost.
//
//   row 0   ?  .  .  .  ?        the two exits "?" at (0,0) and (0,4)
//   row 1   #  #  .  #  #
//   row 2   #  #  S  #  #        start (2,2)
//   row 3   #  #  P  #  #        the priest (3,2)
//
// 13 states: the six free cells × where heaven is (left, right), and `done`, the absorbing state
// after an exit (reward 0, observation "done"). Actions up, down, left, right (deterministic; a
// move into a wall or off the grid stays, reward 0) and sense (stays, reward −sense_cost).
// Entering heaven pays heaven_reward, hell hell_reward, and moves to done. Observations: "none"
// after every move and after sensing away from the priest; in the priest's cell `sense` gives
// "heaven-left" or "heaven-right", right with probability priest_accuracy. γ = 0.95,
// b₀ = ½ (start, heaven left) + ½ (start, heaven right).
//
// With the defaults (1, −1, sense cost 0.1, a truthful priest), the optimal plan walks down,
// asks, walks 3 up and 2 to heaven: value −0.1·γ + γ⁶ = 0.640; any plan that does not ask gets
// ½·1 + ½·(−1) = 0 at best, whenever it exits.
//
// QMDP never senses here (Littman, Cassandra & Kaelbling 1995: it acts as if the state will be
// known after one step, so information is worth nothing to it). Its value of sensing is
// Q(b, sense) = −c + γ Σ_s b(s) V*(s), and every belief reached from b₀ knows the cell (the moves
// are deterministic, b₀ knows the start). Each of the six cells has a wall or the grid's edge on
// some side, and bumping into it is Q(b, bump) = 0 + γ Σ_s b(s) V*(s) > Q(b, sense) as c > 0.
// (In done every action gives 0 and changes nothing: done is absorbing with reward 0.) In fact
// QMDP walks up, one step left to (0,1), and bumps into the wall there for ever: bumping is worth
// γ·½(1 + γ²) = 0.9037 to it, a step back right γ² = 0.9025, and an exit ½ − ½ = 0. A planner in
// belief space asks: PBVI with 8 or more expansions finds 0.640 (pomdp/pbvi.hpp).
#pragma once

#include <vector>

#include "mdp/finite_mdp.hpp"
#include "pomdp/finite_pomdp.hpp"

namespace rl::pomdp {

struct HeavenHellOptions {
  double heaven_reward = 1.0;    // finite, > hell_reward
  double hell_reward = -1.0;     // finite
  double sense_cost = 0.1;       // R(s, sense) = −sense_cost; > 0 (so QMDP never senses)
  double priest_accuracy = 1.0;  // P(the priest tells the truth): [0.5, 1]
  double gamma = 0.95;           // [0, 1)
};

// Throws InvalidOption naming the option and its allowed range.
void validate(const HeavenHellOptions& options);

// The numbers of the model.
inline constexpr int kHeavenHellCells = 6;  // (0,1) (0,2) (0,3) (1,2) (2,2) (3,2)
inline constexpr State kHeavenHellDone = 2 * kHeavenHellCells;
inline constexpr Action kHeavenHellUp = 0;
inline constexpr Action kHeavenHellDown = 1;
inline constexpr Action kHeavenHellLeft = 2;
inline constexpr Action kHeavenHellRight = 3;
inline constexpr Action kHeavenHellSense = 4;
inline constexpr Observation kHeavenHellNone = 0;
inline constexpr Observation kHeavenHellSaysLeft = 1;   // "heaven-left"
inline constexpr Observation kHeavenHellSaysRight = 2;  // "heaven-right"
inline constexpr Observation kHeavenHellSeesDone = 3;   // "done"

// Where the states are, for drawing a belief over the maze with the exits unknown.
struct HeavenHellLayout {
  mdp::GridLayout grid;          // 4×5, walls marked; labels "S", "P", and "?" on both exits
  std::vector<int> state_cell;   // per state its cell (row-major), −1 for done
  std::vector<int> heaven_side;  // per state 0 (heaven on the left), 1 (right), −1 for done
  int start_cell = -1;
  int priest_cell = -1;
  int left_exit_cell = -1;
  int right_exit_cell = -1;
};

struct HeavenHell {
  FinitePomdp pomdp;
  HeavenHellLayout layout;
};

// State s = side · 6 + cell index (side 0: heaven on the left), done = 12. Names "(2,2) L".
HeavenHell heaven_hell(const HeavenHellOptions& options = {});

}  // namespace rl::pomdp
