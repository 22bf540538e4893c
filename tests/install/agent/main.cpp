// UCB1-Tuned (Auer, Cesa-Bianchi & Fischer 2002, §4): UCB1 with the bonus scaled by an upper
// bound on each arm's reward variance, run on Bernoulli arms next to the built-in UCB1.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "bandits/agents.hpp"
#include "bandits/experiment.hpp"

class Ucb1Tuned {
 public:
  explicit Ucb1Tuned(int arms) : q_(arms, 0.0), sq_(arms, 0.0), n_(arms, 0) {}

  int select(rl::Rng& rng) const {
    rl::bandits::ArgmaxTies best;
    const double ln_t = std::log(t_ + 1.0);
    for (int a = 0; a < arms(); ++a) {
      double bound = std::numeric_limits<double>::infinity();  // untried arms first
      if (n_[a] > 0) {
        const double v = sq_[a] / n_[a] - q_[a] * q_[a] + std::sqrt(2.0 * ln_t / n_[a]);
        bound = q_[a] + std::sqrt(ln_t / n_[a] * std::min(0.25, v));
      }
      best.offer(a, bound, rng);
    }
    return best.arm();
  }
  rl::bandits::ArmUpdate update(int arm, double reward) {
    ++t_;
    ++n_[arm];
    const double old = q_[arm];
    q_[arm] += (reward - old) / n_[arm];  // sample average, S&B eq. 2.4
    sq_[arm] += reward * reward;
    return {.arm = arm,
            .reward = reward,
            .old_estimate = old,
            .new_estimate = q_[arm],
            .step_size = 1.0 / n_[arm]};
  }
  void reset() { *this = Ucb1Tuned(arms()); }
  std::string name() const { return "UCB1-Tuned"; }
  const std::vector<double>& estimates() const { return q_; }
  int arms() const { return static_cast<int>(q_.size()); }

 private:
  std::vector<double> q_;
  std::vector<double> sq_;  // Σ R² per arm
  std::vector<int> n_;
  int t_ = 0;
};

int main() {
  using namespace rl::bandits;
  const int k = 10;
  const ExperimentResult r = run_experiment(
      {.arms = k, .kind = ArmKind::Bernoulli}, {Ucb::ucb1(k), Ucb1Tuned(k)},
      {.runs = 200, .steps = 2000, .seed = 1, .record_steps = log_spaced_steps(2000, 20)});
  for (const AgentResult& a : r.agents) {
    fmt::print("{}: regret {:.1f}, optimal {:.0f}%\n", a.name, a.regret.mean.back(),
               100 * a.optimal.mean.back());
  }
  // The paper's finding on Bernoulli arms: UCB1-Tuned has far less regret than UCB1.
  return r.agents[1].regret.mean.back() < r.agents[0].regret.mean.back() ? 0 : 1;
}
