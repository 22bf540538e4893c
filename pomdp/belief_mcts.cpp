#include "pomdp/belief_mcts.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "pomdp/belief.hpp"
#include "pomdp/qmdp.hpp"

namespace rl::pomdp {

namespace {

// The index i with u < cdf[i] in [begin, end), or the last one (rounding may leave the
// cumulative sum a hair below 1).
int draw(const double* cdf, int begin, int end, Rng& rng) {
  const double u = uniform01(rng);
  for (int i = begin; i < end; ++i) {
    if (u < cdf[i]) return i;
  }
  return end - 1;
}

}  // namespace

BeliefSimulatorModel::BeliefSimulatorModel(const FinitePomdp& pomdp)
    : num_states_(pomdp.num_states()),
      num_actions_(pomdp.num_actions()),
      num_observations_(pomdp.num_observations()) {
  const int S = num_states_;
  const int A = num_actions_;
  const int O = num_observations_;
  rewards_.resize(static_cast<std::size_t>(S * A));
  t_begin_.reserve(static_cast<std::size_t>(S * A + 1));
  for (State s = 0; s < S; ++s) {
    for (Action a = 0; a < A; ++a) {
      rewards_[static_cast<std::size_t>(s * A + a)] = pomdp.reward(s, a);
      t_begin_.push_back(static_cast<int>(t_next_.size()));
      double cdf = 0.0;
      for (State next = 0; next < S; ++next) {
        const double p = pomdp.transition(a)(s, next);
        if (p <= 0.0) continue;
        cdf += p;
        t_next_.push_back(next);
        t_cdf_.push_back(cdf);
      }
    }
  }
  t_begin_.push_back(static_cast<int>(t_next_.size()));
  z_begin_.reserve(static_cast<std::size_t>(A * S + 1));
  for (Action a = 0; a < A; ++a) {
    for (State next = 0; next < S; ++next) {
      z_begin_.push_back(static_cast<int>(z_obs_.size()));
      double cdf = 0.0;
      for (Observation o = 0; o < O; ++o) {
        const double p = pomdp.observation(a)(next, o);
        if (p <= 0.0) continue;
        cdf += p;
        z_obs_.push_back(o);
        z_cdf_.push_back(cdf);
      }
    }
  }
  z_begin_.push_back(static_cast<int>(z_obs_.size()));
  // An observation ends the history when every state that can emit it is absorbing, reward 0.
  const std::vector<bool> absorbing = absorbing_zero_reward_states(pomdp);
  ends_history_.assign(static_cast<std::size_t>(O), true);
  std::vector<bool> seen(static_cast<std::size_t>(O), false);
  for (Action a = 0; a < A; ++a) {
    for (State next = 0; next < S; ++next) {
      for (Observation o = 0; o < O; ++o) {
        if (pomdp.observation(a)(next, o) <= 0.0) continue;
        seen[static_cast<std::size_t>(o)] = true;
        if (!absorbing[static_cast<std::size_t>(next)])
          ends_history_[static_cast<std::size_t>(o)] = false;
      }
    }
  }
  for (Observation o = 0; o < O; ++o) {
    if (!seen[static_cast<std::size_t>(o)]) ends_history_[static_cast<std::size_t>(o)] = false;
  }
  actions_.resize(static_cast<std::size_t>(A));
  for (Action a = 0; a < A; ++a) actions_[static_cast<std::size_t>(a)] = a;
}

State BeliefSimulatorModel::sample_next_state(State s, Action a, Rng& rng) const {
  const std::size_t row = static_cast<std::size_t>(s * num_actions_ + a);
  const int i = draw(t_cdf_.data(), t_begin_[row], t_begin_[row + 1], rng);
  return t_next_[static_cast<std::size_t>(i)];
}

Observation BeliefSimulatorModel::sample_observation(Action a, State next, Rng& rng) const {
  const std::size_t row = static_cast<std::size_t>(a * num_states_ + next);
  const int i = draw(z_cdf_.data(), z_begin_[row], z_begin_[row + 1], rng);
  return z_obs_[static_cast<std::size_t>(i)];
}

BeliefSampler make_belief_sampler(const Belief& b) {
  BeliefSampler sampler;
  double sum = 0.0;
  for (Eigen::Index s = 0; s < b.size(); ++s) {
    if (!(b(s) > 0.0)) continue;
    sum += b(s);
    sampler.states.push_back(static_cast<State>(s));
    sampler.cdf.push_back(sum);
  }
  if (sampler.states.empty()) throw InvalidModel("make_belief_sampler: the belief has no mass");
  for (double& c : sampler.cdf) c /= sum;  // the last entry is 1 exactly
  sampler.belief = b / sum;
  return sampler;
}

BeliefTracker::BeliefTracker(const FinitePomdp& pomdp, Eigen::MatrixXd q_mdp)
    : pomdp_(&pomdp), q_(std::move(q_mdp)) {
  if (q_.rows() != pomdp.num_states() || q_.cols() != pomdp.num_actions()) {
    throw InvalidModel(
        fmt::format("BeliefTracker: Q_MDP is {}x{}, the POMDP has {} states and {} "
                    "actions",
                    q_.rows(), q_.cols(), pomdp.num_states(), pomdp.num_actions()));
  }
  belief_ = pomdp.initial_belief();
  predicted_.resize(pomdp.num_states());
}

void BeliefTracker::update(Action a, Observation o) {
  // b′ ∝ Z(o|·,a) ∘ (Tᵀ b), in place in the two preallocated vectors.
  predicted_.noalias() = pomdp_->transition(a).transpose() * belief_;
  predicted_.array() *= pomdp_->observation(a).col(o).array();
  const double p = predicted_.sum();
  if (p > 0.0) {
    belief_ = predicted_ / p;
  }
}

Action BeliefTracker::qmdp_action() const {
  Action best = 0;
  double best_value = q_.col(0).dot(belief_);
  for (Action a = 1; a < static_cast<Action>(q_.cols()); ++a) {
    const double v = q_.col(a).dot(belief_);
    if (v > best_value) {
      best_value = v;
      best = a;
    }
  }
  return best;
}

State BeliefSampler::sample(Rng& rng) const {
  const int i = draw(cdf.data(), 0, static_cast<int>(cdf.size()), rng);
  return states[static_cast<std::size_t>(i)];
}

BeliefSimulator::BeliefSimulator(const BeliefSimulatorModel& model, const BeliefSampler& root,
                                 BeliefTracker* tracker)
    : model_(&model), root_(&root), tracker_(tracker) {
  for (State s : root.states) {
    if (s < 0 || s >= model.num_states()) {
      throw InvalidModel(fmt::format(
          "BeliefSimulator: the root belief has state {}, outside [0, {})", s, model.num_states()));
    }
  }
}

mdp::StepResult BeliefSimulator::step(Action a, Rng& rng) {
  if (state_ < 0) {
    // Root sampling: this iteration's world starts from a state drawn from the root belief.
    state_ = root_->sample(rng);
    if (tracker_ != nullptr) tracker_->reset(root_->belief);
  }
  const double r = model_->reward(state_, a);                      // R(s,a)
  const State next = model_->sample_next_state(state_, a, rng);    // s′ ~ T(·|s,a)
  const Observation o = model_->sample_observation(a, next, rng);  // o ~ Z(·|s′,a)
  state_ = next;
  if (tracker_ != nullptr) tracker_->update(a, o);
  return {o, r, model_->ends_history(o), false};
}

Action BeliefSimulator::rollout_action(State /*observation*/, Rng& rng) {
  if (tracker_ != nullptr) return tracker_->qmdp_action();
  // The same draw as the Environment MCTS's own random rollout.
  return uniform_int(rng, model_->num_actions());
}

void validate(const BeliefMctsOptions& options) {
  if (options.iterations < 1) {
    throw_invalid_option("BeliefMctsOptions.iterations", std::to_string(options.iterations),
                         ">= 1");
  }
  if (std::isnan(options.uct_c) || std::isinf(options.uct_c)) {
    throw_invalid_option("BeliefMctsOptions.uct_c", fmt::format("{}", options.uct_c),
                         ">= 0, or negative for the range of R(s,a)");
  }
  if (options.depth < 1) {
    throw_invalid_option("BeliefMctsOptions.depth", std::to_string(options.depth), ">= 1");
  }
  if (!(options.gamma <= 1.0) || std::isnan(options.gamma)) {
    throw_invalid_option("BeliefMctsOptions.gamma", fmt::format("{}", options.gamma),
                         "[0, 1], or negative for the POMDP's gamma");
  }
  if (options.max_nodes < 2) {
    throw_invalid_option("BeliefMctsOptions.max_nodes", std::to_string(options.max_nodes), ">= 2");
  }
}

namespace {

BeliefMctsOptions resolved(const FinitePomdp& pomdp, BeliefMctsOptions options) {
  validate(options);
  if (options.gamma < 0.0) options.gamma = pomdp.gamma();
  if (options.uct_c < 0.0) options.uct_c = pomdp.rewards().maxCoeff() - pomdp.rewards().minCoeff();
  return options;
}

planning::EnvironmentMctsOptions search_options(const BeliefMctsOptions& o) {
  return {.gamma = o.gamma,
          .uct_c = o.uct_c,
          .iterations = o.iterations,
          .time_budget_seconds = 0.0,
          .max_depth = o.depth,
          .max_nodes = o.max_nodes};
}

// The root's "state": no observation yet (one past the last observation).
State root_state(const BeliefSimulatorModel& model) {
  return model.num_observations();
}

}  // namespace

BeliefMctsController::BeliefMctsController(const FinitePomdp& pomdp, BeliefMctsOptions options)
    : pomdp_(&pomdp),
      options_(resolved(pomdp, options)),
      model_(std::make_shared<const BeliefSimulatorModel>(pomdp)),
      mcts_(search_options(options_)),
      tracker_(options_.rollout == BeliefRollout::qmdp
                   ? std::make_unique<BeliefTracker>(pomdp, qmdp(pomdp).q)
                   : nullptr),
      belief_(pomdp.initial_belief()) {}

planning::EnvironmentMctsResult BeliefMctsController::plan(const Belief& b, Rng& rng) {
  check_belief(*pomdp_, b, "the belief to plan from");
  root_ = make_belief_sampler(b);
  const BeliefSimulator simulator(*model_, root_, tracker_.get());
  return mcts_.search(simulator, root_state(*model_), rng);
}

Action BeliefMctsController::act(Rng& rng) {
  return plan(belief_, rng).best_action;
}

void BeliefMctsController::observe(Action a, Observation o) {
  belief_ = update_belief(*pomdp_, belief_, a, o).belief;
}

BeliefPolicy belief_mcts_policy(const FinitePomdp& pomdp, BeliefMctsOptions options) {
  const BeliefMctsOptions o = resolved(pomdp, options);
  auto model = std::make_shared<const BeliefSimulatorModel>(pomdp);
  // QMDP's Q once; each call (each search) has its own tracker, so calls may run concurrently.
  auto q = std::make_shared<const Eigen::MatrixXd>(
      o.rollout == BeliefRollout::qmdp ? qmdp(pomdp).q : Eigen::MatrixXd());
  return [model, q, o, &pomdp](const Belief& b, Rng& rng) {
    const BeliefSampler root = make_belief_sampler(b);
    std::unique_ptr<BeliefTracker> tracker =
        o.rollout == BeliefRollout::qmdp ? std::make_unique<BeliefTracker>(pomdp, *q) : nullptr;
    const BeliefSimulator simulator(*model, root, tracker.get());
    planning::EnvironmentMcts<BeliefSimulator> mcts(search_options(o));
    return mcts.search(simulator, root_state(*model), rng).best_action;
  };
}

}  // namespace rl::pomdp
