// The lecture's road map L, M, R (backward induction).
#include "mdp/road_map.hpp"

#include <utility>
#include "mdp/catalogue.hpp"

namespace rl::mdp {

using namespace road_map;

FiniteMdp road_map_problem() {
  MdpBuilder b(3, 2);
  b.set_name("road map L, M, R (lecture: backward induction)");
  b.set_state_name(kL, "L").set_state_name(kM, "M").set_state_name(kR, "R");
  b.set_action_name(kSouth, "south").set_action_name(kEast, "east");
  b.set_terminal(kR);
  b.add_transition(kM, kSouth, 1.0, kR, -6.0);
  b.add_transition(kL, kEast, 1.0, kM, -3.0);
  b.add_transition(kL, kSouth, 1.0, kR, -13.0);
  b.set_start(kL);
  GridLayout grid(1, 3);
  for (State s = 0; s < 3; ++s) grid.cell_state[static_cast<std::size_t>(s)] = s;
  grid.cell_label = {"L", "M", "R"};
  b.set_grid(std::move(grid));
  b.set_gamma(1.0);
  return b.build();
}

// In the catalogue (catalogue.hpp), in course order.
namespace {
const ProblemRegistrar registrar{{.name = "road-map",
                                  .description = "lecture Deep RL II: L -> M -> R",
                                  .build = [] { return road_map_problem(); },
                                  .large = false,
                                  .order = 170}};
}  // namespace

}  // namespace rl::mdp
