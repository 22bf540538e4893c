// A randomized robustness test of the .POMDP reader: a few thousand malformed files, made by
// mutating the shipped ones and a few small texts that use every form of entry (tokens deleted,
// inserted, replaced and swapped; characters flipped, inserted and deleted; lines duplicated and
// deleted; truncations; random bytes). Each must either parse to a valid model or throw
// rl::ParseError with a sane position and a one-line message, or rl::InvalidModel prefixed with
// the file name -- never anything else, never a crash (ASan/UBSan runs this too), never a hang.
// Every model that parses is also written and read back, to the same numbers.
#include <algorithm>
#include <string>
#include <string_view>
#include <vector>

#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "pomdp/embedded_pomdps.hpp"
#include "pomdp/pomdp_format.hpp"

namespace rl::pomdp {
namespace {

// 4000 cases take about 0.2 s in RelWithDebInfo; about 19% parse, 78% are ParseErrors and 3.5%
// InvalidModels.
constexpr int kCases = 4000;

const std::vector<std::string>& seeds() {
  static const std::vector<std::string> texts = [] {
    std::vector<std::string> all;
    for (const std::string& name : embedded_pomdp_names()) {
      all.emplace_back(embedded_pomdp_text(name));
    }
    // Counts instead of names, every matrix form, start by index, reset, cost.
    all.emplace_back(
        "discount: 0.5\nvalues: cost\nstates: 3\nactions: 2\nobservations: 2\nstart: 2\n"
        "T: 0 identity\nT: 1 : 0 reset\nT: 1 : 1 uniform\nT: 1 : 2\n0.25 0.25 0.5\n"
        "O: 0\n1 0\n0 1\n0.5 0.5\nO: 1 uniform\n"
        "R: 0 : 0\n1 2\n3 4\n5 6\nR: 1 : * : 2 1e-3 2E+1\nR: * : 2 : * : 1 -7\n");
    // Point entries with wildcards, start lists.
    all.emplace_back(
        "discount:1 states:a b actions:x y observations:p q start include: a b\n"
        "T:*:*:* 0.5 O:x:*:p 1 O:x:*:q 0 O:y uniform\n"
        "R:*:*:*:* 1 R:y:a:b:q -2.5\n");
    all.emplace_back(
        "discount: 0.9\nstates: l r\nactions: 1\nobservations: o\nstart exclude: l\n"
        "T: * : l 1.0 0.0\nT: * : r : r 1\nO: * uniform\n");
    return all;
  }();
  return texts;
}

constexpr std::string_view kTokens[] = {"T",          "O",
                                        "R",          ":",
                                        "*",          "discount",
                                        "values",     "states",
                                        "actions",    "observations",
                                        "start",      "include",
                                        "exclude",    "reward",
                                        "cost",       "uniform",
                                        "identity",   "reset",
                                        "0",          "1",
                                        "2",          "3",
                                        "100",        "0.5",
                                        "0.25",       "-1",
                                        "1.0",        "1e400",
                                        "-1e400",     "1e-400",
                                        "nan",        "inf",
                                        "+1",         "--1",
                                        ".",          "1e",
                                        "0x1",        "99999999999999999999",
                                        "4294967297", "listen",
                                        "tiger-left", "hear-right",
                                        "x1y1",       "end",
                                        "sated",      "done",
                                        "r2c2-L",     "a",
                                        "b",          "#",
                                        "\n",         "3000",
                                        "open-left",  "2/3",
                                        "é"};

char random_char(Rng& rng) {
  switch (uniform_int(rng, 4)) {
    case 0:
      return ":*# \n.-0123456789TORe"[uniform_int(rng, 19)];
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

std::string random_token(Rng& rng) {
  return std::string(kTokens[uniform_int(rng, static_cast<int>(std::size(kTokens)))]);
}

// Where the words of `s` start and end (separated by spaces, tabs and line breaks).
std::vector<std::pair<std::size_t, std::size_t>> words(const std::string& s) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\n' || s[i] == '\t')) ++i;
    std::size_t j = i;
    while (j < s.size() && s[j] != ' ' && s[j] != '\n' && s[j] != '\t') ++j;
    if (j > i) out.emplace_back(i, j - i);
    i = j;
  }
  return out;
}

std::size_t random_line_start(Rng& rng, const std::string& s) {
  std::size_t p = random_pos(rng, s);
  while (p > 0 && s[p - 1] != '\n') --p;
  return p;
}

void mutate(std::string& s, Rng& rng) {
  const auto w = words(s);
  const auto pick = [&] {
    return w[static_cast<std::size_t>(uniform_int(rng, static_cast<int>(w.size())))];
  };
  switch (uniform_int(rng, 11)) {
    case 0:  // delete a word
      if (!w.empty()) {
        const auto [p, n] = pick();
        s.erase(p, n);
      }
      break;
    case 1: {  // insert a word
      const std::size_t p = w.empty() ? 0 : pick().first;
      s.insert(p, random_token(rng) + " ");
      break;
    }
    case 2:  // replace a word
      if (!w.empty()) {
        const auto [p, n] = pick();
        s.replace(p, n, random_token(rng));
      }
      break;
    case 3:  // swap two words
      if (w.size() >= 2) {
        auto a = pick();
        auto b = pick();
        if (a.first > b.first) std::swap(a, b);
        if (a.first + a.second <= b.first) {
          const std::string first = s.substr(a.first, a.second);
          const std::string second = s.substr(b.first, b.second);
          s.replace(b.first, b.second, first);
          s.replace(a.first, a.second, second);
        }
      }
      break;
    case 4:  // flip a character
      if (!s.empty()) s[random_pos(rng, s) % s.size()] = random_char(rng);
      break;
    case 5: {  // insert a few characters
      const int n = 1 + uniform_int(rng, 4);
      for (int i = 0; i < n; ++i) s.insert(random_pos(rng, s), 1, random_char(rng));
      break;
    }
    case 6:  // delete a range of characters
      s.erase(random_pos(rng, s), static_cast<std::size_t>(1 + uniform_int(rng, 12)));
      break;
    case 7:  // truncate
      s.resize(random_pos(rng, s));
      break;
    case 8: {  // duplicate a line
      const std::size_t p = random_line_start(rng, s);
      const std::size_t e = s.find('\n', p);
      s.insert(p, s.substr(p, e == std::string::npos ? std::string::npos : e - p + 1));
      break;
    }
    case 9: {  // delete a line
      const std::size_t p = random_line_start(rng, s);
      const std::size_t e = s.find('\n', p);
      s.erase(p, e == std::string::npos ? std::string::npos : e - p + 1);
      break;
    }
    default:  // random bytes, rarely
      if (uniform_int(rng, 4) == 0) {
        s.assign(static_cast<std::size_t>(uniform_int(rng, 120)), ' ');
        for (char& ch : s) ch = random_char(rng);
      }
      break;
  }
}

std::string escaped(const std::string& s) {
  std::string out;
  for (char ch : s.substr(0, 3000)) {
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

// The written model reads back to the same numbers.
bool round_trips(const FinitePomdp& p) {
  const FinitePomdp q = parse_pomdp(write_pomdp(p), "fuzz.pomdp");
  if (q.num_states() != p.num_states() || q.num_actions() != p.num_actions() ||
      q.num_observations() != p.num_observations() || q.gamma() != p.gamma() ||
      q.initial_belief() != p.initial_belief() || q.rewards() != p.rewards()) {
    return false;
  }
  for (Action a = 0; a < p.num_actions(); ++a) {
    if (q.transition(a) != p.transition(a) || q.observation(a) != p.observation(a)) return false;
  }
  return true;
}

TEST(PomdpFormatFuzz, MutatedFilesParseOrThrowParseErrorOrInvalidModelNeverAnythingElse) {
  Rng rng = make_rng(20261220);
  int parsed = 0;
  int parse_errors = 0;
  int invalid_models = 0;
  int failures = 0;
  for (int i = 0; i < kCases && failures < 5; ++i) {
    std::string text =
        seeds()[static_cast<std::size_t>(uniform_int(rng, static_cast<int>(seeds().size())))];
    const int mutations = 1 + uniform_int(rng, 3);
    for (int k = 0; k < mutations; ++k) mutate(text, rng);

    try {
      const FinitePomdp p = parse_pomdp(text, "fuzz.pomdp");
      ++parsed;
      EXPECT_GE(p.num_states(), 1);
      try {
        if (!round_trips(p)) {
          ADD_FAILURE() << "the written model reads back differently\n" << escaped(text);
          ++failures;
        }
      } catch (const std::exception& e) {
        ADD_FAILURE() << "writing or reading back failed: " << e.what() << "\n" << escaped(text);
        ++failures;
      }
    } catch (const ParseError& e) {
      ++parse_errors;
      const int lines = static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 1;
      const std::string what = e.what();
      if (e.line() < 1 || e.line() > lines || e.column() < 1 ||
          static_cast<std::size_t>(e.column()) > text.size() + 1 ||
          what.find_first_of("\n\r") != std::string::npos || what.rfind("fuzz.pomdp:", 0) != 0) {
        ADD_FAILURE() << "bad ParseError " << e.line() << ":" << e.column() << " " << escaped(what)
                      << "\n"
                      << escaped(text);
        ++failures;
      }
    } catch (const InvalidModel& e) {
      ++invalid_models;
      if (std::string(e.what()).rfind("fuzz.pomdp: ", 0) != 0) {
        ADD_FAILURE() << "InvalidModel without the file name: " << e.what() << "\n"
                      << escaped(text);
        ++failures;
      }
    } catch (const std::exception& e) {
      ADD_FAILURE() << "unexpected exception: " << e.what() << "\n" << escaped(text);
      ++failures;
    }
  }
  // All three outcomes occur often, so the generator exercises the parser and the builder.
  EXPECT_GT(parsed, kCases / 10);
  EXPECT_GT(parse_errors, kCases / 4);
  EXPECT_GT(invalid_models, kCases / 100);
}

}  // namespace
}  // namespace rl::pomdp
