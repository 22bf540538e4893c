// Features, demonstrations and the feature gridworld of inverse reinforcement learning.
#include "tabular/irl_problem.hpp"

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "mdp/gridworld_map.hpp"

namespace rl::tabular {

using mdp::FiniteMdp;
using mdp::TabularPolicy;

void validate_features(const FiniteMdp& mdp, const Eigen::MatrixXd& features,
                       std::string_view where) {
  if (features.rows() != mdp.num_states() || features.cols() < 1) {
    throw InvalidModel(fmt::format(
        "{}: features is {} × {}: allowed: {} rows (one per state) and at least one column", where,
        features.rows(), features.cols(), mdp.num_states()));
  }
  for (Eigen::Index s = 0; s < features.rows(); ++s) {
    for (Eigen::Index k = 0; k < features.cols(); ++k) {
      if (!std::isfinite(features(s, k))) {
        throw InvalidModel(fmt::format("{}: features({}, {}) = {}: allowed: finite numbers", where,
                                       s, k, features(s, k)));
      }
    }
  }
}

void validate_demonstrations(const FiniteMdp& mdp, std::span<const Demonstration> demos,
                             int max_states, std::string_view where) {
  if (demos.empty()) {
    throw_invalid_option(fmt::format("{}: demonstrations", where), "none",
                         "at least one demonstration");
  }
  for (std::size_t i = 0; i < demos.size(); ++i) {
    const Demonstration& d = demos[i];
    const int length = d.length();
    if (length < 1 || (max_states > 0 && length > max_states)) {
      throw InvalidModel(fmt::format(
          "{}: demonstration {} visits {} states: allowed: {}", where, i, length,
          max_states > 0 ? fmt::format("1 to {} (the horizon)", max_states) : "at least 1"));
    }
    if (d.actions.size() + 1 != d.states.size()) {
      throw InvalidModel(fmt::format(
          "{}: demonstration {} has {} states and {} actions: allowed: one action fewer than "
          "states",
          where, i, d.states.size(), d.actions.size()));
    }
    for (int t = 0; t < length; ++t) {
      const State s = d.states[static_cast<std::size_t>(t)];
      if (s < 0 || s >= mdp.num_states()) {
        throw InvalidModel(fmt::format("{}: demonstration {}, step {}: state {}: allowed: 0 to {}",
                                       where, i, t, s, mdp.num_states() - 1));
      }
    }
    for (int t = 0; t + 1 < length; ++t) {
      const State s = d.states[static_cast<std::size_t>(t)];
      if (mdp.is_terminal(s)) {
        throw InvalidModel(fmt::format(
            "{}: demonstration {}, step {}: state {} is terminal: allowed: a terminal state only "
            "at the end",
            where, i, t, mdp.state_name(s)));
      }
      const Action a = d.actions[static_cast<std::size_t>(t)];
      if (a < 0 || a >= mdp.num_actions() || !mdp.is_legal(s, a)) {
        throw InvalidModel(
            fmt::format("{}: demonstration {}, step {}: action {} is not legal in state {}", where,
                        i, t, a, mdp.state_name(s)));
      }
      const State next = d.states[static_cast<std::size_t>(t) + 1];
      bool possible = false;
      for (const mdp::Outcome& o : mdp.outcomes(s, a)) possible |= (o.next == next && o.prob > 0.0);
      if (!possible) {
        throw InvalidModel(
            fmt::format("{}: demonstration {}, step {}: {} cannot follow state {} and action {}",
                        where, i, t, next, mdp.state_name(s), mdp.action_name(a)));
      }
    }
  }
}

FiniteMdp state_reward_mdp(const FiniteMdp& mdp, const Eigen::VectorXd& reward) {
  if (reward.size() != mdp.num_states() || !reward.allFinite()) {
    throw InvalidModel(fmt::format(
        "state_reward_mdp: reward has {} entries{}: allowed: {} finite entries (one per state)",
        reward.size(), reward.allFinite() ? "" : ", not all finite", mdp.num_states()));
  }
  mdp::MdpBuilder b(mdp.num_states(), mdp.num_actions());
  b.set_name(mdp.name()).set_gamma(mdp.gamma());
  for (State s = 0; s < mdp.num_states(); ++s) {
    b.set_state_name(s, mdp.state_name(s));
    if (mdp.is_terminal(s)) b.set_terminal(s);
    for (int k = mdp.pair_begin(s); k < mdp.pair_end(s); ++k) {
      for (const mdp::Outcome& o : mdp.pair_outcomes(k)) {
        b.add_transition(s, mdp.pair_action(k), o.prob, o.next, reward(s));
      }
    }
  }
  for (Action a = 0; a < mdp.num_actions(); ++a) b.set_action_name(a, mdp.action_name(a));
  const Eigen::VectorXd& d0 = mdp.start_distribution();
  b.set_start_distribution(std::vector<double>(d0.data(), d0.data() + d0.size()));
  if (mdp.grid()) b.set_grid(*mdp.grid());
  return std::move(b).build();
}

Demonstration sample_trajectory(const FiniteMdp& mdp, const TabularPolicy& policy, State start,
                                int max_states, Rng& rng) {
  if (max_states < 1) {
    throw_invalid_option("sample_trajectory: max_states", std::to_string(max_states), "at least 1");
  }
  if (start < 0 || start >= mdp.num_states()) {
    throw_invalid_option("sample_trajectory: start", std::to_string(start),
                         fmt::format("a state, 0 to {}", mdp.num_states() - 1));
  }
  Demonstration d;
  d.states.reserve(static_cast<std::size_t>(max_states));
  d.actions.reserve(static_cast<std::size_t>(max_states));
  State s = start;
  d.states.push_back(s);
  while (!mdp.is_terminal(s) && d.length() < max_states) {
    const Action a = policy.sample(s, rng);
    const std::span<const mdp::Outcome> outcomes = mdp.outcomes(s, a);
    // s' by inverse CDF over p(·|s,a); the last outcome takes any rounding remainder.
    const double u = uniform01(rng);
    double cumulative = 0.0;
    State next = outcomes.back().next;
    for (const mdp::Outcome& o : outcomes) {
      cumulative += o.prob;
      if (u < cumulative) {
        next = o.next;
        break;
      }
    }
    d.actions.push_back(a);
    d.states.push_back(next);
    s = next;
  }
  return d;
}

std::vector<Demonstration> sample_demonstrations(const FiniteMdp& mdp, const TabularPolicy& policy,
                                                 std::span<const State> starts, int count,
                                                 int max_states, Rng& rng) {
  if (starts.empty()) {
    throw_invalid_option("sample_demonstrations: starts", "none", "at least one state");
  }
  if (count < 1) {
    throw_invalid_option("sample_demonstrations: count", std::to_string(count), "at least 1");
  }
  std::vector<Demonstration> demos;
  demos.reserve(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    const State start = starts[static_cast<std::size_t>(i) % starts.size()];
    demos.push_back(sample_trajectory(mdp, policy, start, max_states, rng));
  }
  return demos;
}

Eigen::VectorXd empirical_start_distribution(int num_states, std::span<const Demonstration> demos) {
  Eigen::VectorXd d0 = Eigen::VectorXd::Zero(num_states);
  if (demos.empty()) return d0;
  for (const Demonstration& d : demos) d0(d.states.front()) += 1.0;
  return d0 / static_cast<double>(demos.size());
}

Eigen::VectorXd state_visit_counts(int num_states, std::span<const Demonstration> demos) {
  Eigen::VectorXd counts = Eigen::VectorXd::Zero(num_states);
  for (const Demonstration& d : demos) {
    for (const State s : d.states) counts(s) += 1.0;
  }
  return counts;
}

FeatureGridworld feature_gridworld(const FeatureGridworldOptions& options) {
  if (!(options.slip >= 0.0 && options.slip <= 0.5)) {
    throw_invalid_option("FeatureGridworldOptions.slip", fmt::format("{}", options.slip),
                         "[0, 0.5]");
  }
  // M: mud; G: the goal; S: a free cell where demonstrations start.
  const std::vector<std::string> rows = {
      "G.........",  //
      "......M...",  //
      "..MM..M...",  //
      "..........",  //
      "MMMMMMMMM.",  //
      "SSSSS.SSS.",  //
      "SSSSS.....",  //
      "SSSSS.MM..",  //
      "SSSSS.....",  //
      "SSSSS.....",  //
  };
  mdp::GridworldMap map;
  map.name = "feature gridworld";
  map.gamma = 1.0;
  map.step_reward = -1.0;
  map.goal_reward = -1.0;
  map.off_grid_reward = -1.0;
  map.wall_reward = -1.0;
  map.slip = options.slip;
  map.uniform_start = true;
  for (const std::string& row : rows) {
    std::string cells = row;
    for (char& c : cells) {
      if (c != 'G') c = '.';
    }
    map.grid.push_back(cells);
  }

  FeatureGridworld world{.mdp = mdp::build_gridworld(map),
                         .features = {},
                         .feature_names = {"step", "mud"},
                         .true_theta = Eigen::Vector2d(-1.0, -3.0),
                         .demo_starts = {},
                         .rows = rows};
  const int cols = static_cast<int>(rows.front().size());
  world.features = Eigen::MatrixXd::Zero(world.mdp.num_states(), 2);
  for (int r = 0; r < static_cast<int>(rows.size()); ++r) {
    for (int c = 0; c < cols; ++c) {
      const State s = r * cols + c;
      const char cell = rows[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
      if (cell == 'G') continue;
      world.features(s, 0) = 1.0;
      if (cell == 'M') world.features(s, 1) = 1.0;
      if (cell == 'S') world.demo_starts.push_back(s);
    }
  }
  return world;
}

}  // namespace rl::tabular
