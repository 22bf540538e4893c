// The gridworld map files of maps/, compiled into the library: the catalogue's gridworlds
// (gridworlds.cpp) are parsed from them, so each map is written once, as a file a student can
// open, copy and edit. The build copies the files in (cmake/EmbedMaps.cmake).
//
//   GridworldMap m = parse_gridworld_map(embedded_map("cliff_walking.txt"), "cliff_walking.txt");
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace rl::mdp {

// The text of maps/<file>. Throws rl::InvalidOption naming the files there if there is none.
std::string_view embedded_map(std::string_view file);

// The file names, in alphabetical order.
std::vector<std::string> embedded_map_names();

namespace detail {
// (file name, text) pairs, generated at build time.
std::span<const std::pair<std::string_view, std::string_view>> embedded_map_files();
}  // namespace detail

}  // namespace rl::mdp
