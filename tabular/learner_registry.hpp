// The registry of TD control learners by name, for lessons that let the user pick one
// (`lesson-control --method NAME`, `--compare A,B,C`) and for code that runs "every learner".
//
// A learner registers itself in the file that defines it, built-in or a student's own:
//
//   const rl::tabular::LearnerRegistrar registrar{{
//       .name = "my-sarsa",                        // what --method accepts
//       .title = "My SARSA",                       // how figures and tables label it
//       .formula = [](const LearnerSettings&) {    // one line in the book's notation
//         return std::string("Q(S,A) <- Q(S,A) + alpha [ R + gamma Q(S',A') - Q(S,A) ]");
//       },
//       .make = [](const mdp::Environment& env, const LearnerSettings& s) {
//         return AnyLearner(MySarsa(env, {.alpha = s.alpha, .epsilon = s.epsilon}));
//       }}};
//
// and then `find_learner("my-sarsa").make(env, settings)` builds it. AnyLearner holds any
// Learner (episode_loop.hpp) with a q() table and runs whole episodes inside the concrete type,
// so a step costs no virtual call on an MdpEnvironment.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/registry.hpp"
#include "mdp/environment.hpp"
#include "mdp/mdp_environment.hpp"
#include "tabular/episode_loop.hpp"

namespace rl::tabular {

// The options every registered learner is built from (each uses the ones it has).
struct LearnerSettings {
  double alpha = 0.5;    // step size
  double gamma = 1.0;    // discount
  double epsilon = 0.1;  // exploration of the ε-greedy behaviour policy
  int n = 4;             // n-step methods
  double lambda = 0.9;   // trace decay of the λ methods
};

// A learner with an action-value table.
template <class L>
concept ControlLearner = Learner<L> && requires(const L& learner) {
  { learner.q() } -> std::convertible_to<const ActionValues&>;
};

// Any ControlLearner as one value type (move-only).
class AnyLearner {
 public:
  template <class L>
  requires(ControlLearner<std::remove_cvref_t<L>> &&
           !std::same_as<std::remove_cvref_t<L>, AnyLearner>) explicit AnyLearner(L&& learner)
      : self_(std::make_unique<Model<std::remove_cvref_t<L>>>(std::forward<L>(learner))) {}

  // The behaviour policy: an action in s.
  Action act(State s, Rng& rng) const { return self_->act(s, rng); }
  // One episode of the agent–environment loop (run_episode in episode_loop.hpp). The
  // MdpEnvironment overload runs with no virtual call per step.
  EpisodeStats run_episode(mdp::MdpEnvironment& env, Rng& rng,
                           const EpisodeObservers& observers = {},
                           const EpisodeOptions& options = {}, int episode = 0) {
    return self_->run(env, rng, observers, options, episode);
  }
  EpisodeStats run_episode(mdp::Environment& env, Rng& rng, const EpisodeObservers& observers = {},
                           const EpisodeOptions& options = {}, int episode = 0) {
    return self_->run(env, rng, observers, options, episode);
  }
  // The action values learned so far (valid until the next call on this AnyLearner).
  const ActionValues& q() const { return self_->q(); }

  // The learner held, if it is an L (nullptr otherwise).
  template <class L>
  const L* get_if() const {
    const auto* model = dynamic_cast<const Model<L>*>(self_.get());
    return model ? &model->learner : nullptr;
  }

 private:
  struct Concept {
    virtual ~Concept() = default;
    virtual Action act(State s, Rng& rng) const = 0;
    virtual EpisodeStats run(mdp::MdpEnvironment& env, Rng& rng, const EpisodeObservers& o,
                             const EpisodeOptions& options, int episode) = 0;
    virtual EpisodeStats run(mdp::Environment& env, Rng& rng, const EpisodeObservers& o,
                             const EpisodeOptions& options, int episode) = 0;
    virtual const ActionValues& q() const = 0;
  };
  template <class L>
  struct Model final : Concept {
    template <class T>
    explicit Model(T&& l) : learner(std::forward<T>(l)) {}
    Action act(State s, Rng& rng) const override { return learner.act(s, rng); }
    EpisodeStats run(mdp::MdpEnvironment& env, Rng& rng, const EpisodeObservers& o,
                     const EpisodeOptions& options, int episode) override {
      return tabular::run_episode(env, learner, rng, o, options, episode);
    }
    EpisodeStats run(mdp::Environment& env, Rng& rng, const EpisodeObservers& o,
                     const EpisodeOptions& options, int episode) override {
      return tabular::run_episode(env, learner, rng, o, options, episode);
    }
    const ActionValues& q() const override {
      if constexpr (std::is_reference_v<decltype(learner.q())>) {
        return learner.q();
      } else {  // a learner that computes its table (Double Q: the mean of Q1 and Q2)
        computed_q = learner.q();
        return computed_q;
      }
    }
    L learner;
    mutable ActionValues computed_q;
  };
  std::unique_ptr<Concept> self_;
};

struct LearnerEntry {
  std::string name;   // what --method accepts: "q-learning"
  std::string title;  // the label in figures and tables: "Q-learning"
  // One line in the book's notation, with the settings that matter filled in.
  std::function<std::string(const LearnerSettings&)> formula;
  // A fresh learner for env's states and legal actions. May throw InvalidOption.
  std::function<AnyLearner(const mdp::Environment&, const LearnerSettings&)> make;
  // Position in listings (course order); ties by name.
  int order = 100;
  // Learns the values of the ε-greedy policy it follows (SARSA), not of the greedy one.
  bool on_policy = false;
};

// Registers an entry at start-up (core/registry.hpp). A name already taken makes the next
// registered_learners() or find_learner() throw InvalidOption.
using LearnerRegistrar = Registrar<LearnerEntry>;

// Every registered learner, in listing order.
std::vector<LearnerEntry> registered_learners();
std::vector<std::string> learner_names();  // in the same order

// The learner called `name`. Throws InvalidOption "<what> = NAME: allowed: sarsa, ...".
LearnerEntry find_learner(std::string_view name, std::string_view what = "learner");

}  // namespace rl::tabular
