#include "planning/nim.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "planning/zobrist.hpp"

namespace rl::planning {

Nim::Nim(NimOptions options) : initial_(std::move(options.heaps)) {
  if (initial_.empty() || static_cast<int>(initial_.size()) > kMaxHeaps) {
    throw InvalidOption(
        fmt::format("NimOptions.heaps = {} heaps: allowed: 1 to {}", initial_.size(), kMaxHeaps));
  }
  for (std::size_t i = 0; i < initial_.size(); ++i) {
    if (initial_[i] < 0 || initial_[i] > kMaxHeapSize) {
      throw InvalidOption(
          fmt::format("NimOptions.heaps[{}] = {}: allowed: 0 to {}", i, initial_[i], kMaxHeapSize));
    }
    max_heap_ = std::max(max_heap_, initial_[i]);
    total_ += initial_[i];
  }
  keys_ = zobrist_keys(initial_.size() * static_cast<std::size_t>(max_heap_ + 1) + 1,
                       0x4E11'0000'0000'0003ULL);
}

std::string Nim::name() const {
  std::string heaps;
  for (int h : initial_) heaps += (heaps.empty() ? "" : "-") + std::to_string(h);
  return "nim " + heaps;
}

Nim::State Nim::state_of(const std::vector<int>& heaps, int to_move) const {
  if (heaps.size() != initial_.size()) {
    throw InvalidModel(fmt::format("nim: {} heap sizes given, the game has {} heaps", heaps.size(),
                                   initial_.size()));
  }
  if (to_move != 0 && to_move != 1) {
    throw InvalidModel(fmt::format("nim: player to move {}: allowed 0 or 1", to_move));
  }
  State s;
  s.to_move = static_cast<std::uint8_t>(to_move);
  for (std::size_t i = 0; i < heaps.size(); ++i) {
    if (heaps[i] < 0 || heaps[i] > max_heap_) {
      throw InvalidModel(
          fmt::format("nim: heap {} of size {}: allowed 0 .. {}", i, heaps[i], max_heap_));
    }
    s.heaps[i] = static_cast<std::uint8_t>(heaps[i]);
    s.hash ^= key(static_cast<int>(i), heaps[i]);
  }
  if (to_move == 1) s.hash ^= keys_.back();
  return s;
}

void Nim::legal_actions(const State& s, std::vector<Action>& actions) const {
  actions.clear();
  for (int h = 0; h < num_heaps(); ++h) {
    for (int k = 1; k <= heap(s, h); ++k) actions.push_back(action(h, k));
  }
}

Nim::State Nim::apply(const State& s, Action a) const {
  const int h = a >= 0 ? a / max_heap_ : -1;
  const int take = a >= 0 ? a % max_heap_ + 1 : 0;
  if (h < 0 || h >= num_heaps() || take > heap(s, h)) [[unlikely]] {
    throw IllegalMove(
        fmt::format("nim: action {} (heap {}, take {}) is illegal at heaps {} (legal: "
                    "take 1 .. size from a non-empty heap)",
                    a, h, take, to_string(s)));
  }
  State next = s;
  const int size = heap(s, h);
  next.heaps[static_cast<std::size_t>(h)] = static_cast<std::uint8_t>(size - take);
  next.hash ^= key(h, size) ^ key(h, size - take) ^ keys_.back();
  next.to_move = static_cast<std::uint8_t>(1 - s.to_move);
  return next;
}

bool Nim::is_terminal(const State& s) const {
  for (int h = 0; h < num_heaps(); ++h) {
    if (heap(s, h) > 0) return false;
  }
  return true;
}

int Nim::nim_sum(const State& s) const {
  int x = 0;
  for (int h = 0; h < num_heaps(); ++h) x ^= heap(s, h);
  return x;
}

std::string Nim::to_string(const State& s) const {
  std::string out;
  for (int h = 0; h < num_heaps(); ++h) out += (h ? " " : "") + std::to_string(heap(s, h));
  return out;
}

std::string Nim::action_name(const State&, Action a) const {
  return fmt::format("{}:{}", a / max_heap_, a % max_heap_ + 1);
}

std::string Nim::render(const State& s, const BoardStyle& style) const {
  std::string out;
  for (int h = 0; h < num_heaps(); ++h) {
    std::string sticks;
    for (int k = 0; k < heap(s, h); ++k) sticks += style.unicode ? "▮" : "|";
    out +=
        fmt::format("heap {}  {}{}  {}\n", h, sticks,
                    std::string(static_cast<std::size_t>(max_heap_ - heap(s, h)), ' '), heap(s, h));
  }
  if (style.show_moves) out += "move: heap:count, e.g. 0:1\n";
  return out;
}

}  // namespace rl::planning
