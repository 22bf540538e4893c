// A randomized robustness test of the map parser: ≥100k malformed maps, made by mutating valid
// ones (character flips, insertions, deletions, truncations, random directives and numbers, huge
// numbers, blank and very long lines, random bytes). Each must either parse and build, or throw
// rl::ParseError with a sane position and a one-line message -- never anything else, never a
// crash (ASan/UBSan runs this too). Nothing is timed (times vary under the sanitizers); instead the
// built model is bounded by its input: a gridworld has at most one state per character of the map
// (plus one absorbing state), so no input can make the builder do more than linear work in states.
#include <algorithm>
#include <cctype>
#include <string>
#include <string_view>
#include <vector>

#include <gtest/gtest.h>

#include "core/rng.hpp"
#include "mdp/gridworld_map.hpp"

namespace rl::mdp {
namespace {

// 100k cases take about 1.5 s in RelWithDebInfo and about 6 s of CPU under ASan+UBSan.
constexpr int kCases = 100'000;

const std::vector<std::string>& seeds() {
  static const std::vector<std::string> maps = {
      "; S&B 3.5\nname gridworld\ngamma 0.9\ncontinuing\nuniform_start\noff_grid_reward -1\n"
      "teleport A a 10\nteleport B b 5\ngrid\n.A.B.\n.....\n...b.\n.....\n.a...\n",
      "step_reward -1\ncliff_reward -100\ngrid\n............\n............\n............\n"
      "SCCCCCCCCCCG\n",
      "name windy\nstep_reward -1\nactions king+stay\nwind_columns 0 0 0 1 1 1 2 2 1 0\n"
      "stochastic_wind\ngrid\n..........\n..........\n..........\nS......G..\n..........\n"
      "..........\n..........\n",
      "actions left down right up\nslip 2/3\ngoal_reward 1\ntime_limit 100\ngrid\nSFFF\nFHFH\n"
      "FFFH\nHFFG\n",
      "gamma 0.95 // maze\ngoal_reward 1\nwall_states\ngrid\n........G\n.........\n.........\n"
      "########.\n.........\n...S.....\n",
      "name tour\nstep_reward -0.04\nhole_reward -1\nwall_reward -0.1\nactions 4+stay\nslip 0.2\n"
      "wind_columns 0 0 1 1 0 0 0\nwind_cell 4 5 0 -1\nteleport T t 2\n\ngrid\nS..#..G\n.#.#.H.\n"
      ".#...#.\nT..#...\n...#.t.\n\ngamma 1/2\n",
      "uniform_start\nstep_reward -1\ngrid\nG...\n....\n....\n...G\n",
  };
  return maps;
}

constexpr std::string_view kDirectiveWords[] = {"name",
                                                "gamma",
                                                "step_reward",
                                                "goal_reward",
                                                "hole_reward",
                                                "cliff_reward",
                                                "off_grid_reward",
                                                "wall_reward",
                                                "teleport",
                                                "actions",
                                                "slip",
                                                "wind_columns",
                                                "wind_cell",
                                                "stochastic_wind",
                                                "continuing",
                                                "uniform_start",
                                                "wall_states",
                                                "time_limit",
                                                "grid",
                                                "gama",
                                                "",
                                                "GRID",
                                                "teleport_",
                                                ";",
                                                "//"};

constexpr std::string_view kTokens[] = {"0",           "1",          "-1",
                                        "0.5",         "2/3",        "1e400",
                                        "-1e400",      "1e-400",     "99999999999999999999",
                                        "-2147483649", "2147483647", "nan",
                                        "inf",         "-inf",       "2/0",
                                        "0/0",         "+3",         "++3",
                                        "-",           "/",          "1/",
                                        "/2",          "0x1F",       "1e",
                                        "3.",          ".",          "A",
                                        "a",           "S",          "B",
                                        "b",           "T",          "king",
                                        "4",           "4+stay",     "king+stay",
                                        "up",          "stay",       "left",
                                        "down",        "right",      "up_left",
                                        "1000",        "-1000",      "1001",
                                        "3",           "5",          "7",
                                        "1.5",         "-0",         "1e308",
                                        "-1e308",      "1/3",        "100"};

constexpr std::string_view kCellChars = ".#SGHCFAaBbTtxZ0 \t;/";

char random_char(Rng& rng) {
  switch (uniform_int(rng, 4)) {
    case 0:
      return kCellChars[static_cast<std::size_t>(
          uniform_int(rng, static_cast<int>(kCellChars.size())))];
    case 1:
      return static_cast<char>(' ' + uniform_int(rng, 95));  // printable ASCII
    case 2:
      return "\n\r\t\0\x7F\xE2\x80\xFF"[uniform_int(rng, 8)];
    default:
      return static_cast<char>(uniform_int(rng, 256));
  }
}

std::size_t random_pos(Rng& rng, const std::string& s) {
  return static_cast<std::size_t>(uniform_int(rng, static_cast<int>(s.size()) + 1));
}

// The start of a random line (or the end of the text).
std::size_t random_line_start(Rng& rng, const std::string& s) {
  std::size_t p = random_pos(rng, s);
  while (p > 0 && s[p - 1] != '\n') --p;
  return p;
}

std::string random_token(Rng& rng) {
  if (uniform_int(rng, 6) == 0) {
    std::string digits(static_cast<std::size_t>(1 + uniform_int(rng, 30)), '0');
    for (char& ch : digits) ch = static_cast<char>('0' + uniform_int(rng, 10));
    if (uniform_int(rng, 2) == 0) digits.insert(0, "-");
    if (uniform_int(rng, 3) == 0)
      digits.insert(static_cast<std::size_t>(uniform_int(rng, static_cast<int>(digits.size()))),
                    "e");
    return digits;
  }
  return std::string(kTokens[uniform_int(rng, static_cast<int>(std::size(kTokens)))]);
}

std::string random_directive(Rng& rng) {
  std::string line(kDirectiveWords[uniform_int(rng, static_cast<int>(std::size(kDirectiveWords)))]);
  const int n = uniform_int(rng, 6);
  for (int i = 0; i < n; ++i) line += (uniform_int(rng, 8) == 0 ? "\t" : " ") + random_token(rng);
  return line + "\n";
}

void mutate(std::string& s, Rng& rng) {
  switch (uniform_int(rng, 13)) {
    case 0:  // flip a character
      if (!s.empty())
        s[static_cast<std::size_t>(uniform_int(rng, static_cast<int>(s.size())))] =
            random_char(rng);
      break;
    case 1: {  // insert a few characters
      const int n = 1 + uniform_int(rng, 5);
      for (int i = 0; i < n; ++i) s.insert(random_pos(rng, s), 1, random_char(rng));
      break;
    }
    case 2: {  // delete a range
      const std::size_t p = random_pos(rng, s);
      s.erase(p, static_cast<std::size_t>(1 + uniform_int(rng, 10)));
      break;
    }
    case 3:  // truncate
      s.resize(random_pos(rng, s));
      break;
    case 4:  // a random directive line
      s.insert(random_line_start(rng, s), random_directive(rng));
      break;
    case 5: {  // duplicate a line
      const std::size_t p = random_line_start(rng, s);
      const std::size_t e = s.find('\n', p);
      s.insert(p, s.substr(p, e == std::string::npos ? std::string::npos : e - p + 1));
      break;
    }
    case 6: {  // delete a line
      const std::size_t p = random_line_start(rng, s);
      const std::size_t e = s.find('\n', p);
      s.erase(p, e == std::string::npos ? std::string::npos : e - p + 1);
      break;
    }
    case 7:  // blank lines and stray whitespace
      s.insert(random_line_start(rng, s),
               std::string_view("\n\n \n\r\n\t\n")
                   .substr(static_cast<std::size_t>(uniform_int(rng, 6))));
      break;
    case 8: {                               // a very long line, of cells or of digits
      if (uniform_int(rng, 4) != 0) break;  // rare: it is the slowest kind
      const std::size_t n = static_cast<std::size_t>(1000 + uniform_int(rng, 20000));
      std::string line(n, '.');
      const bool digits = uniform_int(rng, 2) == 0;
      for (char& ch : line) {
        ch = digits ? static_cast<char>(uniform_int(rng, 3) == 0 ? ' ' : '0' + uniform_int(rng, 10))
                    : kCellChars[static_cast<std::size_t>(uniform_int(rng, 8))];
      }
      s.insert(random_line_start(rng, s), (digits ? "wind_columns " : "") + line + "\n");
      break;
    }
    case 9: {  // swap two lines' starts (moves text across lines)
      const std::size_t a = random_line_start(rng, s);
      const std::size_t b = random_line_start(rng, s);
      if (a < s.size() && b < s.size()) std::swap(s[a], s[b]);
      break;
    }
    case 10: {  // replace a digit run with an odd number
      const std::size_t p = s.find_first_of("0123456789", random_pos(rng, s));
      if (p == std::string::npos) break;
      std::size_t e = p;
      while (e < s.size() && (std::isdigit(static_cast<unsigned char>(s[e])) != 0 || s[e] == '.'))
        ++e;
      s.replace(p, e - p, random_token(rng));
      break;
    }
    case 11: {  // a grid character becomes another cell kind (gives many maps that still parse)
      const std::size_t p = s.find_first_of(".SGHCF#", random_pos(rng, s));
      if (p != std::string::npos) s[p] = ".#SGHCFAaTt"[uniform_int(rng, 11)];
      break;
    }
    default: {  // random bytes
      if (uniform_int(rng, 3) != 0) break;
      s.assign(static_cast<std::size_t>(uniform_int(rng, 200)), ' ');
      for (char& ch : s) ch = random_char(rng);
      break;
    }
  }
}

std::string escaped(const std::string& s) {
  std::string out;
  for (char ch : s.substr(0, 2000)) {
    const auto u = static_cast<unsigned char>(ch);
    if (ch == '\n') {
      out += "\\n\n";
    } else if (u < 0x20 || u >= 0x7F) {
      out += "\\x" + std::string(1, "0123456789ABCDEF"[u >> 4]) + "0123456789ABCDEF"[u & 15];
    } else {
      out += ch;
    }
  }
  return out;
}

TEST(GridworldMapFuzz, MalformedMapsParseOrThrowParseErrorNeverAnythingElse) {
  Rng rng = make_rng(20240611);
  int parsed = 0;
  int parse_errors = 0;
  int failures = 0;
  for (int i = 0; i < kCases && failures < 5; ++i) {
    std::string text =
        seeds()[static_cast<std::size_t>(uniform_int(rng, static_cast<int>(seeds().size())))];
    const int mutations = 1 + uniform_int(rng, 3);
    for (int k = 0; k < mutations; ++k) mutate(text, rng);

    try {
      const GridworldMap map = parse_gridworld_map(text, "fuzz.txt");
      ++parsed;
      try {
        const FiniteMdp mdp = build_gridworld(map);
        EXPECT_GT(mdp.num_states(), 0);
        if (static_cast<std::size_t>(mdp.num_states()) > text.size() + 1) {
          ADD_FAILURE() << mdp.num_states() << " states from " << text.size() << " characters\n"
                        << escaped(text);
          ++failures;
        }
        if (i % 8 == 0) validate_gridworld(map);
      } catch (const std::exception& e) {
        // The header promises that a parsed map always builds.
        ADD_FAILURE() << "a parsed map failed to build: " << e.what() << "\n" << escaped(text);
        ++failures;
      }
    } catch (const ParseError& e) {
      ++parse_errors;
      const int lines = static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 1;
      const std::string what = e.what();
      if (e.line() < 1 || e.line() > lines || e.column() < 1 ||
          static_cast<std::size_t>(e.column()) > text.size() + 1 ||
          what.find_first_of("\n\r") != std::string::npos || what.rfind("fuzz.txt:", 0) != 0) {
        ADD_FAILURE() << "bad ParseError " << e.line() << ":" << e.column() << " " << escaped(what)
                      << "\n"
                      << escaped(text);
        ++failures;
      }
    } catch (const std::exception& e) {
      ADD_FAILURE() << "unexpected exception: " << e.what() << "\n" << escaped(text);
      ++failures;
    }
  }
  // Both kinds occur often, so the generator exercises the parser and the builder.
  EXPECT_GT(parsed, kCases / 20);
  EXPECT_GT(parse_errors, kCases / 4);
}

}  // namespace
}  // namespace rl::mdp
