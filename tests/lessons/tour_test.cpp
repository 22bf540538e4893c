// The short guided walk of `tour`: it fits a screen or two, stays within 100 columns, shows every
// lesson with the command that runs it, and prints the same text for the same seed.
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "lessons/cli/registry.hpp"
#include "lessons/text/style.hpp"

namespace {

// Runs tour in-process with `args` and returns what it printed on stdout.
std::string run_tour(std::vector<std::string> args, int* exit_code = nullptr) {
  args.insert(args.begin(), "tour");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::ostringstream captured;
  std::streambuf* saved = std::cout.rdbuf(captured.rdbuf());
  const int rc = rl::cli::run_lesson("tour", static_cast<int>(args.size()), argv.data());
  std::cout.rdbuf(saved);
  if (exit_code != nullptr) *exit_code = rc;
  return captured.str();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

class TourWalk : public ::testing::TestWithParam<bool> {};

TEST_P(TourWalk, FitsAScreenOrTwoWithinOneHundredColumns) {
  std::vector<std::string> args = {"--color", "never"};
  if (GetParam()) args.push_back("--ascii");
  int rc = -1;
  const std::string out = run_tour(args, &rc);
  ASSERT_EQ(rc, 0);
  const std::vector<std::string> lines = lines_of(out);
  // About ten lines a lesson.
  EXPECT_LE(lines.size(), 10u * rl::cli::registered_lessons().size())
      << "the walk should fit a screen or two";
  for (const std::string& line : lines) {
    EXPECT_LE(rl::text::display_width(line), 100) << line;
    if (GetParam()) {
      for (const char c : line) {
        ASSERT_LT(static_cast<unsigned char>(c), 128u)
            << "--ascii printed a non-ASCII byte: " << line;
      }
    }
  }
}

TEST_P(TourWalk, ShowsEveryLessonWithItsPictureAndCommand) {
  std::vector<std::string> args = {"--color", "never"};
  if (GetParam()) args.push_back("--ascii");
  const std::string out = run_tour(args);
  for (const rl::cli::LessonInfo& info : rl::cli::registered_lessons()) {
    if (info.name == "tour") continue;
    EXPECT_NE(out.find(info.name + "  " + info.summary), std::string::npos) << info.name;
    EXPECT_NE(out.find("/" + info.name), std::string::npos) << "no command for " << info.name;
  }
}

INSTANTIATE_TEST_SUITE_P(UnicodeAndAscii, TourWalk, ::testing::Values(false, true));

TEST(Tour, SameSeedSameWalk) {
  EXPECT_EQ(run_tour({"--color", "never", "--seed", "3"}),
            run_tour({"--color", "never", "--seed", "3"}));
}

TEST(Tour, AnUnknownLessonIsAUsageError) {
  int rc = -1;
  const std::string out = run_tour({"lesson-nope"}, &rc);
  EXPECT_EQ(rc, 2);
  EXPECT_EQ(out, "") << "nothing on stdout before a usage error";
}

TEST(Tour, TheFigure41PictureHoldsTheBooksValues) {
  // Fig 4.1's last row (k = infinity): v_pi of the random policy, rounded as in the book.
  const std::string out = run_tour({"--color", "never"});
  EXPECT_NE(out.find("│  G  │ -14 │ -20 │ -22 │"), std::string::npos) << out;
  EXPECT_NE(out.find("│ -22 │ -20 │ -14 │  G  │"), std::string::npos) << out;
}

}  // namespace
