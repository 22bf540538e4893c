// A corridor of four cells, 0 1 2 3, with the goal at cell 3: "left" and "right" move one cell
// (bumping into the left wall stays), every step costs 1, γ = 1. From cell s the shortest way
// takes 3 − s steps, so v*(s) = −(3 − s): v* = (−3, −2, −1, 0).
#include "mdp/catalogue.hpp"
#include "mdp/finite_mdp.hpp"

namespace {

rl::mdp::FiniteMdp corridor() {
  rl::mdp::MdpBuilder b(4, 2);
  b.set_name("corridor of 4 cells").set_gamma(1.0).set_terminal(3).set_start(0);
  b.set_action_name(0, "left").set_action_name(1, "right");
  for (int s = 0; s < 3; ++s) {
    b.add_transition(s, 0, 1.0, s == 0 ? 0 : s - 1, -1.0);
    b.add_transition(s, 1, 1.0, s + 1, -1.0);
  }
  return std::move(b).build();
}

const rl::mdp::ProblemRegistrar registrar{{.name = "corridor",
                                           .description = "4 cells, -1 a step, goal on the right",
                                           .build = corridor,
                                           .order = 500}};

}  // namespace
