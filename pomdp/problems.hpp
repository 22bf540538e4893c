// The POMDPs of the toolkit's lessons, built in code. (pomdps/*.pomdp holds some of them in
// Cassandra's text format, read by pomdp/pomdp_format.hpp.)
#pragma once

#include "pomdp/finite_pomdp.hpp"

namespace rl::pomdp {

// The tiger problem (Kaelbling, Littman & Cassandra 1998, §3.4): a tiger is behind the left or
// the right door. Listening costs 1 and hears the tiger on its side with probability 0.85;
// opening the tiger's door costs 100, the other door pays 10, and either opening resets the
// problem (the tiger is placed again at random, the observation then carries no information).
// γ = 0.95, b₀ = (½, ½). States tiger-left, tiger-right; actions listen, open-left, open-right;
// observations hear-left, hear-right.
struct TigerOptions {
  double listen_accuracy = 0.85;  // in [0.5, 1]
  double listen_cost = 1.0;       // R(s, listen) = −listen_cost
  double treasure = 10.0;         // opening the door without the tiger
  double tiger = -100.0;          // opening the tiger's door
  double gamma = 0.95;
};
FinitePomdp tiger(const TigerOptions& options = {});

}  // namespace rl::pomdp
