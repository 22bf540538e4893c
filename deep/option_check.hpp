// Option validation with one message shape for every learner:
//   "<who>: <name> must be <rule>, got <value>"   (rl::InvalidOption)
//
//   const OptionCheck check("PpoOptions");
//   check.unit("gamma", o.gamma);
//   check.at_least("epochs", o.epochs, 1);
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace rl::deep {

// Validation messages: "<who>: <name> must be <rule>, got <value>" (rl::InvalidOption).
class OptionCheck {
 public:
  explicit OptionCheck(std::string who) : who_(std::move(who)) {}
  [[noreturn]] void fail(const std::string& what) const;
  void positive(const char* name, double v) const;      // finite, > 0
  void non_negative(const char* name, double v) const;  // finite, ≥ 0
  void unit(const char* name, double v) const;          // in [0, 1]
  void at_least(const char* name, long long v, long long min) const;
  void hidden_sizes(const char* name, const std::vector<int>& sizes) const;  // each ≥ 1

 private:
  std::string who_;
};

}  // namespace rl::deep
