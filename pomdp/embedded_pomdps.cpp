#include "pomdp/embedded_pomdps.hpp"

#include <algorithm>

#include "core/errors.hpp"
#include "pomdp/pomdp_format.hpp"

namespace rl::pomdp {

namespace {

constexpr std::string_view kExtension = ".pomdp";

std::string_view without_extension(std::string_view file) {
  if (file.ends_with(kExtension)) file.remove_suffix(kExtension.size());
  return file;
}

}  // namespace

std::vector<std::string> embedded_pomdp_names() {
  std::vector<std::string> names;
  for (const auto& [file, text] : detail::embedded_pomdp_files()) {
    names.emplace_back(without_extension(file));
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string_view embedded_pomdp_text(std::string_view name) {
  const std::string_view wanted = without_extension(name);
  for (const auto& [file, text] : detail::embedded_pomdp_files()) {
    if (without_extension(file) == wanted) return text;
  }
  std::string allowed;
  for (const std::string& known : embedded_pomdp_names()) {
    allowed += (allowed.empty() ? "" : ", ") + known;
  }
  throw InvalidOption("pomdp file = " + std::string(name) + ": allowed: " + allowed);
}

FinitePomdp embedded_pomdp(std::string_view name) {
  const std::string_view text = embedded_pomdp_text(name);
  return parse_pomdp(text, std::string(without_extension(name)) + std::string(kExtension));
}

}  // namespace rl::pomdp
