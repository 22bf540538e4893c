#include "pomdp/problems.hpp"

#include <fmt/format.h>

#include "core/errors.hpp"

namespace rl::pomdp {

FinitePomdp tiger(const TigerOptions& options) {
  if (!(options.listen_accuracy >= 0.5 && options.listen_accuracy <= 1.0)) {
    throw_invalid_option("TigerOptions.listen_accuracy", fmt::format("{}", options.listen_accuracy),
                         "[0.5, 1]");
  }
  enum : int { kLeft = 0, kRight = 1 };  // the tiger's side
  enum : int { kListen = 0, kOpenLeft = 1, kOpenRight = 2 };
  enum : int { kHearLeft = 0, kHearRight = 1 };
  PomdpBuilder b(2, 3, 2);
  b.set_name("tiger").set_gamma(options.gamma).set_initial_belief({0.5, 0.5});
  b.set_state_name(kLeft, "tiger-left").set_state_name(kRight, "tiger-right");
  b.set_action_name(kListen, "listen")
      .set_action_name(kOpenLeft, "open-left")
      .set_action_name(kOpenRight, "open-right");
  b.set_observation_name(kHearLeft, "hear-left").set_observation_name(kHearRight, "hear-right");
  const double p = options.listen_accuracy;
  for (State s : {kLeft, kRight}) {
    // Listening leaves the tiger where it is; opening a door resets the problem.
    b.set_transition(s, kListen, s, 1.0);
    for (Action open : {kOpenLeft, kOpenRight}) {
      b.set_transition(s, open, kLeft, 0.5).set_transition(s, open, kRight, 0.5);
    }
    b.set_reward(s, kListen, -options.listen_cost);
    b.set_observation(kListen, s, s == kLeft ? kHearLeft : kHearRight, p);
    b.set_observation(kListen, s, s == kLeft ? kHearRight : kHearLeft, 1.0 - p);
    for (Action open : {kOpenLeft, kOpenRight}) {
      b.set_observation(open, s, kHearLeft, 0.5).set_observation(open, s, kHearRight, 0.5);
    }
  }
  b.set_reward(kLeft, kOpenLeft, options.tiger).set_reward(kLeft, kOpenRight, options.treasure);
  b.set_reward(kRight, kOpenLeft, options.treasure).set_reward(kRight, kOpenRight, options.tiger);
  return b.build();
}

}  // namespace rl::pomdp
