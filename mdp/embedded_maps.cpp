#include "mdp/embedded_maps.hpp"

#include <algorithm>

#include "core/errors.hpp"

namespace rl::mdp {

std::vector<std::string> embedded_map_names() {
  std::vector<std::string> names;
  for (const auto& [file, text] : detail::embedded_map_files()) names.emplace_back(file);
  std::sort(names.begin(), names.end());
  return names;
}

std::string_view embedded_map(std::string_view file) {
  for (const auto& [name, text] : detail::embedded_map_files()) {
    if (name == file) return text;
  }
  std::string allowed;
  for (const std::string& name : embedded_map_names()) {
    allowed += (allowed.empty() ? "" : ", ") + name;
  }
  throw InvalidOption("map file = " + std::string(file) + ": allowed: " + allowed);
}

}  // namespace rl::mdp
