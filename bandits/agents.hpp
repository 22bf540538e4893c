// rl::bandits::Agent: any bandit agent, built-in or a student's own, as one value type, so a
// list of different agents can be stored, copied and run side by side.
//
//   std::vector<Agent> agents = {EpsilonGreedy(10, {.epsilon = 0.1}), Ucb(10, {.c = 2}),
//                                MyAgent(10)};          // anything that satisfies BanditAgent
//   ExperimentResult r = run_experiment(TestbedOptions{}, agents, {.runs = 2000});
//
// Agent erases the type once per run, not once per pull: run_experiment calls play(), which runs
// the whole loop of run_loop.hpp inside the concrete type (one virtual call per run). Calls made
// through the wrapper itself (select, update) are virtual; they are there for step-by-step
// lessons and tests.
//
// An agent that needs rewards in [0, 1] (Beta-Bernoulli Thompson sampling) says so with a member
//   static constexpr bool needs_unit_rewards() { return true; }
// and run_experiment then accepts it only on Bernoulli arms.
#pragma once

#include <concepts>
#include <memory>
#include <span>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "bandits/agent.hpp"
#include "bandits/epsilon_greedy.hpp"
#include "bandits/explore_first.hpp"
#include "bandits/gradient_bandit.hpp"
#include "bandits/run_loop.hpp"
#include "bandits/softmax.hpp"
#include "bandits/thompson.hpp"
#include "bandits/ucb.hpp"

namespace rl::bandits {

static_assert(BanditAgent<EpsilonGreedy> && BanditAgent<ExploreFirst> && BanditAgent<Ucb> &&
              BanditAgent<GradientBandit> && BanditAgent<Softmax> && BanditAgent<BetaThompson> &&
              BanditAgent<GaussianThompson>);

class Agent {
 public:
  // Any BanditAgent (copied into the Agent).
  template <class A>
  requires(BanditAgent<std::remove_cvref_t<A>> && !std::same_as<std::remove_cvref_t<A>, Agent>)
      Agent(A&& agent)  // NOLINT(google-explicit-constructor): agents convert like values
      : self_(std::make_unique<Model<std::remove_cvref_t<A>>>(std::forward<A>(agent))) {}

  Agent(const Agent& other) : self_(other.self_->clone()) {}
  Agent& operator=(const Agent& other) {
    if (this != &other) self_ = other.self_->clone();
    return *this;
  }
  Agent(Agent&&) noexcept = default;
  Agent& operator=(Agent&&) noexcept = default;
  ~Agent() = default;

  // The BanditAgent interface, forwarded to the agent held.
  int select(Rng& rng) { return self_->select(rng); }
  ArmUpdate update(int arm, double reward) { return self_->update(arm, reward); }
  void reset() { self_->reset(); }
  std::string name() const { return self_->name(); }
  const std::vector<double>& estimates() const { return self_->estimates(); }
  int arms() const { return self_->arms(); }
  bool needs_unit_rewards() const { return self_->needs_unit_rewards(); }

  // One whole run: reset(), then play_run (run_loop.hpp) on the concrete type.
  void play(Testbed& testbed, Rng& agent_rng, Rng& reward_rng, int steps,
            std::span<const int> record, RunSums& sums) {
    self_->play(testbed, agent_rng, reward_rng, steps, record, sums);
  }

  // The agent held, if it is an A (nullptr otherwise).
  template <class A>
  const A* get_if() const {
    const auto* model = dynamic_cast<const Model<A>*>(self_.get());
    return model ? &model->agent : nullptr;
  }

 private:
  struct Concept {
    virtual ~Concept() = default;
    virtual std::unique_ptr<Concept> clone() const = 0;
    virtual int select(Rng& rng) = 0;
    virtual ArmUpdate update(int arm, double reward) = 0;
    virtual void reset() = 0;
    virtual std::string name() const = 0;
    virtual const std::vector<double>& estimates() const = 0;
    virtual int arms() const = 0;
    virtual bool needs_unit_rewards() const = 0;
    virtual void play(Testbed& testbed, Rng& agent_rng, Rng& reward_rng, int steps,
                      std::span<const int> record, RunSums& sums) = 0;
  };

  template <class A>
  struct Model final : Concept {
    template <class T>
    explicit Model(T&& a) : agent(std::forward<T>(a)) {}
    std::unique_ptr<Concept> clone() const override { return std::make_unique<Model>(agent); }
    int select(Rng& rng) override { return agent.select(rng); }
    ArmUpdate update(int arm, double reward) override { return agent.update(arm, reward); }
    void reset() override { agent.reset(); }
    std::string name() const override { return agent.name(); }
    const std::vector<double>& estimates() const override { return agent.estimates(); }
    int arms() const override { return agent.arms(); }
    bool needs_unit_rewards() const override {
      if constexpr (requires { A::needs_unit_rewards(); }) {
        return A::needs_unit_rewards();
      } else {
        return false;
      }
    }
    void play(Testbed& testbed, Rng& agent_rng, Rng& reward_rng, int steps,
              std::span<const int> record, RunSums& sums) override {
      agent.reset();
      play_run(agent, testbed, agent_rng, reward_rng, steps, record, sums);
    }
    A agent;
  };

  std::unique_ptr<Concept> self_;
};

inline std::string name(const Agent& agent) {
  return agent.name();
}
inline int arms(const Agent& agent) {
  return agent.arms();
}
// True for agents that need rewards in [0, 1] (Beta-Bernoulli Thompson sampling).
inline bool needs_unit_rewards(const Agent& agent) {
  return agent.needs_unit_rewards();
}

}  // namespace rl::bandits
