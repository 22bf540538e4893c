// At a fixed batch size, a training update (forward, loss, backward, clipping, Adam) and a
// predict() with a PredictBuffer allocate nothing; nor does a DQN agent's step at steady state
// (acting, the environment, replay, the update), with every option switched on.
//
// How: this file defines malloc for the test binary (ELF symbol interposition on glibc), counting
// calls while a flag is set and forwarding every call to glibc's __libc_malloc; Eigen allocates
// only through malloc. Under AddressSanitizer, which owns malloc itself, the test is skipped.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cstddef>
#include <span>

#include "core/rng.hpp"
#include "deep/a2c.hpp"
#include "deep/cartpole.hpp"
#include "deep/ddpg.hpp"
#include "deep/dqn.hpp"
#include "deep/losses.hpp"
#include "deep/mlp.hpp"
#include "deep/optimizers.hpp"
#include "deep/ppo.hpp"
#include "deep/reinforce.hpp"
#include "deep/sac.hpp"
#include "deep/short_corridor.hpp"
#include "deep/td3.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define RL_COUNT_MALLOC 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define RL_COUNT_MALLOC 0
#endif
#endif
#if !defined(RL_COUNT_MALLOC) && defined(__GLIBC__)
#define RL_COUNT_MALLOC 1
#endif
#if !defined(RL_COUNT_MALLOC)
#define RL_COUNT_MALLOC 0
#endif

namespace {
std::atomic<bool> counting{false};
std::atomic<long> malloc_calls{0};
}  // namespace

#if RL_COUNT_MALLOC
extern "C" void* __libc_malloc(std::size_t size);  // NOLINT: glibc's own malloc
extern "C" void* malloc(std::size_t size) noexcept {
  if (counting.load(std::memory_order_relaxed)) malloc_calls.fetch_add(1);
  return __libc_malloc(size);
}
#endif

namespace rl::deep {
namespace {

// Counts the malloc calls of f().
template <class F>
long mallocs_of(F f) {
  malloc_calls = 0;
  counting = true;
  f();
  counting = false;
  return malloc_calls.load();
}

TEST(MlpAllocations, NonePerUpdateOrPredictAtAFixedBatchSize) {
  if (!RL_COUNT_MALLOC) GTEST_SKIP() << "malloc cannot be counted here (sanitizer or not glibc)";
  Rng rng = make_rng(1);
  Mlp net({.layer_sizes = {4, 64, 64, 2}}, rng);
  Mlp target({.layer_sizes = {4, 64, 64, 2}}, rng);
  Adam adam(net.num_parameters());
  const Eigen::MatrixXd x = Eigen::MatrixXd::Random(4, 64);
  const Eigen::MatrixXd y = Eigen::MatrixXd::Random(2, 64);
  Eigen::MatrixXd mask = Eigen::MatrixXd::Zero(2, 64);
  mask.row(0).setOnes();
  const Eigen::VectorXd w = Eigen::VectorXd::Ones(64);
  Eigen::MatrixXd grad(2, 64);
  PredictBuffer buffer;
  const Eigen::Vector4d obs(0.1, 0.2, 0.3, 0.4);
  auto update = [&] {
    target.forward(x);
    huber_loss(net.forward(x), y, grad, 1.0, {&w, &mask});
    net.backward(grad);
    clip_gradient_norm(net.gradients(), 10.0);
    adam.step(net);
    target.soft_update(net, 0.005);
    net.predict(obs, buffer);
  };
  update();  // the first call sizes the workspaces
  EXPECT_GT(mallocs_of([&] { net.forward(Eigen::MatrixXd::Random(4, 3)); }), 0)
      << "the counter does not see Eigen's allocations";
  EXPECT_GT(mallocs_of([&] { net.predict(obs); }), 0);  // without a buffer it allocates
  net.forward(x);
  EXPECT_EQ(mallocs_of([&] {
              for (int i = 0; i < 10; ++i) update();
            }),
            0);
}

TEST(Dqn, NoAllocationPerStepAtSteadyState) {
  if (!RL_COUNT_MALLOC) GTEST_SKIP() << "malloc is not counted in this build (sanitizer)";
  // Warm up (the buffer fills, the workspaces are sized, every option path has run once), then
  // 2,000 training steps with acting, n-step, prioritized replay, Double DQN and dueling must not
  // call malloc once.
  DqnOptions o{.layer_sizes = {4, 16, 16, 2},
               .batch_size = 32,
               .buffer_size = 1000,
               .learning_starts = 100,
               .total_steps = 10000};
  o.double_dqn = true;
  o.dueling = true;
  o.prioritized = true;
  o.n_step = 3;
  o.target_update_interval = 50;
  Rng rng = make_rng(6);
  Dqn agent(o, rng);
  CartPole env;
  std::array<double, 4> obs{};
  auto copy = [&](std::span<const double> v) { std::copy(v.begin(), v.end(), obs.begin()); };
  copy(env.reset(rng));
  auto run = [&](int steps) {
    for (int k = 0; k < steps; ++k) {
      const int a = agent.act(obs, rng);
      const ControlStep s = env.step(a, rng);
      agent.observe({.obs = obs,
                     .action = a,
                     .reward = s.reward,
                     .next_obs = s.observation,
                     .terminated = s.terminated,
                     .truncated = s.truncated},
                    rng);
      if (s.terminated || s.truncated) {
        copy(env.reset(rng));
      } else {
        copy(s.observation);
      }
    }
  };
  run(1500);
  EXPECT_EQ(mallocs_of([&] { run(2000); }), 0)
      << "allocations in 2,000 steps (the agent's own buffers are preallocated; Mlp::predict and "
         "Mlp::backward must not resize their ping-pong buffers between layers of different "
         "sizes)";
  EXPECT_GT(agent.updates(), 3000);
}

}  // namespace
}  // namespace rl::deep

namespace rl::deep {
namespace {

TEST(Reinforce, NoAllocationPerEpisodeOrUpdateAtSteadyState) {
  if (!RL_COUNT_MALLOC) GTEST_SKIP() << "malloc is not counted in this build (sanitizer)";
  // With and without the baseline, one or three episodes per update: after 30 warm-up episodes
  // (the episode buffers have grown to the longest episode), 30 more episodes with their updates
  // must not call malloc.
  for (const bool baseline : {false, true}) {
    for (const int per_update : {1, 3}) {
      Rng rng = make_rng(1);
      ReinforceOptions o;
      o.baseline = baseline;
      o.episodes_per_update = per_update;
      Reinforce learner(o, rng);
      auto run = [&](int episodes) {
        for (int e = 0; e < episodes; ++e) {
          learner.run_episode(rng);
          if (learner.batch_episodes() == per_update) learner.update();
        }
      };
      run(30);
      EXPECT_EQ(mallocs_of([&] { run(30); }), 0)
          << "baseline " << baseline << ", " << per_update << " episode(s) per update";
    }
  }
}

TEST(LinearSoftmaxReinforce, NoAllocationPerEpisodeAtSteadyState) {
  if (!RL_COUNT_MALLOC) GTEST_SKIP() << "malloc is not counted in this build (sanitizer)";
  LinearReinforceOptions o;
  o.alpha = 0x1p-12;
  o.initial_theta = short_corridor_initial_theta(0.05);
  LinearSoftmaxReinforce agent(short_corridor_features(), o);
  ShortCorridor env;
  Rng rng = make_rng(2);
  for (int e = 0; e < 200; ++e) agent.run_episode(env, rng);
  EXPECT_EQ(mallocs_of([&] {
              for (int e = 0; e < 200; ++e) agent.run_episode(env, rng);
            }),
            0);
}

}  // namespace
}  // namespace rl::deep

namespace rl::deep {
namespace {

// Off-policy learners at steady state: after the random warm-up and the first updates, 150
// training steps (each an environment step and one update of batch 128) inside one Pendulum
// episode must not call malloc. Steps 1,011–1,160 lie inside the sixth episode (200 steps each),
// so no episode ends and the returned TrainingChunk stays empty.
template <class Learner, class Options>
long steady_state_mallocs(const Options& options) {
  Rng rng = make_rng(4);
  Learner learner(options, rng);
  learner.train(1010, rng);
  return mallocs_of([&] {
    for (int k = 0; k < 150; ++k) learner.train(1, rng);
  });
}

TEST(OffPolicyLearners, NoAllocationPerStepAtSteadyState) {
  if (!RL_COUNT_MALLOC) GTEST_SKIP() << "malloc is not counted in this build (sanitizer)";
  EXPECT_EQ((steady_state_mallocs<Ddpg, DdpgOptions>({})), 0) << "DDPG";
  DdpgOptions ou;
  ou.noise = NoiseType::ornstein_uhlenbeck;
  EXPECT_EQ((steady_state_mallocs<Ddpg, DdpgOptions>(ou)), 0) << "DDPG with OU noise";
  EXPECT_EQ((steady_state_mallocs<Td3, Td3Options>({})), 0) << "TD3";
  EXPECT_EQ((steady_state_mallocs<Sac, SacOptions>({})), 0) << "SAC";
}

}  // namespace
}  // namespace rl::deep

namespace rl::deep {
namespace {

// On-policy learners: after three warm-up rollouts, collecting a rollout of K×n steps, computing
// its advantages (GAE) and running the updates must not call malloc (PPO: 4 epochs × 4
// minibatches; A2C: one update per rollout).
TEST(OnPolicyLearners, NoAllocationPerRolloutAtSteadyState) {
  if (!RL_COUNT_MALLOC) GTEST_SKIP() << "malloc is not counted in this build (sanitizer)";
  PpoOptions p;
  p.num_envs = 4;
  p.num_steps = 64;
  p.total_steps = 1'000'000;
  Rng rng = make_rng(5);
  Ppo ppo(p, rng);
  auto ppo_rollout = [&] {
    ppo.collector().collect(ppo.policy(), ppo.value(), rng, p.num_steps);
    ppo.update_rollout(rng);
  };
  for (int i = 0; i < 3; ++i) ppo_rollout();
  EXPECT_EQ(mallocs_of([&] {
              for (int i = 0; i < 5; ++i) ppo_rollout();
            }),
            0)
      << "PPO";

  A2cOptions a;
  A2c a2c(a, rng);
  auto a2c_rollout = [&] {
    a2c.collector().collect(a2c.policy(), a2c.value(), rng, a.num_steps);
    a2c.collector().compute_advantages(a.gamma, a.gae_lambda);
    a2c.update(a2c.collector().batch());
  };
  for (int i = 0; i < 3; ++i) a2c_rollout();
  EXPECT_EQ(mallocs_of([&] {
              for (int i = 0; i < 20; ++i) a2c_rollout();
            }),
            0)
      << "A2C";
}

}  // namespace
}  // namespace rl::deep
