#include "deep/mlp.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include "core/errors.hpp"
#include "core/rng.hpp"

namespace rl::deep {

namespace {

// f(z) in place, for the activations of one layer.
void apply_activation(Activation f, Eigen::MatrixXd& z) {
  switch (f) {
    case Activation::identity:
      break;
    case Activation::relu:
      z = z.cwiseMax(0.0);
      break;
    case Activation::tanh:
      z = z.array().tanh();
      break;
  }
}
void apply_activation(Activation f, Eigen::VectorXd& z) {
  switch (f) {
    case Activation::identity:
      break;
    case Activation::relu:
      z = z.cwiseMax(0.0);
      break;
    case Activation::tanh:
      z = z.array().tanh();
      break;
  }
}

// δ ← δ ⊙ f′(z), with f′ written in terms of the layer's output a = f(z), which is what forward()
// keeps: ReLU′ = [a > 0], tanh′ = 1 − a², identity′ = 1.
void multiply_by_derivative(Activation f, const Eigen::MatrixXd& a, Eigen::MatrixXd& delta) {
  switch (f) {
    case Activation::identity:
      break;
    case Activation::relu:
      delta = (a.array() > 0.0).select(delta, 0.0);
      break;
    case Activation::tanh:
      delta.array() *= 1.0 - a.array().square();
      break;
  }
}

std::string shape(const std::vector<int>& sizes, const std::vector<Activation>& activations) {
  std::vector<std::string_view> names;
  for (Activation f : activations) names.push_back(to_string(f));
  return fmt::format("{{{}}} ({})", fmt::join(sizes, ", "), fmt::join(names, ", "));
}

std::vector<Activation> resolve_activations(const MlpOptions& o) {
  if (o.layer_sizes.size() < 2) {
    throw InvalidOption(
        fmt::format("MlpOptions.layer_sizes = {} entries: allowed: at least 2 "
                    "({{inputs, ..., outputs}})",
                    o.layer_sizes.size()));
  }
  for (size_t i = 0; i < o.layer_sizes.size(); ++i) {
    if (o.layer_sizes[i] < 1) {
      throw InvalidOption(
          fmt::format("MlpOptions.layer_sizes[{}] = {}: allowed: ≥ 1", i, o.layer_sizes[i]));
    }
  }
  const size_t layers = o.layer_sizes.size() - 1;
  if (!o.activations.empty()) {
    if (o.activations.size() != layers) {
      throw InvalidOption(
          fmt::format("MlpOptions.activations = {} entries: allowed: {} (one per dense layer of "
                      "{} layer sizes)",
                      o.activations.size(), layers, o.layer_sizes.size()));
    }
    return o.activations;
  }
  std::vector<Activation> fs(layers, o.hidden);
  fs.back() = o.output;
  return fs;
}

}  // namespace

std::string_view to_string(Activation f) {
  switch (f) {
    case Activation::identity:
      return "identity";
    case Activation::relu:
      return "relu";
    case Activation::tanh:
      return "tanh";
  }
  return "?";
}

Activation parse_activation(std::string_view name) {
  for (Activation f : {Activation::identity, Activation::relu, Activation::tanh}) {
    if (name == to_string(f)) return f;
  }
  throw InvalidOption(fmt::format("unknown activation '{}'; allowed: identity, relu, tanh", name));
}

Mlp::Mlp(std::vector<int> sizes, std::vector<Activation> activations)
    : sizes_(std::move(sizes)), activations_(std::move(activations)) {
  Eigen::Index n = 0;
  for (size_t l = 0; l + 1 < sizes_.size(); ++l) {
    offsets_.push_back(n);
    n += Eigen::Index{sizes_[l + 1]} * (sizes_[l] + 1);  // W_l (out×in) then b_l (out)
  }
  params_ = Eigen::VectorXd::Zero(n);
  grads_ = Eigen::VectorXd::Zero(n);
  a_.resize(sizes_.size());
  delta_.resize(activations_.size());
}

Mlp::Mlp(const MlpOptions& options, Rng& rng)
    : Mlp(options.layer_sizes, resolve_activations(options)) {
  for (int l = 0; l < num_layers(); ++l) {
    const double fan_in = sizes_[static_cast<size_t>(l)];
    const double fan_out = sizes_[static_cast<size_t>(l) + 1];
    // He: Var W = 2/fan_in; Glorot: Var W = 2/(fan_in + fan_out); U(±r) has variance r²/3.
    const double r = activations_[static_cast<size_t>(l)] == Activation::relu
                         ? std::sqrt(6.0 / fan_in)
                         : std::sqrt(6.0 / (fan_in + fan_out));
    auto w = weights(l);
    for (Eigen::Index j = 0; j < w.cols(); ++j) {
      for (Eigen::Index i = 0; i < w.rows(); ++i) w(i, j) = r * (2.0 * uniform01(rng) - 1.0);
    }
    biases(l).setZero();
  }
}

Eigen::Index Mlp::bias_offset(int layer) const {
  const auto l = static_cast<size_t>(layer);
  return offsets_[l] + Eigen::Index{sizes_[l + 1]} * sizes_[l];
}

Eigen::Map<Eigen::MatrixXd> Mlp::weights(int layer) {
  const auto l = static_cast<size_t>(layer);
  return {params_.data() + weight_offset(layer), sizes_[l + 1], sizes_[l]};
}
Eigen::Map<const Eigen::MatrixXd> Mlp::weights(int layer) const {
  const auto l = static_cast<size_t>(layer);
  return {params_.data() + weight_offset(layer), sizes_[l + 1], sizes_[l]};
}
Eigen::Map<Eigen::VectorXd> Mlp::biases(int layer) {
  return {params_.data() + bias_offset(layer), sizes_[static_cast<size_t>(layer) + 1]};
}
Eigen::Map<const Eigen::VectorXd> Mlp::biases(int layer) const {
  return {params_.data() + bias_offset(layer), sizes_[static_cast<size_t>(layer) + 1]};
}
Eigen::Map<Eigen::MatrixXd> Mlp::weight_gradients(int layer) {
  const auto l = static_cast<size_t>(layer);
  return {grads_.data() + weight_offset(layer), sizes_[l + 1], sizes_[l]};
}
Eigen::Map<const Eigen::MatrixXd> Mlp::weight_gradients(int layer) const {
  const auto l = static_cast<size_t>(layer);
  return {grads_.data() + weight_offset(layer), sizes_[l + 1], sizes_[l]};
}
Eigen::Map<Eigen::VectorXd> Mlp::bias_gradients(int layer) {
  return {grads_.data() + bias_offset(layer), sizes_[static_cast<size_t>(layer) + 1]};
}
Eigen::Map<const Eigen::VectorXd> Mlp::bias_gradients(int layer) const {
  return {grads_.data() + bias_offset(layer), sizes_[static_cast<size_t>(layer) + 1]};
}

void Mlp::resize_workspace(Eigen::Index batch) {
  for (size_t i = 0; i < sizes_.size(); ++i) a_[i].resize(sizes_[i], batch);
  for (size_t i = 0; i + 1 < sizes_.size(); ++i) delta_[i].resize(sizes_[i + 1], batch);
  input_grad_.resize(sizes_.front(), batch);
}

const Eigen::MatrixXd& Mlp::forward(const Eigen::Ref<const Eigen::MatrixXd>& input) {
  if (input.rows() != input_size() || input.cols() < 1) {
    throw InvalidOption(fmt::format("Mlp::forward: input is {}×{}; the network takes {}×B, B ≥ 1",
                                    input.rows(), input.cols(), input_size()));
  }
  if (input.cols() != a_.front().cols()) resize_workspace(input.cols());
  a_[0] = input;
  for (int l = 0; l < num_layers(); ++l) {
    const auto i = static_cast<size_t>(l);
    Eigen::MatrixXd& z = a_[i + 1];
    z.noalias() = weights(l) * a_[i];  // z = W a_prev + b
    z.colwise() += biases(l);
    apply_activation(activations_[i], z);  // a = f(z), in place
  }
  return a_.back();
}

void Mlp::backward(const Eigen::Ref<const Eigen::MatrixXd>& output_gradient) {
  if (output_gradient.rows() != output_size() || output_gradient.cols() != a_.back().cols()) {
    throw InvalidOption(fmt::format(
        "Mlp::backward: output gradient is {}×{}; the last forward() gave {}×{}",
        output_gradient.rows(), output_gradient.cols(), a_.back().rows(), a_.back().cols()));
  }
  // δ_l = dL/dz_l, from the last layer back to the first.
  const int last = num_layers() - 1;
  delta_.back() = output_gradient;
  multiply_by_derivative(activations_.back(), a_.back(), delta_.back());
  for (int l = last; l >= 0; --l) {
    const auto i = static_cast<size_t>(l);
    const Eigen::MatrixXd& x = a_[i];  // this layer's input
    const Eigen::MatrixXd& delta = delta_[i];
    weight_gradients(l).noalias() = delta * x.transpose();  // dW = δ xᵀ
    bias_gradients(l).noalias() = delta.rowwise().sum();    // db = Σ δ  (over the batch)
    if (l > 0) {
      delta_[i - 1].noalias() = weights(l).transpose() * delta;       // δ_prev = Wᵀ δ
      multiply_by_derivative(activations_[i - 1], x, delta_[i - 1]);  //        ⊙ f′(z_prev)
    } else {
      input_grad_.noalias() = weights(0).transpose() * delta;  // dL/dx = W₀ᵀ δ
    }
  }
}

const Eigen::VectorXd& Mlp::predict(const Eigen::Ref<const Eigen::VectorXd>& x,
                                    PredictBuffer& buffer) const {
  if (x.size() != input_size()) {
    throw InvalidOption(fmt::format("Mlp::predict: input has {} entries; the network takes {}",
                                    x.size(), input_size()));
  }
  buffer.layers.resize(sizes_.size());  // no-op after the first call
  buffer.layers[0] = x;
  for (int l = 0; l < num_layers(); ++l) {
    const auto i = static_cast<size_t>(l);
    Eigen::VectorXd& z = buffer.layers[i + 1];
    z.resize(sizes_[i + 1]);  // no-op after the first call
    z.noalias() = weights(l) * buffer.layers[i];
    z += biases(l);
    apply_activation(activations_[i], z);
  }
  return buffer.layers.back();
}

Eigen::VectorXd Mlp::predict(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  PredictBuffer buffer;
  return predict(x, buffer);
}

bool Mlp::same_architecture(const Mlp& other) const {
  return sizes_ == other.sizes_ && activations_ == other.activations_;
}

void Mlp::copy_from(const Mlp& other) {
  if (!same_architecture(other)) {
    throw InvalidOption(fmt::format("Mlp::copy_from: source is {}, this network is {}",
                                    shape(other.sizes_, other.activations_),
                                    shape(sizes_, activations_)));
  }
  params_ = other.params_;
}

void Mlp::soft_update(const Mlp& other, double tau) {
  if (!(tau >= 0.0 && tau <= 1.0)) {
    throw InvalidOption(fmt::format("Mlp::soft_update: tau = {}; allowed [0, 1]", tau));
  }
  if (!same_architecture(other)) {
    throw InvalidOption(fmt::format("Mlp::soft_update: source is {}, this network is {}",
                                    shape(other.sizes_, other.activations_),
                                    shape(sizes_, activations_)));
  }
  params_ = tau * other.params_ + (1.0 - tau) * params_;  // Polyak: θ ← τ θ′ + (1 − τ) θ
}

// ---- files ----

namespace {

constexpr std::string_view kMagic = "rl-mlp";
constexpr int kVersion = 1;
constexpr long long kMaxParameters = 100'000'000;  // 800 MB of doubles

// Reads the file line by line and reports problems as "path:line:column: ...".
class LineReader {
 public:
  LineReader(std::istream& in, std::string path) : in_(in), path_(std::move(path)) {}

  // The next line split into words; throws if the file ends first.
  const std::vector<std::string>& next(std::string_view expecting) {
    std::string line;
    if (!std::getline(in_, line)) {
      throw ParseError(path_, line_ + 1, 1,
                       fmt::format("file ends early (truncated?): expected {}", expecting));
    }
    ++line_;
    words_.clear();
    columns_.clear();
    size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
      const size_t start = i;
      while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
      if (i > start) {
        words_.push_back(line.substr(start, i - start));
        columns_.push_back(static_cast<int>(start) + 1);
      }
    }
    return words_;
  }
  [[noreturn]] void fail(size_t word, const std::string& what) const {
    const int column = word < columns_.size() ? columns_[word] : 1;
    throw ParseError(path_, line_, column, what);
  }
  // Line `keyword value...`: checks the keyword and that there are `count` values (−1: ≥ 1).
  const std::vector<std::string>& keyword_line(std::string_view keyword, int count) {
    const auto& w = next(fmt::format("'{} ...'", keyword));
    if (w.empty() || w[0] != keyword) {
      fail(0, fmt::format("expected '{}', found '{}'", keyword, w.empty() ? "" : w[0]));
    }
    const int values = static_cast<int>(w.size()) - 1;
    if ((count < 0 && values < 1) || (count >= 0 && values != count)) {
      fail(0, fmt::format("'{}' line has {} values; expected {}", keyword, values,
                          count < 0 ? std::string("at least 1") : std::to_string(count)));
    }
    return w;
  }
  long long integer(size_t word) const {
    long long v = 0;
    const std::string& s = words_[word];
    const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || p != s.data() + s.size())
      fail(word, fmt::format("'{}' is not an integer", s));
    return v;
  }
  double number(size_t word) const {
    double v = 0;
    const std::string& s = words_[word];
    const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || p != s.data() + s.size() || !std::isfinite(v)) {
      fail(word, fmt::format("'{}' is not a finite number", s));
    }
    return v;
  }

 private:
  std::istream& in_;
  std::string path_;
  int line_ = 0;
  std::vector<std::string> words_;
  std::vector<int> columns_;
};

std::ifstream open_for_reading(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("cannot open network file '{}' for reading", path));
  return in;
}

// Reads the header; returns the architecture, leaves the reader at the first parameter.
std::pair<std::vector<int>, std::vector<Activation>> read_header(LineReader& r) {
  const auto& m = r.next(fmt::format("the header '{} {}'", kMagic, kVersion));
  if (m.empty() || m[0] != kMagic) {
    r.fail(0, fmt::format("not an rl-mlp network file (expected the header '{} {}')", kMagic,
                          kVersion));
  }
  if (m.size() != 2 || r.integer(1) != kVersion) {
    r.fail(m.size() > 1 ? 1 : 0, fmt::format("unsupported rl-mlp version '{}'; this build reads {}",
                                             m.size() > 1 ? m[1] : "", kVersion));
  }
  const auto& lw = r.keyword_line("layers", -1);
  if (lw.size() < 3) r.fail(0, "'layers' needs at least 2 sizes (inputs and outputs)");
  std::vector<int> sizes;
  for (size_t i = 1; i < lw.size(); ++i) {
    const long long s = r.integer(i);
    if (s < 1 || s > 1'000'000) r.fail(i, fmt::format("layer size {} outside [1, 1000000]", s));
    sizes.push_back(static_cast<int>(s));
  }
  // A corrupted size must not make us allocate terabytes.
  long long count = 0;
  for (size_t l = 0; l + 1 < sizes.size(); ++l) count += (sizes[l] + 1LL) * sizes[l + 1];
  if (count > kMaxParameters) {
    r.fail(1, fmt::format("these layer sizes need {} parameters; at most {} are accepted", count,
                          kMaxParameters));
  }
  const auto& aw = r.keyword_line("activations", static_cast<int>(sizes.size()) - 1);
  std::vector<Activation> fs;
  for (size_t i = 1; i < aw.size(); ++i) {
    try {
      fs.push_back(parse_activation(aw[i]));
    } catch (const InvalidOption& e) {
      r.fail(i, e.what());
    }
  }
  return {sizes, fs};
}

void read_parameters(LineReader& r, Eigen::VectorXd& params) {
  r.keyword_line("parameters", 1);
  if (r.integer(1) != params.size()) {
    r.fail(1, fmt::format("{} parameters declared; the layer sizes need {}", r.integer(1),
                          params.size()));
  }
  for (Eigen::Index k = 0; k < params.size(); ++k) {
    const auto& w = r.next(fmt::format("parameter {} of {}", k + 1, params.size()));
    if (w.size() != 1) {
      r.fail(w.size() > 1 ? 1 : 0,
             fmt::format("expected one number (parameter {} of {})", k + 1, params.size()));
    }
    params[k] = r.number(0);
  }
  const auto& e = r.next("'end'");
  if (e.size() != 1 || e[0] != "end") r.fail(0, "expected 'end' after the parameters");
}

}  // namespace

void Mlp::save(const std::string& path) const {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(fmt::format("cannot open '{}' for writing", path));
  std::vector<std::string_view> names;
  for (Activation f : activations_) names.push_back(to_string(f));
  std::string text =
      fmt::format("{} {}\nlayers {}\nactivations {}\nparameters {}\n", kMagic, kVersion,
                  fmt::join(sizes_, " "), fmt::join(names, " "), params_.size());
  for (Eigen::Index k = 0; k < params_.size(); ++k) {
    text += fmt::format("{}\n", params_[k]);  // shortest decimal that reads back to the same bits
  }
  text += "end\n";
  out << text;
  out.flush();
  if (!out) throw std::runtime_error(fmt::format("error writing network file '{}'", path));
}

Mlp Mlp::load(const std::string& path) {
  std::ifstream in = open_for_reading(path);
  LineReader r(in, path);
  auto [sizes, fs] = read_header(r);
  Mlp net(std::move(sizes), std::move(fs));
  read_parameters(r, net.params_);
  return net;
}

void Mlp::load_parameters(const std::string& path) {
  std::ifstream in = open_for_reading(path);
  LineReader r(in, path);
  const auto [sizes, fs] = read_header(r);
  if (sizes != sizes_ || fs != activations_) {
    throw ParseError(path, 2, 1,
                     fmt::format("the file's network is {}; this network is {}", shape(sizes, fs),
                                 shape(sizes_, activations_)));
  }
  Eigen::VectorXd params(params_.size());
  read_parameters(r, params);  // into a copy: a bad file leaves this network unchanged
  params_ = params;
}

std::vector<int> mlp_layer_sizes(int inputs, const std::vector<int>& hidden, int outputs) {
  std::vector<int> sizes{inputs};
  sizes.insert(sizes.end(), hidden.begin(), hidden.end());
  sizes.push_back(outputs);
  return sizes;
}

}  // namespace rl::deep
