#include "tabular/off_policy_mc.hpp"

#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "tabular/prediction_common.hpp"

namespace rl::tabular {

// ---------------------------------------------------------------------------------------------
// Off-policy MC prediction

namespace {
const OffPolicyMcPredictionOptions& checked(const OffPolicyMcPredictionOptions& o) {
  require_range("OffPolicyMcPredictionOptions.gamma", o.gamma, 0.0, 1.0);
  require_finite("OffPolicyMcPredictionOptions.initial_value", o.initial_value);
  return o;
}

// Same sizes, both valid, and b(a|s) > 0 wherever π(a|s) > 0 (coverage, §5.5).
void require_coverage(const mdp::TabularPolicy& target, const mdp::TabularPolicy& behaviour) {
  require_policy("OffPolicyMcPrediction (target policy)", target);
  require_policy("OffPolicyMcPrediction (behaviour policy)", behaviour);
  if (target.num_states() != behaviour.num_states() ||
      target.num_actions() != behaviour.num_actions()) {
    throw InvalidOption(fmt::format(
        "OffPolicyMcPrediction: the target policy is {}x{} but the behaviour policy is {}x{} "
        "(states x actions must match)",
        target.num_states(), target.num_actions(), behaviour.num_states(),
        behaviour.num_actions()));
  }
  for (State s = 0; s < target.num_states(); ++s) {
    for (Action a = 0; a < target.num_actions(); ++a) {
      if (target.prob(s, a) > 0.0 && !(behaviour.prob(s, a) > 0.0)) {
        throw InvalidOption(fmt::format(
            "OffPolicyMcPrediction: the behaviour policy does not cover the target policy in "
            "state {}, action {}: pi = {} but b = 0 (b must be > 0 wherever pi > 0)",
            s, a, target.prob(s, a)));
      }
    }
  }
}
}  // namespace

OffPolicyMcPrediction::OffPolicyMcPrediction(mdp::TabularPolicy target,
                                             mdp::TabularPolicy behaviour,
                                             OffPolicyMcPredictionOptions options)
    : options_(checked(options)), target_(std::move(target)), behaviour_(std::move(behaviour)) {
  require_coverage(target_, behaviour_);
  v_ = Values::Constant(target_.num_states(), options_.initial_value);
  weight_sum_ = Values::Zero(target_.num_states());
  in_episode_.assign(static_cast<std::size_t>(target_.num_states()), 0);
  episode_.reserve(64);
  updates_.reserve(64);
}

void OffPolicyMcPrediction::begin_episode() {
  for (const Step& step : episode_) in_episode_[static_cast<std::size_t>(step.state)] = 0;
  episode_.clear();
}

Update OffPolicyMcPrediction::update(const Transition& t) {
  if (t.state < 0 || t.state >= target_.num_states() || t.action < 0 ||
      t.action >= target_.num_actions()) {
    throw std::invalid_argument(fmt::format(
        "OffPolicyMcPrediction::update: state {} or action {} is out of range ({} states, {} "
        "actions)",
        t.state, t.action, target_.num_states(), target_.num_actions()));
  }
  if (!(behaviour_.prob(t.state, t.action) > 0.0)) {
    throw std::invalid_argument(fmt::format(
        "OffPolicyMcPrediction::update: action {} in state {} has b = 0, so it cannot come from "
        "the behaviour policy",
        t.action, t.state));
  }
  episode_.push_back(Step{t.state, t.action, t.reward});
  ++in_episode_[static_cast<std::size_t>(t.state)];
  if (t.terminated) return learn_from_episode();
  Update nothing;  // the returns are known only at the end of the episode
  nothing.state = t.state;
  nothing.old_value = v_(t.state);
  nothing.new_value = nothing.old_value;
  if (t.truncated) {  // no complete return: drop the episode
    begin_episode();
    ++episodes_dropped_;
  }
  return nothing;
}

Update OffPolicyMcPrediction::learn_from_episode() {
  updates_.clear();
  double g = 0.0;
  double w = 1.0;
  for (int t = static_cast<int>(episode_.size()) - 1; t >= 0; --t) {
    const Step& step = episode_[static_cast<std::size_t>(t)];
    g = options_.gamma * g + step.reward;  // G ← γ G + R_{t+1}
    w *= ratio(step.state, step.action);   // W = ρ_{t:T−1}        (eq. 5.3)
    const bool first_visit = --in_episode_[static_cast<std::size_t>(step.state)] == 0;
    if (options_.visits == Visits::First && !first_visit) continue;

    ImportanceSampledUpdate r;
    r.time = t;
    r.ratio = w;
    r.g = g;
    Update& u = r.update;
    u.state = step.state;
    u.old_value = v_(step.state);
    u.kind = Target::Return;
    u.count = 1;
    double& sum = weight_sum_(step.state);
    if (options_.sampling == ImportanceSampling::Ordinary) {
      sum += 1.0;           // N(s): every return counts, even one with ρ = 0
      u.reward = w * g;     // the sample is ρG
      u.alpha = 1.0 / sum;  // V ← V + (ρG − V)/N: the mean of ρG   (eq. 5.5)
    } else {
      sum += w;  // C(s) ← C(s) + W                                  (eq. 5.8)
      u.reward = g;
      u.alpha = sum > 0.0 ? w / sum : 0.0;  // V ← V + (W/C)(G − V)   (eq. 5.7)
    }
    u.target = u.reward;  // a complete return: nothing is bootstrapped
    u.td_error = u.target - u.old_value;
    u.new_value = u.old_value + u.alpha * u.td_error;
    v_(step.state) = u.new_value;
    r.weight_sum = sum;
    updates_.push_back(r);
  }
  episode_.clear();
  ++episodes_learned_;
  Update last = updates_.back().update;  // S_0: always a first visit
  last.count = static_cast<int>(updates_.size());
  return last;
}

// ---------------------------------------------------------------------------------------------
// Off-policy MC control

namespace {
const OffPolicyMcControlOptions& checked(const OffPolicyMcControlOptions& o) {
  require_range("OffPolicyMcControlOptions.gamma", o.gamma, 0.0, 1.0);
  o.epsilon.validate("OffPolicyMcControlOptions.epsilon");
  require_finite("OffPolicyMcControlOptions.initial_q", o.initial_q);
  return o;
}
}  // namespace

OffPolicyMcControl::OffPolicyMcControl(int num_states, int num_actions,
                                       OffPolicyMcControlOptions options)
    : OffPolicyMcControl(LegalActions(num_states, num_actions), options) {}

OffPolicyMcControl::OffPolicyMcControl(const mdp::Environment& env,
                                       OffPolicyMcControlOptions options)
    : OffPolicyMcControl(LegalActions(env), options) {}

OffPolicyMcControl::OffPolicyMcControl(LegalActions legal, OffPolicyMcControlOptions options)
    : options_(checked(options)),
      legal_(std::move(legal)),
      q_(ActionValues::Constant(legal_.num_states(), legal_.num_actions(), options.initial_q)),
      c_(ActionValues::Zero(legal_.num_states(), legal_.num_actions())),
      policy_(static_cast<std::size_t>(legal_.num_states()), kNoAction),
      epsilon_(options.epsilon(0)) {
  for (State s = 0; s < legal_.num_states(); ++s) {
    if (!legal_(s).empty()) policy_[static_cast<std::size_t>(s)] = legal_(s).front();
  }
  episode_.reserve(64);
  updates_.reserve(64);
}

void OffPolicyMcControl::set_policy(State s, Action a) {
  if (s < 0 || s >= legal_.num_states()) {
    throw InvalidOption(
        fmt::format("OffPolicyMcControl::set_policy: state {} is out of range [0, {})", s,
                    legal_.num_states()));
  }
  for (const Action legal : legal_(s)) {
    if (legal == a) {
      policy_[static_cast<std::size_t>(s)] = a;
      return;
    }
  }
  throw InvalidOption(
      fmt::format("OffPolicyMcControl::set_policy: action {} is not legal in state {}", a, s));
}

double OffPolicyMcControl::behaviour_probability(State s, Action a) const {
  const std::span<const Action> legal = legal_(s);
  if (legal.empty()) return 0.0;
  const double greedy = a == policy_[static_cast<std::size_t>(s)] ? 1.0 - epsilon_ : 0.0;
  return epsilon_ / static_cast<double>(legal.size()) + greedy;
}

Update OffPolicyMcControl::update(const Transition& t) {
  // π does not change during an episode, so b(A_t|S_t) is the probability act() used.
  episode_.push_back(Step{t.state, t.action, t.reward, behaviour_probability(t.state, t.action)});
  if (t.terminated || t.truncated) return learn_from_episode();
  Update nothing;  // the returns are known only at the end of the episode
  nothing.state = t.state;
  nothing.action = t.action;
  nothing.old_value = q_(t.state, t.action);
  nothing.new_value = nothing.old_value;
  return nothing;
}

Update OffPolicyMcControl::learn_from_episode() {
  updates_.clear();
  double g = 0.0;
  double w = 1.0;
  for (int t = static_cast<int>(episode_.size()) - 1; t >= 0; --t) {
    const Step& step = episode_[static_cast<std::size_t>(t)];
    g = options_.gamma * g + step.reward;  // G ← γ G + R_{t+1}

    ImportanceSampledUpdate r;
    r.time = t;
    r.g = g;
    r.ratio = w;
    Update& u = r.update;
    u.state = step.state;
    u.action = step.action;
    u.old_value = q_(step.state, step.action);
    u.reward = g;
    u.target = g;
    u.td_error = g - u.old_value;
    double& c = c_(step.state, step.action);
    c += w;                                            // C(S_t,A_t) ← C + W
    u.alpha = w / c;                                   // w > 0 here, so c > 0
    u.new_value = u.old_value + u.alpha * u.td_error;  // Q ← Q + (W/C)(G − Q)
    u.kind = Target::Return;
    u.count = 1;
    q_(step.state, step.action) = u.new_value;
    r.weight_sum = c;
    updates_.push_back(r);

    // π(S_t) ← argmax_a Q(S_t,a); a tie keeps the current action.
    Action& greedy = policy_[static_cast<std::size_t>(step.state)];
    for (const Action a : legal_(step.state)) {
      if (q_(step.state, a) > q_(step.state, greedy)) greedy = a;
    }
    if (step.action != greedy) break;  // π(A_t|S_t) = 0: earlier returns get weight 0
    w /= step.behaviour;               // W ← W · 1 / b(A_t|S_t)
  }
  episode_.clear();
  epsilon_ = options_.epsilon(++episodes_done_);
  Update last = updates_.back().update;
  last.count = static_cast<int>(updates_.size());
  return last;
}

}  // namespace rl::tabular
