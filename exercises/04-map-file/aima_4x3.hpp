// The published numbers of the 4×3 world (Russell & Norvig, Artificial Intelligence: A Modern
// Approach, 3rd ed., §17.1–17.2), for the checks and `exercise run 04`. Nothing to edit here.
#pragma once

#include <array>
#include <cmath>
#include <string>

namespace rl::exercises::aima_4x3 {

inline constexpr int kRows = 3;
inline constexpr int kCols = 4;

// Figure 17.3: the utilities U(s) of the optimal policy with R(s) = −0.04 and γ = 1, to three
// decimals, row 0 at the top (the book's row 3). NaN: the wall and the two terminal cells.
inline const std::array<std::array<double, kCols>, kRows> kUtilities = {{
    {0.812, 0.868, 0.918, std::nan("")},
    {0.762, std::nan(""), 0.660, std::nan("")},
    {0.705, 0.655, 0.611, 0.388},
}};

// The book's R(s) is paid in the state being left, the toolkit's reward on the move that
// leaves it; with −0.04 for every non-terminal state the two differ by that one reward:
//   v(s) = U(s) − R(s) = U(s) + 0.04       for every non-terminal s.
inline constexpr double kStepReward = -0.04;

// Figure 17.2(a): the optimal policy for R(s) = −0.04 ("" on the wall and the terminals). Note
// (2,2) and (2,3), the bottom row: they take the long way round, away from the −1.
inline const std::array<std::array<const char*, kCols>, kRows> kPolicy = {{
    {"right", "right", "right", ""},
    {"up", "", "up", ""},
    {"up", "left", "left", "left"},
}};

}  // namespace rl::exercises::aima_4x3
