// FiniteMdp and MdpBuilder: every validation failure with its exact message, the CSR layout,
// r(s,a).
#include "mdp/finite_mdp.hpp"

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

namespace rl::mdp {
namespace {

// Runs f and expects rl::InvalidModel with exactly `message`.
void expect_invalid_model(const std::function<void()>& f, const std::string& message) {
  try {
    f();
    ADD_FAILURE() << "expected rl::InvalidModel(\"" << message << "\"), nothing was thrown";
  } catch (const InvalidModel& e) {
    EXPECT_EQ(std::string(e.what()), message);
  }
}

// 5 states, 3 actions; every non-terminal state has one valid action so that a test can break
// exactly one thing. State 4 is terminal.
MdpBuilder valid_builder() {
  MdpBuilder b(5, 3);
  b.set_action_name(1, "right");
  for (State s = 0; s < 4; ++s) b.add_transition(s, 0, 1.0, s + 1, -1.0);
  b.set_terminal(4);
  return b;
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(MdpBuilder, ValidBuilderBuilds) {
  EXPECT_NO_THROW(valid_builder().build());
}

TEST(MdpBuilder, ProbabilitiesNotSummingToOne) {
  MdpBuilder b = valid_builder();
  b.add_transition(3, 1, 0.4, 0, 0.0).add_transition(3, 1, 0.5, 1, 0.0);
  expect_invalid_model([&] { b.build(); },
                       "state 3 (s3), action 1 (right): probabilities sum to 0.9, expected 1 "
                       "(within 1e-9)");
  MdpBuilder over = valid_builder();
  over.add_transition(2, 2, 0.6, 0, 0.0).add_transition(2, 2, 0.6, 1, 0.0);
  expect_invalid_model([&] { over.build(); },
                       "state 2 (s2), action 2 (a2): probabilities sum to 1.2, expected 1 (within "
                       "1e-9)");
}

TEST(MdpBuilder, SumWithinToleranceIsAccepted) {
  MdpBuilder b = valid_builder();
  b.add_transition(1, 1, 0.5 + 4e-10, 0, 0.0).add_transition(1, 1, 0.5, 2, 0.0);
  EXPECT_NO_THROW(b.build());
  MdpBuilder off = valid_builder();
  off.add_transition(1, 1, 0.5 + 2e-9, 0, 0.0).add_transition(1, 1, 0.5, 2, 0.0);
  expect_invalid_model([&] { off.build(); },
                       "state 1 (s1), action 1 (right): probabilities sum to 1.000000002, "
                       "expected 1 (within 1e-9)");
}

TEST(MdpBuilder, NegativeProbability) {
  MdpBuilder b = valid_builder();
  b.add_transition(0, 2, -0.1, 1, 0.0).add_transition(0, 2, 1.1, 2, 0.0);
  expect_invalid_model([&] { b.build(); },
                       "state 0 (s0), action 2 (a2): probability -0.1 is negative");
}

TEST(MdpBuilder, NonFiniteProbability) {
  MdpBuilder nan = valid_builder();
  nan.add_transition(1, 2, kNaN, 1, 0.0);
  expect_invalid_model([&] { nan.build(); },
                       "state 1 (s1), action 2 (a2): probability nan is not finite");
  MdpBuilder inf = valid_builder();
  inf.add_transition(1, 1, kInf, 1, 0.0);
  expect_invalid_model([&] { inf.build(); },
                       "state 1 (s1), action 1 (right): probability inf is not finite");
}

TEST(MdpBuilder, NextStateOutOfRange) {
  MdpBuilder b = valid_builder();
  b.add_transition(2, 1, 1.0, 7, 0.0);
  expect_invalid_model([&] { b.build(); },
                       "state 2 (s2), action 1 (right): next state 7 is out of range [0, 5)");
  MdpBuilder neg = valid_builder();
  neg.add_transition(0, 2, 1.0, -1, 0.0);
  expect_invalid_model([&] { neg.build(); },
                       "state 0 (s0), action 2 (a2): next state -1 is out of range [0, 5)");
}

TEST(MdpBuilder, NonFiniteReward) {
  MdpBuilder nan = valid_builder();
  nan.add_transition(3, 2, 1.0, 0, kNaN);
  expect_invalid_model([&] { nan.build(); },
                       "state 3 (s3), action 2 (a2): reward nan is not finite");
  MdpBuilder inf = valid_builder();
  inf.add_transition(3, 2, 1.0, 0, -kInf);
  expect_invalid_model([&] { inf.build(); },
                       "state 3 (s3), action 2 (a2): reward -inf is not finite");
}

TEST(MdpBuilder, NonTerminalStateWithoutActions) {
  MdpBuilder b(5, 2);
  for (State s = 0; s < 3; ++s) b.add_transition(s, 0, 1.0, s + 1, 0.0);
  b.set_terminal(3);
  expect_invalid_model([&] { b.build(); }, "state 4 (s4) is not terminal but has no actions");
  MdpBuilder named(2, 1);
  named.set_state_name(0, "start").set_terminal(1);
  expect_invalid_model([&] { named.build(); },
                       "state 0 (start) is not terminal but has no actions");
}

TEST(MdpBuilder, TransitionFromTerminalState) {
  MdpBuilder b = valid_builder();
  b.add_transition(4, 1, 1.0, 0, 0.0);
  expect_invalid_model([&] { b.build(); },
                       "state 4 (s4) is terminal but has a transition for action 1 (right)");
}

TEST(MdpBuilder, EmptyModel) {
  expect_invalid_model([] { MdpBuilder(0, 2).build(); }, "the model has no states");
  expect_invalid_model([] { MdpBuilder(3, 0).build(); }, "the model has no actions");
  expect_invalid_model([] { MdpBuilder(-1, 2); }, "MdpBuilder: num_states -1 is negative");
  expect_invalid_model([] { MdpBuilder(2, -3); }, "MdpBuilder: num_actions -3 is negative");
}

TEST(MdpBuilder, StartDistributionErrors) {
  MdpBuilder size = valid_builder();
  size.set_start_distribution({0.5, 0.5});
  expect_invalid_model([&] { size.build(); },
                       "start distribution: has 2 entries, expected 5 (one per state)");
  MdpBuilder neg = valid_builder();
  neg.set_start_distribution({1.5, -0.5, 0, 0, 0});
  expect_invalid_model([&] { neg.build(); }, "start distribution: d0(1) = -0.5 is negative");
  MdpBuilder nan = valid_builder();
  nan.set_start_distribution({kNaN, 0, 0, 0, 0});
  expect_invalid_model([&] { nan.build(); }, "start distribution: d0(0) = nan is not finite");
  MdpBuilder sum = valid_builder();
  sum.set_start_distribution({0.3, 0.3, 0.3, 0, 0});
  expect_invalid_model([&] { sum.build(); },
                       "start distribution: probabilities sum to 0.9, expected 1 (within 1e-9)");
  MdpBuilder terminal = valid_builder();
  terminal.set_start_distribution({0.5, 0, 0, 0, 0.5});
  expect_invalid_model([&] { terminal.build(); },
                       "start distribution: d0(4) = 0.5 puts mass on terminal state 4 (s4)");
  MdpBuilder terminal_start = valid_builder();
  terminal_start.set_start(4);
  expect_invalid_model([&] { terminal_start.build(); },
                       "start distribution: d0(4) = 1 puts mass on terminal state 4 (s4)");
  MdpBuilder all_terminal(2, 1);
  all_terminal.set_terminal(0).set_terminal(1);
  expect_invalid_model([&] { all_terminal.build(); },
                       "start distribution: every state is terminal, there is no start state");
}

TEST(MdpBuilder, SettersRejectOutOfRangeIndicesAtOnce) {
  MdpBuilder b(5, 3);
  expect_invalid_model([&] { b.set_state_name(5, "x"); },
                       "set_state_name: state 5 is out of range [0, 5)");
  expect_invalid_model([&] { b.set_action_name(-1, "x"); },
                       "set_action_name: action -1 is out of range [0, 3)");
  expect_invalid_model([&] { b.set_terminal(9); }, "set_terminal: state 9 is out of range [0, 5)");
  expect_invalid_model([&] { b.set_start(-2); }, "set_start: state -2 is out of range [0, 5)");
  expect_invalid_model([&] { b.add_transition(5, 0, 1.0, 0, 0.0); },
                       "add_transition: state 5 is out of range [0, 5)");
  expect_invalid_model([&] { b.add_transition(0, 3, 1.0, 0, 0.0); },
                       "add_transition: action 3 is out of range [0, 3)");
  expect_invalid_model([&] { b.set_gamma(1.5); }, "set_gamma: gamma 1.5 is out of range [0, 1]");
  expect_invalid_model([&] { b.set_gamma(kNaN); }, "set_gamma: gamma nan is out of range [0, 1]");
}

TEST(MdpBuilder, GridLayoutIsChecked) {
  MdpBuilder b = valid_builder();
  GridLayout grid(2, 3);
  grid.cell_state[4] = 9;
  b.set_grid(grid);
  expect_invalid_model([&] { b.build(); },
                       "grid layout: cell 4 holds state 9, expected -1 or [0, 5)");
  GridLayout ragged(2, 3);
  ragged.wall.pop_back();
  b.set_grid(ragged);
  expect_invalid_model([&] { b.build(); }, "grid layout: wall has 5 entries, expected 6");
  expect_invalid_model([] { GridLayout(-1, 3); }, "grid layout: size -1x3 is negative");
}

TEST(MdpBuilder, GridStateCellIsDerivedFromCellState) {
  MdpBuilder b = valid_builder();
  GridLayout grid(2, 3);  // states 0..4 in cells 0..4, cell 5 is a wall
  for (int c = 0; c < 5; ++c) grid.cell_state[static_cast<std::size_t>(c)] = c;
  grid.wall[5] = true;
  grid.cell_label[4] = "G";
  b.set_grid(grid);
  const FiniteMdp mdp = b.build();
  ASSERT_TRUE(mdp.grid().has_value());
  EXPECT_EQ(mdp.grid()->state_cell, (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_EQ(mdp.grid()->row_of(4), 1);
  EXPECT_EQ(mdp.grid()->col_of(4), 1);
  EXPECT_EQ(mdp.grid()->cell(1, 2), 5);
  EXPECT_EQ(mdp.grid()->cell_label[4], "G");
}

// A model whose transitions are added out of order, with legal actions differing by state:
//   s0: a2 → {0.25: s1 r=4, 0.75: s2 r=0}, a0 → {1: s0 r=-1}
//   s1: a1 → {0.5: s2 r=1, 0.5: s2 r=3}   (two outcomes with the same next state stay separate)
//   s2: a0 → {0.1: s3 r=10, 0.9: s0 r=-2}
//   s3: terminal
MdpBuilder layout_builder_without_grid() {
  MdpBuilder b(4, 3);
  b.set_name("layout");
  b.add_transition(2, 0, 0.1, 3, 10.0);
  b.add_transition(0, 2, 0.25, 1, 4.0);
  b.add_transition(1, 1, 0.5, 2, 1.0);
  b.add_transition(0, 0, 1.0, 0, -1.0);
  b.add_transition(0, 2, 0.75, 2, 0.0);
  b.add_transition(2, 0, 0.9, 0, -2.0);
  b.add_transition(1, 1, 0.5, 2, 3.0);
  b.set_terminal(3).set_state_name(3, "goal").set_action_name(2, "jump").set_gamma(0.9);
  return b;
}

FiniteMdp layout_model() {
  const MdpBuilder b = layout_builder_without_grid();
  return b.build();
}

// The builder of layout_model() with a 2 × 2 grid, for comparing the two build()s.
MdpBuilder layout_builder() {
  MdpBuilder b = layout_builder_without_grid();
  GridLayout grid(2, 2);
  for (int c = 0; c < 4; ++c) grid.cell_state[static_cast<std::size_t>(c)] = c;
  grid.cell_label[3] = "G";
  b.set_grid(std::move(grid));
  return b;
}

void expect_same_model(const FiniteMdp& a, const FiniteMdp& b) {
  EXPECT_EQ(a.name(), b.name());
  ASSERT_EQ(a.num_states(), b.num_states());
  ASSERT_EQ(a.num_actions(), b.num_actions());
  ASSERT_EQ(a.num_pairs(), b.num_pairs());
  ASSERT_EQ(a.num_outcomes(), b.num_outcomes());
  EXPECT_EQ(a.gamma(), b.gamma());
  EXPECT_EQ(a.start_distribution(), b.start_distribution());
  for (State s = 0; s < a.num_states(); ++s) {
    EXPECT_EQ(a.state_name(s), b.state_name(s));
    EXPECT_EQ(a.is_terminal(s), b.is_terminal(s));
    EXPECT_EQ(a.pair_begin(s), b.pair_begin(s));
  }
  for (Action x = 0; x < a.num_actions(); ++x) EXPECT_EQ(a.action_name(x), b.action_name(x));
  for (int k = 0; k < a.num_pairs(); ++k) {
    EXPECT_EQ(a.pair_action(k), b.pair_action(k));
    EXPECT_EQ(a.pair_reward(k), b.pair_reward(k));
    ASSERT_EQ(a.pair_outcomes(k).size(), b.pair_outcomes(k).size());
    for (std::size_t i = 0; i < a.pair_outcomes(k).size(); ++i) {
      const Outcome& x = a.pair_outcomes(k)[i];
      const Outcome& y = b.pair_outcomes(k)[i];
      EXPECT_TRUE(x.prob == y.prob && x.next == y.next && x.reward == y.reward &&
                  x.terminal == y.terminal);
    }
  }
  ASSERT_EQ(a.grid().has_value(), b.grid().has_value());
  if (a.grid()) {
    EXPECT_EQ(a.grid()->cell_state, b.grid()->cell_state);
    EXPECT_EQ(a.grid()->state_cell, b.grid()->state_cell);
    EXPECT_EQ(a.grid()->cell_label, b.grid()->cell_label);
  }
}

TEST(MdpBuilder, MovingBuildGivesTheSameModel) {
  MdpBuilder b = layout_builder();
  const FiniteMdp copied = b.build();
  expect_same_model(copied, b.build());  // building a copy leaves the builder as it was
  const FiniteMdp moved = std::move(b).build();
  expect_same_model(copied, moved);
  // And it is the model of CsrLayout: pairs (0,0) (0,2) (1,1) (2,0), r(0,2) = 0.25·4 + 0.75·0.
  EXPECT_EQ(moved.pair_action(1), 2);
  EXPECT_DOUBLE_EQ(moved.pair_reward(1), 1.0);
  EXPECT_EQ(moved.state_name(3), "goal");
  EXPECT_EQ(moved.action_name(2), "jump");
  EXPECT_EQ(moved.grid()->state_cell, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(moved.grid()->cell_label[3], "G");
  // A temporary builder builds through the moving overload too.
  expect_same_model(copied, layout_builder().build());
}

TEST(MdpBuilder, MovingBuildNamesTheOffendingPair) {
  MdpBuilder b = valid_builder();
  b.set_state_name(0, "home").add_transition(0, 1, 0.5, 1, 0.0);
  expect_invalid_model([&] { (void)std::move(b).build(); },
                       "state 0 (home), action 1 (right): probabilities sum to 0.5, expected 1 "
                       "(within 1e-9)");
}

TEST(FiniteMdp, CsrLayout) {
  const FiniteMdp mdp = layout_model();
  EXPECT_EQ(mdp.name(), "layout");
  EXPECT_EQ(mdp.num_states(), 4);
  EXPECT_EQ(mdp.num_actions(), 3);
  EXPECT_EQ(mdp.num_pairs(), 4);
  EXPECT_EQ(mdp.num_outcomes(), 7);
  EXPECT_DOUBLE_EQ(mdp.gamma(), 0.9);

  // Pairs sorted by (s, a): (0,0) (0,2) (1,1) (2,0); s3 has none.
  const std::vector<int> begin = {0, 2, 3, 4};
  const std::vector<int> end = {2, 3, 4, 4};
  for (State s = 0; s < 4; ++s) {
    EXPECT_EQ(mdp.pair_begin(s), begin[static_cast<std::size_t>(s)]) << "s=" << s;
    EXPECT_EQ(mdp.pair_end(s), end[static_cast<std::size_t>(s)]) << "s=" << s;
  }
  EXPECT_EQ(mdp.pair_action(0), 0);
  EXPECT_EQ(mdp.pair_action(1), 2);
  EXPECT_EQ(mdp.pair_action(2), 1);
  EXPECT_EQ(mdp.pair_action(3), 0);

  // Outcomes of a pair keep the order in which they were added.
  const auto o02 = mdp.pair_outcomes(1);
  ASSERT_EQ(o02.size(), 2u);
  EXPECT_EQ(o02[0].next, 1);
  EXPECT_DOUBLE_EQ(o02[0].prob, 0.25);
  EXPECT_DOUBLE_EQ(o02[0].reward, 4.0);
  EXPECT_EQ(o02[1].next, 2);
  EXPECT_DOUBLE_EQ(o02[1].prob, 0.75);
  const auto o11 = mdp.outcomes(1, 1);
  ASSERT_EQ(o11.size(), 2u);
  EXPECT_DOUBLE_EQ(o11[0].reward, 1.0);
  EXPECT_DOUBLE_EQ(o11[1].reward, 3.0);
  const auto o20 = mdp.outcomes(2, 0);
  ASSERT_EQ(o20.size(), 2u);
  EXPECT_EQ(o20[0].next, 3);
  EXPECT_TRUE(o20[0].terminal);
  EXPECT_EQ(o20[1].next, 0);
  EXPECT_FALSE(o20[1].terminal);
  EXPECT_EQ(mdp.pair_outcomes(0).data() + 1, mdp.pair_outcomes(1).data());  // contiguous
}

TEST(FiniteMdp, LegalActionsDifferByState) {
  const FiniteMdp mdp = layout_model();
  EXPECT_EQ(std::vector<Action>(mdp.legal_actions(0).begin(), mdp.legal_actions(0).end()),
            (std::vector<Action>{0, 2}));
  EXPECT_EQ(std::vector<Action>(mdp.legal_actions(1).begin(), mdp.legal_actions(1).end()),
            (std::vector<Action>{1}));
  EXPECT_TRUE(mdp.legal_actions(3).empty());
  EXPECT_TRUE(mdp.is_legal(0, 2));
  EXPECT_FALSE(mdp.is_legal(0, 1));
  EXPECT_FALSE(mdp.is_legal(3, 0));
  EXPECT_FALSE(mdp.is_legal(7, 0));
  EXPECT_EQ(mdp.pair_index(0, 2), 1);
  EXPECT_EQ(mdp.pair_index(2, 0), 3);
  EXPECT_EQ(mdp.pair_index(1, 0), -1);
  EXPECT_EQ(mdp.pair_index(-1, 0), -1);
  expect_invalid_model([&] { mdp.outcomes(0, 1); },
                       "outcomes: action 1 is not legal in state 0 (s0) (legal actions: 0, 2)");
  expect_invalid_model([&] { mdp.expected_reward(3, 0); },
                       "expected_reward: action 0 is not legal in state 3 (goal) (legal actions: "
                       "none)");
  expect_invalid_model([&] { mdp.outcomes(4, 0); }, "outcomes: state 4 is out of range [0, 4)");
}

TEST(FiniteMdp, ExpectedRewardsHandComputed) {
  const FiniteMdp mdp = layout_model();
  EXPECT_DOUBLE_EQ(mdp.expected_reward(0, 0), -1.0);
  EXPECT_DOUBLE_EQ(mdp.expected_reward(0, 2), 0.25 * 4.0 + 0.75 * 0.0);  // 1
  EXPECT_DOUBLE_EQ(mdp.expected_reward(1, 1), 0.5 * 1.0 + 0.5 * 3.0);    // 2
  EXPECT_DOUBLE_EQ(mdp.expected_reward(2, 0), 0.1 * 10.0 + 0.9 * -2.0);  // -0.8
  EXPECT_DOUBLE_EQ(mdp.pair_reward(3), -0.8);
}

TEST(FiniteMdp, NamesTerminalsAndDefaultStart) {
  const FiniteMdp mdp = layout_model();
  EXPECT_EQ(mdp.state_name(0), "s0");
  EXPECT_EQ(mdp.state_name(3), "goal");
  EXPECT_EQ(mdp.action_name(1), "a1");
  EXPECT_EQ(mdp.action_name(2), "jump");
  EXPECT_TRUE(mdp.is_terminal(3));
  EXPECT_FALSE(mdp.is_terminal(0));
  ASSERT_EQ(mdp.terminal_states().size(), 1u);
  EXPECT_EQ(mdp.terminal_states()[0], 3);
  // Uniform over the 3 non-terminal states, zero on the terminal one.
  const Eigen::VectorXd& d0 = mdp.start_distribution();
  ASSERT_EQ(d0.size(), 4);
  EXPECT_DOUBLE_EQ(d0[0], 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(d0[1], 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(d0[2], 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(d0[3], 0.0);
  EXPECT_FALSE(mdp.grid().has_value());
}

TEST(FiniteMdp, ExplicitStart) {
  MdpBuilder b = valid_builder();
  EXPECT_EQ(b.set_start(2).build().start_distribution(),
            (Eigen::VectorXd(5) << 0, 0, 1, 0, 0).finished());
  b.set_start_distribution({0.25, 0, 0.75, 0, 0});
  EXPECT_EQ(b.build().start_distribution(), (Eigen::VectorXd(5) << 0.25, 0, 0.75, 0, 0).finished());
}

}  // namespace
}  // namespace rl::mdp
