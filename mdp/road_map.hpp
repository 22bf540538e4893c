// The road map of the course lecture "Deep Reinforcement Learning Part II" (background planning
// by backward induction).
//
// Three places L, M, R with deterministic roads; the episode ends on reaching R. The rewards are
// minus the driving costs:
//   M --south--> R   −6     (the lecture: P^south_{M→R} = 1, R^south_{M→R} = −6)
//   L --east---> M   −3
//   L --south--> R   −13
// Backward induction from R gives V(M) = −6, then Q(L, east) = −3 + V(M) = −9 and
// Q(L, south) = −13, so V(L) = −9 and the best route is L → M → R.
//
// The lecture's figure is lost in the text; its numbers are V(M) = −6, Q(L, south) = −13 and
// V(L) = −3 + (−6) = −9. We read "Q(L, south) = −13" as a direct road from L to R costing 13,
// and name the road L → M "east". Deterministic, finite horizon (at most 2 steps), γ = 1.
//
// Encoding: states L = 0, M = 1, R = 2 (terminal); actions 0 "south", 1 "east". Start L. The
// GridLayout is one row "L M R".
#pragma once

#include "mdp/finite_mdp.hpp"

namespace rl::mdp {

namespace road_map {
inline constexpr State kL = 0;
inline constexpr State kM = 1;
inline constexpr State kR = 2;
inline constexpr Action kSouth = 0;
inline constexpr Action kEast = 1;
}  // namespace road_map

FiniteMdp road_map_problem();

}  // namespace rl::mdp
