// lesson-control's Figure 6.4 against the book (S&B Example 6.6).
#include "lessons/lesson_control.hpp"

#include <numeric>

#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "mdp/gridworlds.hpp"
#include "mdp/reachability.hpp"

namespace rl::lessons {
namespace {

double mean_of_last(const std::vector<double>& y, std::size_t n) {
  return std::accumulate(y.end() - static_cast<std::ptrdiff_t>(n), y.end(), 0.0) /
         static_cast<double>(n);
}

const std::vector<CliffMethod>& figure() {
  // 20 runs of 500 episodes (the lesson averages 100): enough for the book's picture, about a
  // second of work.
  static const std::vector<CliffMethod> methods = cliff_figure({.runs = 20, .seed = 1});
  return methods;
}

TEST(LessonControlFigure64, QLearningLearnsTheOptimalPathAlongTheCliff) {
  const CliffMethod& q = figure()[1];
  ASSERT_EQ(q.name, "Q-learning");
  // The shortest path from S, by breadth-first search on the model: 13 steps.
  const mdp::FiniteMdp cliff = mdp::cliff_walking();
  const int shortest =
      mdp::steps_to_terminal(cliff)[static_cast<std::size_t>(q.common_path.states.front())];
  EXPECT_EQ(shortest, 13);
  ASSERT_TRUE(q.has_common_path);
  EXPECT_EQ(static_cast<int>(q.common_path.states.size()), shortest);
  EXPECT_EQ(q.common_path.total_reward, -13.0);
}

TEST(LessonControlFigure64, SarsaTakesTheSaferLongerPath) {
  const CliffMethod& sarsa = figure()[0];
  ASSERT_EQ(sarsa.name, "SARSA");
  ASSERT_TRUE(sarsa.has_common_path);
  EXPECT_GT(sarsa.common_path.states.size(), 13u);  // away from the edge, one or two rows up
  EXPECT_TRUE(sarsa.common_path.reached_terminal);
}

TEST(LessonControlFigure64, OnlinePerformanceAsInTheFigure) {
  // Figure 6.4 after the first hundred episodes: SARSA near −25, Q-learning near −50 (its
  // exploratory steps drop it into the cliff), Expected SARSA at least as good as SARSA. Each
  // mean is over 20 runs × 100 episodes; its standard error is about 1, so the bands are wide
  // enough for any seed and narrow enough to catch swapped learners or a wrong target.
  const double sarsa = mean_of_last(figure()[0].mean_rewards, 100);
  const double q = mean_of_last(figure()[1].mean_rewards, 100);
  const double expected = mean_of_last(figure()[2].mean_rewards, 100);
  EXPECT_GT(sarsa, -35.0);
  EXPECT_LT(sarsa, -15.0);
  EXPECT_GT(q, -70.0);
  EXPECT_LT(q, -35.0);
  EXPECT_GT(sarsa - q, 10.0);
  EXPECT_GT(expected, sarsa - 3.0);
}

TEST(LessonControlFigure64, TheSameOnOneAndTwoThreads) {
  const CliffSettings settings{.learners = {"q-learning"}, .runs = 4, .episodes = 50, .seed = 3};
  CliffSettings one = settings;
  one.threads = 1;
  EXPECT_EQ(cliff_figure(one)[0].mean_rewards, cliff_figure(settings)[0].mean_rewards);
}

TEST(LessonControlFigure64, AnUnknownLearnerIsNamed) {
  try {
    cliff_figure({.learners = {"sarsa", "qlearning"}, .runs = 1, .episodes = 1});
    FAIL();
  } catch (const InvalidOption& e) {
    EXPECT_NE(std::string(e.what()).find("qlearning"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("q-learning"), std::string::npos);
  }
}

}  // namespace
}  // namespace rl::lessons
