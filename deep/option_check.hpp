// Option validation with the toolkit's one message shape (core/errors.hpp):
//   "<who>.<name> = <value>: allowed: <rule>"   (rl::InvalidOption)
//
//   const OptionCheck check("PpoOptions");
//   check.unit("gamma", o.gamma);
//   check.at_least("epochs", o.epochs, 1);
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace rl::deep {

// Validation messages: "<who>.<name> = <value>: allowed: <rule>" (rl::InvalidOption).
class OptionCheck {
 public:
  explicit OptionCheck(std::string who) : who_(std::move(who)) {}
  [[noreturn]] void fail(const std::string& what) const;  // "<who>.<what>"
  [[noreturn]] void fail(const char* name, const std::string& value,
                         const std::string& allowed) const;
  void positive(const char* name, double v) const;      // finite, > 0
  void non_negative(const char* name, double v) const;  // finite, ≥ 0
  void unit(const char* name, double v) const;          // in [0, 1]
  void at_least(const char* name, long long v, long long min) const;
  void hidden_sizes(const char* name, const std::vector<int>& sizes) const;  // each ≥ 1

 private:
  std::string who_;
};

}  // namespace rl::deep
