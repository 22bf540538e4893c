#include "tabular/sarsa_lambda.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "tabular/learner_registry.hpp"

namespace rl::tabular {
namespace {
const SarsaLambdaOptions& checked(const SarsaLambdaOptions& o) {
  require_range("SarsaLambdaOptions.lambda", o.lambda, 0.0, 1.0);
  validate_td_options("SarsaLambdaOptions", o.alpha, o.gamma, o.epsilon, o.initial_q);
  return o;
}
}  // namespace

SarsaLambda::SarsaLambda(int num_states, int num_actions, SarsaLambdaOptions options)
    : SarsaLambda(LegalActions(num_states, num_actions), options) {}

SarsaLambda::SarsaLambda(const mdp::Environment& env, SarsaLambdaOptions options)
    : SarsaLambda(LegalActions(env), options) {}

SarsaLambda::SarsaLambda(LegalActions legal, SarsaLambdaOptions options)
    : options_(checked(options)),
      legal_(std::move(legal)),
      q_(ActionValues::Constant(legal_.num_states(), legal_.num_actions(), options.initial_q)),
      traces_(legal_.num_states(), legal_.num_actions()),
      epsilon_(options.epsilon(0)) {}

Update SarsaLambda::update(const Transition& t, Action next_action) {
  Update u;
  u.state = t.state;
  u.action = t.action;
  u.old_value = q_(t.state, t.action);
  u.reward = t.reward;
  if (t.terminated) {
    u.kind = Target::Terminal;
  } else {
    if (next_action < 0) {
      throw std::invalid_argument(
          "SarsaLambda::update: a non-terminal transition needs the next action");
    }
    u.kind = Target::Sarsa;
    u.next = t.next;
    u.next_action = next_action;
    u.discount = options_.gamma;
    u.bootstrap = q_(t.next, next_action);
  }
  u.target = u.reward + u.discount * u.bootstrap;
  u.td_error = u.target - u.old_value;  // δ
  u.alpha = options_.alpha;
  if (!std::isfinite(u.td_error)) throw_diverged("SarsaLambda", u);

  traces_.decay(options_.gamma * options_.lambda);   // e ← γλ e
  traces_.visit(t.state, t.action, options_.trace);  // e(S,A) ← e(S,A) + 1, or 1
  traces_.apply(q_, options_.alpha * u.td_error);    // Q ← Q + α δ e
  u.new_value = q_(t.state, t.action);
  u.count = traces_.active_pairs();

  if (t.terminated || t.truncated) {
    traces_.clear();
    epsilon_ = options_.epsilon(++episodes_done_);
  }
  return u;
}

// In the registry of learners (learner_registry.hpp), for lessons that pick one by name.
namespace {
const LearnerRegistrar registrar{
    {.name = "sarsa-lambda",
     .title = "SARSA(lambda)",
     .formula =
         [](const LearnerSettings& s) {
           return fmt::format(
               "delta = R + gamma Q(S',A') - Q(S,A);  Q += alpha delta e;  e <- gamma lambda e   "
               "(12.7), lambda = {:g}, replacing traces",
               s.lambda);
         },
     .make =
         [](const mdp::Environment& env, const LearnerSettings& s) {
           return AnyLearner(SarsaLambda(env, {.lambda = s.lambda,
                                               .trace = TraceKind::Replacing,
                                               .alpha = s.alpha,
                                               .gamma = s.gamma,
                                               .epsilon = s.epsilon}));
         },
     .order = 60,
     .on_policy = true}};
}  // namespace

}  // namespace rl::tabular
