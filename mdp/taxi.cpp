// Taxi (Gymnasium Taxi-v3): the transition table built the way Gymnasium builds it.
#include "mdp/taxi.hpp"

#include <algorithm>
#include <array>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "mdp/catalogue.hpp"

namespace rl::mdp {

using namespace taxi;

namespace {

constexpr std::array<std::string_view, 7> kMap = {
    "+---------+",  //
    "|R: | : :G|",  //
    "| : | : : |",  //
    "| : : : : |",  //
    "| | : | : |",  //
    "|Y| : |B: |",  //
    "+---------+",
};
constexpr std::string_view kMapText =
    "+---------+\n|R: | : :G|\n| : | : : |\n| : : : : |\n| | : | : |\n|Y| : |B: |\n+---------+\n";

struct Cell {
  int row;
  int col;
};
constexpr std::array<Cell, 4> kDepots = {{{0, 0}, {0, 4}, {4, 0}, {4, 3}}};
constexpr std::array<char, 4> kDepotNames = {'R', 'G', 'Y', 'B'};

// Gymnasium: cell (row, col) is map character (1 + row, 1 + 2·col); the character to its right
// (2 + 2·col) is ':' when the taxi may move east, and the one to its left (2·col) when it may
// move west.
bool can_move_east(int row, int col) {
  return kMap[static_cast<std::size_t>(1 + row)][static_cast<std::size_t>(2 + 2 * col)] == ':';
}
bool can_move_west(int row, int col) {
  return kMap[static_cast<std::size_t>(1 + row)][static_cast<std::size_t>(2 * col)] == ':';
}

int depot_at(int row, int col) {
  for (int i = 0; i < 4; ++i) {
    if (kDepots[static_cast<std::size_t>(i)].row == row &&
        kDepots[static_cast<std::size_t>(i)].col == col) {
      return i;
    }
  }
  return -1;
}

}  // namespace

namespace taxi {

State encode(int row, int col, int passenger, int destination) {
  if (row < 0 || row > 4 || col < 0 || col > 4 || passenger < 0 || passenger > 4 ||
      destination < 0 || destination > 3) {
    throw InvalidOption(fmt::format(
        "taxi::encode: ({}, {}, passenger {}, destination {}) out of range (row, col 0..4, "
        "passenger 0..4, destination 0..3)",
        row, col, passenger, destination));
  }
  return ((row * 5 + col) * 5 + passenger) * 4 + destination;
}

TaxiState decode(State s) {
  if (s < 0 || s >= kNumStates) {
    throw InvalidOption(fmt::format("taxi::decode: state {} is out of range [0, 500)", s));
  }
  TaxiState t{};
  t.destination = s % 4;
  s /= 4;
  t.passenger = s % 5;
  s /= 5;
  t.col = s % 5;
  t.row = s / 5;
  return t;
}

}  // namespace taxi

std::string_view taxi_map() {
  return kMapText;
}

FiniteMdp taxi_problem() {
  MdpBuilder b(kNumStates, kNumActions);
  b.set_name("Taxi-v3");
  const std::array<const char*, 6> action_names = {"south", "north",  "east",
                                                   "west",  "pickup", "dropoff"};
  for (Action a = 0; a < kNumActions; ++a) {
    b.set_action_name(a, action_names[static_cast<std::size_t>(a)]);
  }

  std::vector<double> d0(kNumStates, 0.0);
  for (State s = 0; s < kNumStates; ++s) {
    const TaxiState t = decode(s);
    const std::string where =
        t.passenger == kInTaxi
            ? std::string("in taxi")
            : fmt::format("at {}", kDepotNames[static_cast<std::size_t>(t.passenger)]);
    b.set_state_name(s, fmt::format("taxi ({},{}), passenger {}, destination {}", t.row, t.col,
                                    where, kDepotNames[static_cast<std::size_t>(t.destination)]));
    if (t.passenger == t.destination) {
      b.set_terminal(s);  // delivered: reached only by the +20 drop-off
      continue;
    }
    if (t.passenger != kInTaxi) d0[static_cast<std::size_t>(s)] = 1.0 / 300.0;

    const int depot = depot_at(t.row, t.col);
    for (Action a = 0; a < kNumActions; ++a) {
      int row = t.row;
      int col = t.col;
      int passenger = t.passenger;
      double reward = -1.0;
      switch (a) {
        case kSouth:
          row = std::min(row + 1, 4);
          break;
        case kNorth:
          row = std::max(row - 1, 0);
          break;
        case kEast:
          if (can_move_east(row, col)) col = std::min(col + 1, 4);
          break;
        case kWest:
          if (can_move_west(row, col)) col = std::max(col - 1, 0);
          break;
        case kPickup:
          if (passenger != kInTaxi && depot == passenger) {
            passenger = kInTaxi;
          } else {
            reward = -10.0;
          }
          break;
        case kDropoff:
          if (passenger == kInTaxi && depot == t.destination) {
            passenger = t.destination;
            reward = 20.0;  // delivered: the next state is terminal
          } else if (passenger == kInTaxi && depot >= 0) {
            passenger = depot;  // gets out at another depot
          } else {
            reward = -10.0;
          }
          break;
        default:
          break;
      }
      b.add_transition(s, a, 1.0, encode(row, col, passenger, t.destination), reward);
    }
  }
  b.set_start_distribution(std::move(d0));
  b.set_gamma(0.99);
  return b.build();
}

// In the catalogue (catalogue.hpp), in course order.
namespace {
const ProblemRegistrar registrar{{.name = "taxi",
                                  .description = "Gymnasium Taxi-v3",
                                  .build = [] { return taxi_problem(); },
                                  .large = false,
                                  .order = 150}};
}  // namespace

}  // namespace rl::mdp
