#include "pomdp/pomdp_format.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "pomdp/embedded_pomdps.hpp"
#include "pomdp/heaven_hell.hpp"
#include "pomdp/problems.hpp"

namespace rl::pomdp {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

const std::string kPomdpDir = std::string(RL_SOURCE_DIR) + "/pomdps/";

// Every number of the two models within `tol`, and the same sizes.
void expect_same_model(const FinitePomdp& a, const FinitePomdp& b, double tol) {
  ASSERT_EQ(a.num_states(), b.num_states());
  ASSERT_EQ(a.num_actions(), b.num_actions());
  ASSERT_EQ(a.num_observations(), b.num_observations());
  EXPECT_NEAR(a.gamma(), b.gamma(), tol);
  for (State s = 0; s < a.num_states(); ++s) {
    EXPECT_NEAR(a.initial_belief()(s), b.initial_belief()(s), tol) << "b0(" << s << ")";
  }
  for (Action act = 0; act < a.num_actions(); ++act) {
    for (State s = 0; s < a.num_states(); ++s) {
      for (State next = 0; next < a.num_states(); ++next) {
        EXPECT_NEAR(a.transition(s, act, next), b.transition(s, act, next), tol)
            << "T(" << next << "|" << s << "," << act << ")";
      }
      for (Observation o = 0; o < a.num_observations(); ++o) {
        EXPECT_NEAR(a.observation(act, s, o), b.observation(act, s, o), tol)
            << "Z(" << o << "|" << s << "," << act << ")";
      }
      EXPECT_NEAR(a.reward(s, act), b.reward(s, act), tol) << "R(" << s << "," << act << ")";
    }
  }
}

void expect_same_names(const FinitePomdp& a, const FinitePomdp& b) {
  EXPECT_EQ(a.state_names(), b.state_names());
  EXPECT_EQ(a.action_names(), b.action_names());
  EXPECT_EQ(a.observation_names(), b.observation_names());
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The preamble of the tiny problems below: 2 states, 2 actions, 2 observations.
const std::string kTiny =
    "discount: 0.9\nvalues: reward\nstates: left right\nactions: stay move\n"
    "observations: dark light\n";

// A tiny problem whose T and O are valid, so that the part under test can be anything else.
const std::string kValidDynamics = "T: * identity\nO: * uniform\n";

FinitePomdp parse(const std::string& text) {
  return parse_pomdp(text, "test.pomdp");
}

// Parses `text` and expects a ParseError at line:column whose message contains `what`.
void expect_error(const std::string& text, int line, int column, const std::string& what) {
  SCOPED_TRACE("text:\n" + text);
  try {
    parse(text);
    ADD_FAILURE() << "no ParseError; expected " << line << ":" << column << ": " << what;
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), "test.pomdp");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.column(), column) << e.what();
    EXPECT_THAT(e.what(), HasSubstr(what));
    const std::string prefix =
        "test.pomdp:" + std::to_string(line) + ":" + std::to_string(column) + ": ";
    EXPECT_THAT(e.what(), StartsWith(prefix));
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "one line: " << e.what();
  }
}

// ---------------------------------------------------------------------------------------------
// The shipped tiger file

TEST(PomdpFormatTiger, FileEqualsTheCodeBuiltTigerEntryByEntry) {
  const FinitePomdp code = tiger();
  for (const FinitePomdp& file : {load_pomdp(kPomdpDir + "tiger.pomdp"), embedded_pomdp("tiger")}) {
    EXPECT_EQ(file.name(), "tiger");
    expect_same_names(file, code);
    expect_same_model(file, code, 1e-15);
  }
  // The numbers of the paper, read from the file (not only equal to the code).
  const FinitePomdp file = embedded_pomdp("tiger");
  const Action listen = *file.find_action("listen");
  const Action open_left = *file.find_action("open-left");
  const Observation hear_left = *file.find_observation("hear-left");
  EXPECT_EQ(file.gamma(), 0.95);
  EXPECT_EQ(file.observation(listen, 0, hear_left), 0.85);
  EXPECT_EQ(file.reward(0, listen), -1.0);
  EXPECT_EQ(file.reward(0, open_left), -100.0);
  EXPECT_EQ(file.reward(1, open_left), 10.0);
  EXPECT_EQ(file.transition(0, open_left, 1), 0.5);
  EXPECT_EQ(file.initial_belief()(0), 0.5);
}

TEST(PomdpFormatTiger, EmbeddedFilesAreTheFilesOnDisk) {
  const std::vector<std::string> names = embedded_pomdp_names();
  EXPECT_THAT(names, ::testing::Contains("tiger"));
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
  std::size_t on_disk = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kPomdpDir)) {
    if (entry.path().extension() == ".pomdp") ++on_disk;
  }
  EXPECT_EQ(names.size(), on_disk);
  for (const std::string& name : names) {
    EXPECT_EQ(embedded_pomdp_text(name), read_text(kPomdpDir + name + ".pomdp")) << name;
    EXPECT_EQ(embedded_pomdp_text(name + ".pomdp"), embedded_pomdp_text(name));
  }
  try {
    embedded_pomdp_text("tigre");
    ADD_FAILURE() << "no InvalidOption";
  } catch (const InvalidOption& e) {
    EXPECT_THAT(e.what(), HasSubstr("pomdp file = tigre: allowed: "));
    EXPECT_THAT(e.what(), HasSubstr("tiger"));
  }
}

// ---------------------------------------------------------------------------------------------
// The other shipped files, against the numbers of their sources

TEST(PomdpFormatShipped, CryingBabyHasTheNumbersOfTheBook) {
  const FinitePomdp p = embedded_pomdp("crying_baby");
  ASSERT_EQ(p.num_states(), 2);
  const State sated = 0;
  const State hungry = 1;
  const Action feed = *p.find_action("feed");
  const Action ignore = *p.find_action("ignore");
  const Action sing = *p.find_action("sing");
  const Observation crying = *p.find_observation("crying");
  EXPECT_EQ(p.gamma(), 0.9);
  EXPECT_EQ(p.transition(hungry, feed, sated), 1.0);
  EXPECT_EQ(p.transition(sated, ignore, hungry), 0.1);
  EXPECT_EQ(p.transition(sated, sing, hungry), 0.1);
  EXPECT_EQ(p.transition(hungry, ignore, hungry), 1.0);
  EXPECT_EQ(p.observation(ignore, hungry, crying), 0.8);
  EXPECT_EQ(p.observation(feed, sated, crying), 0.1);
  EXPECT_EQ(p.observation(sing, hungry, crying), 0.9);
  EXPECT_EQ(p.observation(sing, sated, crying), 0.0);
  EXPECT_EQ(p.reward(hungry, ignore), -10.0);
  EXPECT_EQ(p.reward(hungry, feed), -15.0);
  EXPECT_EQ(p.reward(sated, feed), -5.0);
  EXPECT_EQ(p.reward(sated, sing), -0.5);
  EXPECT_EQ(p.reward(hungry, sing), -10.5);
  EXPECT_EQ(p.reward(sated, ignore), 0.0);
}

TEST(PomdpFormatShipped, Aima4x3HasTheBooksDynamicsSensorAndStart) {
  const FinitePomdp p = embedded_pomdp("aima_4x3");
  ASSERT_EQ(p.num_states(), 12);
  ASSERT_EQ(p.num_actions(), 4);
  ASSERT_EQ(p.num_observations(), 3);
  const auto state = [&](const std::string& name) {
    const auto& names = p.state_names();
    return static_cast<State>(std::find(names.begin(), names.end(), name) - names.begin());
  };
  const Action up = *p.find_action("up");
  const Action right = *p.find_action("right");
  // AIMA §17.1: from (1,1), the plan [Up, Up, Right, Right, Right] reaches (4,3) with
  // probability 0.8^5 + 0.1^4 · 0.8 = 0.32776.
  Eigen::RowVectorXd d = Eigen::RowVectorXd::Zero(12);
  d(state("x1y1")) = 1.0;
  for (Action a : {up, up, right, right, right}) d = d * p.transition(a);
  EXPECT_NEAR(d(state("x4y3")), 0.32776, 1e-12);
  EXPECT_NEAR(p.transition(state("x1y1"), up, state("x1y2")), 0.8, 1e-15);
  EXPECT_NEAR(p.transition(state("x1y1"), up, state("x2y1")), 0.1, 1e-15);
  EXPECT_NEAR(p.transition(state("x3y2"), right, state("x4y2")), 0.8, 1e-15);
  EXPECT_EQ(p.transition(state("x4y3"), up, state("end")), 1.0);
  EXPECT_EQ(p.transition(state("end"), right, state("end")), 1.0);
  // The wall sensor: 1 in the third column, 2 elsewhere, wrong with probability 0.1.
  const Observation one = *p.find_observation("one-wall");
  const Observation two = *p.find_observation("two-walls");
  EXPECT_EQ(p.observation(up, state("x3y1"), one), 0.9);
  EXPECT_EQ(p.observation(up, state("x1y2"), two), 0.9);
  EXPECT_EQ(p.observation(up, state("x1y2"), one), 0.1);
  EXPECT_EQ(p.observation(up, state("end"), *p.find_observation("end")), 1.0);
  EXPECT_EQ(p.reward(state("x2y1"), up), -0.04);
  EXPECT_EQ(p.reward(state("x4y3"), up), 1.0);
  EXPECT_EQ(p.reward(state("x4y2"), right), -1.0);
  EXPECT_EQ(p.reward(state("end"), right), 0.0);
  for (State s = 0; s < 12; ++s) {
    const bool nonterminal = s != state("x4y3") && s != state("x4y2") && s != state("end");
    EXPECT_NEAR(p.initial_belief()(s), nonterminal ? 1.0 / 9.0 : 0.0, 1e-15) << s;
  }
}

TEST(PomdpFormatShipped, HeavenHellFileEqualsTheCodeBuiltModel) {
  const FinitePomdp code = heaven_hell().pomdp;
  const FinitePomdp file = embedded_pomdp("heaven_hell");
  EXPECT_EQ(file.action_names(), code.action_names());
  EXPECT_EQ(file.observation_names(), code.observation_names());
  expect_same_model(file, code, 1e-15);
  EXPECT_EQ(file.state_name(4), "r2c2-L");  // the code's "(2,2) L", which the format cannot name
}

// ---------------------------------------------------------------------------------------------
// Each form of entry, on a 2-state problem, against the numbers written by hand.

TEST(PomdpFormatSyntax, PointEntriesWithNamesAndIndices) {
  const FinitePomdp p = parse(kTiny +
                              "T: stay : left : left 1.0\n"
                              "T: stay : right : right 1\n"
                              "T: move : left : right 0.75\n"
                              "T: move : left : left 0.25\n"
                              "T: 1 : 1 : 0 1.0\n"  // move : right : left
                              "O: * : left : dark 0.9\n"
                              "O: * : left : light 0.1\n"
                              "O: stay : right : light 1.0\n"
                              "O: move : 1 : 1 0.6\n"
                              "O: move : 1 : dark 0.4\n"
                              "R: stay : * : * : * 1\n"
                              "R: move : left : * : * -2.5\n"
                              "R: 1 : 1 : * : * 3e-1\n");
  EXPECT_EQ(p.name(), "test");
  EXPECT_EQ(p.gamma(), 0.9);
  EXPECT_EQ(p.state_names(), (std::vector<std::string>{"left", "right"}));
  EXPECT_EQ(p.action_names(), (std::vector<std::string>{"stay", "move"}));
  EXPECT_EQ(p.observation_names(), (std::vector<std::string>{"dark", "light"}));
  EXPECT_EQ(p.transition(0), Eigen::Matrix2d::Identity());
  EXPECT_EQ(p.transition(1), (Eigen::Matrix2d() << 0.25, 0.75, 1.0, 0.0).finished());
  EXPECT_EQ(p.observation(0), (Eigen::Matrix2d() << 0.9, 0.1, 0.0, 1.0).finished());
  EXPECT_EQ(p.observation(1), (Eigen::Matrix2d() << 0.9, 0.1, 0.4, 0.6).finished());
  EXPECT_EQ(p.rewards(), (Eigen::Matrix2d() << 1.0, -2.5, 1.0, 0.3).finished());
  EXPECT_EQ(p.initial_belief(), Eigen::Vector2d(0.5, 0.5));  // no start: uniform
}

TEST(PomdpFormatSyntax, Rows) {
  const FinitePomdp p = parse(kTiny +
                              "T: stay : left 1 0\n"
                              "T: stay : right\n0 1\n"
                              "T: move : * 0.5 0.5\n"
                              "O: stay : * 0.3 0.7\n"
                              "O: move : left 1 0\n"
                              "O: move : right uniform\n"
                              "R: * : right : * 2 2\n"
                              "R: move : left : right 4 8\n");
  EXPECT_EQ(p.transition(0), Eigen::Matrix2d::Identity());
  EXPECT_EQ(p.transition(1), (Eigen::Matrix2d() << 0.5, 0.5, 0.5, 0.5).finished());
  EXPECT_EQ(p.observation(0), (Eigen::Matrix2d() << 0.3, 0.7, 0.3, 0.7).finished());
  EXPECT_EQ(p.observation(1), (Eigen::Matrix2d() << 1.0, 0.0, 0.5, 0.5).finished());
  // R(left, move) = T(right|left,move) · Σ_o Z(o|right,move) R(move,left,right,o)
  //               = 0.5 · (0.5·4 + 0.5·8) = 3; the other end state, left, has R = 0.
  EXPECT_EQ(p.reward(0, 1), 3.0);
  EXPECT_EQ(p.reward(0, 0), 0.0);
  EXPECT_EQ(p.reward(1, 0), 2.0);
  EXPECT_EQ(p.reward(1, 1), 2.0);
}

TEST(PomdpFormatSyntax, Matrices) {
  const FinitePomdp p = parse(kTiny +
                              "T: stay\n1 0\n0 1\n"
                              "T: move\n0.2 0.8\n0.6 0.4\n"
                              "O: stay\n0.5 0.5\n0.25 0.75\n"
                              "O: move uniform\n"
                              "R: stay : left\n1 2\n3 4\n");
  EXPECT_EQ(p.transition(1), (Eigen::Matrix2d() << 0.2, 0.8, 0.6, 0.4).finished());
  EXPECT_EQ(p.observation(0), (Eigen::Matrix2d() << 0.5, 0.5, 0.25, 0.75).finished());
  EXPECT_EQ(p.observation(1), (Eigen::Matrix2d() << 0.5, 0.5, 0.5, 0.5).finished());
  // R: stay : left is the matrix R(stay, left, s', o); staying in left, s' = left:
  // R(left, stay) = Σ_o Z(o|left,stay) R(stay,left,left,o) = 0.5·1 + 0.5·2 = 1.5.
  EXPECT_EQ(p.reward(0, 0), 1.5);
  EXPECT_EQ(p.reward(1, 0), 0.0);
}

TEST(PomdpFormatSyntax, IdentityUniformAndReset) {
  const FinitePomdp p = parse(
      "discount: 0.5\nstates: a b c\nactions: stay go back\nobservations: 1\n"
      "start: 0.2 0.3 0.5\n"
      "T: * identity\n"
      "T: go uniform\n"
      "T: back : b reset\n"
      "T: back : c uniform\n"
      "O: * uniform\n");
  EXPECT_EQ(p.transition(0), Eigen::Matrix3d::Identity());
  EXPECT_EQ(p.transition(1), Eigen::Matrix3d::Constant(1.0 / 3.0));
  EXPECT_EQ(p.transition(2),
            (Eigen::Matrix3d() << 1, 0, 0, 0.2, 0.3, 0.5, 1.0 / 3, 1.0 / 3, 1.0 / 3).finished());
  EXPECT_EQ(p.observation(2), Eigen::Vector3d::Ones());  // one observation, named "0"
  EXPECT_EQ(p.observation_names(), std::vector<std::string>{"0"});
}

TEST(PomdpFormatSyntax, WildcardsAndLaterEntriesOverwriteEarlierOnes) {
  const FinitePomdp p = parse(kTiny +
                              "T: * : * : * 0.5\n"
                              "T: move : left : left 0\n"
                              "T: move : left : right 1.0\n"
                              "O: * : * : * 0.5\n"
                              "R: * : * : * : * 7\n"
                              "R: move : * : * : * -1\n"
                              "R: move : right : left : dark 100\n");
  EXPECT_EQ(p.transition(0), Eigen::Matrix2d::Constant(0.5));
  EXPECT_EQ(p.transition(1), (Eigen::Matrix2d() << 0.0, 1.0, 0.5, 0.5).finished());
  EXPECT_EQ(p.observation(1), Eigen::Matrix2d::Constant(0.5));
  EXPECT_EQ(p.reward(0, 0), 7.0);
  EXPECT_EQ(p.reward(1, 0), 7.0);
  EXPECT_EQ(p.reward(0, 1), -1.0);  // only s' = right is reached, where R = -1
  // From right with move: s' = left (T = 0.5) has R = 100 for dark and -1 for light; s' = right
  // (T = 0.5) has -1: 0.5·(0.5·100 + 0.5·(-1)) + 0.5·(-1) = 24.75 - 0.5 = 24.25.
  EXPECT_EQ(p.reward(1, 1), 24.25);
}

TEST(PomdpFormatSyntax, NamesAndIndicesAreTheSameAndCountsNameByNumber) {
  const FinitePomdp by_name = parse(kTiny +
                                    "T: stay : left : left 1\nT: stay : right : right 1\n"
                                    "T: move : left : right 1\nT: move : right : left 1\n"
                                    "O: stay : left : dark 1\nO: stay : right : light 1\n"
                                    "O: move : * : dark 0.5\nO: move : * : light 0.5\n"
                                    "R: move : right : * : * 5\n");
  const FinitePomdp by_index = parse(
      "discount: 0.9\nvalues: reward\nstates: 2\nactions: 2\nobservations: 2\n"
      "T: 0 : 0 : 0 1\nT: 0 : 1 : 1 1\nT: 1 : 0 : 1 1\nT: 1 : 1 : 0 1\n"
      "O: 0 : 0 : 0 1\nO: 0 : 1 : 1 1\nO: 1 : * : 0 0.5\nO: 1 : * : 1 0.5\n"
      "R: 1 : 1 : * : * 5\n");
  expect_same_model(by_name, by_index, 0.0);
  EXPECT_EQ(by_index.state_names(), (std::vector<std::string>{"0", "1"}));
  EXPECT_EQ(by_index.action_names(), (std::vector<std::string>{"0", "1"}));
  EXPECT_EQ(by_name.reward(1, 1), 5.0);
}

TEST(PomdpFormatSyntax, ValuesCostNegatesEveryReward) {
  const FinitePomdp p = parse(
      "discount: 0.9\nvalues: cost\nstates: left right\nactions: stay move\n"
      "observations: dark light\n" +
      kValidDynamics +
      "R: stay : * : * : * 2\n"
      "R: move : left : left 1 3\n"      // a row: −(0.5·1 + 0.5·3) = −2
      "R: move : right\n0 0\n-4 -4\n");  // a matrix: stays in right, −(−4) = 4
  EXPECT_EQ(p.reward(0, 0), -2.0);
  EXPECT_EQ(p.reward(1, 0), -2.0);
  EXPECT_EQ(p.reward(0, 1), -2.0);
  EXPECT_EQ(p.reward(1, 1), 4.0);
}

TEST(PomdpFormatSyntax, StartForms) {
  const std::string preamble =
      "discount: 0.9\nvalues: reward\nstates: a b c\nactions: x\nobservations: o\n";
  const std::string entries = "T: x identity\nO: x uniform\n";
  const auto start = [&](const std::string& line) {
    return parse(preamble + line + "\n" + entries).initial_belief();
  };
  EXPECT_EQ(start(""), Eigen::Vector3d::Constant(1.0 / 3.0));
  EXPECT_EQ(start("start: uniform"), Eigen::Vector3d::Constant(1.0 / 3.0));
  EXPECT_EQ(start("start: 0.2 0.3 0.5"), Eigen::Vector3d(0.2, 0.3, 0.5));
  EXPECT_EQ(start("start: b"), Eigen::Vector3d(0, 1, 0));
  EXPECT_EQ(start("start: 2"), Eigen::Vector3d(0, 0, 1));  // one whole number: a state index
  EXPECT_EQ(start("start include: a c"), Eigen::Vector3d(0.5, 0, 0.5));
  EXPECT_EQ(start("start include: 1"), Eigen::Vector3d(0, 1, 0));
  EXPECT_EQ(start("start exclude: a"), Eigen::Vector3d(0, 0.5, 0.5));
  EXPECT_EQ(start("start exclude: 0 c"), Eigen::Vector3d(0, 1, 0));
  // With one state, a single number is the probability list.
  EXPECT_EQ(parse("discount: 1\nstates: 1\nactions: 1\nobservations: 1\nstart: 1.0\n"
                  "T: 0 identity\nO: 0 uniform\n")
                .initial_belief(),
            Eigen::VectorXd::Ones(1));
}

TEST(PomdpFormatSyntax, FreeLayoutCommentsAndNumbers) {
  // Line breaks are spaces; ':' and '*' need no spaces around them; '#' comments anywhere.
  const FinitePomdp a = parse(
      "# a comment\ndiscount:9e-1 values:reward states:left right actions:stay move "
      "observations:dark light # the preamble\n"
      "T:*identity O:stay:*:dark 1.0E0 O:stay:*:light 0 O:move uniform\n"
      "R:*:*:*:* +2.5E-1 R:move:left:right:* -1.\n");
  EXPECT_EQ(a.gamma(), 0.9);
  EXPECT_EQ(a.observation(0), (Eigen::Matrix2d() << 1, 0, 1, 0).finished());
  EXPECT_EQ(a.reward(0, 0), 0.25);
  EXPECT_EQ(a.reward(0, 1), 0.25);  // move stays in left: R(move,left,right,·) is not reached
  EXPECT_EQ(a.reward(1, 1), 0.25);
  // Tabs, CR LF line ends, a file without a final line break.
  const FinitePomdp b = parse(
      "discount:\t0.9\r\nstates: left right\r\nactions: stay move\r\n"
      "observations: dark light\r\nT: * identity\r\nO: * uniform");
  EXPECT_EQ(b.transition(1), Eigen::Matrix2d::Identity());
  EXPECT_EQ(b.rewards(), Eigen::Matrix2d::Zero());  // `values:` is optional: reward
  // Numbers without a digit on one side of the point.
  const FinitePomdp c = parse(kTiny + "start: .25 .75\nT: * identity\nO: * : * 1. 0\n");
  EXPECT_EQ(c.initial_belief(), Eigen::Vector2d(0.25, 0.75));
  EXPECT_EQ(c.observation(1), (Eigen::Matrix2d() << 1, 0, 1, 0).finished());
}

// ---------------------------------------------------------------------------------------------
// The reward reduction

TEST(PomdpFormatRewards, ReductionOverEndStateAndObservationMatchesAHandComputation) {
  // One action `go` from s0: T(s0|s0) = 0.2, T(s1|s0) = 0.8; from s1 it stays.
  // Z(o|s0) = (0.7, 0.3), Z(o|s1) = (0.1, 0.9) for o = (beep, quiet).
  // R(go, s0, s', o):  s' = s0: (10, -10)   s' = s1: (4, 0) (the point entry overwrites the
  // row's 2 with 4 for beep).
  //   R(s0) = 0.2·(0.7·10 + 0.3·(−10)) + 0.8·(0.1·4 + 0.9·0) = 0.2·4 + 0.8·0.4 = 1.12.
  // R(go, s1, ·, ·) is the matrix [[100, 100], [1, 3]]; from s1 only s' = s1 is reached:
  //   R(s1) = 0.1·1 + 0.9·3 = 2.8 (the 100s of the unreachable s' = s0 do not count).
  const FinitePomdp p = parse(
      "discount: 0.9\nstates: s0 s1\nactions: go\nobservations: beep quiet\n"
      "T: go\n0.2 0.8\n0 1\n"
      "O: go\n0.7 0.3\n0.1 0.9\n"
      "R: go : s0 : s0 10 -10\n"
      "R: go : s0 : s1 2 0\n"
      "R: go : s0 : s1 : beep 4\n"
      "R: go : s1\n100 100\n1 3\n");
  EXPECT_NEAR(p.reward(0, 0), 1.12, 1e-15);
  EXPECT_NEAR(p.reward(1, 0), 2.8, 1e-15);
}

// ---------------------------------------------------------------------------------------------
// Writing

TEST(PomdpFormatWrite, RoundTripOfTigerAndOfEveryShippedFile) {
  const FinitePomdp code = tiger();
  const std::string text = write_pomdp(code);
  const FinitePomdp back = parse_pomdp(text, "tiger.pomdp");
  expect_same_names(back, code);
  expect_same_model(back, code, 1e-15);
  EXPECT_THAT(text, HasSubstr("R: listen : tiger-left : * : * -1\n"));
  EXPECT_THAT(text, HasSubstr("states: tiger-left tiger-right\n"));

  for (const std::string& name : embedded_pomdp_names()) {
    SCOPED_TRACE(name);
    const FinitePomdp original = embedded_pomdp(name);
    const FinitePomdp again = parse_pomdp(write_pomdp(original), name + ".pomdp");
    expect_same_names(again, original);
    expect_same_model(again, original, 1e-15);
    EXPECT_EQ(write_pomdp(again), write_pomdp(original));  // a fixed point
  }
}

TEST(PomdpFormatWrite, NumberedNamesAreWrittenAsACountAndOddNamesAreRefused) {
  const FinitePomdp numbered =
      parse("discount: 0.5\nstates: 3\nactions: 1\nobservations: 2\nT: * uniform\nO: * uniform\n");
  EXPECT_THAT(write_pomdp(numbered), HasSubstr("states: 3\nactions: 1\nobservations: 2\n"));

  PomdpBuilder b(1, 1, 1);
  b.set_transition(0, 0, 0, 1.0).set_observation(0, 0, 0, 1.0);
  b.set_state_name(0, "(2,2) L");
  try {
    write_pomdp(b.build());
    ADD_FAILURE() << "no InvalidModel";
  } catch (const InvalidModel& e) {
    EXPECT_THAT(e.what(), HasSubstr("state 0 name '(2,2) L' cannot be written"));
  }
  b.set_state_name(0, "start");
  EXPECT_THROW(write_pomdp(b.build()), InvalidModel);  // a word of the format
  PomdpBuilder twice(2, 1, 1);
  twice.set_transition(0, 0, 0, 1.0).set_transition(1, 0, 1, 1.0);
  twice.set_observation(0, 0, 0, 1.0).set_observation(0, 1, 0, 1.0);
  twice.set_state_name(0, "x").set_state_name(1, "x");
  try {
    write_pomdp(twice.build());
    ADD_FAILURE() << "no InvalidModel";
  } catch (const InvalidModel& e) {
    EXPECT_THAT(e.what(), HasSubstr("states 0 and 1 are both named 'x'"));
  }
}

// ---------------------------------------------------------------------------------------------
// Errors, each with its line and column

TEST(PomdpFormatErrors, UnknownKeywords) {
  expect_error("discont: 0.9\n", 1, 1, "unknown keyword 'discont'; known: discount, values");
  expect_error("discount: 0.9\nstates: a b\nactoins: 2\n", 3, 1, "unknown keyword 'actoins'");
  expect_error(kTiny + kValidDynamics + "Q: stay identity\n", 8, 1,
               "unknown keyword 'Q'; expected T:, O: or R:");
  expect_error(kTiny + "T: stay identity\n  discount: 0.5\n", 7, 3,
               "'discount:' must come before the first T:, O: or R: entry");
  expect_error(kTiny + "T: stay identity\nstart: uniform\n", 7, 1,
               "'start:' must come after the preamble and before the first T:, O: or R: entry");
  expect_error("discount: 0.9\nvalues: rewards\n", 2, 9, "expected reward or cost after 'values:'");
  expect_error("discount 0.9\n", 1, 10, "expected ':' after 'discount', found '0.9'");
}

TEST(PomdpFormatErrors, NamesThatAreNotDeclared) {
  expect_error(kTiny + "T: jump identity\n", 6, 4,
               "unknown action 'jump'; the actions are stay, move");
  expect_error(kTiny + "T: stay : up 1 0\n", 6, 11,
               "unknown state 'up'; the states are left, right");
  expect_error(kTiny + kValidDynamics + "R: stay : left : left : dim 1\n", 8, 25,
               "unknown observation 'dim'; the observations are dark, light");
  expect_error("discount: 0.9\nstates: 3\nactions: 1\nobservations: 1\nT: 0 : a : 0 1\n", 5, 8,
               "unknown state 'a'; the states are numbered 0 .. 2");
  expect_error(kTiny + "T: uniform\n", 6, 4,
               "expected an action (an action name, an index 0 .. 1 or *), found the keyword "
               "'uniform'");
}

TEST(PomdpFormatErrors, IndicesOutOfRange) {
  expect_error(kTiny + "T: 2 identity\n", 6, 4,
               "action index 2 is out of range: there are 2 actions, numbered 0 .. 1");
  expect_error(kTiny + "O: stay : 0 : 7 1\n", 6, 15, "observation index 7 is out of range");
  expect_error("discount: 0.9\nstates: 1\nactions: 1\nobservations: 1\nT: 0 : 1 : 0 1\n", 5, 8,
               "state index 1 is out of range: there is 1 state, numbered 0 .. 0");
  expect_error(kTiny + "T: 1.5 identity\n", 6, 4, "found '1.5'");
}

TEST(PomdpFormatErrors, RowsAndMatricesOfTheWrongLength) {
  expect_error(kTiny + "T: stay : left 1 0 0\n", 6, 20,
               "too many numbers: 'T: stay : left' takes 2 probabilities (one per end state), or "
               "uniform, or reset; this is number 3");
  expect_error(kTiny + "T: stay : left 1\nT: move identity\n", 7, 1,
               "too few numbers: 'T: stay : left' takes 2 probabilities (one per end state), or "
               "uniform, or reset; found 1");
  expect_error(kTiny + "T: stay\n1 0\n0\n", 9, 1,
               "too few numbers: 'T: stay' takes 4 probabilities (2 rows of 2), or identity, or "
               "uniform; found 3");
  expect_error(kTiny + "T: * identity\nO: stay identity\n", 7, 9,
               "'O: stay' takes 4 probabilities (2 rows of 2, one row per end state), or uniform; "
               "found 'identity'");
  expect_error(kTiny + kValidDynamics + "R: stay : left : right 1 2 3\n", 8, 28,
               "too many numbers: 'R: stay : left : right' takes 2 numbers (one per observation)");
  expect_error(kTiny + kValidDynamics + "R: stay : left : right : dark 1 2\n", 8, 33,
               "'R: stay : left : right : dark' takes one number; found another");
  expect_error(kTiny + kValidDynamics + "R: stay 1\n", 8, 9,
               "expected ':' and a start state after 'R: stay', found '1'");
  expect_error("discount: 0.9\nstates: a b c\nactions: x\nobservations: o\nstart: 0.5 0.5\n", 6, 1,
               "'start:' takes 3 probabilities (one per state), `uniform`, a state name or "
               "index, found 2 numbers");
}

TEST(PomdpFormatErrors, MissingPreambleItems) {
  expect_error("", 1, 1, "the preamble has no 'discount:'");
  expect_error("# only a comment\n", 2, 1, "the preamble has no 'discount:'");
  expect_error("discount: 0.9\nactions: 2\nobservations: 2\nT: * identity\n", 4, 1,
               "the preamble has no 'states:'; a .POMDP file gives discount:, states:, actions: "
               "and observations: before start:, T:, O: and R:");
  expect_error("discount: 0.9\nstates: 2\nobservations: 2\nstart: uniform\n", 4, 1,
               "the preamble has no 'actions:'");
  expect_error("discount: 0.9\nstates: 2\nactions: 2\n", 4, 1,
               "the preamble has no 'observations:'");
  expect_error("discount: 0.9\ndiscount: 0.8\n", 2, 1,
               "'discount:' is given twice (first on line 1)");
  expect_error("discount: 0.9\nstates: a b a\n", 2, 13,
               "state 'a' is declared twice (it is state 0)");
  expect_error("discount: 0.9\nstates: 0\n", 2, 9, "expected the number of states");
  expect_error("discount: 0.9\nstates: uniform\n", 2, 9,
               "(a word of the format, which cannot name a state)");
  expect_error("discount: 0.9\nstates: a b.c\n", 2, 11, "'b.c' is not a name");
  expect_error("discount: 0.9\nstates: 5000\nactions: 1\nobservations: 1\n", 2, 1,
               "more than the 10000000 allowed");
}

TEST(PomdpFormatErrors, BadNumbers) {
  expect_error("discount: 0.9x\n", 1, 11,
               "bad number '0.9x' for discount; expected a number like 1, 0.85, -1 or 1e-3");
  expect_error("discount: 1.5\n", 1, 11, "discount '1.5' is outside [0, 1]");
  expect_error(kTiny + "T: stay : left : left 1e400\n", 6, 23, "out of range");
  expect_error(kTiny + "T: stay : left : left nan\n", 6, 23, "bad number 'nan'");
  expect_error(kTiny + "T: stay : left : left 1.5\n", 6, 23,
               "probability '1.5' for 'T: stay : left : left' is outside [0, 1]");
  expect_error(kTiny + "T: stay : left -0.5 1.5\n", 6, 16, "probability '-0.5'");
  expect_error(kTiny + kValidDynamics + "R: * : * : * : * --1\n", 8, 18, "bad number '--1'");
  expect_error(kTiny + "start include: *\n", 6, 16, "'*' is not allowed here");
  expect_error(kTiny + "start exclude: left right\n", 6, 16, "excludes every state");
}

TEST(PomdpFormatErrors, InvalidModelsComeFromTheBuilderWithTheFileName) {
  try {
    parse(kTiny +
          "T: stay : left 0.5 0.4\nT: stay : right 0 1\nT: move identity\n"
          "O: * uniform\n");
    ADD_FAILURE() << "no InvalidModel";
  } catch (const InvalidModel& e) {
    EXPECT_EQ(std::string(e.what()), "test.pomdp: T(·|s=left, a=stay) sums to 0.9, not 1");
  }
  EXPECT_THROW(parse(kTiny + "T: * identity\n"), InvalidModel);  // Z is 0 everywhere
  EXPECT_THROW(parse(kTiny + "start: 0.5 0.6\n" + kValidDynamics), InvalidModel);
}

TEST(PomdpFormatErrors, AFileThatCannotBeOpenedIsOneErrorNamingThePath) {
  const std::string path = kPomdpDir + "no-such-problem.pomdp";
  try {
    load_pomdp(path);
    ADD_FAILURE() << "no ParseError";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line(), 0);
    EXPECT_EQ(e.column(), 0);
    EXPECT_EQ(std::string(e.what()),
              path + ": cannot open the .POMDP file (No such file or directory)");
  }
  try {
    load_pomdp(kPomdpDir);
    ADD_FAILURE() << "no ParseError";
  } catch (const ParseError& e) {
    EXPECT_THAT(e.what(), HasSubstr("this is a directory, not a .POMDP file"));
  }
  try {
    load_pomdp(kPomdpDir + "tiger.pomdp");
  } catch (const std::exception& e) {
    ADD_FAILURE() << e.what();
  }
}

}  // namespace
}  // namespace rl::pomdp
