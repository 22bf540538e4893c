// lesson-irl's sections: the recovered reward against the hidden one, the feature matching of
// both methods, and behaviour cloning against IRL on states the demonstrations never visited.
#include "lessons/lesson_irl.hpp"

#include <cmath>
#include <iostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "lessons/cli/lesson_app.hpp"
#include "lessons/cli/registry.hpp"
#include "lessons/text/style.hpp"
#include "mdp/policy.hpp"

namespace rl::lessons {
namespace {

struct Computed {
  IrlSettings settings;
  IrlProblem problem;
  RecoveredReward recovered;
  FeatureMatching matching;
  CloningComparison cloning;
};

const Computed& computed() {
  static const Computed c = [] {
    const IrlSettings settings;
    IrlProblem problem = make_irl_problem(settings);
    RecoveredReward recovered = recover_reward(problem, settings);
    FeatureMatching matching = feature_matching(problem, recovered, settings);
    CloningComparison cloning = compare_cloning(problem, recovered, settings);
    return Computed{.settings = settings,
                    .problem = std::move(problem),
                    .recovered = std::move(recovered),
                    .matching = std::move(matching),
                    .cloning = std::move(cloning)};
  }();
  return c;
}

TEST(LessonIrl, DemonstrationsComeFromTheStartsAndEndInG) {
  const Computed& c = computed();
  ASSERT_EQ(c.problem.demos.size(), 50u);
  for (const tabular::Demonstration& d : c.problem.demos) {
    EXPECT_TRUE(c.problem.world.mdp.is_terminal(d.states.back()));
    EXPECT_LE(d.length(), 20);  // the longest optimal path: 19 moves, from (5,8)... or less
  }
  EXPECT_EQ(c.problem.visits[99], 0.0);  // (9,9) is never visited
}

TEST(LessonIrl, RecoveredRewardHasTheExpertsPolicy) {
  const Computed& c = computed();
  EXPECT_EQ(c.recovered.history.size(), 300u);
  EXPECT_LT(c.recovered.theta[0], 0.0);
  EXPECT_GT(c.recovered.mud_ratio, 2.0);  // what the demonstrations reveal: 2 < ratio < 4
  EXPECT_LT(c.recovered.mud_ratio, 4.0);
  EXPECT_EQ(c.recovered.states, 99);
  EXPECT_GE(c.recovered.agreeing_states, 95);
  // In units of a step, an ordinary cell costs exactly 1 and a mud cell 1 + ratio.
  EXPECT_NEAR(c.recovered.reward_in_steps[90], -1.0, 1e-12);
  EXPECT_NEAR(c.recovered.reward_in_steps[41], -1.0 - c.recovered.mud_ratio, 1e-12);
  EXPECT_EQ(c.recovered.true_reward[41], -4.0);
}

TEST(LessonIrl, BothMethodsMatchTheFeatures) {
  const Computed& c = computed();
  EXPECT_LT(c.matching.maxent_gap.back(), 0.02);
  EXPECT_GT(c.matching.maxent_gap.front(), 10 * c.matching.maxent_gap.back());
  EXPECT_GT(c.matching.maxent_log_likelihood.back(), c.matching.maxent_log_likelihood.front());
  EXPECT_TRUE(c.matching.projection.converged);
  EXPECT_LE(c.matching.projection.iterations.back().distance, c.settings.epsilon);
}

// By hand: from (9,9) the expert goes up column 9 and along row 3 without touching mud, 18 steps:
// return −18, and G is reached for sure. The clone has never seen (9,9) and walks at random.
TEST(LessonIrl, CloningFailsWhereTheDemonstrationsNeverWent) {
  const Computed& c = computed();
  bool found = false;
  for (const StartComparison& s : c.cloning.starts) {
    if (s.demonstrated) {
      // Along the demonstrations the clone takes only optimal actions: as good as the expert.
      EXPECT_NEAR(s.cloning_return, s.expert_return, 1e-9);
      EXPECT_NEAR(s.cloning_success, 1.0, 1e-9);
      continue;
    }
    // A random walk until a demonstrated cell: measured P(G) 0.38 to 0.82 and 6 to 14 less reward.
    EXPECT_LT(s.cloning_success, 0.9);
    EXPECT_LT(s.cloning_return, s.expert_return - 5.0);
    EXPECT_NEAR(s.irl_return, s.expert_return, 1e-9);
    EXPECT_NEAR(s.irl_success, 1.0, 1e-9);
    if (s.start == 99) {
      found = true;
      EXPECT_NEAR(s.expert_return, -18.0, 1e-9);
      EXPECT_LT(s.cloning_success, 0.5);
    }
  }
  EXPECT_TRUE(found);
  EXPECT_GT(c.cloning.undemonstrated_states, 10);
  EXPECT_LT(c.cloning.mean_cloning_success, c.cloning.mean_irl_success - 0.15);
  EXPECT_NEAR(c.cloning.mean_irl_return, c.cloning.mean_expert_return, 1e-9);
  EXPECT_LT(c.cloning.mean_cloning_return, c.cloning.mean_expert_return - 5.0);
}

// The finite-horizon evaluation against a random walk on the chain worked out by hand: from
// (0,1) a uniform policy reaches G at (0,0) in one step with probability 1/4.
TEST(LessonIrl, FiniteHorizonEvaluationByHand) {
  const Computed& c = computed();
  const mdp::FiniteMdp& mdp = c.problem.world.mdp;
  const FiniteHorizonEvaluation one =
      evaluate_finite_horizon(mdp, mdp::TabularPolicy::uniform(mdp), c.recovered.true_reward, 1);
  EXPECT_NEAR(one.success[1], 0.25, 1e-12);
  EXPECT_NEAR(one.value[1], -1.0, 1e-12);
  EXPECT_NEAR(one.value[41], -4.0, 1e-12);
  EXPECT_EQ(one.success[99], 0.0);
}

TEST(LessonIrl, SameSeedSameNumbers) {
  IrlSettings s;
  s.iterations = 20;
  const IrlProblem a = make_irl_problem(s);
  const IrlProblem b = make_irl_problem(s);
  ASSERT_EQ(a.demos.size(), b.demos.size());
  for (std::size_t i = 0; i < a.demos.size(); ++i) EXPECT_EQ(a.demos[i].states, b.demos[i].states);
  EXPECT_EQ(recover_reward(a, s).theta, recover_reward(b, s).theta);
}

// Runs lesson-irl in-process and returns what it printed on stdout.
std::string run_irl(std::vector<std::string> args, int* exit_code) {
  args.insert(args.begin(), "lesson-irl");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::ostringstream captured;
  std::ostringstream errors;
  std::streambuf* saved = std::cout.rdbuf(captured.rdbuf());
  std::streambuf* saved_err = std::cerr.rdbuf(errors.rdbuf());
  *exit_code = cli::run_lesson("lesson-irl", static_cast<int>(args.size()), argv.data());
  std::cout.rdbuf(saved);
  std::cerr.rdbuf(saved_err);
  return captured.str();
}

void expect_fits(const std::string& text, bool ascii, std::size_t max_lines) {
  std::istringstream in(text);
  std::size_t lines = 0;
  for (std::string line; std::getline(in, line); ++lines) {
    EXPECT_LE(text::display_width(line), 100) << line;
    if (!ascii) continue;
    for (const char ch : line) {
      ASSERT_LT(static_cast<unsigned char>(ch), 128u) << "non-ASCII with --ascii: " << line;
    }
  }
  EXPECT_LE(lines, max_lines);
  EXPECT_GT(lines, 0u);
}

TEST(LessonIrl, OutputFitsOneHundredColumnsAndIsAsciiWithAscii) {
  for (const bool ascii : {false, true}) {
    std::vector<std::string> args = {"--quick", "--color", "never"};
    if (ascii) args.push_back("--ascii");
    int rc = -1;
    const std::string out = run_irl(args, &rc);
    ASSERT_EQ(rc, 0);
    expect_fits(out, ascii, 400);
    EXPECT_NE(out.find("What to notice"), std::string::npos);
  }
  int rc = -1;
  EXPECT_EQ(run_irl({"--horizon", "0"}, &rc), "");
  EXPECT_EQ(rc, 2);
}

TEST(LessonIrl, PreviewIsAFewLines) {
  for (const bool ascii : {false, true}) {
    bool found = false;
    for (const cli::LessonInfo& info : cli::registered_lessons()) {
      if (info.name != "lesson-irl") continue;
      found = true;
      EXPECT_EQ(info.order, 47);
      ASSERT_NE(info.preview, nullptr);
      std::ostringstream printed;
      std::istringstream no_input;
      cli::CommonOptions options;
      options.color = cli::ColorMode::Never;
      options.ascii = ascii;
      cli::Output out(options, printed, no_input);
      info.preview(out);
      expect_fits(printed.str(), ascii, 8);
    }
    EXPECT_TRUE(found);
  }
}

}  // namespace
}  // namespace rl::lessons
