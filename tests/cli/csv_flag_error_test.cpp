// --csv DIR that cannot be created: one line on stderr naming --csv once, exit status 2, nothing
// on stdout.
#include <algorithm>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "lessons/cli/lesson_app.hpp"

namespace {

TEST(CsvFlag, UncreatableDirectoryIsOneLineNamingTheFlagOnce) {
  rl::cli::LessonApp app{"lesson-test", "A lesson for tests"};
  // /proc admits no new directories, even for root.
  std::vector<std::string> args = {"lesson-test", "--csv", "/proc/no-such-dir/x"};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  std::ostringstream out, err;
  const std::optional<int> exit_code =
      app.parse(static_cast<int>(argv.size()), argv.data(), out, err);
  ASSERT_TRUE(exit_code.has_value());
  EXPECT_EQ(*exit_code, 2);
  EXPECT_EQ(out.str(), "");
  const std::string text = err.str();
  EXPECT_EQ(text.rfind("lesson-test: --csv: cannot create the directory '/proc/no-such-dir/x'", 0),
            0U)
      << text;
  EXPECT_EQ(text.find("--csv", text.find("--csv") + 1), std::string::npos) << text;
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text;
}

}  // namespace
