#include "pomdp/pomdp_format.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <optional>
#include <sstream>
#include <system_error>
#include <unordered_map>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "core/text_file.hpp"

namespace rl::pomdp {

namespace {

// ---------------------------------------------------------------------------------------------
// Words

constexpr std::array<std::string_view, 17> kReservedWords = {
    "discount", "values", "states", "actions", "observations", "start", "include",
    "exclude",  "reward", "cost",   "uniform", "identity",     "reset", "T",
    "O",        "R",      "*"};

bool is_reserved(std::string_view word) {
  return std::find(kReservedWords.begin(), kReservedWords.end(), word) != kReservedWords.end();
}

bool is_letter(char ch) {
  return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z');
}
bool is_digit(char ch) {
  return ch >= '0' && ch <= '9';
}
bool is_space(char ch) {
  return ch == ' ' || ch == '\t' || ch == '\n' || ch == '\r' || ch == '\v' || ch == '\f';
}

// A NAME: a letter followed by letters, digits, '_' and '-' (Cassandra's STRING token).
bool is_name(std::string_view word) {
  if (word.empty() || !is_letter(word.front())) return false;
  return std::all_of(word.begin(), word.end(), [](char ch) {
    return is_letter(ch) || is_digit(ch) || ch == '_' || ch == '-';
  });
}

// A name that may be declared: a NAME that is not a word of the format.
bool is_declarable(std::string_view word) {
  return is_name(word) && !is_reserved(word);
}

// A word for messages: quoted, shortened when very long, non-printable bytes shown as '?'.
std::string quote(std::string_view text) {
  std::string out;
  const std::size_t limit = 40;
  for (std::size_t i = 0; i < text.size() && i < limit; ++i) {
    const auto byte = static_cast<unsigned char>(text[i]);
    out += (byte >= 0x20 && byte <= 0x7E) ? text[i] : '?';
  }
  if (text.size() > limit) out += "...";
  return "'" + out + "'";
}

// ---------------------------------------------------------------------------------------------
// Numbers: "1", "0.85", "-1", "1e-3", "+2.5E+2". Locale-independent (std::from_chars).

enum class NumberError { none, malformed, out_of_range };

NumberError parse_real(std::string_view s, double& out) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty() || s.front() == '+') return NumberError::malformed;
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec == std::errc::result_out_of_range) return NumberError::out_of_range;
  if (ec != std::errc() || end != s.data() + s.size()) return NumberError::malformed;
  if (!std::isfinite(v)) return NumberError::malformed;  // "inf", "nan"
  out = v;
  return NumberError::none;
}

// A whole number written with digits only ("0", "12"); nullopt for anything else or > `limit`.
std::optional<long> parse_index(std::string_view s, long limit) {
  if (s.empty() || !std::all_of(s.begin(), s.end(), is_digit)) return std::nullopt;
  long v = 0;
  for (char ch : s) {
    v = v * 10 + (ch - '0');
    if (v > limit) return limit + 1;
  }
  return v;
}

// ---------------------------------------------------------------------------------------------
// Tokens

enum class TokenKind { word, colon, end };

struct Token {
  TokenKind kind = TokenKind::end;
  std::string_view text;
  int line = 1;
  int column = 1;  // 1-based, in bytes
};

bool looks_like_number(std::string_view word) {
  return !word.empty() && (is_digit(word.front()) || word.front() == '-' || word.front() == '+' ||
                           word.front() == '.');
}

// The words of the text, comments removed, then one `end` token. ':' and '*' are words of their
// own, wherever they are written.
std::vector<Token> tokenize(std::string_view text) {
  std::vector<Token> tokens;
  int line = 1;
  std::size_t line_start = 0;
  std::size_t i = 0;
  while (i < text.size()) {
    const char ch = text[i];
    if (ch == '\n') {
      ++line;
      line_start = ++i;
      continue;
    }
    if (is_space(ch)) {
      ++i;
      continue;
    }
    if (ch == '#') {
      while (i < text.size() && text[i] != '\n') ++i;
      continue;
    }
    const int column = static_cast<int>(i - line_start) + 1;
    if (ch == ':' || ch == '*') {
      tokens.push_back(
          {ch == ':' ? TokenKind::colon : TokenKind::word, text.substr(i, 1), line, column});
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < text.size() && !is_space(text[j]) && text[j] != ':' && text[j] != '*' &&
           text[j] != '#') {
      ++j;
    }
    tokens.push_back({TokenKind::word, text.substr(i, j - i), line, column});
    i = j;
  }
  tokens.push_back({TokenKind::end, {}, line, static_cast<int>(text.size() - line_start) + 1});
  return tokens;
}

std::string describe(const Token& t) {
  if (t.kind == TokenKind::end) return "the end of the file";
  if (t.kind == TokenKind::colon) return "':'";
  return quote(t.text);
}

// ---------------------------------------------------------------------------------------------
// What the entries say, before the model is built

// The three kinds of things that are declared and referred to.
enum class Kind { state, action, observation };

const char* singular(Kind k) {
  switch (k) {
    case Kind::state:
      return "state";
    case Kind::action:
      return "action";
    case Kind::observation:
      return "observation";
  }
  return "?";
}
const char* article(Kind k) {
  return k == Kind::state ? "a" : "an";
}
const char* plural(Kind k) {
  switch (k) {
    case Kind::state:
      return "states";
    case Kind::action:
      return "actions";
    case Kind::observation:
      return "observations";
  }
  return "?";
}

struct Declaration {
  int count = 0;
  std::vector<std::string> names;  // empty when declared by a count: then "0" .. "N-1"
  std::unordered_map<std::string_view, int> index;  // name -> its index
  std::optional<Token> token;                       // the keyword, once declared
  int size() const { return count; }
  bool by_count() const { return names.empty(); }
  std::string name(int i) const {
    return by_count() ? std::to_string(i) : names[static_cast<std::size_t>(i)];
  }
};

// One R: entry, kept until every T and O entry is read (see reduce_rewards).
struct RewardEntry {
  enum class Form { point, row, matrix };
  Form form = Form::point;
  int action = -1;             // -1: `*`, every action
  int state = -1;              // -1: every state
  int next = -1;               // point and row: the end state s′, -1 for every one
  int observation = -1;        // point: -1 for every one
  double value = 0.0;          // point
  std::vector<double> values;  // row: O values; matrix: S×O values, row s′ after row s′
};

// A row or matrix of T, Z or R (row-major), or the word that stands for it.
struct Numbers {
  enum class Word { none, uniform, identity, reset };
  Word word = Word::none;
  std::vector<double> values;
};

// ---------------------------------------------------------------------------------------------
// The reward reduction

bool all_equal(const Eigen::MatrixXd& m) {
  for (Eigen::Index c = 0; c < m.cols(); ++c) {
    for (Eigen::Index r = 0; r < m.rows(); ++r) {
      if (m(r, c) != m(0, 0)) return false;
    }
  }
  return true;
}

// R(s,a) = Σ_s′ T(s′|s,a) Σ_o Z(o|s′,a) R(a,s,s′,o), where R(a,s,s′,o) is what the last entry
// that covers (a,s,s′,o) set (0 where none does). Only the end states s′ with T(s′|s,a) > 0
// matter, so for each pair (s,a) the entries that cover it are applied, in the file's order, to
// a table M(s′,o) over those end states, which is then summed. When M holds one number V
// everywhere, R(s,a) = V exactly: a reward that depends on neither s′ nor o is not rounded by the
// sums.
Eigen::MatrixXd reduce_rewards(const std::vector<RewardEntry>& entries,
                               const std::vector<Eigen::MatrixXd>& transitions,
                               const std::vector<Eigen::MatrixXd>& observations, int num_states,
                               int num_observations) {
  const int num_actions = static_cast<int>(transitions.size());
  const auto pair_index = [&](int a, int s) {
    return static_cast<std::size_t>(a) * num_states + s;
  };
  // The entries that cover each pair, by how they name it: both a and s, a only, s only, neither.
  std::vector<std::vector<int>> by_pair(static_cast<std::size_t>(num_actions) * num_states);
  std::vector<std::vector<int>> by_action(static_cast<std::size_t>(num_actions));
  std::vector<std::vector<int>> by_state(static_cast<std::size_t>(num_states));
  std::vector<int> every_pair;
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const RewardEntry& e = entries[k];
    const int id = static_cast<int>(k);
    if (e.action >= 0 && e.state >= 0) {
      by_pair[pair_index(e.action, e.state)].push_back(id);
    } else if (e.action >= 0) {
      by_action[static_cast<std::size_t>(e.action)].push_back(id);
    } else if (e.state >= 0) {
      by_state[static_cast<std::size_t>(e.state)].push_back(id);
    } else {
      every_pair.push_back(id);
    }
  }

  Eigen::MatrixXd rewards = Eigen::MatrixXd::Zero(num_states, num_actions);
  std::vector<int> covering;
  std::vector<int> support;  // the s′ with T(s′|s,a) > 0
  std::vector<int> row_of(static_cast<std::size_t>(num_states), -1);  // s′ -> its row in M
  Eigen::MatrixXd m;
  for (int a = 0; a < num_actions; ++a) {
    const Eigen::MatrixXd& t = transitions[static_cast<std::size_t>(a)];
    const Eigen::MatrixXd& z = observations[static_cast<std::size_t>(a)];
    for (int s = 0; s < num_states; ++s) {
      covering.clear();
      for (const std::vector<int>* list :
           {&by_pair[pair_index(a, s)], &by_action[static_cast<std::size_t>(a)],
            &by_state[static_cast<std::size_t>(s)], &every_pair}) {
        covering.insert(covering.end(), list->begin(), list->end());
      }
      if (covering.empty()) continue;
      std::sort(covering.begin(), covering.end());  // the file's order: later entries win

      support.clear();
      for (int next = 0; next < num_states; ++next) {
        if (t(s, next) != 0.0) {
          row_of[static_cast<std::size_t>(next)] = static_cast<int>(support.size());
          support.push_back(next);
        }
      }
      m.setZero(static_cast<Eigen::Index>(support.size()), num_observations);
      // The rows of M an entry writes: every one, or the row of its s′ (none if T(s′|s,a) = 0).
      const auto rows = [&](int next, auto&& write) {
        if (next < 0) {
          for (int r = 0; r < static_cast<int>(support.size()); ++r) write(r);
        } else if (const int r = row_of[static_cast<std::size_t>(next)]; r >= 0) {
          write(r);
        }
      };
      for (int id : covering) {
        const RewardEntry& e = entries[static_cast<std::size_t>(id)];
        switch (e.form) {
          case RewardEntry::Form::point:
            rows(e.next, [&](int r) {
              if (e.observation < 0) {
                m.row(r).setConstant(e.value);
              } else {
                m(r, e.observation) = e.value;
              }
            });
            break;
          case RewardEntry::Form::row:
            rows(e.next, [&](int r) {
              for (int o = 0; o < num_observations; ++o) {
                m(r, o) = e.values[static_cast<std::size_t>(o)];
              }
            });
            break;
          case RewardEntry::Form::matrix:
            for (int r = 0; r < static_cast<int>(support.size()); ++r) {
              const std::size_t base =
                  static_cast<std::size_t>(support[static_cast<std::size_t>(r)]) *
                  static_cast<std::size_t>(num_observations);
              for (int o = 0; o < num_observations; ++o) m(r, o) = e.values[base + o];
            }
            break;
        }
      }

      if (m.size() > 0 && all_equal(m)) {
        rewards(s, a) = m(0, 0);
      } else {
        double r = 0.0;
        for (int k = 0; k < static_cast<int>(support.size()); ++k) {
          const int next = support[static_cast<std::size_t>(k)];
          double given_next = 0.0;  // Σ_o Z(o|s′,a) R(a,s,s′,o)
          for (int o = 0; o < num_observations; ++o) given_next += z(next, o) * m(k, o);
          r += t(s, next) * given_next;
        }
        rewards(s, a) = r;
      }
      for (int next : support) row_of[static_cast<std::size_t>(next)] = -1;
    }
  }
  return rewards;
}

// ---------------------------------------------------------------------------------------------
// The parser

// "pomdps/tiger.pomdp" -> "tiger".
std::string model_name(const std::string& source) {
  std::string_view name = source;
  if (const std::size_t slash = name.find_last_of("/\\"); slash != std::string_view::npos) {
    name.remove_prefix(slash + 1);
  }
  for (std::string_view ext : {".pomdp", ".POMDP"}) {
    if (name.size() > ext.size() && name.ends_with(ext)) name.remove_suffix(ext.size());
  }
  return name.empty() ? source : std::string(name);
}

class PomdpParser {
 public:
  PomdpParser(std::string_view text, const std::string& source)
      : tokens_(tokenize(text)), source_(source) {}

  FinitePomdp parse() {
    parse_preamble();
    parse_start();
    parse_entries();
    return build();
  }

 private:
  // --- tokens and errors

  const Token& peek() const { return tokens_[pos_]; }
  const Token& next() {
    const Token& t = tokens_[pos_];
    if (t.kind != TokenKind::end) ++pos_;
    return t;
  }
  bool peek_word(std::string_view word) const {
    return peek().kind == TokenKind::word && peek().text == word;
  }
  bool peek_number() const {
    return peek().kind == TokenKind::word && looks_like_number(peek().text);
  }

  [[noreturn]] void fail(const Token& at, const std::string& what) const {
    throw ParseError(source_, at.line, at.column, what);
  }

  void expect_colon(std::string_view after) {
    if (peek().kind != TokenKind::colon) {
      fail(peek(), fmt::format("expected ':' after {}, found {}", after, describe(peek())));
    }
    next();
  }

  // --- numbers

  double number(const Token& t, std::string_view what) const {
    double v = 0.0;
    switch (t.kind == TokenKind::word ? parse_real(t.text, v) : NumberError::malformed) {
      case NumberError::none:
        return v;
      case NumberError::out_of_range:
        fail(t, fmt::format("number {} for {} is out of range (a double reaches about 1.8e308)",
                            quote(t.text), what));
      case NumberError::malformed:
        break;
    }
    fail(t, fmt::format("bad number {} for {}; expected a number like 1, 0.85, -1 or 1e-3",
                        t.kind == TokenKind::word ? quote(t.text) : describe(t), what));
  }

  double probability(const Token& t, std::string_view what) const {
    const double p = number(t, what);
    if (!(p >= 0.0 && p <= 1.0)) {
      fail(t, fmt::format("probability {} for {} is outside [0, 1]", quote(t.text), what));
    }
    return p;
  }

  // --- the preamble

  Declaration& declaration(Kind k) {
    switch (k) {
      case Kind::state:
        return states_;
      case Kind::action:
        return actions_;
      case Kind::observation:
        return observations_;
    }
    return states_;
  }

  void parse_preamble() {
    static constexpr std::string_view kKnown =
        "known: discount, values, states, actions, observations, start, T, O, R";
    while (true) {
      const Token& t = peek();
      if (t.kind == TokenKind::end) break;
      if (t.kind == TokenKind::word &&
          (t.text == "start" || t.text == "T" || t.text == "O" || t.text == "R")) {
        break;
      }
      if (t.kind != TokenKind::word || looks_like_number(t.text)) {
        fail(t, fmt::format("expected a keyword, found {}; {}", describe(t), kKnown));
      }
      if (t.text == "discount") {
        once(discount_token_, "discount");
        next();
        expect_colon("'discount'");
        const Token& value = next();
        discount_ = number(value, "discount");
        if (!(discount_ >= 0.0 && discount_ <= 1.0)) {
          fail(value, fmt::format("discount {} is outside [0, 1]", quote(value.text)));
        }
      } else if (t.text == "values") {
        once(values_token_, "values");
        next();
        expect_colon("'values'");
        const Token& value = next();
        if (value.kind == TokenKind::word && (value.text == "reward" || value.text == "cost")) {
          sign_ = value.text == "cost" ? -1.0 : 1.0;
        } else {
          fail(value,
               fmt::format("expected reward or cost after 'values:', found {}", describe(value)));
        }
      } else if (t.text == "states") {
        parse_declaration(Kind::state);
      } else if (t.text == "actions") {
        parse_declaration(Kind::action);
      } else if (t.text == "observations") {
        parse_declaration(Kind::observation);
      } else {
        fail(t, fmt::format("unknown keyword {}; {}", quote(t.text), kKnown));
      }
    }

    // Everything that is required, checked where the preamble ends.
    const Token& end = peek();
    const auto missing = [&](std::string_view item) {
      fail(end, fmt::format("the preamble has no '{}:'; a .POMDP file gives discount:, states:, "
                            "actions: and observations: before start:, T:, O: and R:",
                            item));
    };
    if (!discount_token_) missing("discount");
    if (!states_.token) missing("states");
    if (!actions_.token) missing("actions");
    if (!observations_.token) missing("observations");

    const double s = states_.size();
    const double a = actions_.size();
    const double o = observations_.size();
    if (s * s * a + s * o * a > static_cast<double>(kMaxPomdpEntries)) {
      fail(*states_.token,
           fmt::format("{} states, {} actions and {} observations make S·S·A + S·O·A = {} "
                       "matrix entries, more than the {} allowed",
                       states_.size(), actions_.size(), observations_.size(), s * s * a + s * o * a,
                       kMaxPomdpEntries));
    }
  }

  void once(std::optional<Token>& seen, std::string_view keyword) {
    if (seen) {
      fail(peek(), fmt::format("'{}:' is given twice (first on line {}); give it once", keyword,
                               seen->line));
    }
    seen = peek();
  }

  // states: N | NAME ...
  void parse_declaration(Kind k) {
    Declaration& d = declaration(k);
    once(d.token, plural(k));
    next();
    expect_colon(fmt::format("'{}'", plural(k)));
    const Token& first = peek();
    if (peek_number()) {
      next();
      const std::optional<long> n = parse_index(first.text, kMaxPomdpEntries);
      if (!n || *n < 1) {
        fail(first, fmt::format("expected the number of {} (a whole number ≥ 1) or a list of their "
                                "names, found {}",
                                plural(k), quote(first.text)));
      }
      if (*n > kMaxPomdpEntries) {
        fail(first, fmt::format("{} {} are more than the {} allowed", first.text, plural(k),
                                kMaxPomdpEntries));
      }
      d.count = static_cast<int>(*n);
      return;
    }
    while (peek().kind == TokenKind::word && !is_reserved(peek().text)) {
      const Token& t = next();
      if (!is_name(t.text)) {
        if (d.names.empty() && looks_like_number(t.text)) {
          fail(t, fmt::format("expected the number of {} (a whole number ≥ 1) or a list of their "
                              "names, found {}",
                              plural(k), quote(t.text)));
        }
        fail(t, fmt::format("{} is not a name: a {} name is a letter followed by letters, digits, "
                            "'_' and '-'",
                            quote(t.text), singular(k)));
      }
      if (peek().kind == TokenKind::colon) {
        // A name is never followed by ':' in a list: it is a misspelt keyword.
        fail(t, fmt::format("unknown keyword {}; known: discount, values, states, actions, "
                            "observations, start, T, O, R",
                            quote(t.text)));
      }
      if (const auto it = d.index.find(t.text); it != d.index.end()) {
        fail(t, fmt::format("{} {} is declared twice (it is {} {}); names must be distinct",
                            singular(k), quote(t.text), singular(k), it->second));
      }
      if (static_cast<long>(d.names.size()) >= kMaxPomdpEntries) {
        fail(t, fmt::format("more than the {} {} allowed", kMaxPomdpEntries, plural(k)));
      }
      d.index.emplace(t.text, static_cast<int>(d.names.size()));
      d.names.emplace_back(t.text);
      d.count = static_cast<int>(d.names.size());
    }
    if (d.names.empty()) {
      const Token& t = peek();
      fail(t, fmt::format(
                  "expected the number of {} or a list of their names after '{}:', found "
                  "{}{}",
                  plural(k), plural(k), describe(t),
                  t.kind == TokenKind::word && is_reserved(t.text)
                      ? fmt::format(" (a word of the format, which cannot name a {})", singular(k))
                      : ""));
    }
  }

  // --- references to states, actions, observations

  // The names of `k` for a message: "tiger-left, tiger-right" or "0 .. 9".
  std::string known(Kind k) {
    const Declaration& d = declaration(k);
    if (d.by_count()) {
      return fmt::format("the {} are numbered 0 .. {}", plural(k), d.size() - 1);
    }
    std::string out = fmt::format("the {} are", plural(k));
    for (int i = 0; i < d.size() && i < 10; ++i) {
      out += (i == 0 ? " " : ", ") + d.names[static_cast<std::size_t>(i)];
    }
    if (d.size() > 10) out += fmt::format(", ... ({} in all)", d.size());
    return out;
  }

  // A name or index of `k`, or `*` (-1) when `wildcard`. `role` names it for messages ("an end
  // state").
  int reference(Kind k, bool wildcard, std::string_view role) {
    const Token& t = next();
    const Declaration& d = declaration(k);
    const std::string allowed = fmt::format("{} {} name, an index 0 .. {}{}", article(k),
                                            singular(k), d.size() - 1, wildcard ? " or *" : "");
    if (t.kind != TokenKind::word) {
      fail(t, fmt::format("expected {} ({}), found {}", role, allowed, describe(t)));
    }
    if (t.text == "*") {
      if (!wildcard) fail(t, fmt::format("'*' is not allowed here; expected {}", allowed));
      return -1;
    }
    if (looks_like_number(t.text)) {
      const std::optional<long> i = parse_index(t.text, kMaxPomdpEntries);
      if (!i) fail(t, fmt::format("expected {} ({}), found {}", role, allowed, quote(t.text)));
      if (*i >= d.size()) {
        fail(t, fmt::format("{} index {} is out of range: there {} {} {}, numbered 0 .. {}",
                            singular(k), t.text, d.size() == 1 ? "is" : "are", d.size(),
                            d.size() == 1 ? singular(k) : plural(k), d.size() - 1));
      }
      return static_cast<int>(*i);
    }
    if (is_reserved(t.text)) {
      fail(t, fmt::format("expected {} ({}), found the keyword {}", role, allowed, quote(t.text)));
    }
    if (const auto it = d.index.find(t.text); it != d.index.end()) return it->second;
    fail(t, fmt::format("unknown {} {}; {}", singular(k), quote(t.text), known(k)));
  }

  // --- the start

  void parse_start() {
    belief_.assign(static_cast<std::size_t>(states_.size()), 1.0 / states_.size());
    if (!peek_word("start")) return;
    next();
    const int n = states_.size();
    if (peek_word("include") || peek_word("exclude")) {
      const bool include = peek().text == "include";
      next();
      expect_colon(include ? "'start include'" : "'start exclude'");
      std::vector<bool> listed(static_cast<std::size_t>(n), false);
      const Token first = peek();
      while (peek().kind == TokenKind::word &&
             (peek_number() || !is_reserved(peek().text) || peek().text == "*")) {
        listed[static_cast<std::size_t>(reference(Kind::state, false, "a state"))] = true;
      }
      const long count = std::count(listed.begin(), listed.end(), true);
      if (count == 0) {
        fail(first, fmt::format("expected a list of states (names or indices) after 'start {}:', "
                                "found {}",
                                include ? "include" : "exclude", describe(first)));
      }
      const long chosen = include ? count : n - count;
      if (chosen == 0) fail(first, "'start exclude:' excludes every state; b₀ needs one state");
      for (int s = 0; s < n; ++s) {
        const bool in = listed[static_cast<std::size_t>(s)] == include;
        belief_[static_cast<std::size_t>(s)] = in ? 1.0 / static_cast<double>(chosen) : 0.0;
      }
      return;
    }
    expect_colon("'start'");
    const Token& t = peek();
    if (peek_word("uniform")) {
      next();
      return;
    }
    if (t.kind == TokenKind::word && !looks_like_number(t.text) && !is_reserved(t.text)) {
      const int s = reference(Kind::state, false, "a state");
      std::fill(belief_.begin(), belief_.end(), 0.0);
      belief_[static_cast<std::size_t>(s)] = 1.0;
      if (peek().kind == TokenKind::word && !is_reserved(peek().text)) {
        fail(peek(), "'start:' takes one state; for several write 'start include: STATE ...'");
      }
      return;
    }
    std::vector<Token> numbers;
    while (peek_number()) numbers.push_back(next());
    if (numbers.size() == 1 && n >= 2 && parse_index(numbers[0].text, kMaxPomdpEntries)) {
      pos_ -= 1;  // a single whole number is a state index
      const int s = reference(Kind::state, false, "a state");
      std::fill(belief_.begin(), belief_.end(), 0.0);
      belief_[static_cast<std::size_t>(s)] = 1.0;
      return;
    }
    if (static_cast<int>(numbers.size()) != n) {
      const Token& at =
          static_cast<int>(numbers.size()) > n ? numbers[static_cast<std::size_t>(n)] : peek();
      fail(at, fmt::format("'start:' takes {} probabilities (one per state), `uniform`, a state "
                           "name or index, found {}{}",
                           n, numbers.empty() ? describe(at) : std::to_string(numbers.size()),
                           numbers.empty() ? "" : " numbers"));
    }
    for (int s = 0; s < n; ++s) {
      belief_[static_cast<std::size_t>(s)] =
          probability(numbers[static_cast<std::size_t>(s)], fmt::format("b₀({})", s));
    }
  }

  // --- the entries

  void parse_entries() {
    const int s = states_.size();
    const int a = actions_.size();
    const int o = observations_.size();
    transitions_.assign(static_cast<std::size_t>(a), Eigen::MatrixXd::Zero(s, s));
    observation_probs_.assign(static_cast<std::size_t>(a), Eigen::MatrixXd::Zero(s, o));
    while (peek().kind != TokenKind::end) {
      const Token& t = next();
      if (t.kind == TokenKind::word && t.text == "T") {
        parse_transition();
      } else if (t.kind == TokenKind::word && t.text == "O") {
        parse_observation();
      } else if (t.kind == TokenKind::word && t.text == "R") {
        parse_reward();
      } else if (t.kind == TokenKind::word &&
                 (t.text == "discount" || t.text == "values" || t.text == "states" ||
                  t.text == "actions" || t.text == "observations" || t.text == "start")) {
        fail(t, fmt::format("'{}:' must come {} the first T:, O: or R: entry", t.text,
                            t.text == "start" ? "after the preamble and before" : "before"));
      } else if (t.kind == TokenKind::word && looks_like_number(t.text)) {
        fail(t, "a number where an entry should start; expected T:, O: or R:");
      } else {
        fail(t, fmt::format("{}; expected T:, O: or R:", t.kind == TokenKind::word
                                                             ? "unknown keyword " + quote(t.text)
                                                             : "unexpected " + describe(t)));
      }
    }
  }

  // `count` numbers for `what`, or one of the `words` allowed in their place.
  Numbers numbers(int count, std::string_view what, std::string_view shape,
                  std::initializer_list<Numbers::Word> words, bool probabilities) {
    Numbers out;
    const Token& t = peek();
    if (t.kind == TokenKind::word && !looks_like_number(t.text)) {
      const std::array<std::pair<Numbers::Word, std::string_view>, 3> spelled = {
          {{Numbers::Word::uniform, "uniform"},
           {Numbers::Word::identity, "identity"},
           {Numbers::Word::reset, "reset"}}};
      for (const auto& [word, text] : spelled) {
        if (t.text == text && std::find(words.begin(), words.end(), word) != words.end()) {
          next();
          out.word = word;
          return out;
        }
      }
    }
    std::string allowed = fmt::format("{} {}{}", count, probabilities ? "probabilities" : "numbers",
                                      shape.empty() ? "" : fmt::format(" ({})", shape));
    for (Numbers::Word w : words) {
      allowed += w == Numbers::Word::uniform    ? ", or uniform"
                 : w == Numbers::Word::identity ? ", or identity"
                                                : ", or reset";
    }
    out.values.reserve(static_cast<std::size_t>(count));
    while (peek_number()) {
      const Token& n = next();
      if (static_cast<int>(out.values.size()) == count) {
        fail(n, fmt::format("too many numbers: {} takes {}; this is number {}", what, allowed,
                            count + 1));
      }
      out.values.push_back(probabilities ? probability(n, what) : sign_ * number(n, what));
    }
    if (static_cast<int>(out.values.size()) != count) {
      const Token& at = peek();
      if (out.values.empty()) {
        fail(at, fmt::format("{} takes {}; found {}", what, allowed, describe(at)));
      }
      fail(at,
           fmt::format("too few numbers: {} takes {}; found {}", what, allowed, out.values.size()));
    }
    return out;
  }

  // A point entry's one number; another number after it is an error.
  const Token& single_value(std::string_view what) {
    const Token& t = next();
    if (peek_number()) {
      fail(peek(), fmt::format("{} takes one number; found another", what));
    }
    return t;
  }

  // The actions an entry covers: `a`, or all of them for -1.
  std::pair<int, int> span(int index, Kind k) {
    return index < 0 ? std::pair<int, int>{0, declaration(k).size()}
                     : std::pair<int, int>{index, index + 1};
  }

  void parse_transition() {
    const int n = states_.size();
    expect_colon("'T'");
    const int a = reference(Kind::action, true, "an action");
    const auto [a0, a1] = span(a, Kind::action);
    if (peek().kind != TokenKind::colon) {
      const Numbers m = numbers(n * n, fmt::format("'T: {}'", name_of(Kind::action, a)),
                                fmt::format("{} rows of {}", n, n),
                                {Numbers::Word::identity, Numbers::Word::uniform}, true);
      for (int act = a0; act < a1; ++act) {
        Eigen::MatrixXd& t = transitions_[static_cast<std::size_t>(act)];
        if (m.word == Numbers::Word::identity) {
          t.setIdentity();
        } else if (m.word == Numbers::Word::uniform) {
          t.setConstant(1.0 / n);
        } else {
          for (int s = 0; s < n; ++s) {
            for (int next_s = 0; next_s < n; ++next_s) {
              t(s, next_s) = m.values[static_cast<std::size_t>(s) * n + next_s];
            }
          }
        }
      }
      return;
    }
    next();
    const int s = reference(Kind::state, true, "a start state");
    const auto [s0, s1] = span(s, Kind::state);
    if (peek().kind != TokenKind::colon) {
      const Numbers row =
          numbers(n, fmt::format("'T: {} : {}'", name_of(Kind::action, a), name_of(Kind::state, s)),
                  "one per end state", {Numbers::Word::uniform, Numbers::Word::reset}, true);
      for (int act = a0; act < a1; ++act) {
        for (int from = s0; from < s1; ++from) {
          for (int to = 0; to < n; ++to) {
            transitions_[static_cast<std::size_t>(act)](from, to) =
                row.word == Numbers::Word::uniform ? 1.0 / n
                : row.word == Numbers::Word::reset ? belief_[static_cast<std::size_t>(to)]
                                                   : row.values[static_cast<std::size_t>(to)];
          }
        }
      }
      return;
    }
    next();
    const int to = reference(Kind::state, true, "an end state");
    const auto [t0, t1] = span(to, Kind::state);
    const std::string what = fmt::format("'T: {} : {} : {}'", name_of(Kind::action, a),
                                         name_of(Kind::state, s), name_of(Kind::state, to));
    const double p = probability(single_value(what), what);
    for (int act = a0; act < a1; ++act) {
      transitions_[static_cast<std::size_t>(act)].block(s0, t0, s1 - s0, t1 - t0).setConstant(p);
    }
  }

  void parse_observation() {
    const int n = states_.size();
    const int num_obs = observations_.size();
    expect_colon("'O'");
    const int a = reference(Kind::action, true, "an action");
    const auto [a0, a1] = span(a, Kind::action);
    if (peek().kind != TokenKind::colon) {
      const Numbers m = numbers(n * num_obs, fmt::format("'O: {}'", name_of(Kind::action, a)),
                                fmt::format("{} rows of {}, one row per end state", n, num_obs),
                                {Numbers::Word::uniform}, true);
      for (int act = a0; act < a1; ++act) {
        Eigen::MatrixXd& z = observation_probs_[static_cast<std::size_t>(act)];
        if (m.word == Numbers::Word::uniform) {
          z.setConstant(1.0 / num_obs);
        } else {
          for (int s = 0; s < n; ++s) {
            for (int o = 0; o < num_obs; ++o) {
              z(s, o) = m.values[static_cast<std::size_t>(s) * num_obs + o];
            }
          }
        }
      }
      return;
    }
    next();
    const int s = reference(Kind::state, true, "an end state");
    const auto [s0, s1] = span(s, Kind::state);
    if (peek().kind != TokenKind::colon) {
      const Numbers row = numbers(
          num_obs, fmt::format("'O: {} : {}'", name_of(Kind::action, a), name_of(Kind::state, s)),
          "one per observation", {Numbers::Word::uniform}, true);
      for (int act = a0; act < a1; ++act) {
        for (int to = s0; to < s1; ++to) {
          for (int o = 0; o < num_obs; ++o) {
            observation_probs_[static_cast<std::size_t>(act)](to, o) =
                row.word == Numbers::Word::uniform ? 1.0 / num_obs
                                                   : row.values[static_cast<std::size_t>(o)];
          }
        }
      }
      return;
    }
    next();
    const int o = reference(Kind::observation, true, "an observation");
    const auto [o0, o1] = span(o, Kind::observation);
    const std::string what = fmt::format("'O: {} : {} : {}'", name_of(Kind::action, a),
                                         name_of(Kind::state, s), name_of(Kind::observation, o));
    const double p = probability(single_value(what), what);
    for (int act = a0; act < a1; ++act) {
      observation_probs_[static_cast<std::size_t>(act)]
          .block(s0, o0, s1 - s0, o1 - o0)
          .setConstant(p);
    }
  }

  void parse_reward() {
    const int n = states_.size();
    const int num_obs = observations_.size();
    RewardEntry e;
    expect_colon("'R'");
    e.action = reference(Kind::action, true, "an action");
    if (peek().kind != TokenKind::colon) {
      fail(peek(), fmt::format("expected ':' and a start state after 'R: {}', found {}; a reward "
                               "entry is R: a : s : s' : o V, R: a : s : s' ROW or R: a : s "
                               "MATRIX",
                               name_of(Kind::action, e.action), describe(peek())));
    }
    next();
    e.state = reference(Kind::state, true, "a start state");
    const std::string head =
        fmt::format("R: {} : {}", name_of(Kind::action, e.action), name_of(Kind::state, e.state));
    if (peek().kind != TokenKind::colon) {
      e.form = RewardEntry::Form::matrix;
      e.values = numbers(n * num_obs, "'" + head + "'",
                         fmt::format("{} rows of {}, row s' column o", n, num_obs), {}, false)
                     .values;
      rewards_.push_back(std::move(e));
      return;
    }
    next();
    e.next = reference(Kind::state, true, "an end state");
    const std::string head3 = head + " : " + name_of(Kind::state, e.next);
    if (peek().kind != TokenKind::colon) {
      e.form = RewardEntry::Form::row;
      e.values = numbers(num_obs, "'" + head3 + "'", "one per observation", {}, false).values;
      rewards_.push_back(std::move(e));
      return;
    }
    next();
    e.observation = reference(Kind::observation, true, "an observation");
    const std::string what = "'" + head3 + " : " + name_of(Kind::observation, e.observation) + "'";
    e.form = RewardEntry::Form::point;
    e.value = sign_ * number(single_value(what), what);
    rewards_.push_back(std::move(e));
  }

  std::string name_of(Kind k, int index) { return index < 0 ? "*" : declaration(k).name(index); }

  // --- the model

  FinitePomdp build() {
    const int n = states_.size();
    const int num_actions = actions_.size();
    const int num_obs = observations_.size();
    const Eigen::MatrixXd rewards =
        reduce_rewards(rewards_, transitions_, observation_probs_, n, num_obs);
    PomdpBuilder b(n, num_actions, num_obs);
    b.set_name(model_name(source_)).set_gamma(discount_).set_initial_belief(belief_);
    for (int s = 0; s < n; ++s) b.set_state_name(s, states_.name(s));
    for (int a = 0; a < num_actions; ++a) b.set_action_name(a, actions_.name(a));
    for (int o = 0; o < num_obs; ++o) b.set_observation_name(o, observations_.name(o));
    for (int a = 0; a < num_actions; ++a) {
      const Eigen::MatrixXd& t = transitions_[static_cast<std::size_t>(a)];
      const Eigen::MatrixXd& z = observation_probs_[static_cast<std::size_t>(a)];
      for (int s = 0; s < n; ++s) {
        for (int next_s = 0; next_s < n; ++next_s) {
          if (t(s, next_s) != 0.0) b.set_transition(s, a, next_s, t(s, next_s));
        }
        for (int o = 0; o < num_obs; ++o) {
          if (z(s, o) != 0.0) b.set_observation(a, s, o, z(s, o));
        }
        if (rewards(s, a) != 0.0) b.set_reward(s, a, rewards(s, a));
      }
    }
    try {
      return b.build();
    } catch (const InvalidModel& e) {
      // "tiger: T(·|s=...) sums to 0.9, not 1" -> "pomdps/tiger.pomdp: T(·|s=...) ...".
      std::string_view what = e.what();
      const std::string model_prefix = model_name(source_) + ": ";
      if (what.starts_with(model_prefix)) what.remove_prefix(model_prefix.size());
      throw InvalidModel(source_ + ": " + std::string(what));
    }
  }

  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
  std::string source_;

  std::optional<Token> discount_token_;
  std::optional<Token> values_token_;
  double discount_ = 0.0;
  double sign_ = 1.0;  // -1 for `values: cost`
  Declaration states_;
  Declaration actions_;
  Declaration observations_;
  std::vector<double> belief_;
  std::vector<Eigen::MatrixXd> transitions_;        // A matrices S×S
  std::vector<Eigen::MatrixXd> observation_probs_;  // A matrices S×O
  std::vector<RewardEntry> rewards_;
};

// ---------------------------------------------------------------------------------------------
// Writing

// The declaration of `names`: the count when they are "0" .. "N-1", else the names, which must
// be distinct declarable names.
std::string declare(const std::vector<std::string>& names, const char* what) {
  bool numbered = true;
  for (std::size_t i = 0; i < names.size() && numbered; ++i) {
    numbered = names[i] == std::to_string(i);
  }
  if (numbered) return std::to_string(names.size());
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string& name = names[i];
    if (!is_declarable(name)) {
      throw InvalidModel(fmt::format(
          "write_pomdp: {} {} name {} cannot be written in the .POMDP format: a name is a letter "
          "followed by letters, digits, '_' and '-', and not a word of the format",
          what, i, quote(name)));
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (names[j] == name) {
        throw InvalidModel(fmt::format(
            "write_pomdp: {}s {} and {} are both named {}; the .POMDP format needs distinct names",
            what, j, i, quote(name)));
      }
    }
    out += (i == 0 ? "" : " ") + name;
  }
  return out;
}

void append_matrix(std::string& out, const Eigen::MatrixXd& m) {
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    for (Eigen::Index c = 0; c < m.cols(); ++c) {
      out += fmt::format("{}{}", c == 0 ? "" : " ", m(r, c));
    }
    out += '\n';
  }
}

}  // namespace

FinitePomdp parse_pomdp(std::string_view text, const std::string& name) {
  return PomdpParser(text, name).parse();
}

FinitePomdp load_pomdp(const std::string& path) {
  return parse_pomdp(read_text_file(path, ".POMDP file"), path);
}

std::string write_pomdp(const FinitePomdp& pomdp) {
  const std::string states = declare(pomdp.state_names(), "state");
  const std::string actions = declare(pomdp.action_names(), "action");
  const std::string observations = declare(pomdp.observation_names(), "observation");
  // References in the entries: the name, or the index when declared by a count (the same text).
  const auto action = [&](Action a) { return pomdp.action_name(a); };
  const auto state = [&](State s) { return pomdp.state_name(s); };

  std::string out;
  out += fmt::format(
      "# {}, written by rl::pomdp::write_pomdp. The rewards are R(s,a), written as\n"
      "# R: a : s : * : * V.\n",
      pomdp.name());
  out += fmt::format("discount: {}\nvalues: reward\nstates: {}\nactions: {}\nobservations: {}\n",
                     pomdp.gamma(), states, actions, observations);
  out += "start:";
  for (Eigen::Index s = 0; s < pomdp.initial_belief().size(); ++s) {
    out += fmt::format(" {}", pomdp.initial_belief()(s));
  }
  out += "\n";
  for (Action a = 0; a < pomdp.num_actions(); ++a) {
    out += fmt::format("\nT: {}\n", action(a));
    append_matrix(out, pomdp.transition(a));
  }
  for (Action a = 0; a < pomdp.num_actions(); ++a) {
    out += fmt::format("\nO: {}\n", action(a));
    append_matrix(out, pomdp.observation(a));
  }
  out += "\n";
  for (Action a = 0; a < pomdp.num_actions(); ++a) {
    for (State s = 0; s < pomdp.num_states(); ++s) {
      if (pomdp.reward(s, a) != 0.0) {
        out += fmt::format("R: {} : {} : * : * {}\n", action(a), state(s), pomdp.reward(s, a));
      }
    }
  }
  return out;
}

}  // namespace rl::pomdp
