// What lesson-dqn computes before it prints, for its tests.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "deep/dqn.hpp"
#include "lessons/cli/lesson_app.hpp"

namespace rl::lessons {

// Called before each training run with the run's name and its number of steps; the observers it
// returns watch that run (a progress bar, --trace lines). Empty: nobody watches.
using DqnWatch = std::function<deep::DqnObservers(const std::string& run, long long steps)>;

// "DQN", "Double DQN", with " + dueling", " + PER" and " + n-step" for the extensions chosen.
std::string dqn_variant_name(const deep::DqnOptions& options);

// The agent lesson-dqn trains with its default flags: DqnOptions' defaults with the schedules
// over total_steps, learning from step 1000 (100 with --quick).
deep::DqnOptions lesson_dqn_agent(long long total_steps, bool quick);

// ---- training with greedy checkpoints (Mnih et al. 2015, Algorithm 1) -------------------------

struct CartPoleDqnSettings {
  std::string name;        // of the run; empty: dqn_variant_name(agent)
  deep::DqnOptions agent;  // the network, the targets, the ε schedule over agent.total_steps
  long long steps = 100000;
  int eval_every = 5000;    // a greedy checkpoint every this many steps
  int eval_episodes = 100;  // episodes of each checkpoint, ε = 0
  // Stop after the first checkpoint whose mean return is ≥ this (CartPole-v1 counts as solved at
  // 475); infinity: train all the steps.
  double stop_at = 475.0;
  // The network and the training draw from make_rng(seed, 0); checkpoint k's start states from
  // make_rng(derive_seed(seed, 1000), k).
  std::uint64_t seed = 1;
};

struct CartPoleDqnRun {
  std::string name;                  // the settings' name
  std::unique_ptr<deep::Dqn> agent;  // the trained agent
  deep::DqnTrainingResult result;    // the training episodes and the checkpoints
  std::vector<double> epsilons;      // ε of the schedule at each checkpoint's step
  long long first_solved = -1;       // the first checkpoint with a mean ≥ 475, or −1
  double seconds = 0.0;              // wall time, the checkpoints included
};

// Trains a DQN on CartPole-v1 with greedy checkpoints.
CartPoleDqnRun cartpole_dqn(const CartPoleDqnSettings& settings, const DqnWatch& watch = {});

// The lesson's training section for a run: the checkpoints table, the learning curve, the steps
// and the first checkpoint at 475.
void print_dqn_training(cli::Output& out, const CartPoleDqnRun& run, int eval_episodes);

// The options with the architecture of the network saved in `path` (deep/mlp.hpp's format): its
// layer sizes, and the dueling head when it has one output more than CartPole's two actions.
// Throws as deep::Mlp::load.
deep::DqnOptions with_saved_network(deep::DqnOptions options, const std::string& path);

// ---- the final greedy evaluation ------------------------------------------------------------

struct CartPoleEvaluation {
  deep::DqnEvaluation evaluation;
  int full_episodes = 0;  // episodes that reach the 500-step time limit
};

// `episodes` new greedy episodes (ε = 0), start states from make_rng(seed, 2000).
CartPoleEvaluation cartpole_final_evaluation(const deep::Dqn& agent, int episodes,
                                             std::uint64_t seed);

// ---- --render: a few greedy steps -----------------------------------------------------------

struct CartPoleFrame {
  std::string picture;  // the cart and the pole (deep/cartpole.hpp's render)
  double q_left = 0.0;  // Q(s, left) and Q(s, right) of the state drawn
  double q_right = 0.0;
  int action = 0;  // the greedy action taken from it
  std::string action_name;
};

struct CartPoleGreedySteps {
  std::vector<CartPoleFrame> frames;  // the start first
  bool ended = false;                 // the episode ended before the steps were done
  bool terminated = false;            // it ended because the pole fell or the cart left
  int length = 0;                     // its steps when it ended
};

// Up to `steps` steps of the greedy policy from a start state drawn from make_rng(seed, 3000).
CartPoleGreedySteps cartpole_greedy_steps(const deep::Dqn& agent, int steps, std::uint64_t seed,
                                          bool ascii);

// ---- overestimation: DQN against Double DQN (van Hasselt, Guez & Silver 2016, Fig. 3) ----------

struct OverestimationSettings {
  deep::DqnOptions agent;  // double_dqn is set for each learner, dueling and PER are off
  long long steps = 30000;
  int eval_every = 2000;
  int eval_episodes = 10;
  std::uint64_t seed = 1;  // both learners train from the same seed (as CartPoleDqnSettings)
};

struct OverestimationLearner {
  CartPoleDqnRun run;  // its checkpoints hold max_a Q(s0, a) and the discounted return obtained
  // Means over the checkpoints of the last two thirds of training (3 · step ≥ steps).
  int checkpoints = 0;
  double mean_start_q = 0.0;
  double mean_return = 0.0;
};

// DQN, then Double DQN, trained from the same seed for the same steps.
std::vector<OverestimationLearner> overestimation_figure(const OverestimationSettings& settings,
                                                         const DqnWatch& watch = {});

// ---- --compare: variants at equal steps -----------------------------------------------------

struct DqnVariant {
  std::string name;
  deep::DqnOptions agent;
};

// DQN, Double DQN, Dueling DQN and DQN + PER, each `base` with its extension alone.
std::vector<DqnVariant> dqn_variants(const deep::DqnOptions& base);

struct DqnComparisonSettings {
  std::vector<DqnVariant> variants;
  long long steps = 100000;
  int eval_every = 5000;
  int eval_episodes = 100;
  int final_episodes = 100;  // of the final greedy evaluation (cartpole_final_evaluation)
  std::uint64_t seed = 1;    // every variant trains from the same seed
};

struct DqnComparisonRow {
  CartPoleDqnRun run;         // named after its variant
  double best = 0.0;          // the best checkpoint's mean return
  double last = 0.0;          // the last checkpoint's
  double final_return = 0.0;  // the final greedy evaluation's mean
};

// Each variant trained for the same steps with the same checkpoints, never stopping early.
std::vector<DqnComparisonRow> dqn_comparison(const DqnComparisonSettings& settings,
                                             const DqnWatch& watch = {});

}  // namespace rl::lessons
