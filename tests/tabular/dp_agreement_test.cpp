// Value iteration and policy iteration agree on v* and on the set of optimal actions for every
// catalogue MDP, and the textbook's values of the gambler's problem come out.
#include <cctype>
#include <cmath>
#include <ostream>
#include <string>

#include <gtest/gtest.h>

#include "mdp/catalogue.hpp"
#include "mdp/gambler.hpp"
#include "tabular/policy_improvement.hpp"
#include "tabular/policy_iteration.hpp"
#include "tabular/q_value_iteration.hpp"
#include "tabular/value_iteration.hpp"

namespace rl::mdp {
// Test names and failure messages show the problem's name, not the bytes of the entry.
void PrintTo(const ProblemEntry& entry, std::ostream* os) { *os << entry.name; }
}  // namespace rl::mdp

namespace rl::tabular {
namespace {

class CatalogueAgreement : public ::testing::TestWithParam<mdp::ProblemEntry> {};

TEST_P(CatalogueAgreement, ValueAndPolicyIterationAgree) {
  const mdp::ProblemEntry& entry = GetParam();
  const mdp::FiniteMdp mdp = entry.build();
  const double gamma = mdp.gamma();
  const double scale = 1.0;  // values of these problems are O(1)…O(600)
  const ValueIterationResult vi = value_iteration(
      mdp, {.gamma = gamma, .theta = 1e-11, .max_sweeps = 1'000'000, .mode = SweepMode::InPlace});
  ASSERT_TRUE(vi.converged) << entry.name;
  const PolicyIterationResult pi = policy_iteration(mdp, {.gamma = gamma});
  ASSERT_TRUE(pi.converged) << entry.name;

  // PI's values are exact v* (a linear solve for the final policy); VI's are within its
  // stopping error, well below 1e-6 for θ = 1e-11 on these problems.
  const double diff = (vi.values - pi.values).lpNorm<Eigen::Infinity>();
  EXPECT_LT(diff, 1e-6 * scale) << entry.name;

  // The optimal action sets, both computed with the same tolerance (1e-6, far above the value
  // error and far below the gaps between truly different actions).
  const ActionSets from_vi = improve_policy(mdp, vi.values, gamma, 1e-6).actions;
  const ActionSets from_pi = improve_policy(mdp, pi.values, gamma, 1e-6).actions;
  for (State s = 0; s < mdp.num_states(); ++s) {
    const auto a = from_vi[s];
    const auto b = from_pi[s];
    EXPECT_EQ(std::vector<Action>(a.begin(), a.end()), std::vector<Action>(b.begin(), b.end()))
        << entry.name << ", state " << s << " (" << mdp.state_name(s) << ")";
  }
}

// Every entry, the large ones (Jack's car rental: 1.9 million outcomes; the binned pendulum)
// included: together about a second in the dev build.
INSTANTIATE_TEST_SUITE_P(Catalogue, CatalogueAgreement, ::testing::ValuesIn(mdp::catalogue()),
                         [](const ::testing::TestParamInfo<mdp::ProblemEntry>& param_info) {
                           std::string name = param_info.param.name;
                           for (char& c : name) {
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           }
                           return name;
                         });

TEST(GamblersProblem, ValuesOfTheBook) {
  // v*(s) is the probability of reaching 100. Betting everything at 50 wins with p_h, and at 25
  // the best is to bet 25 twice: p_h². (S&B Example 4.3, Figure 4.3.)
  for (double p : {0.25, 0.4}) {
    const auto mdp = mdp::gamblers_problem({.p_heads = p, .goal = 100});
    const ValueIterationResult vi = value_iteration(mdp, {.gamma = 1.0, .theta = 1e-13});
    ASSERT_TRUE(vi.converged);
    EXPECT_NEAR(vi.values[50], p, 1e-10);
    EXPECT_NEAR(vi.values[25], p * p, 1e-10);
    EXPECT_NEAR(vi.values[75], p + (1 - p) * p, 1e-10);  // win 25, else 50 left: p_h
    // At 50 the only optimal stake is everything; at 25 betting 25 is among the optimal ones.
    const ActionSets best = improve_policy(mdp, vi.values, 1.0, 1e-9).actions;
    EXPECT_EQ(std::vector<Action>(best[50].begin(), best[50].end()), std::vector<Action>{50});
    EXPECT_TRUE(best.contains(25, 25));
    const PolicyIterationResult pi = policy_iteration(mdp, {.gamma = 1.0});
    EXPECT_NEAR(pi.values[50], p, 1e-12);
    EXPECT_NEAR(pi.values[25], p * p, 1e-12);
    const QValueIterationResult qvi = q_value_iteration(mdp, {.gamma = 1.0, .theta = 1e-13});
    EXPECT_NEAR(qvi.values[25], p * p, 1e-10);
  }
}

}  // namespace
}  // namespace rl::tabular
