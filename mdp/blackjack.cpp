// Blackjack (Sutton & Barto Example 5.1): the simulated environment and the exact model.
#include "mdp/blackjack.hpp"

#include <stdexcept>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "mdp/catalogue.hpp"

namespace rl::mdp {

using namespace blackjack;

namespace {

// Draws a card from the infinite deck: 13 equally likely ranks, the four of value 10 merged.
int draw_card(Rng& rng) {
  const int rank = uniform_int(rng, 13) + 1;  // 1..13
  return rank > 10 ? 10 : rank;
}

// The sum of a hand whose cards add up to `hard` (aces as 1): one ace counts 11 if that fits.
int hand_sum(int hard, bool has_ace) {
  return has_ace && hard + 10 <= 21 ? hard + 10 : hard;
}
bool has_usable_ace(int hard, bool has_ace) {
  return has_ace && hard + 10 <= 21;
}

// Final-sum distribution (17..21, bust) of a dealer holding `hard` with or without an ace, who
// hits below 17 and sticks on 17 or more (soft 17 included).
std::array<double, 6> dealer_from(int hard, bool has_ace) {
  std::array<double, 6> dist{};
  const int sum = hand_sum(hard, has_ace);
  if (sum > 21) {
    dist[5] = 1.0;
    return dist;
  }
  if (sum >= 17) {
    dist[static_cast<std::size_t>(sum - 17)] = 1.0;
    return dist;
  }
  for (int card = 1; card <= 10; ++card) {
    const std::array<double, 6> next = dealer_from(hard + card, has_ace || card == 1);
    for (std::size_t k = 0; k < 6; ++k) dist[k] += card_probability(card) * next[k];
  }
  return dist;
}

// Adds to d0 the decision states reached from a hand of `hard` (+ ace) with probability p,
// hitting automatically while the sum is below 12 (which can never bust).
void auto_hit(int hard, bool has_ace, double p, std::vector<double>& mass_by_hand) {
  const int sum = hand_sum(hard, has_ace);
  if (sum >= 12) {
    const bool usable = has_usable_ace(hard, has_ace);
    mass_by_hand[static_cast<std::size_t>((sum - 12) * 2 + (usable ? 1 : 0))] += p;
    return;
  }
  for (int card = 1; card <= 10; ++card) {
    auto_hit(hard + card, has_ace || card == 1, p * card_probability(card), mass_by_hand);
  }
}

std::string card_name(int card) {
  return card == 1 ? "A" : std::to_string(card);
}

}  // namespace

namespace blackjack {

double card_probability(int card) {
  if (card < 1 || card > 10) {
    throw InvalidOption(fmt::format("blackjack: card {} is out of range [1, 10]", card));
  }
  return card == 10 ? 4.0 / 13.0 : 1.0 / 13.0;
}

State encode(int player_sum, int dealer_showing, bool usable_ace) {
  if (player_sum < 12 || player_sum > 21) {
    throw InvalidOption(
        fmt::format("blackjack::encode: player_sum {} is out of range [12, 21]", player_sum));
  }
  if (dealer_showing < 1 || dealer_showing > 10) {
    throw InvalidOption(fmt::format("blackjack::encode: dealer_showing {} is out of range [1, 10]",
                                    dealer_showing));
  }
  return ((player_sum - 12) * 10 + (dealer_showing - 1)) * 2 + (usable_ace ? 1 : 0);
}

Hand decode(State s) {
  if (s < 0 || s >= kDecisionStates) {
    throw InvalidOption(
        fmt::format("blackjack::decode: state {} is not a decision state (allowed: [0, 200))", s));
  }
  return Hand{12 + s / 20, 1 + (s / 2) % 10, s % 2 == 1};
}

std::string state_name(State s) {
  if (s == kLose) return "lose";
  if (s == kDraw) return "draw";
  if (s == kWin) return "win";
  if (s < 0 || s >= kNumStates) return "s" + std::to_string(s);
  const Hand h = decode(s);
  return fmt::format("sum {}, dealer {}, {}", h.player_sum, card_name(h.dealer_showing),
                     h.usable_ace ? "usable ace" : "no usable ace");
}

std::array<double, 6> dealer_final_distribution(int dealer_showing) {
  if (dealer_showing < 1 || dealer_showing > 10) {
    throw InvalidOption(fmt::format(
        "dealer_final_distribution: dealer_showing {} is out of range [1, 10]", dealer_showing));
  }
  // One card shown; the hidden card is the first draw of the recursion (a sum ≤ 11 always hits).
  return dealer_from(dealer_showing, dealer_showing == 1);
}

}  // namespace blackjack

// ---------------------------------------------------------------------------------------------
// The environment

Blackjack::Blackjack(BlackjackOptions options) : options_(options) {}

int Blackjack::player_sum() const {
  return hand_sum(player_hard_, player_ace_);
}
bool Blackjack::usable_ace() const {
  return has_usable_ace(player_hard_, player_ace_);
}

State Blackjack::reset(Rng& rng) {
  int first = 0;
  int second = 0;
  do {
    first = draw_card(rng);
    second = draw_card(rng);
    player_natural_ = (first == 1 && second == 10) || (first == 10 && second == 1);
  } while (player_natural_ && options_.redeal_naturals);
  player_hard_ = first + second;
  player_ace_ = first == 1 || second == 1;
  while (player_sum() < 12) {  // no decision below 12: hit
    const int card = draw_card(rng);
    player_hard_ += card;
    player_ace_ = player_ace_ || card == 1;
  }
  dealer_showing_ = draw_card(rng);
  dealer_final_ = 0;
  state_ = encode(player_sum(), dealer_showing_, usable_ace());
  return state_;
}

StepResult Blackjack::step(Action action, Rng& rng) {
  if (state_ < 0) throw std::logic_error("Blackjack::step: called before reset()");
  if (state_ >= kDecisionStates) {
    throw std::logic_error("Blackjack::step: the episode has ended; call reset()");
  }
  if (action == kHit) {
    const int card = draw_card(rng);
    player_hard_ += card;
    player_ace_ = player_ace_ || card == 1;
    player_natural_ = false;
    if (player_sum() > 21) {
      state_ = kLose;
      return StepResult{kLose, -1.0, true, false};
    }
    state_ = encode(player_sum(), dealer_showing_, usable_ace());
    return StepResult{state_, 0.0, false, false};
  }
  if (action == kStick) {
    // The dealer reveals the hidden card and hits below 17.
    const int hidden = draw_card(rng);
    const bool dealer_natural =
        (dealer_showing_ == 1 && hidden == 10) || (dealer_showing_ == 10 && hidden == 1);
    int hard = dealer_showing_ + hidden;
    bool ace = dealer_showing_ == 1 || hidden == 1;
    while (hand_sum(hard, ace) < 17) {
      const int card = draw_card(rng);
      hard += card;
      ace = ace || card == 1;
    }
    dealer_final_ = hand_sum(hard, ace);
    const int player = player_sum();
    double reward = 0.0;
    if (player_natural_) {
      reward = dealer_natural ? 0.0 : 1.0;  // only with redeal_naturals = false
    } else if (dealer_final_ > 21 || player > dealer_final_) {
      reward = 1.0;
    } else if (player < dealer_final_) {
      reward = -1.0;
    }
    state_ = reward > 0.0 ? kWin : (reward < 0.0 ? kLose : kDraw);
    return StepResult{state_, reward, true, false};
  }
  throw InvalidModel(fmt::format(
      "Blackjack::step: action {} is not legal in state {} ({}); legal actions: 0 (stick), 1 (hit)",
      action, state_, blackjack::state_name(state_)));
}

std::span<const Action> Blackjack::legal_actions(State s) const {
  if (s >= 0 && s < kDecisionStates) return actions_;
  return {};
}

std::string Blackjack::action_name(Action a) const {
  if (a == kStick) return "stick";
  if (a == kHit) return "hit";
  return Environment::action_name(a);
}

// ---------------------------------------------------------------------------------------------
// The exact model

FiniteMdp blackjack_model() {
  MdpBuilder b(kNumStates, 2);
  b.set_name("blackjack (Example 5.1, exact infinite-deck model)");
  b.set_action_name(kStick, "stick").set_action_name(kHit, "hit");
  for (State s = 0; s < kNumStates; ++s) b.set_state_name(s, state_name(s));
  b.set_terminal(kLose).set_terminal(kDraw).set_terminal(kWin);

  std::array<std::array<double, 6>, 11> dealer{};
  for (int d = 1; d <= 10; ++d) dealer[static_cast<std::size_t>(d)] = dealer_final_distribution(d);

  for (State s = 0; s < kDecisionStates; ++s) {
    const Hand h = decode(s);
    // Stick: compare with the dealer's final sum.
    const std::array<double, 6>& final_sum = dealer[static_cast<std::size_t>(h.dealer_showing)];
    double p_win = final_sum[5];  // the dealer busts
    double p_draw = 0.0;
    double p_lose = 0.0;
    for (int total = 17; total <= 21; ++total) {
      const double p = final_sum[static_cast<std::size_t>(total - 17)];
      if (h.player_sum > total) p_win += p;
      if (h.player_sum == total) p_draw += p;
      if (h.player_sum < total) p_lose += p;
    }
    if (p_win > 0.0) b.add_transition(s, kStick, p_win, kWin, 1.0);
    if (p_draw > 0.0) b.add_transition(s, kStick, p_draw, kDraw, 0.0);
    if (p_lose > 0.0) b.add_transition(s, kStick, p_lose, kLose, -1.0);

    // Hit: one card from the infinite deck; outcomes with the same next state are merged.
    const int hard = h.usable_ace ? h.player_sum - 10 : h.player_sum;
    std::array<double, kDecisionStates> p_next{};
    double p_bust = 0.0;
    for (int card = 1; card <= 10; ++card) {
      const int new_hard = hard + card;
      // A usable ace stays usable while it fits; a new ace is usable if it fits. An ace already
      // counted as 1 (hard ≥ 12) can never become usable again.
      const bool ace = h.usable_ace || card == 1;
      const int sum = hand_sum(new_hard, ace);
      if (sum > 21) {
        p_bust += card_probability(card);
      } else {
        p_next[static_cast<std::size_t>(encode(
            sum, h.dealer_showing, has_usable_ace(new_hard, ace)))] += card_probability(card);
      }
    }
    for (State next = 0; next < kDecisionStates; ++next) {
      const double p = p_next[static_cast<std::size_t>(next)];
      if (p > 0.0) b.add_transition(s, kHit, p, next, 0.0);
    }
    if (p_bust > 0.0) b.add_transition(s, kHit, p_bust, kLose, -1.0);
  }

  // Start: the player's first two cards (no natural), hit up to 12; the dealer's card apart.
  std::vector<double> mass_by_hand(20, 0.0);  // (sum − 12)·2 + usable
  for (int first = 1; first <= 10; ++first) {
    for (int second = 1; second <= 10; ++second) {
      const bool natural = (first == 1 && second == 10) || (first == 10 && second == 1);
      if (natural) continue;  // dealt again (BlackjackOptions::redeal_naturals)
      auto_hit(first + second, first == 1 || second == 1,
               card_probability(first) * card_probability(second), mass_by_hand);
    }
  }
  double total = 0.0;  // = 1 − 8/169
  for (double m : mass_by_hand) total += m;
  std::vector<double> d0(kNumStates, 0.0);
  for (int sum = 12; sum <= 21; ++sum) {
    for (int usable = 0; usable <= 1; ++usable) {
      const double p_hand = mass_by_hand[static_cast<std::size_t>((sum - 12) * 2 + usable)] / total;
      for (int d = 1; d <= 10; ++d) {
        d0[static_cast<std::size_t>(encode(sum, d, usable == 1))] = p_hand * card_probability(d);
      }
    }
  }
  b.set_start_distribution(std::move(d0));

  // Figure 5.1: usable ace on top, no usable ace below; sum 21 at the top of each panel.
  GridLayout grid(21, 10);
  for (int col = 0; col < 10; ++col) {
    grid.wall[static_cast<std::size_t>(grid.cell(10, col))] = true;
  }
  for (State s = 0; s < kDecisionStates; ++s) {
    const Hand h = decode(s);
    const int row = (h.usable_ace ? 0 : 11) + (21 - h.player_sum);
    grid.cell_state[static_cast<std::size_t>(grid.cell(row, h.dealer_showing - 1))] = s;
  }
  b.set_grid(std::move(grid));
  b.set_gamma(1.0);
  return b.build();
}

// In the catalogue (catalogue.hpp), in course order.
namespace {
const ProblemRegistrar registrar{{.name = "blackjack",
                                  .description = "S&B Ex. 5.1: exact infinite deck",
                                  .build = [] { return blackjack_model(); },
                                  .large = false,
                                  .order = 120}};
}  // namespace

}  // namespace rl::mdp
