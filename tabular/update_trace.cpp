#include "tabular/update_trace.hpp"

#include <cmath>

#include <fmt/format.h>

namespace rl::tabular {
namespace {

std::string replace_minus(std::string text, bool unicode) {
  if (!unicode) return text;
  std::string out;
  for (const char c : text) {
    if (c == '-') {
      out += "\u2212";
    } else {
      out += c;
    }
  }
  return out;
}

// Shortest form of a parameter: "-1", "0.5"; a discount keeps one decimal ("1.0").
std::string short_number(double x, bool keep_decimal) {
  std::string s = fmt::format("{:.4g}", x + 0.0);  // + 0.0 turns -0 into 0
  if (keep_decimal && s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

}  // namespace

std::string format_update(const Update& u, const TraceLabels& labels) {
  const bool uni = labels.unicode;
  const auto state = [&](State s) { return labels.state ? labels.state(s) : std::to_string(s); };
  const auto action = [&](Action a) {
    return labels.action ? labels.action(a) : fmt::format("a{}", a);
  };
  const auto value = [&](double x) {
    return replace_minus(fmt::format("{:.{}f}", x + 0.0, labels.precision), uni);
  };
  const std::string prime = uni ? "\u2032" : "'";
  const std::string arrow = uni ? "\u2192" : "->";
  const std::string times = uni ? "\u00b7" : "*";

  if (!u.updated()) return "(no update yet)";
  std::string table = "Q";
  if (u.table == 1) table = "Q1";
  if (u.table == 2) table = "Q2";
  const std::string other = u.table == 1 ? "Q2" : "Q1";
  std::string entry;
  if (u.action == kNoAction) {
    entry = fmt::format("V(s={})", state(u.state));
  } else {
    entry = fmt::format("{}(s={},{})", table, state(u.state), action(u.action));
  }
  std::string line =
      fmt::format("{} {} {} {}  target = ", entry, value(u.old_value), arrow, value(u.new_value));
  const std::string reward = replace_minus(short_number(u.reward, false), uni);
  const std::string discount = replace_minus(short_number(u.discount, true), uni) + times;
  const std::string next = u.next >= 0 ? state(u.next) : "?";
  switch (u.kind) {
    case Target::None:
    case Target::Terminal:
      line += fmt::format("{} (terminal)", reward);
      break;
    case Target::Return:
      line += fmt::format("G = {}", reward);
      break;
    case Target::Sarsa:
      line +=
          fmt::format("{} + {}Q(s{}={},{})", reward, discount, prime, next, action(u.next_action));
      break;
    case Target::NStep:
      line += fmt::format("{} + {}Q(s={},{})", reward, discount, next, action(u.next_action));
      break;
    case Target::Max:
      line += fmt::format("{} + {}max Q(s{}={},{})", reward, discount, prime, next,
                          uni ? "\u00b7" : ".");
      break;
    case Target::Expected:
      line += fmt::format("{} + {}{} Q(s{}={},{})", reward, discount, uni ? "E_\u03c0" : "E_pi",
                          prime, next, uni ? "\u00b7" : ".");
      break;
    case Target::DoubleQ1:
    case Target::DoubleQ2:
      line += fmt::format("{} + {}{}(s{}={},argmax {}={})", reward, discount, other, prime, next,
                          table, action(u.next_action));
      break;
    case Target::StateValue:
      line += fmt::format("{} + {}V(s{}={})", reward, discount, prime, next);
      break;
  }
  line += fmt::format(" = {}", value(u.target));
  if (u.count > 1) line += fmt::format("  ({} entries)", u.count);
  return line;
}

}  // namespace rl::tabular
