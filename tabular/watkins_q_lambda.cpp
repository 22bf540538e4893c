#include "tabular/watkins_q_lambda.hpp"

#include <cmath>
#include <utility>

#include <fmt/format.h>

#include "tabular/learner_registry.hpp"

namespace rl::tabular {
namespace {
const WatkinsQLambdaOptions& checked(const WatkinsQLambdaOptions& o) {
  require_range("WatkinsQLambdaOptions.lambda", o.lambda, 0.0, 1.0);
  validate_td_options("WatkinsQLambdaOptions", o.alpha, o.gamma, o.epsilon, o.initial_q);
  return o;
}
}  // namespace

WatkinsQLambda::WatkinsQLambda(int num_states, int num_actions, WatkinsQLambdaOptions options)
    : WatkinsQLambda(LegalActions(num_states, num_actions), options) {}

WatkinsQLambda::WatkinsQLambda(const mdp::Environment& env, WatkinsQLambdaOptions options)
    : WatkinsQLambda(LegalActions(env), options) {}

WatkinsQLambda::WatkinsQLambda(LegalActions legal, WatkinsQLambdaOptions options)
    : options_(checked(options)),
      legal_(std::move(legal)),
      q_(ActionValues::Constant(legal_.num_states(), legal_.num_actions(), options.initial_q)),
      traces_(legal_.num_states(), legal_.num_actions()),
      epsilon_(options.epsilon(0)) {}

Update WatkinsQLambda::update(const Transition& t) {
  // Was A_t greedy in S_t? If not, the episode stopped following the greedy target policy.
  if (q_(t.state, t.action) == max_value(q_, t.state, legal_)) {  // ties count as greedy
    traces_.decay(options_.gamma * options_.lambda);              // e ← γλ e
  } else {
    traces_.clear();  // e ← 0
    ++cuts_;
  }

  Update u;
  u.state = t.state;
  u.action = t.action;
  u.old_value = q_(t.state, t.action);
  u.reward = t.reward;
  if (t.terminated) {
    u.kind = Target::Terminal;
  } else {
    u.kind = Target::Max;
    u.next = t.next;
    u.discount = options_.gamma;
    u.bootstrap = max_value(q_, t.next, legal_);
  }
  u.target = u.reward + u.discount * u.bootstrap;
  u.td_error = u.target - u.old_value;  // δ
  u.alpha = options_.alpha;
  if (!std::isfinite(u.td_error)) throw_diverged("WatkinsQLambda", u);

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
    {.name = "q-lambda",
     .title = "Watkins's Q(lambda)",
     .formula =
         [](const LearnerSettings& s) {
           return fmt::format(
               "delta = R + gamma max_a Q(S',a) - Q(S,A);  e cut after exploratory actions   "
               "(12.10), lambda = {:g}, replacing traces",
               s.lambda);
         },
     .make =
         [](const mdp::Environment& env, const LearnerSettings& s) {
           return AnyLearner(WatkinsQLambda(env, {.lambda = s.lambda,
                                                  .trace = TraceKind::Replacing,
                                                  .alpha = s.alpha,
                                                  .gamma = s.gamma,
                                                  .epsilon = s.epsilon}));
         },
     .order = 70,
     .on_policy = false}};
}  // namespace

}  // namespace rl::tabular
