// One-step Tree Backup (Sutton & Barto §7.5 with n = 1): Expected SARSA's target with the
// behaviour policy replaced by the greedy target policy, so it learns q* off-policy,
//   Q(S,A) <- Q(S,A) + alpha [ R + gamma max_a Q(S',a) - Q(S,A) ],
// written here from scratch and registered as "tree-backup".
#include <string>

#include "tabular/learner_registry.hpp"
#include "tabular/td_common.hpp"

namespace {

using namespace rl::tabular;

class TreeBackup {
 public:
  TreeBackup(const rl::mdp::Environment& env, double alpha, double gamma, double epsilon)
      : legal_(env),
        q_(ActionValues::Zero(legal_.num_states(), legal_.num_actions())),
        alpha_(alpha),
        gamma_(gamma),
        epsilon_(epsilon) {}

  rl::Action act(rl::State s, rl::Rng& rng) const {
    return epsilon_greedy_action(q_, s, legal_, epsilon_, rng);
  }
  Update update(const Transition& t) {
    // Σ_a π(a|S′) Q(S′,a) with π greedy: max_a Q(S′,a) over the legal actions (0 if terminal).
    const double bootstrap =
        t.terminated ? 0.0 : max_value(legal_(t.next), [&](rl::Action a) { return q_(t.next, a); });
    const double old = q_(t.state, t.action);
    const double target = t.reward + gamma_ * bootstrap;
    q_(t.state, t.action) = old + alpha_ * (target - old);
    return {.state = t.state,
            .action = t.action,
            .old_value = old,
            .target = target,
            .td_error = target - old,
            .new_value = q_(t.state, t.action),
            .alpha = alpha_,
            .reward = t.reward,
            .discount = t.terminated ? 0.0 : gamma_,
            .bootstrap = bootstrap,
            .next = t.next};
  }
  const ActionValues& q() const { return q_; }

 private:
  LegalActions legal_;
  ActionValues q_;
  double alpha_, gamma_, epsilon_;
};

const LearnerRegistrar registrar{
    {.name = "tree-backup",
     .title = "Tree Backup",
     .formula =
         [](const LearnerSettings&) {
           return std::string(
               "Q(S,A) <- Q(S,A) + alpha [ R + gamma sum_a pi(a|S') Q(S',a) - Q(S,A) ],"
               " pi greedy   (7.16)");
         },
     .make =
         [](const rl::mdp::Environment& env, const LearnerSettings& s) {
           return AnyLearner(TreeBackup(env, s.alpha, s.gamma, s.epsilon));
         },
     .order = 200}};

}  // namespace
