// Mlp: a forward and backward pass computed by hand, the parameter layout, seeded He/Glorot
// initialisation, workspaces that are not reallocated, predict, copy and Polyak updates, fitting
// sin on [−π, π], save/load round trips and clear errors for bad files, option checks.
#include "deep/mlp.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <utility>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "deep/losses.hpp"
#include "deep/optimizers.hpp"

namespace rl::deep {
namespace {

using ::testing::HasSubstr;

// The 2-2-1 network of the hand computation below:
//   W₀ = [1 −1; 0.5 2], b₀ = (0, −1), ReLU;  W₁ = [2 −3], b₁ = 0.5, identity.
Mlp hand_network() {
  Rng rng = make_rng(1);
  Mlp net({.layer_sizes = {2, 2, 1}}, rng);
  net.weights(0) << 1.0, -1.0, 0.5, 2.0;
  net.biases(0) << 0.0, -1.0;
  net.weights(1) << 2.0, -3.0;
  net.biases(1) << 0.5;
  return net;
}

std::string temp_file(const std::string& tag) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return (std::filesystem::temp_directory_path() /
          (std::string("rl_mlp_test_") + info->name() + "_" + tag + ".txt"))
      .string();
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

TEST(Mlp, ParameterLayoutIsLayerByLayerWeightsColumnMajorThenBiases) {
  const Mlp net = hand_network();
  ASSERT_EQ(net.num_parameters(), 9);  // 2·2 + 2 + 1·2 + 1
  Eigen::VectorXd expected(9);
  expected << 1.0, 0.5, -1.0, 2.0, 0.0, -1.0, 2.0, -3.0, 0.5;
  EXPECT_EQ(net.parameters(), expected);
  Rng rng = make_rng(2);
  const Mlp dqn({.layer_sizes = {4, 64, 64, 2}}, rng);
  EXPECT_EQ(dqn.num_parameters(), 4 * 64 + 64 + 64 * 64 + 64 + 64 * 2 + 2);  // 4610
  EXPECT_EQ(dqn.num_layers(), 3);
  EXPECT_EQ(dqn.input_size(), 4);
  EXPECT_EQ(dqn.output_size(), 2);
  EXPECT_EQ(dqn.activations(),
            (std::vector<Activation>{Activation::relu, Activation::relu, Activation::identity}));
}

TEST(Mlp, ForwardAndBackwardByHand) {
  Mlp net = hand_network();
  // Column 0: x = (1, 2): z₀ = (1−2, 0.5+4−1) = (−1, 3.5), a₀ = (0, 3.5), y = 2·0 − 3·3.5 + 0.5 =
  // −10. Column 1: x = (0, 0): z₀ = (0, −1), a₀ = (0, 0), y = 0.5.
  Eigen::MatrixXd x(2, 2);
  x << 1.0, 0.0, 2.0, 0.0;
  const Eigen::MatrixXd& y = net.forward(x);
  ASSERT_EQ(y.rows(), 1);
  ASSERT_EQ(y.cols(), 2);
  EXPECT_DOUBLE_EQ(y(0, 0), -10.0);
  EXPECT_DOUBLE_EQ(y(0, 1), 0.5);
  EXPECT_EQ(net.layer_output(0).col(0), Eigen::Vector2d(0.0, 3.5));

  // dL/dy = (1, 1). Layer 1: δ₁ = (1, 1); dW₁ = δ₁ a₀ᵀ = (0, 3.5) + (0, 0); db₁ = 1 + 1 = 2.
  // Layer 0: δ₀ = W₁ᵀ δ₁ ⊙ [z₀ > 0]: column 0 (2, −3) ⊙ (0, 1) = (0, −3), column 1 (0, 0)
  // (ReLU′(0) = 0); dW₀ = δ₀ xᵀ = [0 0; −3 −6]; db₀ = (0, −3).
  // dL/dx = W₀ᵀ δ₀: column 0 = (1·0 + 0.5·(−3), −1·0 + 2·(−3)) = (−1.5, −6), column 1 = 0.
  net.backward(Eigen::MatrixXd::Ones(1, 2));
  Eigen::MatrixXd dW0(2, 2);
  dW0 << 0.0, 0.0, -3.0, -6.0;
  EXPECT_EQ(net.weight_gradients(0), dW0);
  EXPECT_EQ(net.bias_gradients(0), Eigen::Vector2d(0.0, -3.0));
  EXPECT_EQ(net.weight_gradients(1), Eigen::RowVector2d(0.0, 3.5));
  EXPECT_EQ(net.bias_gradients(1)(0), 2.0);
  Eigen::MatrixXd dx(2, 2);
  dx << -1.5, 0.0, -6.0, 0.0;
  EXPECT_EQ(net.input_gradient(), dx);
  // The flat gradient vector holds the same numbers in the parameter layout.
  Eigen::VectorXd flat(9);
  flat << 0.0, -3.0, 0.0, -6.0, 0.0, -3.0, 0.0, 3.5, 2.0;
  EXPECT_EQ(net.gradients(), flat);
}

TEST(Mlp, TanhLayerByHand) {
  // 1-1-1: w₀ = 0.5, tanh; w₁ = 2, identity; x = 2: y = 2 tanh(1).
  // dy/dw₁ = tanh(1); dy/dw₀ = 2 (1 − tanh²(1)) · x; dy/dx = 2 (1 − tanh²(1)) · 0.5.
  Rng rng = make_rng(3);
  Mlp net({.layer_sizes = {1, 1, 1}, .hidden = Activation::tanh}, rng);
  net.weights(0)(0, 0) = 0.5;
  net.weights(1)(0, 0) = 2.0;
  const double t = std::tanh(1.0);
  EXPECT_DOUBLE_EQ(net.forward(Eigen::MatrixXd::Constant(1, 1, 2.0))(0, 0), 2.0 * t);
  net.backward(Eigen::MatrixXd::Ones(1, 1));
  EXPECT_DOUBLE_EQ(net.weight_gradients(1)(0, 0), t);
  EXPECT_DOUBLE_EQ(net.weight_gradients(0)(0, 0), 2.0 * (1.0 - t * t) * 2.0);
  EXPECT_DOUBLE_EQ(net.bias_gradients(0)(0), 2.0 * (1.0 - t * t));
  EXPECT_DOUBLE_EQ(net.input_gradient()(0, 0), 2.0 * (1.0 - t * t) * 0.5);
}

TEST(Mlp, PerLayerActivations) {
  Rng rng = make_rng(4);
  Mlp net({.layer_sizes = {1, 1, 1, 1},
           .activations = {Activation::tanh, Activation::relu, Activation::identity}},
          rng);
  net.parameters() << 1.0, 0.0, -1.0, 0.0, 3.0, 0.0;  // w₀=1, b₀=0, w₁=−1, b₁=0, w₂=3, b₂=0
  // x = −1: a₀ = tanh(−1) < 0, z₁ = −tanh(−1) = tanh(1) > 0 passes the ReLU, y = 3 tanh(1).
  EXPECT_DOUBLE_EQ(net.forward(Eigen::MatrixXd::Constant(1, 1, -1.0))(0, 0), 3.0 * std::tanh(1.0));
  // x = +1: z₁ = −tanh(1) < 0, the ReLU gives 0, y = 0.
  EXPECT_DOUBLE_EQ(net.forward(Eigen::MatrixXd::Constant(1, 1, 1.0))(0, 0), 0.0);
}

TEST(Mlp, InitialisationIsSeededAndScaledByHeAndGlorot) {
  Rng a = make_rng(42), b = make_rng(42), c = make_rng(43);
  const MlpOptions options{.layer_sizes = {64, 256, 64}, .hidden = Activation::relu};
  const Mlp n1(options, a), n2(options, b), n3(options, c);
  EXPECT_EQ(n1.parameters(), n2.parameters());
  EXPECT_NE(n1.parameters(), n3.parameters());
  // Layer 0 is followed by ReLU: He, U(±√(6/64)), variance 2/64. Layer 1 (identity): Glorot,
  // U(±√(6/(256+64))), variance 2/320. With 16,384 draws the sample variance of a uniform has
  // relative standard deviation √(0.8/16384) ≈ 0.7 %, so 5 % is > 7 sigma.
  const auto w0 = n1.weights(0).array();
  const auto w1 = n1.weights(1).array();
  EXPECT_LE(w0.abs().maxCoeff(), std::sqrt(6.0 / 64.0));
  EXPECT_LE(w1.abs().maxCoeff(), std::sqrt(6.0 / 320.0));
  EXPECT_NEAR(w0.square().mean() / (2.0 / 64.0), 1.0, 0.05);
  EXPECT_NEAR(w1.square().mean() / (2.0 / 320.0), 1.0, 0.05);
  EXPECT_NEAR(w0.mean(), 0.0, 5.0 * std::sqrt(2.0 / 64.0 / 16384.0));
  EXPECT_TRUE(n1.biases(0).isZero());
  EXPECT_TRUE(n1.biases(1).isZero());
  Rng d = make_rng(42);
  const Mlp tanh_net({.layer_sizes = {64, 256, 64}, .hidden = Activation::tanh}, d);
  EXPECT_NEAR(tanh_net.weights(0).array().square().mean() / (2.0 / 320.0), 1.0, 0.05);
}

TEST(Mlp, WorkspacesAreReusedAtAFixedBatchSize) {
  Rng rng = make_rng(5);
  Mlp net({.layer_sizes = {4, 64, 64, 2}}, rng);
  Eigen::MatrixXd x = Eigen::MatrixXd::Random(4, 64);
  const double* out = net.forward(x).data();
  net.backward(Eigen::MatrixXd::Ones(2, 64));
  const double* in_grad = net.input_gradient().data();
  const double* grads = net.gradients().data();
  for (int i = 0; i < 3; ++i) {
    x.setRandom();
    EXPECT_EQ(net.forward(x).data(), out);
    net.backward(Eigen::MatrixXd::Ones(2, 64));
    EXPECT_EQ(net.input_gradient().data(), in_grad);
    EXPECT_EQ(net.gradients().data(), grads);
  }
  // A different batch size resizes, then results agree column by column.
  const Eigen::MatrixXd big = net.forward(x);
  const Eigen::MatrixXd one = net.forward(x.col(7));
  EXPECT_TRUE(one.isApprox(big.col(7), 1e-14));
}

TEST(Mlp, PredictEqualsTheForwardColumn) {
  Rng rng = make_rng(6);
  Mlp net({.layer_sizes = {3, 16, 16, 4}, .hidden = Activation::tanh}, rng);
  const Eigen::MatrixXd x = Eigen::MatrixXd::Random(3, 5);
  const Eigen::MatrixXd y = net.forward(x);
  PredictBuffer buffer;
  for (int j = 0; j < 5; ++j) {
    EXPECT_TRUE(net.predict(x.col(j)).isApprox(y.col(j), 1e-14));
    const Eigen::VectorXd& p = net.predict(x.col(j), buffer);
    EXPECT_TRUE(p.isApprox(y.col(j), 1e-14));
  }
  EXPECT_THROW(net.predict(Eigen::VectorXd::Zero(2)), InvalidOption);
}

TEST(Mlp, ShapeErrorsThrow) {
  Rng rng = make_rng(7);
  Mlp net({.layer_sizes = {3, 4, 2}}, rng);
  EXPECT_THROW(net.forward(Eigen::MatrixXd::Zero(2, 5)), InvalidOption);
  EXPECT_THROW(net.forward(Eigen::MatrixXd::Zero(3, 0)), InvalidOption);
  net.forward(Eigen::MatrixXd::Zero(3, 5));
  EXPECT_THROW(net.backward(Eigen::MatrixXd::Zero(2, 4)), InvalidOption);
  EXPECT_THROW(net.backward(Eigen::MatrixXd::Zero(3, 5)), InvalidOption);
}

TEST(Mlp, PolyakTauOneCopiesTauZeroFreezesTauHalfAverages) {
  Rng rng = make_rng(8);
  const MlpOptions options{.layer_sizes = {4, 8, 2}};
  const Mlp online(options, rng);
  Mlp target(options, rng);
  const Eigen::VectorXd before = target.parameters();
  ASSERT_NE(before, online.parameters());

  target.soft_update(online, 0.0);
  EXPECT_EQ(target.parameters(), before);
  target.soft_update(online, 0.5);
  EXPECT_TRUE(target.parameters().isApprox(0.5 * (before + online.parameters()), 1e-15));
  target.soft_update(online, 1.0);
  EXPECT_EQ(target.parameters(), online.parameters());

  Mlp other(options, rng);
  other.copy_from(online);
  EXPECT_EQ(other.parameters(), online.parameters());
  const Eigen::MatrixXd x = Eigen::MatrixXd::Random(4, 3);
  EXPECT_EQ(other.forward(x), target.forward(x));

  EXPECT_THROW(target.soft_update(online, -0.1), InvalidOption);
  EXPECT_THROW(target.soft_update(online, 1.5), InvalidOption);
  EXPECT_THROW(target.soft_update(online, std::nan("")), InvalidOption);
  const Mlp wider({.layer_sizes = {4, 9, 2}}, rng);
  const Mlp tanh_net({.layer_sizes = {4, 8, 2}, .hidden = Activation::tanh}, rng);
  EXPECT_THROW(target.copy_from(wider), InvalidOption);
  EXPECT_THROW(target.copy_from(tanh_net), InvalidOption);
  EXPECT_THROW(target.soft_update(wider, 0.5), InvalidOption);
}

// sin on [−π, π] with 1-32-32-1 tanh and Adam on the full batch of 128 evenly spaced points:
// 3000 steps at lr 0.01, then 1000 at lr 0.001 (Adam at a constant lr has loss spikes; the
// second phase settles them), measured on 1000 points in between. Over seeds 0–15 this gave a
// test MSE from 1.2e-7 to 2.1e-5 (dev build; seed 3, used here, 5.7e-7; printed). The bound
// 1e-3 (the brief's figure, 0.2 % of sin's variance ½) is 50× the worst seed, so another
// compiler's rounding or Rng stream will not break it, while an untrained net (MSE ≈ 0.2–0.8),
// a linear fit (≈ 0.1) or a wrong gradient fails it.
TEST(Mlp, FitsSinOnMinusPiToPi) {
  constexpr double pi = std::numbers::pi;
  Rng rng = make_rng(3);
  Mlp net({.layer_sizes = {1, 32, 32, 1}, .hidden = Activation::tanh}, rng);
  Eigen::MatrixXd x(1, 128);
  for (int j = 0; j < 128; ++j) x(0, j) = -pi + 2.0 * pi * j / 127.0;
  const Eigen::MatrixXd y = x.array().sin().matrix();
  Eigen::MatrixXd grad;
  const double initial = mse_loss(net.forward(x), y, grad);
  double loss = initial;
  for (const auto& [lr, steps] : {std::pair{0.01, 3000}, std::pair{0.001, 1000}}) {
    Adam adam(net.num_parameters(), {.learning_rate = lr});
    for (int step = 0; step < steps; ++step) {
      loss = mse_loss(net.forward(x), y, grad);
      net.backward(grad);
      adam.step(net);
    }
  }
  Eigen::MatrixXd xt(1, 1000);
  for (int j = 0; j < 1000; ++j) xt(0, j) = -pi + 2.0 * pi * (j + 0.5) / 1000.0;
  const Eigen::MatrixXd yt = xt.array().sin().matrix();
  const double test_mse = (net.forward(xt) - yt).squaredNorm() / 1000.0;
  std::printf("sin fit: initial MSE %.3g, final train MSE %.3g, test MSE %.3g\n", initial, loss,
              test_mse);
  EXPECT_GT(initial, 0.05);
  EXPECT_LT(test_mse, 1e-3);
}

// ---- files ----

TEST(MlpFile, SaveLoadRoundTripIsExact) {
  Rng rng = make_rng(9);
  Mlp net({.layer_sizes = {4, 64, 64, 2}, .hidden = Activation::relu}, rng);
  net.biases(0).setRandom();
  net.parameters()[17] = 1e-300;  // extreme values survive too
  net.parameters()[18] = -123456.789e10;
  const std::string path = temp_file("net");
  net.save(path);
  const Mlp loaded = Mlp::load(path);
  EXPECT_TRUE(loaded.same_architecture(net));
  EXPECT_EQ(loaded.parameters(), net.parameters());  // bit for bit
  const Eigen::MatrixXd x = Eigen::MatrixXd::Random(4, 10);
  Mlp copy = loaded;
  EXPECT_EQ(copy.forward(x), net.forward(x));
  EXPECT_EQ(read_text(path).substr(0, 73),
            "rl-mlp 1\nlayers 4 64 64 2\nactivations relu relu identity\nparameters 4610\n");

  Rng rng2 = make_rng(10);
  Mlp other({.layer_sizes = {4, 64, 64, 2}}, rng2);
  other.load_parameters(path);
  EXPECT_EQ(other.parameters(), net.parameters());
  std::filesystem::remove(path);
}

TEST(MlpFile, TanhAndPerLayerActivationsRoundTrip) {
  Rng rng = make_rng(11);
  const Mlp net({.layer_sizes = {2, 3, 3, 1},
                 .activations = {Activation::tanh, Activation::relu, Activation::tanh}},
                rng);
  const std::string path = temp_file("net");
  net.save(path);
  const Mlp loaded = Mlp::load(path);
  EXPECT_EQ(loaded.activations(), net.activations());
  EXPECT_EQ(loaded.parameters(), net.parameters());
  std::filesystem::remove(path);
}

// Loading `text` throws rl::ParseError whose message contains the path and `problem`.
void expect_parse_error(const std::string& path, const std::string& text,
                        const std::string& problem) {
  write_text(path, text);
  try {
    Mlp::load(path);
    ADD_FAILURE() << "no error for:\n" << text;
  } catch (const ParseError& e) {
    EXPECT_THAT(e.what(), HasSubstr(path)) << text;
    EXPECT_THAT(e.what(), HasSubstr(problem)) << text;
  }
}

TEST(MlpFile, BadFilesThrowClearErrors) {
  Rng rng = make_rng(12);
  const Mlp net({.layer_sizes = {2, 2, 1}}, rng);
  const std::string path = temp_file("bad");
  net.save(path);
  const std::string good = read_text(path);
  const std::string body = good.substr(good.find("parameters"));
  const std::string header = good.substr(0, good.find("parameters"));

  expect_parse_error(path, "", "file ends early");
  expect_parse_error(path, "PK\x03\x04 zipped\n", "not an rl-mlp network file");
  expect_parse_error(path, "rl-mlp 2\n" + good.substr(9), "unsupported rl-mlp version '2'");
  expect_parse_error(path, "rl-mlp 1\nlayers 2\n", "at least 2 sizes");
  expect_parse_error(path, "rl-mlp 1\nlayers 2 0 1\n", "layer size 0");
  expect_parse_error(path, "rl-mlp 1\nlayers 2 x 1\n", "'x' is not an integer");
  // (4+1)·10⁶ + (10⁶+1)·10⁶ + (10⁶+1)·2 parameters
  expect_parse_error(path, "rl-mlp 1\nlayers 4 1000000 1000000 2\n",
                     "these layer sizes need 1000008000002 parameters; at most 100000000");
  expect_parse_error(path, "rl-mlp 1\nlayers 2 2 1\nactivations relu\n",
                     "'activations' line has 1 values; expected 2");
  expect_parse_error(path, "rl-mlp 1\nlayers 2 2 1\nactivations relu sigmoid\n" + body,
                     "unknown activation 'sigmoid'");
  expect_parse_error(path, header + "parameters 8\n",
                     "8 parameters declared; the layer sizes need 9");
  // Truncated: the file stops in the middle of the numbers, or before 'end'.
  expect_parse_error(path, good.substr(0, good.size() - 12), "file ends early");
  expect_parse_error(path, good.substr(0, good.size() - 4),
                     "file ends early (truncated?): expected 'end'");
  // A corrupted number.
  std::string corrupted = good;
  corrupted.replace(corrupted.find("parameters 9\n") + 13, 1, "#");
  expect_parse_error(path, corrupted, "is not a finite number");
  expect_parse_error(path, header + "parameters 9\n1\n2\n3\nnan\n", "'nan' is not a finite number");
  expect_parse_error(path, header + "parameters 9\n1 2\n", "expected one number");
  expect_parse_error(path, good.substr(0, good.size() - 4) + "more\n", "expected 'end'");

  // The error names the line: the corrupted number is on line 5.
  write_text(path, corrupted);
  try {
    Mlp::load(path);
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line(), 5);
    EXPECT_EQ(e.file(), path);
  }
  std::filesystem::remove(path);
}

TEST(MlpFile, MissingFileAndMismatchingArchitecture) {
  const std::string missing = temp_file("does_not_exist");
  std::filesystem::remove(missing);
  try {
    Mlp::load(missing);
    ADD_FAILURE();
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("cannot open network file '" + missing + "'"));
  }
  Rng rng = make_rng(13);
  const Mlp small({.layer_sizes = {2, 2, 1}}, rng);
  const std::string path = temp_file("small");
  small.save(path);
  Mlp big({.layer_sizes = {4, 64, 64, 2}}, rng);
  const Eigen::VectorXd before = big.parameters();
  try {
    big.load_parameters(path);
    ADD_FAILURE();
  } catch (const ParseError& e) {
    EXPECT_THAT(e.what(), HasSubstr(path));
    EXPECT_THAT(e.what(), HasSubstr("{2, 2, 1} (relu, identity)"));
    EXPECT_THAT(e.what(), HasSubstr("{4, 64, 64, 2} (relu, relu, identity)"));
  }
  EXPECT_EQ(big.parameters(), before);
  std::filesystem::remove(path);
}

// ---- options ----

TEST(MlpOptions, InvalidOptionsThrow) {
  Rng rng = make_rng(14);
  auto message = [&](const MlpOptions& o) {
    try {
      Mlp net(o, rng);
    } catch (const InvalidOption& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(message({.layer_sizes = {}}),
              HasSubstr("MlpOptions.layer_sizes = 0 entries: allowed: at least 2"));
  EXPECT_THAT(message({.layer_sizes = {4}}), HasSubstr("at least 2"));
  EXPECT_THAT(message({.layer_sizes = {4, 0, 2}}), HasSubstr("layer_sizes[1] = 0"));
  EXPECT_THAT(message({.layer_sizes = {4, -3, 2}}),
              HasSubstr("MlpOptions.layer_sizes[1] = -3: allowed: ≥ 1"));
  EXPECT_THAT(
      message({.layer_sizes = {4, 8, 2}, .activations = {Activation::relu}}),
      HasSubstr("MlpOptions.activations = 1 entries: allowed: 2 (one per dense layer of 3"));
  EXPECT_EQ(parse_activation("tanh"), Activation::tanh);
  EXPECT_THROW(parse_activation("sigmoid"), InvalidOption);
  EXPECT_EQ(to_string(Activation::relu), "relu");
}

}  // namespace
}  // namespace rl::deep
