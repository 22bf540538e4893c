// Speed of the MLP core (deep/mlp, losses, optimizers) on DQN's CartPole network, 4-64-64-2 ReLU,
// single-threaded.
//
//   cmake --preset release -B build/release && cmake --build build/release --target bench-nn &&
//   build/release/bin/bench-nn
//
// The bar is ≥ 13,500 environment steps/s of DQN with one batch-64 update per step,
// i.e. a budget of 74 µs per step for everything (acting, environment, replay, update).
//
// BM_Update/<batch>: one training update as the brief defines it: forward of the batch, MSE
//   gradient, backward, Adam step. items_per_second = updates per second.
// BM_DqnUpdate/<batch>: what a DQN step really costs: forward of s′ through the target net,
//   forward of s through the online net, masked Huber loss on the chosen actions, backward,
//   clipping by global norm, Adam.
// BM_Part*: forward, backward and the Adam step alone, the single-sample predict of acting, and
//   Eigen's bare 64×64×64 product for calibration.
#include <benchmark/benchmark.h>

#include "core/rng.hpp"
#include "deep/losses.hpp"
#include "deep/mlp.hpp"
#include "deep/optimizers.hpp"

namespace {

using namespace rl;
using namespace rl::deep;

const MlpOptions kCartPoleNet{.layer_sizes = {4, 64, 64, 2}, .hidden = Activation::relu};

Eigen::MatrixXd random_matrix(Eigen::Index rows, Eigen::Index cols, Rng& rng) {
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index j = 0; j < cols; ++j) {
    for (Eigen::Index i = 0; i < rows; ++i) m(i, j) = 2.0 * uniform01(rng) - 1.0;
  }
  return m;
}

void BM_Update(benchmark::State& state) {
  const auto batch = static_cast<Eigen::Index>(state.range(0));
  Rng rng = make_rng(1);
  Mlp net(kCartPoleNet, rng);
  Adam adam(net.num_parameters(), {.learning_rate = 1e-4});
  const Eigen::MatrixXd x = random_matrix(4, batch, rng);
  const Eigen::MatrixXd y = random_matrix(2, batch, rng);
  Eigen::MatrixXd grad(2, batch);
  for (auto _ : state) {
    const double loss = mse_loss(net.forward(x), y, grad);
    net.backward(grad);
    adam.step(net);
    benchmark::DoNotOptimize(loss);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Update)->Arg(32)->Arg(64)->Arg(128);

void BM_DqnUpdate(benchmark::State& state) {
  const auto batch = static_cast<Eigen::Index>(state.range(0));
  Rng rng = make_rng(2);
  Mlp online(kCartPoleNet, rng);
  Mlp target(kCartPoleNet, rng);
  Adam adam(online.num_parameters(), {.learning_rate = 1e-4});
  const Eigen::MatrixXd s = random_matrix(4, batch, rng);
  const Eigen::MatrixXd s2 = random_matrix(4, batch, rng);
  Eigen::MatrixXd y(2, batch), mask = Eigen::MatrixXd::Zero(2, batch), grad(2, batch);
  for (Eigen::Index j = 0; j < batch; ++j) mask(j % 2, j) = 1.0;
  for (auto _ : state) {
    const Eigen::MatrixXd& q_next = target.forward(s2);
    const Eigen::MatrixXd& q = online.forward(s);
    y = q;
    for (Eigen::Index j = 0; j < batch; ++j) {
      y(j % 2, j) = 1.0 + 0.99 * q_next.col(j).maxCoeff();  // r + γ max_a′ Q_target(s′, a′)
    }
    const double loss = huber_loss(q, y, grad, 1.0, {.mask = &mask});
    online.backward(grad);
    clip_gradient_norm(online.gradients(), 10.0);
    adam.step(online);
    benchmark::DoNotOptimize(loss);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_DqnUpdate)->Arg(64);

void BM_PartForward(benchmark::State& state) {
  Rng rng = make_rng(3);
  Mlp net(kCartPoleNet, rng);
  const Eigen::MatrixXd x = random_matrix(4, 64, rng);
  for (auto _ : state) benchmark::DoNotOptimize(net.forward(x).data());
  state.SetItemsProcessed(state.iterations());
}
void BM_PartBackward(benchmark::State& state) {
  Rng rng = make_rng(4);
  Mlp net(kCartPoleNet, rng);
  const Eigen::MatrixXd x = random_matrix(4, 64, rng);
  const Eigen::MatrixXd g = random_matrix(2, 64, rng);
  net.forward(x);
  for (auto _ : state) {
    net.backward(g);
    benchmark::DoNotOptimize(net.gradients().data());
  }
  state.SetItemsProcessed(state.iterations());
}
void BM_PartAdamStep(benchmark::State& state) {
  Rng rng = make_rng(5);
  Mlp net(kCartPoleNet, rng);
  Adam adam(net.num_parameters(), {.learning_rate = 1e-6});
  net.gradients().setConstant(1e-3);
  for (auto _ : state) {
    adam.step(net);
    benchmark::DoNotOptimize(net.parameters().data());
  }
  state.SetItemsProcessed(state.iterations());
}
void BM_PartPredict(benchmark::State& state) {
  Rng rng = make_rng(6);
  const Mlp net(kCartPoleNet, rng);
  const Eigen::Vector4d obs(0.01, -0.02, 0.03, 0.04);
  PredictBuffer buffer;
  for (auto _ : state) benchmark::DoNotOptimize(net.predict(obs, buffer).data());
  state.SetItemsProcessed(state.iterations());
}
// Calibration: Eigen's own 64×64 by 64×64 product (2·64³ = 524,288 flops), the bulk of each
// pass (the hidden 64→64 layer is one such product forward and two backward).
void BM_PartGemm64(benchmark::State& state) {
  Rng rng = make_rng(7);
  const Eigen::MatrixXd a = random_matrix(64, 64, rng), b = random_matrix(64, 64, rng);
  Eigen::MatrixXd c(64, 64);
  for (auto _ : state) {
    c.noalias() = a * b;
    benchmark::DoNotOptimize(c.data());
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["flops"] = benchmark::Counter(
      2.0 * 64 * 64 * 64 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PartGemm64);
BENCHMARK(BM_PartForward);
BENCHMARK(BM_PartBackward);
BENCHMARK(BM_PartAdamStep);
BENCHMARK(BM_PartPredict);

}  // namespace
