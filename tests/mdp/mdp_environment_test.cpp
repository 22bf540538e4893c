// MdpEnvironment: sampled frequencies match the model, time limits truncate, bad steps throw.
#include "mdp/mdp_environment.hpp"

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/rng.hpp"

namespace rl::mdp {
namespace {

// s0, a0 → {0.2: s1 r=1, 0 (never): s4 r=99, 0.5: s2 r=2, 0.3: s3 r=3};  s0, a1 → s1 r=-1
// s1, a0 → s1 r=0 (a self-loop); s2, s3, s4 are terminal.
// Start: d0 = (0.6, 0.4, 0, 0, 0).
FiniteMdp model() {
  MdpBuilder b(5, 2);
  b.set_name("sampling").set_action_name(0, "go").set_action_name(1, "safe");
  b.add_transition(0, 0, 0.2, 1, 1.0);
  b.add_transition(0, 0, 0.0, 4, 99.0);
  b.add_transition(0, 0, 0.5, 2, 2.0);
  b.add_transition(0, 0, 0.3, 3, 3.0);
  b.add_transition(0, 1, 1.0, 1, -1.0);
  b.add_transition(1, 0, 1.0, 1, 0.0);
  b.set_terminal(2).set_terminal(3).set_terminal(4);
  b.set_start_distribution({0.6, 0.4, 0, 0, 0});
  return b.build();
}

// Tolerance for an empirical frequency of N independent draws with probability p: the standard
// error is sqrt(p (1 − p) / N); 4 standard errors fail by chance with probability ≈ 6e-5 (and the
// seed is fixed, so the test is deterministic).
double tolerance(double p, int n) {
  return 4.0 * std::sqrt(p * (1.0 - p) / n);
}

TEST(MdpEnvironment, SampledTransitionFrequenciesMatchProbabilities) {
  const FiniteMdp mdp = model();
  MdpEnvironment env(mdp);
  Rng rng = make_rng(2024);
  constexpr int kDraws = 200000;
  std::vector<int> count(5, 0);
  int start0 = 0;
  for (int i = 0; i < kDraws; ++i) {
    const State s = env.reset(rng);
    start0 += s == 0 ? 1 : 0;
    if (s != 0) continue;
    const StepResult r = env.step(0, rng);
    ++count[static_cast<std::size_t>(r.next)];
    // The reward and the terminal flag belong to the outcome that was drawn.
    EXPECT_DOUBLE_EQ(r.reward, static_cast<double>(r.next));
    EXPECT_EQ(r.terminated, r.next != 1);
    EXPECT_FALSE(r.truncated);
  }
  EXPECT_NEAR(static_cast<double>(start0) / kDraws, 0.6, tolerance(0.6, kDraws));
  const std::vector<double> p = {0.0, 0.2, 0.5, 0.3, 0.0};
  for (State s = 1; s <= 3; ++s) {
    EXPECT_NEAR(static_cast<double>(count[static_cast<std::size_t>(s)]) / start0,
                p[static_cast<std::size_t>(s)], tolerance(p[static_cast<std::size_t>(s)], start0))
        << "next state " << s;
  }
  EXPECT_EQ(count[4], 0);  // probability 0 is never drawn
}

TEST(MdpEnvironment, DeterministicTransitionsDrawNoRandomNumber) {
  const FiniteMdp mdp = model();
  MdpEnvironment env(mdp);
  Rng rng = make_rng(5);
  State s = env.reset(rng);
  while (s != 0) s = env.reset(rng);
  const Rng before = rng;
  const StepResult r = env.step(1, rng);
  EXPECT_EQ(r.next, 1);
  EXPECT_DOUBLE_EQ(r.reward, -1.0);
  EXPECT_TRUE(rng == before);
}

TEST(MdpEnvironment, TimeLimitTruncates) {
  const FiniteMdp mdp = model();
  MdpEnvironment env(mdp, {.time_limit = 3});
  Rng rng = make_rng(1);
  State s = env.reset(rng);
  while (s != 1) s = env.reset(rng);
  for (int t = 1; t <= 3; ++t) {
    const StepResult r = env.step(0, rng);  // the self-loop s1 → s1 never terminates
    EXPECT_EQ(r.next, 1);
    EXPECT_FALSE(r.terminated);
    EXPECT_EQ(r.truncated, t == 3) << "t=" << t;
    EXPECT_EQ(env.elapsed_steps(), t);
  }
  EXPECT_TRUE(env.episode_over());
  try {
    env.step(0, rng);
    ADD_FAILURE() << "stepping after truncation must throw";
  } catch (const std::logic_error& e) {
    EXPECT_EQ(
        std::string(e.what()),
        "MdpEnvironment::step: the episode has ended (truncated after 3 steps); call reset()");
  }
  // reset() starts a new episode with a fresh step count.
  env.reset(rng);
  EXPECT_EQ(env.elapsed_steps(), 0);
  EXPECT_FALSE(env.episode_over());
}

TEST(MdpEnvironment, TerminationWinsOverTheTimeLimit) {
  const FiniteMdp mdp = model();
  MdpEnvironment env(mdp, {.time_limit = 1});
  Rng rng = make_rng(3);
  for (int i = 0; i < 50; ++i) {
    if (env.reset(rng) != 0) continue;
    const StepResult r = env.step(0, rng);
    EXPECT_EQ(r.terminated, r.next != 1);
    EXPECT_EQ(r.truncated, r.next == 1);  // the last step reached a non-terminal state
  }
}

TEST(MdpEnvironment, BadStepsThrow) {
  const FiniteMdp mdp = model();
  MdpEnvironment env(mdp);
  Rng rng = make_rng(9);
  EXPECT_THROW(env.step(0, rng), std::logic_error);
  State s = env.reset(rng);
  while (s != 1) s = env.reset(rng);
  try {
    env.step(1, rng);
    ADD_FAILURE() << "an illegal action must throw";
  } catch (const InvalidModel& e) {
    EXPECT_EQ(std::string(e.what()),
              "MdpEnvironment::step: action 1 (safe) is not legal in state 1 (s1); legal "
              "actions: 0 (go)");
  }
  try {
    env.step(2, rng);
    ADD_FAILURE() << "an out-of-range action must throw";
  } catch (const InvalidModel& e) {
    EXPECT_EQ(std::string(e.what()), "MdpEnvironment::step: action 2 is out of range [0, 2)");
  }
  // Reach a terminal state, then step once more.
  while (env.reset(rng) != 0) {
  }
  StepResult r = env.step(0, rng);
  while (!r.terminated) {
    while (env.reset(rng) != 0) {
    }
    r = env.step(0, rng);
  }
  EXPECT_THROW(env.step(0, rng), std::logic_error);
  EXPECT_THROW(MdpEnvironment(mdp, {.time_limit = -1}), InvalidOption);
}

TEST(MdpEnvironment, InterfaceForwardsToTheModel) {
  auto shared = std::make_shared<const FiniteMdp>(model());
  MdpEnvironment env(shared);
  const Environment& e = env;
  EXPECT_EQ(e.num_states(), 5);
  EXPECT_EQ(e.num_actions(), 2);
  EXPECT_EQ(e.name(), "sampling");
  EXPECT_EQ(e.state_name(3), "s3");
  EXPECT_EQ(e.action_name(1), "safe");
  EXPECT_EQ(e.legal_actions(0).size(), 2u);
  EXPECT_TRUE(e.legal_actions(2).empty());
  EXPECT_EQ(&env.mdp(), shared.get());

  MdpEnvironment owner(model());  // owns a moved-in model
  Rng rng = make_rng(4);
  const State s = owner.reset(rng);
  EXPECT_TRUE(s == 0 || s == 1);
  EXPECT_EQ(owner.state(), s);
}

}  // namespace
}  // namespace rl::mdp
