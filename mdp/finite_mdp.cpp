// FiniteMdp accessors and MdpBuilder: validation and packing into compressed sparse rows.
#include "mdp/finite_mdp.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <utility>

#include <fmt/format.h>

namespace rl::mdp {

namespace {

constexpr double kProbTolerance = 1e-9;

// "state 3 (s3)" / "action 1 (right)": the index and the name, as every error message shows them.
std::string state_label(State s, const std::vector<std::string>& names) {
  return fmt::format("state {} ({})", s, names[static_cast<std::size_t>(s)]);
}
std::string action_label(Action a, const std::vector<std::string>& names) {
  return fmt::format("action {} ({})", a, names[static_cast<std::size_t>(a)]);
}

void check_index(const char* where, const char* what, int index, int size) {
  if (index < 0 || index >= size) {
    throw InvalidModel(fmt::format("{}: {} {} is out of range [0, {})", where, what, index, size));
  }
}

std::string join_actions(std::span<const Action> actions) {
  if (actions.empty()) return "none";
  std::string out;
  for (Action a : actions) {
    if (!out.empty()) out += ", ";
    out += std::to_string(a);
  }
  return out;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// GridLayout

GridLayout::GridLayout(int rows_, int cols_) : rows(rows_), cols(cols_) {
  if (rows_ < 0 || cols_ < 0) {
    throw InvalidModel(fmt::format("grid layout: size {}x{} is negative", rows_, cols_));
  }
  const auto cells = static_cast<std::size_t>(rows_) * static_cast<std::size_t>(cols_);
  cell_state.assign(cells, -1);
  wall.assign(cells, false);
  cell_label.assign(cells, "");
}

// ---------------------------------------------------------------------------------------------
// FiniteMdp

int FiniteMdp::pair_index(State s, Action a) const {
  if (s < 0 || s >= num_states()) return -1;
  const std::span<const Action> legal = legal_actions(s);
  const auto it = std::lower_bound(legal.begin(), legal.end(), a);
  if (it == legal.end() || *it != a) return -1;
  return pair_begin(s) + static_cast<int>(it - legal.begin());
}

bool FiniteMdp::is_legal(State s, Action a) const {
  return pair_index(s, a) >= 0;
}

std::span<const Outcome> FiniteMdp::outcomes(State s, Action a) const {
  check_index("outcomes", "state", s, num_states());
  const int k = pair_index(s, a);
  if (k < 0) {
    throw InvalidModel(fmt::format("outcomes: action {} is not legal in {} (legal actions: {})", a,
                                   state_label(s, state_names_), join_actions(legal_actions(s))));
  }
  return pair_outcomes(k);
}

double FiniteMdp::expected_reward(State s, Action a) const {
  check_index("expected_reward", "state", s, num_states());
  const int k = pair_index(s, a);
  if (k < 0) {
    throw InvalidModel(
        fmt::format("expected_reward: action {} is not legal in {} (legal actions: {})", a,
                    state_label(s, state_names_), join_actions(legal_actions(s))));
  }
  return pair_reward(k);
}

// ---------------------------------------------------------------------------------------------
// MdpBuilder: setters check indices at once; everything else is checked in build().

MdpBuilder::MdpBuilder(int num_states, int num_actions)
    : num_states_(num_states), num_actions_(num_actions) {
  if (num_states < 0) {
    throw InvalidModel(fmt::format("MdpBuilder: num_states {} is negative", num_states));
  }
  if (num_actions < 0) {
    throw InvalidModel(fmt::format("MdpBuilder: num_actions {} is negative", num_actions));
  }
  state_names_.reserve(static_cast<std::size_t>(num_states));
  for (State s = 0; s < num_states; ++s) state_names_.push_back("s" + std::to_string(s));
  action_names_.reserve(static_cast<std::size_t>(num_actions));
  for (Action a = 0; a < num_actions; ++a) action_names_.push_back("a" + std::to_string(a));
  terminal_.assign(static_cast<std::size_t>(num_states), false);
}

MdpBuilder& MdpBuilder::set_name(std::string name) {
  name_ = std::move(name);
  return *this;
}

MdpBuilder& MdpBuilder::set_state_name(State s, std::string name) {
  check_index("set_state_name", "state", s, num_states_);
  state_names_[static_cast<std::size_t>(s)] = std::move(name);
  return *this;
}

MdpBuilder& MdpBuilder::set_action_name(Action a, std::string name) {
  check_index("set_action_name", "action", a, num_actions_);
  action_names_[static_cast<std::size_t>(a)] = std::move(name);
  return *this;
}

MdpBuilder& MdpBuilder::set_terminal(State s, bool terminal) {
  check_index("set_terminal", "state", s, num_states_);
  terminal_[static_cast<std::size_t>(s)] = terminal;
  return *this;
}

MdpBuilder& MdpBuilder::add_transition(State s, Action a, double prob, State next, double reward) {
  check_index("add_transition", "state", s, num_states_);
  check_index("add_transition", "action", a, num_actions_);
  // prob, next and reward are checked in build(), where the message can name the pair.
  entries_.push_back(Entry{s, a, prob, next, reward});
  return *this;
}

MdpBuilder& MdpBuilder::set_start(State s) {
  check_index("set_start", "state", s, num_states_);
  std::vector<double> d0(static_cast<std::size_t>(num_states_), 0.0);
  d0[static_cast<std::size_t>(s)] = 1.0;
  start_ = std::move(d0);
  return *this;
}

MdpBuilder& MdpBuilder::set_start_distribution(std::vector<double> d0) {
  start_ = std::move(d0);  // checked in build()
  return *this;
}

MdpBuilder& MdpBuilder::set_gamma(double gamma) {
  if (!(gamma >= 0.0 && gamma <= 1.0)) {
    throw InvalidModel(fmt::format("set_gamma: gamma {} is out of range [0, 1]", gamma));
  }
  gamma_ = gamma;
  return *this;
}

MdpBuilder& MdpBuilder::set_grid(GridLayout grid) {
  grid_ = std::move(grid);  // checked in build()
  return *this;
}

namespace {

// Checks the sizes and indices of a grid layout; fills state_cell from cell_state when empty.
GridLayout checked_grid(GridLayout grid, int num_states) {
  if (grid.rows < 0 || grid.cols < 0) {
    throw InvalidModel(fmt::format("grid layout: size {}x{} is negative", grid.rows, grid.cols));
  }
  const auto cells = static_cast<std::size_t>(grid.rows) * static_cast<std::size_t>(grid.cols);
  auto check_size = [&](const char* field, std::size_t size, std::size_t expected) {
    if (size != expected) {
      throw InvalidModel(
          fmt::format("grid layout: {} has {} entries, expected {}", field, size, expected));
    }
  };
  check_size("cell_state", grid.cell_state.size(), cells);
  check_size("wall", grid.wall.size(), cells);
  check_size("cell_label", grid.cell_label.size(), cells);
  for (std::size_t c = 0; c < cells; ++c) {
    const State s = grid.cell_state[c];
    if (s < -1 || s >= num_states) {
      throw InvalidModel(fmt::format("grid layout: cell {} holds state {}, expected -1 or [0, {})",
                                     c, s, num_states));
    }
  }
  if (grid.state_cell.empty()) {
    grid.state_cell.assign(static_cast<std::size_t>(num_states), -1);
    for (std::size_t c = 0; c < cells; ++c) {
      const State s = grid.cell_state[c];
      if (s >= 0) grid.state_cell[static_cast<std::size_t>(s)] = static_cast<int>(c);
    }
  }
  check_size("state_cell", grid.state_cell.size(), static_cast<std::size_t>(num_states));
  for (State s = 0; s < num_states; ++s) {
    const int c = grid.state_cell[static_cast<std::size_t>(s)];
    if (c < -1 || c >= static_cast<int>(cells)) {
      throw InvalidModel(fmt::format(
          "grid layout: state {} sits in cell {}, expected -1 or [0, {})", s, c, cells));
    }
  }
  return grid;
}

}  // namespace

FiniteMdp MdpBuilder::build() const& {
  return build_from(*this);
}

FiniteMdp MdpBuilder::build() && {
  return build_from(std::move(*this));
}

template <typename Self>
FiniteMdp MdpBuilder::build_from(Self&& self) {
  // Consuming: the builder's own data may be reordered and moved out (see build() &&).
  constexpr bool consume = !std::is_const_v<std::remove_reference_t<Self>>;
  const int num_states = self.num_states_;
  const int num_actions = self.num_actions_;
  const std::vector<bool>& terminal = self.terminal_;
  if (num_states == 0) throw InvalidModel("the model has no states");
  if (num_actions == 0) throw InvalidModel("the model has no actions");

  const auto& snames = self.state_names_;
  const auto& anames = self.action_names_;
  auto pair_label = [&](State s, Action a) {
    return state_label(s, snames) + ", " + action_label(a, anames);
  };

  // Sort the entries by (s, a), keeping the order in which outcomes of one pair were added.
  // Builders that add transitions in state order (most do) skip the sort; a consuming build
  // sorts the builder's own entries instead of a copy.
  const auto by_pair = [](const Entry& x, const Entry& y) {
    return x.s != y.s ? x.s < y.s : x.a < y.a;
  };
  std::vector<Entry> sorted_copy;
  if (!std::is_sorted(self.entries_.begin(), self.entries_.end(), by_pair)) {
    if constexpr (consume) {
      std::stable_sort(self.entries_.begin(), self.entries_.end(), by_pair);
    } else {
      sorted_copy = self.entries_;
      std::stable_sort(sorted_copy.begin(), sorted_copy.end(), by_pair);
    }
  }
  const std::vector<Entry>& entries = sorted_copy.empty() ? self.entries_ : sorted_copy;

  // Check every outcome on its own.
  for (const Entry& e : entries) {
    if (terminal[static_cast<std::size_t>(e.s)]) {
      throw InvalidModel(fmt::format("{} is terminal but has a transition for {}",
                                     state_label(e.s, snames), action_label(e.a, anames)));
    }
    if (!std::isfinite(e.prob)) {
      throw InvalidModel(
          fmt::format("{}: probability {} is not finite", pair_label(e.s, e.a), e.prob));
    }
    if (e.prob < 0.0) {
      throw InvalidModel(
          fmt::format("{}: probability {} is negative", pair_label(e.s, e.a), e.prob));
    }
    if (e.next < 0 || e.next >= num_states) {
      throw InvalidModel(fmt::format("{}: next state {} is out of range [0, {})",
                                     pair_label(e.s, e.a), e.next, num_states));
    }
    if (!std::isfinite(e.reward)) {
      throw InvalidModel(
          fmt::format("{}: reward {} is not finite", pair_label(e.s, e.a), e.reward));
    }
  }

  FiniteMdp mdp;
  mdp.gamma_ = self.gamma_;
  mdp.terminal_ = terminal;
  for (State s = 0; s < num_states; ++s) {
    if (terminal[static_cast<std::size_t>(s)]) mdp.terminal_list_.push_back(s);
  }

  // Pack into CSR: one pass over the sorted entries, a new pair whenever (s, a) changes.
  mdp.outcomes_.reserve(entries.size());
  mdp.state_pair_begin_.assign(static_cast<std::size_t>(num_states) + 1, 0);
  mdp.pair_outcome_begin_.push_back(0);
  std::size_t i = 0;
  for (State s = 0; s < num_states; ++s) {
    mdp.state_pair_begin_[static_cast<std::size_t>(s)] = static_cast<int>(mdp.pair_action_.size());
    while (i < entries.size() && entries[i].s == s) {
      const Action a = entries[i].a;
      double total_prob = 0.0;
      double reward = 0.0;  // r(s,a) = Σ p r  (S&B eq. 3.5)
      for (; i < entries.size() && entries[i].s == s && entries[i].a == a; ++i) {
        const Entry& e = entries[i];
        total_prob += e.prob;
        reward += e.prob * e.reward;
        mdp.outcomes_.push_back(
            Outcome{e.prob, e.next, e.reward,
                    static_cast<bool>(terminal[static_cast<std::size_t>(e.next)])});
      }
      if (!(std::abs(total_prob - 1.0) <= kProbTolerance)) {
        throw InvalidModel(fmt::format("{}: probabilities sum to {:.12g}, expected 1 (within 1e-9)",
                                       pair_label(s, a), total_prob));
      }
      mdp.pair_action_.push_back(a);
      mdp.pair_reward_.push_back(reward);
      mdp.pair_outcome_begin_.push_back(static_cast<int>(mdp.outcomes_.size()));
    }
    if (mdp.state_pair_begin_[static_cast<std::size_t>(s)] ==
            static_cast<int>(mdp.pair_action_.size()) &&
        !terminal[static_cast<std::size_t>(s)]) {
      throw InvalidModel(
          fmt::format("{} is not terminal but has no actions", state_label(s, snames)));
    }
  }
  mdp.state_pair_begin_[static_cast<std::size_t>(num_states)] =
      static_cast<int>(mdp.pair_action_.size());
  if constexpr (consume) {
    // Packed: the transitions are no longer needed (the largest part of a big builder).
    sorted_copy.clear();
    std::vector<Entry>().swap(self.entries_);
  }

  // Start distribution d0: given, or uniform over the non-terminal states.
  mdp.start_ = Eigen::VectorXd::Zero(num_states);
  if (self.start_) {
    const std::vector<double>& d0 = *self.start_;
    if (d0.size() != static_cast<std::size_t>(num_states)) {
      throw InvalidModel(
          fmt::format("start distribution: has {} entries, expected {} (one per state)", d0.size(),
                      num_states));
    }
    double total = 0.0;
    for (State s = 0; s < num_states; ++s) {
      const double p = d0[static_cast<std::size_t>(s)];
      if (!std::isfinite(p)) {
        throw InvalidModel(fmt::format("start distribution: d0({}) = {} is not finite", s, p));
      }
      if (p < 0.0) {
        throw InvalidModel(fmt::format("start distribution: d0({}) = {} is negative", s, p));
      }
      if (p > 0.0 && terminal[static_cast<std::size_t>(s)]) {
        throw InvalidModel(fmt::format("start distribution: d0({}) = {} puts mass on terminal {}",
                                       s, p, state_label(s, snames)));
      }
      total += p;
      mdp.start_[s] = p;
    }
    if (!(std::abs(total - 1.0) <= kProbTolerance)) {
      throw InvalidModel(fmt::format(
          "start distribution: probabilities sum to {:.12g}, expected 1 (within 1e-9)", total));
    }
  } else {
    const int non_terminal = num_states - static_cast<int>(mdp.terminal_list_.size());
    if (non_terminal == 0) {
      throw InvalidModel("start distribution: every state is terminal, there is no start state");
    }
    for (State s = 0; s < num_states; ++s) {
      if (!terminal[static_cast<std::size_t>(s)]) mdp.start_[s] = 1.0 / non_terminal;
    }
  }

  // The last step that can throw; then the names, which every message above may use.
  if (self.grid_) {
    if constexpr (consume) {
      mdp.grid_ = checked_grid(std::move(*self.grid_), num_states);
    } else {
      mdp.grid_ = checked_grid(*self.grid_, num_states);
    }
  }
  if constexpr (consume) {
    mdp.name_ = std::move(self.name_);
    mdp.state_names_ = std::move(self.state_names_);
    mdp.action_names_ = std::move(self.action_names_);
  } else {
    mdp.name_ = self.name_;
    mdp.state_names_ = self.state_names_;
    mdp.action_names_ = self.action_names_;
  }
  return mdp;
}

}  // namespace rl::mdp
