// A registry of named entries that register themselves at start-up, in the file that defines
// them: the catalogue problems (mdp/catalogue.hpp), the TD control learners
// (tabular/learner_registry.hpp), the control environments (deep/control_environments.hpp).
//
//   struct ThingEntry { std::string name; int order = 100; ... };
//   const rl::Registrar<ThingEntry> registrar{{.name = "thing", ...}};   // in thing.cpp
//   for (const ThingEntry& e : rl::Registry<ThingEntry>::entries()) ...  // in listing order
//   ThingEntry e = rl::Registry<ThingEntry>::find("thing", "--thing");
//
// Entry needs a `std::string name` and an `int order` (listing position, ties by name). The
// module that holds registering sources is linked whole (REGISTERS in cmake/RLModule.cmake), or
// the linker would drop the registrations nobody calls.
#pragma once

#include <algorithm>
#include <mutex>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/errors.hpp"

namespace rl {

template <class Entry>
class Registry {
 public:
  // Adds `entry`. Registrations run before main(), where an exception would end the program
  // without a word, so an empty or duplicate name is kept aside and reported by the next read.
  static void add(Entry entry) {
    State& s = state();
    const std::lock_guard<std::mutex> lock(s.mutex);
    const bool taken = std::any_of(s.entries.begin(), s.entries.end(),
                                   [&](const Entry& e) { return e.name == entry.name; });
    if (s.error.empty() && (entry.name.empty() || taken)) {
      s.error = "registered name '" + entry.name + "' is " + (taken ? "taken twice" : "empty") +
                "; allowed: a new, non-empty name";
    }
    if (!entry.name.empty() && !taken) s.entries.push_back(std::move(entry));
  }

  // Every entry in listing order. Throws InvalidOption if a registration was bad.
  static std::vector<Entry> entries() {
    State& s = state();
    std::vector<Entry> out;
    {
      const std::lock_guard<std::mutex> lock(s.mutex);
      if (!s.error.empty()) throw InvalidOption(s.error);
      out = s.entries;
    }
    std::stable_sort(out.begin(), out.end(), [](const Entry& a, const Entry& b) {
      return a.order != b.order ? a.order < b.order : a.name < b.name;
    });
    return out;
  }

  static std::vector<std::string> names() {
    std::vector<std::string> out;
    for (const Entry& e : entries()) out.push_back(e.name);
    return out;
  }

  // The entry called `name`. Throws InvalidOption "<what> = <name>: allowed: a, b, c".
  static Entry find(std::string_view name, std::string_view what) {
    std::vector<Entry> all = entries();
    for (Entry& e : all) {
      if (e.name == name) return std::move(e);
    }
    std::string allowed;
    for (const Entry& e : all) allowed += (allowed.empty() ? "" : ", ") + e.name;
    throw InvalidOption(std::string(what) + " = " + std::string(name) + ": allowed: " + allowed);
  }

 private:
  struct State {
    std::mutex mutex;
    std::vector<Entry> entries;
    std::string error;
  };
  static State& state() {
    static State s;
    return s;
  }
};

// Registers one entry at start-up: `const Registrar<ThingEntry> registrar{{...}};`.
template <class Entry>
struct Registrar {
  explicit Registrar(Entry entry) { Registry<Entry>::add(std::move(entry)); }
};

}  // namespace rl
