// lesson-bandits against the book (S&B chapter 2, Figs 2.2–2.6), against numbers computed here
// from the problem's definition, and against the regret rates of the course notes.
//
// The figures run 400 runs instead of the book's 2000 (Fig 2.6: 400 runs of 1000 steps, as in the
// book but fewer runs). On the 10-armed testbed the mean reward over steps 901–1000 of one run
// varies between runs mostly through q*(best), whose standard deviation is about 0.59 (the
// maximum of 10 standard normals), so over 400 runs its standard error is about 0.03; a fraction
// of optimal actions near p has a standard error of at most √(p(1−p)/400) ≤ 0.025.
#include "lessons/lesson_bandits.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include <gtest/gtest.h>

namespace rl::lessons {
namespace {

// The mean of a curve over steps from..to (1-based, both included).
double window(const bandits::Curve& curve, int from, int to) {
  return std::accumulate(curve.mean.begin() + (from - 1), curve.mean.begin() + to, 0.0) /
         (to - from + 1);
}

// E[max of k independent standard normals] = ∫ x · k φ(x) Φ(x)^(k−1) dx, by Simpson's rule.
double expected_max_of_normals(int k) {
  const double pi = std::acos(-1.0);
  const auto f = [&](double x) {
    const double phi = std::exp(-0.5 * x * x) / std::sqrt(2.0 * pi);
    return x * k * phi * std::pow(0.5 * std::erfc(-x / std::sqrt(2.0)), k - 1);
  };
  const int n = 4000;  // even
  const double a = -10.0;
  const double h = 20.0 / n;
  double sum = f(a) + f(a + n * h);
  for (int i = 1; i < n; ++i) sum += (i % 2 == 1 ? 4.0 : 2.0) * f(a + i * h);
  return sum * h / 3.0;
}

const BanditExperiment kExperiment{.runs = 400, .steps = 1000, .seed = 1};

// ----------------------------------------------------------------------------------------------
// Figure 2.2

const BanditFigure& figure_2_2() {
  static const BanditFigure f = epsilon_greedy_figure({.experiment = kExperiment});
  return f;
}

TEST(LessonBanditsFigure22, TheAgentsAreGreedyAndTheTwoEpsilons) {
  const BanditFigure& f = figure_2_2();
  EXPECT_EQ(f.labels, (std::vector<std::string>{"ε = 0 (greedy)", "ε = 0.01", "ε = 0.1"}));
  ASSERT_EQ(f.result.agents.size(), 3u);
  EXPECT_EQ(f.result.runs, 400);
  EXPECT_EQ(f.result.steps.size(), 1000u);
}

TEST(LessonBanditsFigure22, AfterAThousandStepsAsInTheBook) {
  // Figure 2.2 at step 1000: ε = 0.1 earns about 1.35–1.4 and picks the optimal arm about 80% of
  // the time; the greedy agent earns about 1 and is optimal in about a third of the runs. The
  // bands are about 3–4 standard errors (see the top of the file).
  const auto& a = figure_2_2().result.agents;
  EXPECT_NEAR(window(a[2].reward, 901, 1000), 1.38, 0.1);
  EXPECT_NEAR(window(a[2].optimal, 901, 1000), 0.80, 0.07);
  EXPECT_NEAR(window(a[0].reward, 901, 1000), 1.03, 0.12);
  EXPECT_NEAR(window(a[0].optimal, 901, 1000), 0.35, 0.08);
  // ε = 0.1 can be optimal at most 1 − ε + ε/k = 91% of the time (§2.3).
  EXPECT_LT(window(a[2].optimal, 901, 1000), 0.91);
}

TEST(LessonBanditsFigure22, EpsilonOneHundredthIsInBetweenAtStepOneThousand) {
  // §2.3: the ε = 0.01 method improves more slowly (it would overtake ε = 0.1 only later): over the
  // second half of the run it is below ε = 0.1 and above greedy in reward and in % optimal. The
  // gaps in % optimal (about 0.2) are many standard errors; in reward the agents share testbeds, so
  // the difference varies much less than each mean.
  const auto& a = figure_2_2().result.agents;
  EXPECT_LT(window(a[1].reward, 501, 1000), window(a[2].reward, 501, 1000));
  EXPECT_GT(window(a[1].reward, 501, 1000), window(a[0].reward, 501, 1000));
  EXPECT_GT(window(a[2].optimal, 501, 1000) - window(a[1].optimal, 501, 1000), 0.1);
  EXPECT_GT(window(a[1].optimal, 501, 1000) - window(a[0].optimal, 501, 1000), 0.1);
}

TEST(LessonBanditsFigure22, AtStepOneEveryArmIsEquallyLikely) {
  // All estimates start at 0, so the first arm is a uniform pick: optimal with probability
  // 1/k = 10%, and its expected reward is E[q*(a)] = 0. 400 runs: standard errors 0.015 and
  // about 0.07 (R has variance 2); the bands are 4 standard errors.
  for (const bandits::AgentResult& a : figure_2_2().result.agents) {
    EXPECT_NEAR(a.optimal.mean[0], 0.1, 0.06) << a.name;
    EXPECT_NEAR(a.reward.mean[0], 0.0, 0.28) << a.name;
  }
}

TEST(LessonBanditsFigure22, ThreadsDoNotChangeTheResult) {
  EpsilonGreedySettings settings{.experiment = {.runs = 7, .steps = 60, .seed = 5, .threads = 2},
                                 .tracking_alpha = 0.1};
  const BanditFigure two = epsilon_greedy_figure(settings);
  settings.experiment.threads = 1;
  const BanditFigure one = epsilon_greedy_figure(settings);
  ASSERT_EQ(two.result.agents.size(), 4u);
  EXPECT_EQ(two.labels.back(), "ε = 0.1, α = 0.1");
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(one.result.agents[i].reward.mean, two.result.agents[i].reward.mean);
    EXPECT_EQ(one.result.agents[i].optimal.mean, two.result.agents[i].optimal.mean);
  }
}

TEST(LessonBanditsTrace, EachUpdateIsTheIncrementalSampleAverage) {
  // Eq. 2.3 by hand: Q_{n+1} = Q_n + (R_n − Q_n) / n, with Q_1 = 0; a first pull makes Q = R.
  const std::vector<TraceStep> trace = epsilon_greedy_trace({}, 0.1, 3, 40);
  ASSERT_EQ(trace.size(), 40u);
  std::vector<int> pulls(10, 0);
  std::vector<double> q(10, 0.0);  // the estimates the updates leave
  for (const TraceStep& s : trace) {
    const bandits::ArmUpdate& u = s.update;
    const auto a = static_cast<std::size_t>(u.arm);
    ++pulls[a];
    EXPECT_EQ(s.pulls, pulls[a]);
    EXPECT_EQ(u.old_estimate, q[a]);
    EXPECT_NEAR(u.new_estimate, u.old_estimate + (u.reward - u.old_estimate) / pulls[a], 1e-12);
    if (pulls[a] == 1) {
      EXPECT_NEAR(u.new_estimate, u.reward, 1e-15);
    }
    q[a] = u.new_estimate;
  }
  // The trace is long enough to pull some arm more than once.
  EXPECT_GT(*std::max_element(pulls.begin(), pulls.end()), 2);
}

// ----------------------------------------------------------------------------------------------
// Figure 2.3

TEST(LessonBanditsFigure23, OptimismSpikesAtStepElevenAndWinsLater) {
  const OptimisticFigure f = optimistic_figure({.experiment = kExperiment});
  const auto& a = f.figure.result.agents;
  // With Q_1 = 5 every arm is tried once in steps 1–10 (each reward disappoints); at step 11
  // Q = 4.5 + 0.1 R, so the arm with the best single reward is chosen. The probability that it
  // is the optimal arm, by simulation here (200 000 testbeds: standard error 0.001):
  std::mt19937_64 gen(12345);
  std::normal_distribution<double> normal;
  int hits = 0;
  const int trials = 200000;
  for (int t = 0; t < trials; ++t) {
    int best = 0;
    int chosen = 0;
    double best_q = -1e9;
    double best_r = -1e9;
    for (int arm = 0; arm < 10; ++arm) {
      const double q = normal(gen);
      const double r = q + normal(gen);
      if (q > best_q) best_q = q, best = arm;
      if (r > best_r) best_r = r, chosen = arm;
    }
    hits += best == chosen ? 1 : 0;
  }
  const double p11 = static_cast<double>(hits) / trials;
  EXPECT_NEAR(p11, 0.44, 0.03);  // the book's spike: a little over 40%
  EXPECT_EQ(f.peak_step, 11);
  // 400 runs: standard error √(p(1−p)/400) = 0.025; 3 standard errors.
  EXPECT_NEAR(f.peak_optimal, p11, 0.075);
  EXPECT_DOUBLE_EQ(f.peak_optimal, a[0].optimal.mean[10]);
  EXPECT_LT(a[1].optimal.mean[10], f.peak_optimal - 0.05);  // the realistic agent has no spike
  // Figure 2.3: the optimistic greedy agent is ahead from a few hundred steps on; at step 1000
  // it picks the optimal arm more often than realistic ε-greedy (book: about 85% against 80%).
  EXPECT_GT(window(a[0].optimal, 301, 1000), window(a[1].optimal, 301, 1000) + 0.05);
  EXPECT_GT(window(a[0].optimal, 901, 1000), window(a[1].optimal, 901, 1000));
  EXPECT_NEAR(window(a[0].optimal, 901, 1000), 0.85, 0.07);
}

// ----------------------------------------------------------------------------------------------
// Figure 2.4

TEST(LessonBanditsFigure24, UcbBeatsEpsilonGreedyAfterTheFirstSteps) {
  const BanditFigure f = ucb_figure({.experiment = kExperiment});
  const bandits::Curve& ucb_curve = f.result.agents[0].reward;
  const bandits::Curve& eps = f.result.agents[1].reward;
  const std::vector<double>& ucb = ucb_curve.mean;
  EXPECT_EQ(f.labels, (std::vector<std::string>{"UCB c = 2", "ε-greedy ε = 0.1"}));
  // Figure 2.4: UCB above ε-greedy from about step 100 on, ending near 1.5 against about 1.4.
  // The difference of the two (paired on the same testbeds) is about 0.12, several times its
  // standard error.
  EXPECT_GT(window(ucb_curve, 101, 1000), window(eps, 101, 1000) + 0.05);
  EXPECT_NEAR(window(ucb_curve, 901, 1000), 1.5, 0.1);
  // Steps 1–10 try every arm once (an untried arm is maximizing, §2.7): mean reward E[q*] = 0,
  // standard error √2/√4000 ≈ 0.022.
  EXPECT_NEAR(window(ucb_curve, 1, 10), 0.0, 0.09);
  // The spike at step 11: every bonus is c√(ln 11), so UCB picks the best single reward R(a) =
  // q*(a) + noise ~ N(0, 2), whose q* has expectation E[max of 10 N(0, 2)] / 2 =
  // E[max of 10 N(0, 1)] / √2 = 1.088. One step over 400 runs: standard error about 0.06.
  const double m10 = expected_max_of_normals(10);
  EXPECT_NEAR(m10, 1.5388, 1e-3);  // the tabulated value
  EXPECT_NEAR(ucb[10], m10 / std::sqrt(2.0), 0.22);
  EXPECT_GT(ucb[10], ucb[9] + 0.5);
  EXPECT_GT(ucb[10], ucb[11]);
}

// ----------------------------------------------------------------------------------------------
// Figure 2.5

TEST(LessonBanditsFigure25, TheBaselineHelps) {
  const BanditFigure f = gradient_figure({.experiment = kExperiment});
  EXPECT_EQ(f.testbed.mean_offset, 4.0);
  ASSERT_EQ(f.labels, (std::vector<std::string>{"α = 0.1, baseline", "α = 0.4, baseline",
                                                "α = 0.1, no baseline", "α = 0.4, no baseline"}));
  const auto& a = f.result.agents;
  const auto late = [&](std::size_t i) { return window(a[i].optimal, 901, 1000); };
  // Figure 2.5 at step 1000: with the baseline about 80% (α = 0.1) and a little less (α = 0.4);
  // without it far lower, α = 0.4 lowest. Standard errors ≤ 0.025; each gap is over 0.1.
  EXPECT_NEAR(late(0), 0.82, 0.08);
  EXPECT_GT(late(0), late(2) + 0.2);
  EXPECT_GT(late(1), late(3) + 0.2);
  EXPECT_GT(late(0), late(1));
  EXPECT_GT(late(2), late(3));
  EXPECT_LT(late(3), 0.45);
}

// ----------------------------------------------------------------------------------------------
// Figure 2.6

TEST(LessonBanditsFigure26, EachMethodPeaksInsideItsRangeAndUcbIsBest) {
  const ParameterStudyFigure f = parameter_study_figure(kExperiment);
  ASSERT_EQ(f.curves.size(), 4u);
  EXPECT_EQ(f.agents, 6 + 7 + 7 + 5);  // ε 1/128..1/4, α 1/32..2, c 1/16..4, Q1 1/4..4
  // The inverted U of Figure 2.6: every method is best at an intermediate parameter value.
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_GT(f.best[i], 0u) << f.curves[i].name;
    EXPECT_LT(f.best[i] + 1, f.curves[i].values.size()) << f.curves[i].name;
  }
  // The book's peaks: ε-greedy near ε = 1/16 (about 1.3), UCB near c = 1/2..1 (about 1.5).
  // Each point's standard error over 400 runs is about 0.025, and the points share testbeds.
  const double eps_best = f.curves[0].values[f.best[0]];
  EXPECT_GE(eps_best, 1.0 / 32);
  EXPECT_LE(eps_best, 1.0 / 8);
  const double ucb_peak = f.curves[2].average_reward[f.best[2]].mean;
  EXPECT_NEAR(ucb_peak, 1.5, 0.08);
  for (std::size_t i : {0u, 1u, 3u}) {
    EXPECT_GT(ucb_peak, f.curves[i].average_reward[f.best[i]].mean) << f.curves[i].name;
  }
  // Far from the peak the curves fall off: greedy-ish ε = 1/128 and too much exploration, ε = 1/4.
  const double eps_peak = f.curves[0].average_reward[f.best[0]].mean;
  EXPECT_LT(f.curves[0].average_reward.front().mean, eps_peak - 0.1);
  EXPECT_LT(f.curves[0].average_reward.back().mean, eps_peak - 0.1);
  EXPECT_NEAR(eps_peak, 1.33, 0.08);
}

// ----------------------------------------------------------------------------------------------
// Regret (course notes)

const RegretFigure& regret() {
  // T = 20 000, 20 runs: about 3 million pulls.
  static const RegretFigure f = regret_figure({.arms = 10, .horizon = 20000, .runs = 20});
  return f;
}

// The recorded step nearest to t, and its index.
std::size_t at(const RegretFigure& f, int t) {
  const std::vector<int>& s = f.result.steps;
  std::size_t best = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (std::abs(s[i] - t) < std::abs(s[best] - t)) best = i;
  return best;
}

const bandits::AgentResult& agent(const RegretFigure& f, const std::string& label) {
  const auto it = std::find(f.labels.begin(), f.labels.end(), label);
  EXPECT_NE(it, f.labels.end()) << label;
  return f.result.agents[static_cast<std::size_t>(it - f.labels.begin())];
}

TEST(LessonBanditsRegret, TheArmsAndTheTunedN) {
  const RegretFigure& f = regret();
  const std::vector<double> means = {0.9, 0.8, 0.7, 0.6, 0.5, 0.4, 0.3, 0.2, 0.1, 0.0};
  ASSERT_EQ(f.coins.fixed_means.size(), 10u);
  for (std::size_t a = 0; a < 10; ++a) EXPECT_NEAR(f.coins.fixed_means[a], means[a], 1e-12);
  // N = (T/K)^(2/3) (ln T)^(1/3) = 2000^(2/3) · 9.90^(1/3) = 158.7 · 2.148 = 341.
  EXPECT_EQ(f.tuned_pulls, 341);
  EXPECT_EQ(f.explore_first_pulls, (std::vector<int>{10, 34, 341}));
  EXPECT_EQ(f.result.steps.back(), 20000);
}

TEST(LessonBanditsRegret, UniformExplorationIsExactlyLinear) {
  // ε = 1: every step costs μ* − mean μ = 0.9 − 0.45 = 0.45 in expectation, so ρ_T = 0.45 T.
  // The gap of a uniform arm has standard deviation 0.287: over 20 000 steps and 20 runs the
  // mean has standard error 0.287 √20000 / √20 = 9.1; the band is 5 standard errors.
  const bandits::AgentResult& u = agent(regret(), "uniform");
  EXPECT_NEAR(u.pseudo_regret.mean.back(), 0.45 * 20000, 45.0);
  EXPECT_NEAR(regret().exponents[0], 1.0, 0.02);
}

TEST(LessonBanditsRegret, ConstantEpsilonGrowsLinearlyAtRateEpsilonTimesTheMeanGap) {
  // Once the best arm is known, ε-greedy still pulls a uniform arm with probability ε: the
  // regret grows by ε (μ* − mean μ) = 0.1 · 0.45 = 0.045 a step. Between t ≈ 2000 and T the
  // slope's standard error is about 0.0003; the band allows a little more for early mistakes.
  const RegretFigure& f = regret();
  const bandits::AgentResult& e = agent(f, "ε = 0.1");
  const std::size_t i = at(f, 2000);
  const double slope =
      (e.pseudo_regret.mean.back() - e.pseudo_regret.mean[i]) / (20000 - f.result.steps[i]);
  EXPECT_GT(slope, 0.043);
  EXPECT_LT(slope, 0.050);
}

TEST(LessonBanditsRegret, ExploreFirstPaysItsRoundRobinThenGrowsAtAConstantSlope) {
  const RegretFigure& f = regret();
  const std::vector<int>& steps = f.result.steps;
  for (int n : f.explore_first_pulls) {
    const std::string label =
        "explore-first N=" + std::to_string(n) + (n == f.tuned_pulls ? " (tuned)" : "");
    const std::vector<double>& rho = agent(f, label).pseudo_regret.mean;
    // Steps 1..N·K pull arms 0, 1, ..., 9, 0, 1, ... in every run: step s costs the gap of arm
    // (s − 1) mod 10, 0.1 · ((s − 1) mod 10), the same in every run.
    double exact = 0.0;
    int s = 0;
    for (std::size_t j = 0; j < steps.size() && steps[j] <= n * 10; ++j) {
      for (; s < steps[j]; ++s) exact += 0.1 * (s % 10);
      EXPECT_NEAR(rho[j], exact, 1e-9 * (1.0 + exact)) << label << " at t = " << steps[j];
    }
    // Then each run commits to one arm, so the mean regret is exactly linear in t: the same
    // slope between any two recorded steps after N·K.
    std::vector<double> slopes;
    for (std::size_t j = 1; j < steps.size(); ++j) {
      if (steps[j - 1] >= n * 10)
        slopes.push_back((rho[j] - rho[j - 1]) / (steps[j] - steps[j - 1]));
    }
    ASSERT_GE(slopes.size(), 2u) << label;
    for (double slope : slopes) EXPECT_NEAR(slope, slopes.front(), 1e-9) << label;
    if (n == f.tuned_pulls) {
      // N = 341 pulls per arm tell 0.9 from 0.8 by four standard deviations: every run commits
      // to the best arm, the regret stops at N Σ Δ = 341 · 4.5 and the curve is flat.
      EXPECT_NEAR(rho.back(), 341 * 4.5, 1e-6);
      EXPECT_NEAR(slopes.front(), 0.0, 1e-12);
    }
    if (n == 10) {
      // Ten pulls confuse 0.9 with 0.8 in about a third of the runs: a positive slope, linear
      // regret (the chance that none of 20 runs commits wrongly is below 0.001).
      EXPECT_GT(slopes.front(), 0.0);
    }
  }
}

TEST(LessonBanditsRegret, UcbOneGrowsLikeTheLogarithm) {
  // ρ_t ≈ a ln t + b grows by the same amount over each decade of t, so the growth per unit of
  // ln t over T/10..T divided by that over T/100..T/10 is 1; linear growth makes it about 10,
  // T^(2/3) growth 4.6. The logarithmic regime is asymptotic and at these t UCB1 is still on its
  // way there, so the ratio is about 1.4–1.5 (seeds 1–6 give 1.41–1.49); the bound 1.8 stays far
  // below T^(2/3)'s 4.6.
  const RegretFigure& f = regret();
  const auto decade_ratio = [&](const std::string& label) {
    const std::vector<double>& rho = agent(f, label).pseudo_regret.mean;
    const std::size_t i0 = at(f, 200);
    const std::size_t i1 = at(f, 2000);
    const std::size_t i2 = at(f, 20000);
    const auto per_log = [&](std::size_t from, std::size_t to) {
      return (rho[to] - rho[from]) /
             std::log(static_cast<double>(f.result.steps[to]) / f.result.steps[from]);
    };
    return per_log(i1, i2) / per_log(i0, i1);
  };
  const double ucb = decade_ratio("UCB1");
  EXPECT_GT(ucb, 0.7);
  EXPECT_LT(ucb, 1.8);
  EXPECT_GT(decade_ratio("uniform"), 8.0);
  EXPECT_GT(decade_ratio("ε = 0.1"), 5.0);
  // And the fitted exponent b of ρ ≈ a T^b over T/10..T is the smallest of all but the flat
  // tuned explore-first.
  const double b_ucb = f.exponents.back();
  EXPECT_LT(b_ucb, 0.4);
  for (std::size_t i = 0; i + 1 < f.labels.size(); ++i) {
    if (f.labels[i] != "explore-first N=341 (tuned)" && f.labels[i] != "explore-first N=34") {
      EXPECT_GT(f.exponents[i], b_ucb) << f.labels[i];
    }
  }
}

TEST(LessonBanditsRegret, ThreadsDoNotChangeTheResult) {
  const RegretSettings settings{.arms = 4, .horizon = 500, .runs = 5, .seed = 9, .threads = 2};
  RegretSettings one = settings;
  one.threads = 1;
  const RegretFigure a = regret_figure(settings);
  const RegretFigure b = regret_figure(one);
  ASSERT_EQ(a.result.agents.size(), b.result.agents.size());
  for (std::size_t i = 0; i < a.result.agents.size(); ++i) {
    EXPECT_EQ(a.result.agents[i].regret.mean, b.result.agents[i].regret.mean);
  }
}

}  // namespace
}  // namespace rl::lessons
