#include "bandits/agent_spec.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include <fmt/core.h>

#include "core/errors.hpp"

namespace rl::bandits {

namespace {

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  const auto last = s.find_last_not_of(" \t");
  return s.substr(first, last - first + 1);
}

[[noreturn]] void bad_item(const std::string& item, const std::string& why) {
  throw InvalidOption(fmt::format("agent '{}': {}; allowed: {}", item, why, agent_spec_forms()));
}

double parse_number(const std::string& text, const std::string& item) {
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE ||
      !std::isfinite(value)) {
    bad_item(item, fmt::format("'{}' is not a number", text));
  }
  return value;
}

int parse_whole(const std::string& text, const std::string& item) {
  const double value = parse_number(text, item);
  if (value != std::floor(value) || value < 1 || value > 1e9) {
    bad_item(item, fmt::format("'{}' is not a whole number >= 1", text));
  }
  return static_cast<int>(value);
}

}  // namespace

std::string agent_spec_forms() {
  return "greedy, uniform, eps:E, eps:E@ALPHA, eps-1/t:E, eps-linear:E, eps-notes[:E], "
         "optimistic:Q1, etc:N, ucb:C, ucb1, gradient:ALPHA, gradient-nb:ALPHA, "
         "softmax:TAU[@ALPHA], "
         "ts-beta, ts-gauss";
}

Agent parse_agent(const std::string& raw, int arms, int steps) {
  const std::string item = trim(raw);
  if (item.empty()) bad_item(raw, "empty item");
  const auto colon = item.find(':');
  const std::string kind = item.substr(0, colon);
  std::string value_text = colon == std::string::npos ? "" : item.substr(colon + 1);
  // An optional "@ALPHA" suffix on the value: a constant step size.
  double alpha = 0.0;
  if (const auto at = value_text.find('@'); at != std::string::npos) {
    if (kind != "eps" && kind != "softmax")
      bad_item(item, "'@ALPHA' only goes with eps: and softmax:");
    alpha = parse_number(value_text.substr(at + 1), item);
    value_text = value_text.substr(0, at);
  }
  const bool has_value = colon != std::string::npos;
  auto value = [&]() {
    if (!has_value || value_text.empty()) bad_item(item, "'" + kind + "' needs a value after ':'");
    return parse_number(value_text, item);
  };
  auto no_value = [&]() {
    if (has_value) bad_item(item, "'" + kind + "' takes no value");
  };
  try {
    if (kind == "greedy") {
      no_value();
      return EpsilonGreedy(arms, {.epsilon = 0.0});
    }
    if (kind == "uniform") {
      no_value();
      return EpsilonGreedy(arms, {.epsilon = 1.0});
    }
    if (kind == "eps") return EpsilonGreedy(arms, {.epsilon = value(), .alpha = alpha});
    if (kind == "eps-1/t") {
      return EpsilonGreedy(
          arms, {.epsilon = value(), .schedule = EpsilonDecay::InverseTime, .decay_steps = arms});
    }
    if (kind == "eps-linear") {
      return EpsilonGreedy(arms, {.epsilon = value(),
                                  .schedule = EpsilonDecay::Linear,
                                  .decay_steps = std::max(steps, 1)});
    }
    if (kind == "eps-notes") {
      const double e = has_value ? value() : 1.0;
      return EpsilonGreedy(arms, {.epsilon = e, .schedule = EpsilonDecay::CourseNotes});
    }
    if (kind == "optimistic") {
      return EpsilonGreedy(arms, {.epsilon = 0.0, .alpha = 0.1, .initial_value = value()});
    }
    if (kind == "etc") {
      if (!has_value) bad_item(item, "'etc' needs N after ':'");
      return ExploreFirst(arms, {.pulls_per_arm = parse_whole(value_text, item)});
    }
    if (kind == "ucb") return Ucb(arms, {.c = value()});
    if (kind == "ucb1") {
      no_value();
      return Ucb::ucb1(arms);
    }
    if (kind == "gradient") return GradientBandit(arms, {.alpha = value(), .baseline = true});
    if (kind == "gradient-nb") return GradientBandit(arms, {.alpha = value(), .baseline = false});
    if (kind == "softmax") return Softmax(arms, {.temperature = value(), .alpha = alpha});
    if (kind == "ts-beta") {
      no_value();
      return BetaThompson(arms);
    }
    if (kind == "ts-gauss") {
      no_value();
      return GaussianThompson(arms);
    }
  } catch (const InvalidOption& e) {
    if (std::string(e.what()).rfind("agent '", 0) == 0) throw;
    throw InvalidOption(fmt::format("agent '{}': {}", item, e.what()));
  }
  bad_item(item, fmt::format("unknown agent '{}'", kind));
}

std::vector<Agent> parse_agents(const std::string& list, int arms, int steps) {
  std::vector<Agent> agents;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = list.find(',', start);
    agents.push_back(parse_agent(list.substr(start, comma - start), arms, steps));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return agents;
}

}  // namespace rl::bandits
