// n-step transitions for replay (Sutton & Barto §7.1; Hessel et al. 2018, "Rainbow", eq. 2):
// the last n steps (s_t, a_t, r_{t+1}), …, (s_{t+n−1}, a_{t+n−1}, r_{t+n}) become one transition
//
//   (s_t, a_t, R^(n) = Σ_{k=0}^{n−1} γ^k r_{t+k+1}, s_{t+n}, terminated, discount γ^n),
//
// so the DQN target r + discount·(1 − terminated)·max_a Q(s′, a) is the n-step target.
//
// At the end of an episode (terminated or truncated at s_T), the steps still waiting are emitted
// with the rewards up to the end: the one that began at s_t gets R = Σ_{k=0}^{T−t−1} γ^k r_{t+k+1},
// next observation s_T, discount γ^{T−t}, and the episode's terminated/truncated flags. A
// terminated end then contributes no bootstrap; a truncated one bootstraps from s_T.
//
//   NStepAccumulator acc(obs_size, 3, 0.99);
//   const int k = acc.push(transition);             // 0, 1 or (at an episode end) several
//   for (int i = 0; i < k; ++i) buffer.add(acc.emitted(i), acc.emitted_discount(i));
//
// With n = 1 every push emits its transition unchanged with discount γ. Nothing is allocated
// after construction; emitted transitions view the accumulator's storage until the next push().
#pragma once

#include <Eigen/Core>
#include <vector>

#include "deep/replay_buffer.hpp"

namespace rl::deep {

class NStepAccumulator {
 public:
  // n ≥ 1, γ in [0, 1], obs_size ≥ 1 (rl::InvalidOption otherwise).
  NStepAccumulator(int obs_size, int n, double gamma);

  int n() const { return n_; }
  double gamma() const { return gamma_; }
  int pending() const { return count_; }  // steps waiting for their n-th reward

  // Adds one environment step (t.obs must be the previous step's t.next_obs within an episode)
  // and returns how many n-step transitions are now complete; read them with emitted(i).
  int push(const Transition& t);
  // The i-th transition completed by the last push() (oldest first), and its discount γ^k.
  Transition emitted(int i) const;
  double emitted_discount(int i) const { return out_discount_[static_cast<std::size_t>(i)]; }
  int emitted_steps(int i) const { return out_steps_[static_cast<std::size_t>(i)]; }  // k
  // Forgets the pending steps (e.g. when an episode is abandoned without an end).
  void clear() {
    count_ = 0;
    emitted_count_ = 0;
  }

 private:
  int slot(int age) const { return (head_ + age) % n_; }  // ring slot of the age-th oldest step
  void emit(int age, int steps);

  int obs_size_;
  int n_;
  double gamma_;
  Eigen::MatrixXd obs_;  // obs_size×n ring of pending s_t
  std::vector<int> actions_;
  std::vector<double> rewards_;
  Eigen::MatrixXd out_obs_;   // obs_size×n, the emitted s_t (copied out of the ring)
  Eigen::VectorXd next_obs_;  // s′ of the last push (shared by everything it emits)
  bool terminated_ = false;
  bool truncated_ = false;
  int head_ = 0;
  int count_ = 0;
  int emitted_count_ = 0;
  std::vector<int> out_actions_;
  std::vector<double> out_reward_;
  std::vector<double> out_discount_;
  std::vector<int> out_steps_;
};

}  // namespace rl::deep
