// A multilayer perceptron: dense layers, each followed by ReLU, tanh or the identity, with the
// backward pass written out so a student can read backpropagation.
//
// Layout: COLUMN PER SAMPLE. A batch is an Eigen::MatrixXd with one column per sample, so a batch
// of B observations of size 4 is a 4×B matrix, and the output of a {4, 64, 64, 2} network is 2×B.
// Every function of rl::deep (losses, gradient check, the DQN) uses this layout.
//
// One dense layer, with input x (in×B, the previous layer's output or the network's input):
//   z = W x + b                 (W is out×in, b has out entries, added to every column)
//   a = f(z)                    (f is ReLU, tanh or the identity)
// Backward, given δ = dL/dz (out×B) for the batch:
//   dW = δ xᵀ                   (the product sums over the batch)
//   db = Σ_columns δ
//   dL/dx = Wᵀ δ, and the previous layer's δ_prev = (Wᵀ δ) ⊙ f′_prev(z_prev)
// (Goodfellow, Bengio & Courville, Deep Learning §6.5, Algorithm 6.4.)
//
// Parameters and their gradients live in two flat vectors of the same length, layer after layer
// (W_l column-major, then b_l), with Eigen::Map views per layer. Optimizers, gradient clipping,
// copying and Polyak averaging are then single vector operations over parameters()/gradients().
//
// Workspaces for the forward and backward passes are members, resized only when the batch size
// changes: at a fixed batch size, forward() and backward() allocate nothing.
// An Mlp is not safe to use from two threads at once (forward() writes its workspace); predict()
// with a caller-owned PredictBuffer is const and can be.
#pragma once

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

#include "core/types.hpp"

namespace rl::deep {

enum class Activation { identity, relu, tanh };

std::string_view to_string(Activation f);  // "identity", "relu", "tanh"
// The inverse of to_string; throws rl::InvalidOption for any other name.
Activation parse_activation(std::string_view name);

struct MlpOptions {
  std::vector<int> layer_sizes = {};     // {inputs, hidden..., outputs}: ≥ 2 entries, all ≥ 1
  Activation hidden = Activation::relu;  // activation of every hidden layer
  Activation output = Activation::identity;  // activation of the last layer
  // If non-empty: one activation per dense layer (layer_sizes.size() − 1 entries), overriding
  // hidden and output.
  std::vector<Activation> activations = {};
};

// {inputs, hidden..., outputs}: the layer_sizes of a network with these hidden layers.
std::vector<int> mlp_layer_sizes(int inputs, const std::vector<int>& hidden, int outputs);

// Scratch space for the allocation-free single-sample predict().
// Its contents are an implementation detail: each layer's output, sized on first use.
struct PredictBuffer {
  std::vector<Eigen::VectorXd> layers;
};

class Mlp {
 public:
  // Validates the options (rl::InvalidOption naming the option) and initialises the parameters
  // from rng: weights uniform, He et al. (2015) U(±√(6/fan_in)) for a layer followed by ReLU,
  // Glorot & Bengio (2010) U(±√(6/(fan_in+fan_out))) for tanh and identity; biases 0.
  // The draws are rl::uniform01, layer by layer, W column-major: identical on every platform.
  Mlp(const MlpOptions& options, Rng& rng);

  // ---- shape ----
  int num_layers() const { return static_cast<int>(activations_.size()); }  // dense layers
  int input_size() const { return sizes_.front(); }
  int output_size() const { return sizes_.back(); }
  const std::vector<int>& layer_sizes() const { return sizes_; }
  const std::vector<Activation>& activations() const { return activations_; }  // one per layer
  Eigen::Index num_parameters() const { return params_.size(); }

  // ---- parameters and gradients: flat vectors, and per-layer views into them ----
  Eigen::VectorXd& parameters() { return params_; }
  const Eigen::VectorXd& parameters() const { return params_; }
  Eigen::VectorXd& gradients() { return grads_; }  // written by backward()
  const Eigen::VectorXd& gradients() const { return grads_; }
  Eigen::Map<Eigen::MatrixXd> weights(int layer);  // out×in
  Eigen::Map<const Eigen::MatrixXd> weights(int layer) const;
  Eigen::Map<Eigen::VectorXd> biases(int layer);  // out
  Eigen::Map<const Eigen::VectorXd> biases(int layer) const;
  Eigen::Map<Eigen::MatrixXd> weight_gradients(int layer);
  Eigen::Map<const Eigen::MatrixXd> weight_gradients(int layer) const;
  Eigen::Map<Eigen::VectorXd> bias_gradients(int layer);
  Eigen::Map<const Eigen::VectorXd> bias_gradients(int layer) const;

  // ---- training passes ----
  // Forward pass of a batch (input_size()×B), caching each layer's output for backward().
  // Returns the output (output_size()×B), a reference into the workspace valid until the next
  // forward(). Throws rl::InvalidOption if the input has the wrong number of rows or no columns.
  const Eigen::MatrixXd& forward(const Eigen::Ref<const Eigen::MatrixXd>& input);
  // Backward pass for the batch of the last forward(): given dL/d(output) (output_size()×B),
  // OVERWRITES gradients() with dL/dθ (not accumulated) and input_gradient() with dL/d(input).
  // Throws rl::InvalidOption if the shape differs from the last forward()'s output.
  void backward(const Eigen::Ref<const Eigen::MatrixXd>& output_gradient);
  const Eigen::MatrixXd& output() const { return a_.back(); }  // of the last forward()
  // dL/d(input) of the last backward() (input_size()×B): for chaining networks (a shared trunk).
  const Eigen::MatrixXd& input_gradient() const { return input_grad_; }
  // The output of dense layer `layer` (after its activation) in the last forward().
  const Eigen::MatrixXd& layer_output(int layer) const {
    return a_[static_cast<size_t>(layer) + 1];
  }
  void zero_gradients() { grads_.setZero(); }

  // ---- acting ----
  // The output for one sample (input_size() entries). Touches no member workspace.
  Eigen::VectorXd predict(const Eigen::Ref<const Eigen::VectorXd>& x) const;
  // The same without allocating once `buffer` has grown to the widest layer; the result is a
  // reference into buffer.
  const Eigen::VectorXd& predict(const Eigen::Ref<const Eigen::VectorXd>& x,
                                 PredictBuffer& buffer) const;

  // ---- target networks ----
  // θ ← θ_other. Throws rl::InvalidOption if the architectures (sizes, activations) differ.
  void copy_from(const Mlp& other);
  // Polyak averaging θ ← τ θ_other + (1 − τ) θ; τ = 1 copies, τ = 0 leaves θ unchanged.
  // Throws rl::InvalidOption if τ is outside [0, 1] or the architectures differ.
  void soft_update(const Mlp& other, double tau);
  bool same_architecture(const Mlp& other) const;

  // ---- files ----
  // A small text file, exact for doubles (shortest round-trip decimal):
  //   rl-mlp 1
  //   layers 4 64 64 2
  //   activations relu relu identity
  //   parameters 4610
  //   <one number per line>
  //   end
  // save() throws std::runtime_error if the file cannot be written.
  void save(const std::string& path) const;
  // A new network from a file. Throws std::runtime_error if it cannot be opened, rl::ParseError
  // ("file:line:column: problem") for a wrong magic or version, bad sizes, an unknown
  // activation, a malformed or missing number, or a truncated file.
  static Mlp load(const std::string& path);
  // Load a file's parameters into this network; as load(), and also throws rl::ParseError if
  // the file's architecture differs from this network's.
  void load_parameters(const std::string& path);

 private:
  Mlp(std::vector<int> sizes, std::vector<Activation> activations);  // parameters zero
  Eigen::Index weight_offset(int layer) const { return offsets_[static_cast<size_t>(layer)]; }
  Eigen::Index bias_offset(int layer) const;
  void resize_workspace(Eigen::Index batch);

  std::vector<int> sizes_;
  std::vector<Activation> activations_;
  std::vector<Eigen::Index> offsets_;  // start of layer l's block (W_l then b_l) in params_
  Eigen::VectorXd params_;
  Eigen::VectorXd grads_;
  // Workspace, one matrix per layer so that no size ever changes at a fixed batch size:
  // a_[0] = input, a_[l+1] = output of layer l; delta_[l] = dL/dz_l.
  std::vector<Eigen::MatrixXd> a_;
  std::vector<Eigen::MatrixXd> delta_;
  Eigen::MatrixXd input_grad_;
};

}  // namespace rl::deep
