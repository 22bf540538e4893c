// Jack's car rental (Sutton & Barto Example 4.2): builds the exact Poisson model.
#include "mdp/jacks_car_rental.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "mdp/catalogue.hpp"

namespace rl::mdp {

namespace {

// P(X = k) for k = 0..n−1 and, in the last entry, P(X ≥ n): X ~ Poisson(mean) censored at n.
std::vector<double> censored_poisson(double mean, int n) {
  std::vector<double> p(static_cast<std::size_t>(n) + 1);
  double term = std::exp(-mean);  // P(X = 0)
  double below = 0.0;             // P(X < k)
  for (int k = 0; k < n; ++k) {
    p[static_cast<std::size_t>(k)] = term;
    below += term;
    term *= mean / (k + 1);
  }
  p[static_cast<std::size_t>(n)] = std::max(0.0, 1.0 - below);
  return p;
}

// One location for one day, given `morning` cars after the overnight moves: p(next | morning)
// and E[rental reward | morning, next], for next = 0..max_cars.
struct DayOutcomes {
  std::vector<double> prob;    // max_cars + 1
  std::vector<double> reward;  // E[rental reward | next]; 0 where prob is 0
};

DayOutcomes one_day(int morning, int max_cars, double request_mean, double return_mean,
                    bool constant_returns, double rental_reward) {
  DayOutcomes day{std::vector<double>(static_cast<std::size_t>(max_cars) + 1, 0.0),
                  std::vector<double>(static_cast<std::size_t>(max_cars) + 1, 0.0)};
  // rented = min(requests, morning).
  const std::vector<double> p_rented = censored_poisson(request_mean, morning);
  for (int rented = 0; rented <= morning; ++rented) {
    const double p_rent = p_rented[static_cast<std::size_t>(rented)];
    const int left = morning - rented;
    const double reward = rental_reward * rented;
    if (constant_returns) {
      const int next = std::min(left + static_cast<int>(return_mean), max_cars);
      day.prob[static_cast<std::size_t>(next)] += p_rent;
      day.reward[static_cast<std::size_t>(next)] += p_rent * reward;
      continue;
    }
    // next = min(left + returns, max_cars): returns ≥ max_cars − left all land on max_cars.
    const std::vector<double> p_returned = censored_poisson(return_mean, max_cars - left);
    for (int returned = 0; returned <= max_cars - left; ++returned) {
      const double p = p_rent * p_returned[static_cast<std::size_t>(returned)];
      day.prob[static_cast<std::size_t>(left + returned)] += p;
      day.reward[static_cast<std::size_t>(left + returned)] += p * reward;
    }
  }
  for (std::size_t next = 0; next < day.prob.size(); ++next) {
    if (day.prob[next] > 0.0) day.reward[next] /= day.prob[next];  // Σ p·r / Σ p = E[r | next]
  }
  return day;
}

void check_mean(const char* name, double mean, bool integer) {
  if (!(std::isfinite(mean) && mean >= 0.0 && mean <= 50.0)) {
    throw InvalidOption(fmt::format("jacks_car_rental: {} {} is out of range [0, 50]", name, mean));
  }
  if (integer && mean != std::floor(mean)) {
    throw InvalidOption(fmt::format(
        "jacks_car_rental: {} {} must be an integer when constant_returns is set", name, mean));
  }
}

void check_finite(const char* name, double value) {
  if (!std::isfinite(value)) {
    throw InvalidOption(fmt::format(
        "jacks_car_rental: {} {} is not finite (allowed: any finite number)", name, value));
  }
}

void validate(const JacksCarRentalOptions& o) {
  if (o.max_cars < 1 || o.max_cars > 30) {
    throw InvalidOption(
        fmt::format("jacks_car_rental: max_cars {} is out of range [1, 30]", o.max_cars));
  }
  if (o.max_move < 0 || o.max_move > o.max_cars) {
    throw InvalidOption(fmt::format("jacks_car_rental: max_move {} is out of range [0, {}]",
                                    o.max_move, o.max_cars));
  }
  check_mean("request_mean_1", o.request_mean_1, false);
  check_mean("request_mean_2", o.request_mean_2, false);
  check_mean("return_mean_1", o.return_mean_1, o.constant_returns);
  check_mean("return_mean_2", o.return_mean_2, o.constant_returns);
  check_finite("rental_reward", o.rental_reward);
  check_finite("move_cost", o.move_cost);
  check_finite("parking_cost", o.parking_cost);
  if (o.free_shuttle_cars < 0 || o.free_shuttle_cars > o.max_move) {
    throw InvalidOption(
        fmt::format("jacks_car_rental: free_shuttle_cars {} is out of range [0, {}] (max_move)",
                    o.free_shuttle_cars, o.max_move));
  }
  if (o.parking_limit < 0 || o.parking_limit > o.max_cars) {
    throw InvalidOption(fmt::format("jacks_car_rental: parking_limit {} is out of range [0, {}]",
                                    o.parking_limit, o.max_cars));
  }
}

}  // namespace

State jacks_state(int cars_1, int cars_2, int max_cars) {
  if (cars_1 < 0 || cars_1 > max_cars || cars_2 < 0 || cars_2 > max_cars) {
    throw InvalidOption(fmt::format("jacks_state: cars ({}, {}) out of range [0, {}] each", cars_1,
                                    cars_2, max_cars));
  }
  return cars_1 * (max_cars + 1) + cars_2;
}

JacksCounts jacks_counts(State s, int max_cars) {
  const int side = max_cars + 1;
  if (s < 0 || s >= side * side) {
    throw InvalidOption(
        fmt::format("jacks_counts: state {} is out of range [0, {})", s, side * side));
  }
  return {s / side, s % side};
}

FiniteMdp jacks_car_rental(JacksCarRentalOptions options) {
  validate(options);
  const JacksCarRentalOptions& o = options;
  const int side = o.max_cars + 1;
  const int num_states = side * side;

  // Per location and morning count: the distribution of (next count, rental reward).
  std::vector<DayOutcomes> day_1, day_2;
  for (int morning = 0; morning <= o.max_cars; ++morning) {
    day_1.push_back(one_day(morning, o.max_cars, o.request_mean_1, o.return_mean_1,
                            o.constant_returns, o.rental_reward));
    day_2.push_back(one_day(morning, o.max_cars, o.request_mean_2, o.return_mean_2,
                            o.constant_returns, o.rental_reward));
  }

  MdpBuilder b(num_states, 2 * o.max_move + 1);
  b.set_name(o.exercise_4_7 ? "Jack's car rental (Exercise 4.7)" : "Jack's car rental");
  for (int move = -o.max_move; move <= o.max_move; ++move) {
    b.set_action_name(jacks_action(move, o.max_move),
                      move > 0 ? fmt::format("+{}", move) : std::to_string(move));
  }
  GridLayout grid(side, side);
  for (int n1 = 0; n1 <= o.max_cars; ++n1) {
    for (int n2 = 0; n2 <= o.max_cars; ++n2) {
      const State s = n1 * side + n2;
      b.set_state_name(s, fmt::format("({}, {})", n1, n2));
      grid.cell_state[static_cast<std::size_t>(grid.cell(o.max_cars - n1, n2))] = s;
    }
  }

  for (int n1 = 0; n1 <= o.max_cars; ++n1) {
    for (int n2 = 0; n2 <= o.max_cars; ++n2) {
      const State s = n1 * side + n2;
      for (int move = -std::min(o.max_move, n2); move <= std::min(o.max_move, n1); ++move) {
        // Overnight: move the cars (the excess above max_cars vanishes), pay for them.
        const int morning_1 = std::min(n1 - move, o.max_cars);
        const int morning_2 = std::min(n2 + move, o.max_cars);
        double cost = o.move_cost * std::abs(move);
        if (o.exercise_4_7) {
          const int paid = move > 0 ? std::max(move - o.free_shuttle_cars, 0) : -move;
          cost = o.move_cost * paid;
          if (morning_1 > o.parking_limit) cost += o.parking_cost;
          if (morning_2 > o.parking_limit) cost += o.parking_cost;
        }
        // The two locations are independent given the morning counts.
        const DayOutcomes& d1 = day_1[static_cast<std::size_t>(morning_1)];
        const DayOutcomes& d2 = day_2[static_cast<std::size_t>(morning_2)];
        for (int next_1 = 0; next_1 <= o.max_cars; ++next_1) {
          const double p1 = d1.prob[static_cast<std::size_t>(next_1)];
          if (p1 == 0.0) continue;
          for (int next_2 = 0; next_2 <= o.max_cars; ++next_2) {
            const double p2 = d2.prob[static_cast<std::size_t>(next_2)];
            if (p2 == 0.0) continue;
            const double reward = d1.reward[static_cast<std::size_t>(next_1)] +
                                  d2.reward[static_cast<std::size_t>(next_2)] - cost;
            b.add_transition(s, jacks_action(move, o.max_move), p1 * p2, next_1 * side + next_2,
                             reward);
          }
        }
      }
    }
  }
  b.set_grid(std::move(grid));
  b.set_gamma(0.9);
  return b.build();
}

// In the catalogue (catalogue.hpp), in course order.
namespace {
const ProblemRegistrar registrar{{.name = "jacks-car-rental",
                                  .description = "S&B Ex. 4.2: 2 locations x 20 cars",
                                  .build = [] { return jacks_car_rental(); },
                                  .large = true,
                                  .order = 40}};
}  // namespace

}  // namespace rl::mdp
