// Blackjack (S&B Example 5.1): encoding, the dealer's final-sum distribution (against a brute-force
// enumeration of card sequences), the exact model's transitions, the exact model's values for the
// policy "stick on 20 or 21" against a brute-force enumeration of the player's cards, and Monte
// Carlo estimates from the Environment against those values.
#include "mdp/blackjack.hpp"

#include <array>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/rng.hpp"

namespace rl::mdp {
namespace {

using namespace blackjack;

TEST(Blackjack, EncodingAndNames) {
  for (State s = 0; s < kDecisionStates; ++s) {
    const Hand h = decode(s);
    EXPECT_EQ(encode(h.player_sum, h.dealer_showing, h.usable_ace), s);
  }
  EXPECT_EQ(encode(12, 1, false), 0);
  EXPECT_EQ(encode(21, 10, true), 199);
  EXPECT_EQ(state_name(encode(13, 1, true)), "sum 13, dealer A, usable ace");
  EXPECT_EQ(state_name(encode(20, 10, false)), "sum 20, dealer 10, no usable ace");
  EXPECT_EQ(state_name(kWin), "win");
  EXPECT_THROW(encode(11, 1, false), InvalidOption);
  EXPECT_THROW(encode(12, 11, false), InvalidOption);
  EXPECT_THROW(decode(kLose), InvalidOption);
  double total = 0.0;
  for (int c = 1; c <= 10; ++c) total += card_probability(c);
  EXPECT_DOUBLE_EQ(total, 1.0);
}

// The dealer's final sum by brute force: every sequence of cards, each hand re-scored from its
// list of cards (an independent formulation of the same rules).
std::array<double, 6> dealer_by_enumeration(int showing) {
  std::array<double, 6> dist{};
  std::vector<int> cards{showing};
  std::function<void(double)> play = [&](double p) {
    int hard = 0;
    bool ace = false;
    for (int c : cards) {
      hard += c;
      ace = ace || c == 1;
    }
    const int sum = (ace && hard + 10 <= 21) ? hard + 10 : hard;
    if (sum > 21) {
      dist[5] += p;
    } else if (sum >= 17) {
      dist[static_cast<std::size_t>(sum - 17)] += p;
    } else {
      for (int c = 1; c <= 10; ++c) {
        cards.push_back(c);
        play(p * (c == 10 ? 4.0 / 13.0 : 1.0 / 13.0));
        cards.pop_back();
      }
    }
  };
  play(1.0);
  return dist;
}

TEST(Blackjack, DealerFinalDistribution) {
  for (int d = 1; d <= 10; ++d) {
    const std::array<double, 6> exact = dealer_final_distribution(d);
    const std::array<double, 6> brute = dealer_by_enumeration(d);
    double total = 0.0;
    for (std::size_t k = 0; k < 6; ++k) {
      EXPECT_NEAR(exact[k], brute[k], 1e-12) << "showing " << d << " outcome " << k;
      total += exact[k];
    }
    EXPECT_NEAR(total, 1.0, 1e-12);
  }
  // The published infinite-deck table (dealer stands on soft 17, no peek), to 4 digits:
  // showing 2: 17..21 = 13.98, 13.49, 12.97, 12.40, 11.80 %, bust 35.36 %;
  // showing A: 13.08 % for each of 17..20 and 36.16 % for 21; showing 6: 16.54 % for 17.
  const std::array<double, 6> two = {0.1398, 0.1349, 0.1297, 0.1240, 0.1180, 0.3536};
  for (std::size_t k = 0; k < 6; ++k) EXPECT_NEAR(dealer_final_distribution(2)[k], two[k], 5e-5);
  EXPECT_NEAR(dealer_final_distribution(1)[0], 0.1308, 5e-5);
  EXPECT_NEAR(dealer_final_distribution(1)[4], 0.3616, 5e-5);
  EXPECT_NEAR(dealer_final_distribution(6)[0], 0.1654, 5e-5);
}

double prob_of(const FiniteMdp& mdp, State s, Action a, State next) {
  double p = 0.0;
  for (const Outcome& o : mdp.outcomes(s, a)) {
    if (o.next == next) p += o.prob;
  }
  return p;
}

TEST(Blackjack, ExactModelTransitions) {
  const FiniteMdp mdp = blackjack_model();
  EXPECT_EQ(mdp.num_states(), kNumStates);
  EXPECT_EQ(mdp.num_actions(), 2);
  EXPECT_EQ(mdp.action_name(kHit), "hit");
  EXPECT_EQ(mdp.terminal_states().size(), 3u);
  for (State s = 0; s < kDecisionStates; ++s) EXPECT_EQ(mdp.legal_actions(s).size(), 2u);
  // Hitting a hard 12 busts only on a ten.
  EXPECT_NEAR(prob_of(mdp, encode(12, 5, false), kHit, kLose), 4.0 / 13.0, 1e-15);
  EXPECT_NEAR(prob_of(mdp, encode(12, 5, false), kHit, encode(13, 5, false)), 1.0 / 13.0, 1e-15);
  // Hitting a hard 21 always busts; a soft 21 never does.
  EXPECT_NEAR(prob_of(mdp, encode(21, 3, false), kHit, kLose), 1.0, 1e-15);
  EXPECT_EQ(prob_of(mdp, encode(21, 3, true), kHit, kLose), 0.0);
  // Soft 13 + ten = hard 13; soft 13 + 8 = soft 21; soft 13 + ace = soft 14.
  EXPECT_NEAR(prob_of(mdp, encode(13, 7, true), kHit, encode(13, 7, false)), 4.0 / 13.0, 1e-15);
  EXPECT_NEAR(prob_of(mdp, encode(13, 7, true), kHit, encode(21, 7, true)), 1.0 / 13.0, 1e-15);
  EXPECT_NEAR(prob_of(mdp, encode(13, 7, true), kHit, encode(14, 7, true)), 1.0 / 13.0, 1e-15);
  // Soft 20 + 2 = hard 12.
  EXPECT_NEAR(prob_of(mdp, encode(20, 7, true), kHit, encode(12, 7, false)), 1.0 / 13.0, 1e-15);
  // Sticking on 21 never loses; on 16 it wins only when the dealer busts.
  EXPECT_EQ(prob_of(mdp, encode(21, 10, false), kStick, kLose), 0.0);
  EXPECT_NEAR(prob_of(mdp, encode(16, 6, false), kStick, kWin), dealer_final_distribution(6)[5],
              1e-15);
  EXPECT_NEAR(mdp.expected_reward(encode(16, 6, false), kStick),
              2.0 * dealer_final_distribution(6)[5] - 1.0, 1e-12);
}

// The policy of Example 5.1: stick on 20 or 21, otherwise hit.
Action stick_on_20(State s) {
  return decode(s).player_sum >= 20 ? kStick : kHit;
}

// v of that policy in the exact model: sweeps until nothing changes (the model is acyclic, so
// this is exact after as many sweeps as the longest episode).
std::vector<double> exact_values(const FiniteMdp& mdp) {
  std::vector<double> v(kNumStates, 0.0);
  for (int sweep = 0; sweep < 30; ++sweep) {
    for (State s = 0; s < kDecisionStates; ++s) {
      double value = 0.0;
      for (const Outcome& o : mdp.outcomes(s, stick_on_20(s))) {
        value += o.prob * (o.reward + v[static_cast<std::size_t>(o.next)]);
      }
      v[static_cast<std::size_t>(s)] = value;
    }
  }
  return v;
}

// 500k episodes from the environment. Every visit of a state s (states never repeat within an
// episode) contributes the return that followed. Tolerances: 4 standard errors of the mean for
// a few chosen states and for the whole episode's return; 5 for every state visited at least
// 1000 times (200 comparisons at 5 s.e.: a false failure has probability < 1e-4).
TEST(Blackjack, MonteCarloMatchesTheExactModel) {
  const FiniteMdp mdp = blackjack_model();
  const std::vector<double> v = exact_values(mdp);

  Blackjack env;
  Rng rng = make_rng(51);
  std::vector<double> sum(kDecisionStates, 0.0), sum_sq(kDecisionStates, 0.0);
  std::vector<int> visits(kDecisionStates, 0);
  std::vector<int> starts(kDecisionStates, 0);
  std::vector<State> visited;
  const int episodes = 500000;
  double total = 0.0, total_sq = 0.0;
  for (int e = 0; e < episodes; ++e) {
    visited.clear();
    State s = env.reset(rng);
    ++starts[static_cast<std::size_t>(s)];
    double g = 0.0;
    for (;;) {
      visited.push_back(s);
      const StepResult r = env.step(stick_on_20(s), rng);
      g += r.reward;
      if (r.terminated) break;
      s = r.next;
    }
    for (State x : visited) {  // γ = 1 and only the last reward is nonzero: G_t = g
      sum[static_cast<std::size_t>(x)] += g;
      sum_sq[static_cast<std::size_t>(x)] += g * g;
      ++visits[static_cast<std::size_t>(x)];
    }
    total += g;
    total_sq += g * g;
  }

  auto check = [&](State s, double k) {
    const auto i = static_cast<std::size_t>(s);
    ASSERT_GT(visits[i], 100) << state_name(s);
    const double mean = sum[i] / visits[i];
    const double var = sum_sq[i] / visits[i] - mean * mean;
    const double se = std::sqrt(var / visits[i]) + 1e-12;
    EXPECT_NEAR(mean, v[i], k * se) << state_name(s) << " visits " << visits[i];
  };
  for (State s :
       {encode(13, 2, false), encode(16, 10, false), encode(19, 7, false), encode(20, 10, false),
        encode(21, 1, false), encode(15, 6, true), encode(18, 1, true), encode(21, 10, true)}) {
    check(s, 4.0);
  }
  for (State s = 0; s < kDecisionStates; ++s) {
    if (visits[static_cast<std::size_t>(s)] >= 1000) check(s, 5.0);
  }

  // The whole episode: E[G_0] = Σ d0(s) v(s).
  double v0 = 0.0;
  for (State s = 0; s < kDecisionStates; ++s)
    v0 += mdp.start_distribution()[s] * v[static_cast<std::size_t>(s)];
  const double mean = total / episodes;
  const double se = std::sqrt((total_sq / episodes - mean * mean) / episodes);
  EXPECT_NEAR(mean, v0, 4.0 * se);

  // The start states follow d0: each frequency within 5 binomial standard errors.
  for (State s = 0; s < kDecisionStates; ++s) {
    const double p = mdp.start_distribution()[s];
    const double f = static_cast<double>(starts[static_cast<std::size_t>(s)]) / episodes;
    EXPECT_NEAR(f, p, 5.0 * std::sqrt(p * (1 - p) / episodes) + 1e-12) << state_name(s);
  }
}

// v of "stick on 20 or 21" by brute force, independent of the model: every sequence of the
// player's cards is played out and each hand re-scored from its hard total and whether it holds
// an ace; sticking is scored against the dealer's final sum by enumeration (above).
double player_by_enumeration(int hard, bool ace, const std::array<double, 6>& dealer) {
  const int score = (ace && hard + 10 <= 21) ? hard + 10 : hard;
  if (score > 21) return -1.0;
  if (score >= 20) {
    double v = dealer[5];  // the dealer busts
    for (int k = 0; k < 5; ++k) {
      const int d = 17 + k;
      v += dealer[static_cast<std::size_t>(k)] * (d < score ? 1.0 : d > score ? -1.0 : 0.0);
    }
    return v;
  }
  double v = 0.0;
  for (int c = 1; c <= 10; ++c) {
    const double p = c == 10 ? 4.0 / 13.0 : 1.0 / 13.0;
    v += p * player_by_enumeration(hard + c, ace || c == 1, dealer);
  }
  return v;
}

TEST(Blackjack, ExactValuesOfStickingOn20MatchBruteForce) {
  const FiniteMdp mdp = blackjack_model();
  const std::vector<double> v = exact_values(mdp);
  for (int d = 1; d <= 10; ++d) {
    const std::array<double, 6> dealer = dealer_by_enumeration(d);
    for (int sum = 12; sum <= 21; ++sum) {
      for (const bool usable : {false, true}) {
        const double brute = player_by_enumeration(usable ? sum - 10 : sum, usable, dealer);
        EXPECT_NEAR(v[static_cast<std::size_t>(encode(sum, d, usable))], brute, 1e-12)
            << state_name(encode(sum, d, usable));
      }
    }
  }
  // From the published dealer table against a 2 (17..21: 13.98, 13.49, 12.97, 12.40, 11.80 %,
  // bust 35.36 %): sticking on 20 is worth 0.1398 + 0.1349 + 0.1297 + 0.3536 − 0.1180 = 0.6400,
  // on 21 it is 1 − 0.1180 = 0.8820 (each entry to ±5e-5, so ±3e-4 on the sums).
  EXPECT_NEAR(v[static_cast<std::size_t>(encode(20, 2, false))], 0.6400, 3e-4);
  EXPECT_NEAR(v[static_cast<std::size_t>(encode(20, 2, true))], 0.6400, 3e-4);
  EXPECT_NEAR(v[static_cast<std::size_t>(encode(21, 2, false))], 0.8820, 3e-4);
}

TEST(Blackjack, StartDistributionExcludesNaturals) {
  const FiniteMdp mdp = blackjack_model();
  double total = 0.0;
  for (State s = 0; s < kNumStates; ++s) total += mdp.start_distribution()[s];
  EXPECT_NEAR(total, 1.0, 1e-12);
  for (State s = kDecisionStates; s < kNumStates; ++s) EXPECT_EQ(mdp.start_distribution()[s], 0.0);
  // The dealer's card is independent of the player's hand: a ten is 4 times as likely as a 2.
  for (int sum = 12; sum <= 21; ++sum) {
    EXPECT_NEAR(mdp.start_distribution()[encode(sum, 10, true)],
                4.0 * mdp.start_distribution()[encode(sum, 2, true)], 1e-15);
  }
  // A soft 12 comes only from two aces: (1/13)², conditioned on no natural (1 − 8/169).
  const double soft_12 = mdp.start_distribution()[encode(12, 7, true)] / card_probability(7);
  EXPECT_NEAR(soft_12, (1.0 / 169.0) / (1.0 - 8.0 / 169.0), 1e-15);
  // A hard 12 at the start: two cards (2+10, 3+9, ..., 6+6 and their orders), or below 12
  // and one more card. Only the two-card part is easy by hand; the rest must add mass.
  double two_card_hard_12 = 2 * (1.0 / 13) * (4.0 / 13) + 2 * 3 * (1.0 / 169) + 1.0 / 169;
  EXPECT_GT(mdp.start_distribution()[encode(12, 7, false)] / card_probability(7),
            two_card_hard_12 / (1.0 - 8.0 / 169.0));
}

TEST(Blackjack, EnvironmentRules) {
  Blackjack env;
  Rng rng = make_rng(3);
  EXPECT_THROW(env.step(kHit, rng), std::logic_error);
  const State s = env.reset(rng);
  EXPECT_GE(env.player_sum(), 12);
  EXPECT_EQ(s, encode(env.player_sum(), env.dealer_showing(), env.usable_ace()));
  EXPECT_THROW(env.step(2, rng), InvalidModel);
  const StepResult r = env.step(kStick, rng);
  EXPECT_TRUE(r.terminated);
  EXPECT_GE(env.dealer_final_sum(), 17);
  EXPECT_EQ(r.next, r.reward > 0 ? kWin : (r.reward < 0 ? kLose : kDraw));
  EXPECT_THROW(env.step(kStick, rng), std::logic_error);
  EXPECT_TRUE(env.legal_actions(kWin).empty());
  EXPECT_EQ(env.action_name(kStick), "stick");
}

// With redeal_naturals = false a natural is dealt with probability 8/169 and shows up as a soft
// 21; sticking on it wins unless the dealer also has a natural (P = 8/169 overall).
// n = 400000 resets: standard errors 0.0004 for the frequency, 0.002 for the mean reward.
TEST(Blackjack, GymnasiumNaturalRule) {
  const FiniteMdp mdp = blackjack_model();
  double soft_21 = 0.0;  // P(first state is a soft 21 | no natural)
  for (int d = 1; d <= 10; ++d) soft_21 += mdp.start_distribution()[encode(21, d, true)];
  const double p_natural = 8.0 / 169.0;
  const double expected = p_natural + (1.0 - p_natural) * soft_21;

  Blackjack env({.redeal_naturals = false});
  Rng rng = make_rng(11);
  const int n = 400000;
  int soft_21_starts = 0;
  double reward_sum = 0.0;
  for (int i = 0; i < n; ++i) {
    env.reset(rng);
    if (env.player_sum() == 21 && env.usable_ace()) {
      ++soft_21_starts;
      reward_sum += env.step(kStick, rng).reward;
    }
  }
  EXPECT_NEAR(static_cast<double>(soft_21_starts) / n, expected,
              4.0 * std::sqrt(expected * (1 - expected) / n));
  // Among soft-21 starts, naturals win with 1 − 8/169 and three-card 21s (v from the model).
  double v_soft = 0.0;
  for (int d = 1; d <= 10; ++d) {
    v_soft += mdp.start_distribution()[encode(21, d, true)] *
              mdp.expected_reward(encode(21, d, true), kStick);
  }
  const double mean_expected =
      (p_natural * (1.0 - p_natural) + (1.0 - p_natural) * v_soft) / expected;
  EXPECT_NEAR(reward_sum / soft_21_starts, mean_expected, 4.0 / std::sqrt(soft_21_starts));
}

}  // namespace
}  // namespace rl::mdp
