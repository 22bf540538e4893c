// What lesson-irl computes before it prints, for its tests.
//
// The problem is tabular/irl_problem.hpp's feature gridworld: its expert is optimal for the
// hidden reward θ*ᵀφ (value iteration, γ = 1, ties uniform) and its demonstrations start in the
// lower left block. Everything is deterministic for a seed: the demonstrations draw from
// derive_seed(seed, 1), and nothing else draws at all (returns are computed exactly).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "mdp/policy.hpp"
#include "tabular/apprenticeship.hpp"
#include "tabular/behaviour_cloning.hpp"
#include "tabular/dp_types.hpp"
#include "tabular/irl_problem.hpp"
#include "tabular/maxent_irl.hpp"

namespace rl::cli {
class Output;
}

namespace rl::lessons {

struct IrlSettings {
  int demos = 50;              // demonstrations, spread evenly over the start cells
  int horizon = 30;            // T: the most states of a demonstration and of a MaxEnt path
  int iterations = 300;        // MaxEnt gradient steps
  double learning_rate = 1.0;  // η of the plain gradient step
  double gamma = 0.95;         // the projection method's discount
  double epsilon = 1e-3;       // the projection method's stopping margin
  std::uint64_t seed = 1;
};

struct IrlProblem {
  tabular::FeatureGridworld world;
  mdp::Values expert_values;               // v* of the hidden reward
  tabular::ActionSets expert_actions;      // its optimal actions
  mdp::TabularPolicy expert_policy{0, 0};  // uniform over them
  std::vector<tabular::Demonstration> demos;
  Eigen::VectorXd visits;  // how often the demonstrations visit each state
};

IrlProblem make_irl_problem(const IrlSettings& settings);

// ---------------------------------------------------------------------------------------------
// The reward MaxEnt IRL recovers, and its optimal policy

struct RecoveredReward {
  Eigen::VectorXd true_reward;      // θ*ᵀφ(s)
  Eigen::VectorXd theta;            // θ̂ after the last step
  Eigen::VectorXd reward;           // θ̂ᵀφ(s)
  bool scaled = false;              // θ̂_step < 0, so that reward_in_steps is rescaled
  Eigen::VectorXd reward_in_steps;  // θ̂ᵀφ(s) / |θ̂_step|: the same reward, a step costing 1
  double mud_ratio = 0.0;           // θ̂_mud / θ̂_step (θ*: 3); NaN unless scaled
  // Value iteration (γ = 1) for θ̂ᵀφ converged. When it does not (θ̂_step ≥ 0: wandering pays),
  // learned_actions are empty and learned_policy is the uniform policy.
  bool solved = false;
  tabular::ActionSets learned_actions;      // optimal for θ̂ᵀφ (γ = 1)
  mdp::TabularPolicy learned_policy{0, 0};  // uniform over them
  int agreeing_states = 0;  // non-terminal states whose learned optimal actions are all optimal
  int states = 0;           // non-terminal states
  std::vector<tabular::MaxEntIrlIteration> history;  // every gradient step
};

RecoveredReward recover_reward(const IrlProblem& problem, const IrlSettings& settings);
void print_recovered_reward(cli::Output& out, const IrlProblem& problem,
                            const RecoveredReward& recovered, const IrlSettings& settings);

// ---------------------------------------------------------------------------------------------
// Matching feature expectations: MaxEnt's gap and the projection method's margin

struct FeatureMatching {
  std::vector<double> maxent_gap;             // ‖f̃ − E_θ[f]‖ at each MaxEnt iteration
  std::vector<double> maxent_log_likelihood;  // at each MaxEnt iteration
  tabular::ApprenticeshipResult projection;
};

FeatureMatching feature_matching(const IrlProblem& problem, const RecoveredReward& recovered,
                                 const IrlSettings& settings);
void print_feature_matching(cli::Output& out, const IrlProblem& problem,
                            const FeatureMatching& matching, const IrlSettings& settings);

// ---------------------------------------------------------------------------------------------
// Behaviour cloning against IRL from start states the demonstrations never visited

struct StartComparison {
  State start = 0;
  bool demonstrated = false;     // some demonstration visits this state
  double expert_return = 0.0;    // of the first T steps, under θ*, exact
  double cloning_return = 0.0;   // expected, exact
  double cloning_success = 0.0;  // P(reach G within T steps), exact
  double irl_return = 0.0;       // the policy optimal for θ̂
  double irl_success = 0.0;
};

struct CloningComparison {
  tabular::BehaviourCloning cloning;
  std::vector<StartComparison> starts;  // a few demonstrated, then undemonstrated ones
  // Means over every non-terminal state no demonstration visits:
  int undemonstrated_states = 0;
  double mean_expert_return = 0.0;
  double mean_cloning_return = 0.0;
  double mean_cloning_success = 0.0;
  double mean_irl_return = 0.0;
  double mean_irl_success = 0.0;
};

// The expected return of the first `steps` steps of `policy` from each state under `reward`
// (paid on leaving a state) and the probability of reaching a terminal state within them, by
// backward induction: V_k = r^π + P^π V_{k−1}, P_k = P^π_term + P^π P_{k−1}.
struct FiniteHorizonEvaluation {
  Eigen::VectorXd value;
  Eigen::VectorXd success;
};
FiniteHorizonEvaluation evaluate_finite_horizon(const mdp::FiniteMdp& mdp,
                                                const mdp::TabularPolicy& policy,
                                                const Eigen::VectorXd& reward, int steps);

CloningComparison compare_cloning(const IrlProblem& problem, const RecoveredReward& recovered,
                                  const IrlSettings& settings);
void print_cloning_comparison(cli::Output& out, const IrlProblem& problem,
                              const CloningComparison& comparison, const IrlSettings& settings);

}  // namespace rl::lessons
