// The student's n-step return as n-step TD prediction (Sutton & Barto §7.1, the box "n-step TD
// for estimating V ≈ v_π"), a learner for the toolkit's episode loop like tabular::NStepTd:
//
//   V(S_τ) ← V(S_τ) + α [ G_{τ:τ+n} − V(S_τ) ]                          (7.2)
//
// for τ = t − n + 1 after step t, and for every τ left when the episode ends. Nothing to edit
// here.
#pragma once

#include <algorithm>
#include <vector>

#include "core/rng.hpp"
#include "exercises/13-n-step-td/n_step_td.hpp"
#include "mdp/policy.hpp"
#include "tabular/prediction_common.hpp"
#include "tabular/td_common.hpp"

namespace rl::exercises {

class StudentNStepTd {
 public:
  StudentNStepTd(int num_states, int n, double alpha, double gamma)
      : policy_(tabular::single_action_policy(num_states)),
        v_(static_cast<std::size_t>(num_states), 0.0),
        n_(n),
        alpha_(alpha),
        gamma_(gamma) {}

  // The walk's one action, drawn from the policy as tabular::NStepTd draws it.
  Action act(State s, Rng& rng) const { return policy_.sample(s, rng); }
  void begin_episode() {
    states_.clear();
    rewards_.clear();
  }

  // Step t: stores R_{t+1} and S_{t+1}, then makes the updates that became possible.
  tabular::Update update(const tabular::Transition& t) {
    if (states_.empty()) states_.push_back(t.state);
    rewards_.push_back(t.reward);
    states_.push_back(t.next);
    const int time = static_cast<int>(rewards_.size()) - 1;  // t
    tabular::Update first;
    if (!t.terminated) {
      if (time + 1 - n_ >= 0) first = update_state(time + 1 - n_, kEpisodeRunning);
    } else {
      const int T = time + 1;
      for (int tau = std::max(0, T - n_); tau < T; ++tau) {
        const tabular::Update u = update_state(tau, T);
        if (first.count == 0) first = u;
      }
    }
    return first;
  }

  const std::vector<double>& table() const { return v_; }
  mdp::Values v() const {
    mdp::Values values(static_cast<int>(v_.size()));
    for (std::size_t s = 0; s < v_.size(); ++s) values(static_cast<int>(s)) = v_[s];
    return values;
  }

 private:
  tabular::Update update_state(int tau, int T) {
    const State s = states_[static_cast<std::size_t>(tau)];
    tabular::Update u;
    u.state = s;
    u.old_value = v_[static_cast<std::size_t>(s)];
    u.target = n_step_return(states_, rewards_, v_, tau, n_, T, gamma_);
    u.td_error = u.target - u.old_value;
    u.alpha = alpha_;
    u.new_value = u.old_value + alpha_ * u.td_error;
    u.kind = tabular::Target::NStep;
    u.count = 1;
    v_[static_cast<std::size_t>(s)] = u.new_value;
    return u;
  }

  mdp::TabularPolicy policy_;
  std::vector<double> v_;
  int n_;
  double alpha_;
  double gamma_;
  std::vector<State> states_;    // S_0, S_1, ... of the episode
  std::vector<double> rewards_;  // R_1, R_2, ... (rewards_[k] = R_{k+1})
};

}  // namespace rl::exercises
