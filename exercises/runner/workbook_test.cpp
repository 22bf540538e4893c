// The runner's reading of the workbook: titles, hints and names, from README text written here
// and from the exercises on disk.
#include "exercises/runner/workbook.hpp"

#include <gtest/gtest.h>

namespace rl::exercises {
namespace {

const char* kReadme = R"(# 07 · Value iteration

Some text.

## Check and run

1. not a hint: another section

## Hints

1. The first hint,
   wrapped over two lines.
2. The second.

3. The third, after a blank line.

## After
1. not a hint either
)";

TEST(Workbook, TheTitleLeavesOutTheNumber) {
  EXPECT_EQ(readme_title(kReadme), "Value iteration");
  EXPECT_EQ(readme_title("# A title without a number\n"), "A title without a number");
  EXPECT_EQ(readme_title("no heading\n"), "");
}

TEST(Workbook, HintsAreTheNumberedItemsOfTheHintsSection) {
  const std::vector<std::string> hints = readme_hints(kReadme);
  ASSERT_EQ(hints.size(), 3u);
  EXPECT_EQ(hints[0], "The first hint, wrapped over two lines.");
  EXPECT_EQ(hints[1], "The second.");
  EXPECT_EQ(hints[2], "The third, after a blank line.");
  EXPECT_TRUE(readme_hints("# T\n## Hints\n").empty());
}

TEST(Workbook, AnExerciseIsFoundByFolderNumberOrName) {
  std::vector<ExerciseInfo> all(2);
  all[0].id = "01-sample-average";
  all[0].number = 1;
  all[1].id = "12-double-q";
  all[1].number = 12;
  EXPECT_EQ(find_exercise(all, "12-double-q")->id, "12-double-q");
  EXPECT_EQ(find_exercise(all, "12")->id, "12-double-q");
  EXPECT_EQ(find_exercise(all, "1")->id, "01-sample-average");
  EXPECT_EQ(find_exercise(all, "01")->id, "01-sample-average");
  EXPECT_EQ(find_exercise(all, "double-q")->id, "12-double-q");
  EXPECT_FALSE(find_exercise(all, "3"));
  EXPECT_FALSE(find_exercise(all, "double"));
  EXPECT_FALSE(find_exercise(all, ""));
}

TEST(Workbook, EveryExerciseOnDiskHasATitleAndTwoOrThreeHints) {
  const std::vector<ExerciseInfo> all =
      discover(std::filesystem::path(RL_SOURCE_DIR) / "exercises");
  ASSERT_GE(all.size(), 1u);
  for (std::size_t i = 0; i < all.size(); ++i) {
    const ExerciseInfo& e = all[i];
    EXPECT_FALSE(e.title.empty()) << e.id << ": README.md needs a '# NN · Title' line";
    EXPECT_GE(e.hints.size(), 2u) << e.id << ": README.md's '## Hints' needs 2-3 numbered hints";
    EXPECT_LE(e.hints.size(), 3u) << e.id;
    EXPECT_TRUE(std::filesystem::exists(e.dir / "student.cpp")) << e.id;
    EXPECT_TRUE(std::filesystem::exists(e.dir / "solution.cpp")) << e.id;
    if (i > 0) {
      EXPECT_LT(all[i - 1].number, e.number) << e.id << ": two exercises share a number";
    }
  }
}

}  // namespace
}  // namespace rl::exercises
