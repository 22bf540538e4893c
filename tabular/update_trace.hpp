// One line of text per Update, for --trace in the lessons (algorithms never print; this only
// builds the string):
//
//   Q(s=36,→) −1.00 → −1.50  target = −1 + 1.0·max Q(s′=37,·) = −2.00
//   Q1(s=0,←) 0.00 → −0.01  target = 0 + 1.0·Q2(s′=1,argmax Q1=a3) = −0.10
//   Q(s=5,↑) −3.00 → −3.20  target = −4 + 0.81·Q(s′=9,→) = −5.00      (n-step)
#pragma once

#include <functional>
#include <string>

#include "tabular/td_common.hpp"

namespace rl::tabular {

struct TraceLabels {
  std::function<std::string(State)> state = {};    // default: the index, "36"
  std::function<std::string(Action)> action = {};  // default: "a<index>"
  bool unicode = true;                             // false: ASCII only (-> ' * E_pi)
  int precision = 2;                               // digits of the values
};

std::string format_update(const Update& update, const TraceLabels& labels = {});

}  // namespace rl::tabular
