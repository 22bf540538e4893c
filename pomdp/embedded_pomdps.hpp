// The problem files of pomdps/, compiled into the library, so that a lesson or a test can open a
// classic POMDP without the files on disk. Each problem is written once, as a .POMDP file a
// student can open, copy and edit (docs/pomdp-format.md); the build copies the files in.
//
//   FinitePomdp tiger = embedded_pomdp("tiger");            // pomdps/tiger.pomdp, parsed
//   std::string_view text = embedded_pomdp_text("tiger");   // its text
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "pomdp/finite_pomdp.hpp"

namespace rl::pomdp {

// The text of pomdps/<name>.pomdp; `name` may be written with or without ".pomdp". Throws
// rl::InvalidOption naming the problems there if there is none.
std::string_view embedded_pomdp_text(std::string_view name);

// The problem parsed (parse_pomdp), named after its file ("tiger").
FinitePomdp embedded_pomdp(std::string_view name);

// The problems' names without ".pomdp", in alphabetical order.
std::vector<std::string> embedded_pomdp_names();

namespace detail {
// (file name, text) pairs, generated when the build is configured.
std::span<const std::pair<std::string_view, std::string_view>> embedded_pomdp_files();
}  // namespace detail

}  // namespace rl::pomdp
