// A corridor whose goal side is shown only at its start: the T-maze of Bakker 2002
// ("Reinforcement Learning with Long Short-Term Memory", NIPS 14), a POMDP that needs a memory
// as long as the corridor.
//
//   entrance   sign   corridor × L   junction ── up:   +4 if the sign said up, else −0.1; ends
//      0        1      2 … L+1         L+2    └─ down: +4 if the sign said down, else −0.1; ends
//
// The agent starts at the entrance (a POMDP shows an observation only after an action, so the
// sign is read on arriving at cell 1). The corridor is one-way: before the junction every action
// (right, up, down) moves one cell right, reward 0. At the junction up and down end the episode
// (+4 or −0.1) and right bumps into the wall (bump_reward, the agent stays). Observations:
// "corridor" (the entrance and the L corridor cells look alike), "sign-up", "sign-down",
// "junction", "end" (the absorbing state after the choice, reward 0). γ = 0.98 (Bakker's),
// b₀ = ½ (entrance, up) + ½ (entrance, down).
//
// Bakker's T-maze lets the agent stand still in the corridor (−0.1); here it cannot, because a
// window agent that explores by standing still would see the same window in two cells ("corridor,
// corridor, sign" after one step or after a pause), and Q-learning on such aliased windows mixes
// their values and can settle on a poor greedy policy even with memory enough (perceptual
// aliasing: Whitehead & Ballard 1991, "Learning to perceive and act by trial and error").
//
// The best policy walks right L+2 times and turns as the sign said: V* = 4 γ^(L+2). An agent that
// remembers the current observation and the k before it (pomdp/window_q_learning.hpp) sees the
// sign at the junction only if k ≥ L+1: the junction is L+1 steps after the sign. With k ≤ L its
// window at the junction never holds the sign, every observation since is the same whichever way
// the sign pointed, so it does the same for both, and its value is at most ½ · 4 γ^(L+2) (the
// other half gets −0.1 or less). States: side · (L+3) + cell, and "end" = 2(L+3).
#pragma once

#include "pomdp/finite_pomdp.hpp"

namespace rl::pomdp {

struct MemoryCorridorOptions {
  int length = 2;              // L, the corridor cells between the sign and the junction: 0 to 100
  double goal_reward = 4.0;    // the right turn; finite, > wrong_reward
  double wrong_reward = -0.1;  // the wrong turn; finite
  double bump_reward = -0.1;   // right at the junction; finite, ≤ 0
  double gamma = 0.98;         // [0, 1]
};

// Throws InvalidOption naming the option and its allowed range.
void validate(const MemoryCorridorOptions& options);

inline constexpr Action kCorridorRight = 0;
inline constexpr Action kCorridorUp = 1;
inline constexpr Action kCorridorDown = 2;
inline constexpr Observation kCorridorSeen = 0;  // "corridor"
inline constexpr Observation kCorridorSignUp = 1;
inline constexpr Observation kCorridorSignDown = 2;
inline constexpr Observation kCorridorJunction = 3;
inline constexpr Observation kCorridorEnd = 4;

FinitePomdp memory_corridor(const MemoryCorridorOptions& options = {});

}  // namespace rl::pomdp
