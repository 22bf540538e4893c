#include "pomdp/alpha_vectors.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <stdexcept>

#include "core/errors.hpp"
#include "pomdp/linear_program.hpp"

namespace rl::pomdp {

double ValueFunction::value(const Belief& b) const {
  return vectors[static_cast<std::size_t>(best(b))].alpha.dot(b);
}

int ValueFunction::best(const Belief& b) const {
  if (vectors.empty()) throw InvalidModel("an empty value function has no best vector");
  int best_index = 0;
  double best_value = vectors.front().alpha.dot(b);
  for (int i = 1; i < size(); ++i) {
    const double v = vectors[static_cast<std::size_t>(i)].alpha.dot(b);
    if (v > best_value) {
      best_value = v;
      best_index = i;
    }
  }
  return best_index;
}

Eigen::VectorXd back_project(const FinitePomdp& pomdp, const Eigen::VectorXd& alpha, Action a,
                             Observation o) {
  // g(s) = Σ_s′ T(s′|s,a) [Z(o|s′,a) α(s′)]
  return pomdp.transition(a) * pomdp.observation(a).col(o).cwiseProduct(alpha);
}

Witness find_witness(const Eigen::VectorXd& alpha, const std::vector<AlphaVector>& others) {
  const int n = static_cast<int>(alpha.size());
  Witness w;
  if (others.empty()) {
    Eigen::Index top = 0;
    alpha.maxCoeff(&top);
    w.delta = std::numeric_limits<double>::infinity();
    w.belief = Belief::Zero(n);
    w.belief(top) = 1.0;
    return w;
  }
  // Variables x = (b_0 … b_{n−2}, d) with b_{n−1} = 1 − Σ b_s and δ = d − L, so that x = 0 (the
  // vertex b = e_{n−1}, δ = −L) is feasible and the LP is in the form `maximize` solves:
  //   d − Σ_{s<n−1} (g_s − g_{n−1}) b_s ≤ L + g_{n−1}   for each β, g = α − β
  //   Σ_{s<n−1} b_s ≤ 1
  // L exceeds every |g|, so each right-hand side is positive and d ≥ 0 never binds.
  const int m = static_cast<int>(others.size());
  double big = 1.0;
  for (const AlphaVector& beta : others) {
    big = std::max(big, 1.0 + (alpha - beta.alpha).cwiseAbs().maxCoeff());
  }
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(m + 1, n);
  Eigen::VectorXd rhs(m + 1);
  for (int i = 0; i < m; ++i) {
    const Eigen::VectorXd g = alpha - others[static_cast<std::size_t>(i)].alpha;
    for (int s = 0; s + 1 < n; ++s) a(i, s) = -(g(s) - g(n - 1));
    a(i, n - 1) = 1.0;
    rhs(i) = big + g(n - 1);
  }
  for (int s = 0; s + 1 < n; ++s) a(m, s) = 1.0;
  rhs(m) = 1.0;
  Eigen::VectorXd c = Eigen::VectorXd::Zero(n);
  c(n - 1) = 1.0;
  const LpResult r = maximize(c, a, rhs);
  if (r.status != LpStatus::optimal) {
    // The program is bounded (b lies in the simplex, d below L + |g|), so this is rounding.
    throw std::runtime_error("the witness linear program failed numerically (reported unbounded)");
  }
  w.belief = Belief::Zero(n);
  double last = 1.0;
  for (int s = 0; s + 1 < n; ++s) {
    w.belief(s) = std::max(0.0, r.x(s));
    last -= w.belief(s);
  }
  w.belief(n - 1) = std::max(0.0, last);
  w.belief /= w.belief.sum();
  // δ recomputed from the witness itself, free of the tableau's rounding.
  double delta = std::numeric_limits<double>::infinity();
  for (const AlphaVector& beta : others)
    delta = std::min(delta, (alpha - beta.alpha).dot(w.belief));
  w.delta = delta;
  return w;
}

std::vector<AlphaVector> prune_dominated(std::vector<AlphaVector> vectors, PruneStats* stats) {
  std::vector<AlphaVector> kept;
  kept.reserve(vectors.size());
  for (AlphaVector& v : vectors) {
    bool dominated = false;
    for (const AlphaVector& k : kept) {
      if ((k.alpha.array() >= v.alpha.array()).all()) {
        dominated = true;
        break;
      }
    }
    if (dominated) continue;
    // v may dominate vectors kept before it.
    std::erase_if(kept,
                  [&](const AlphaVector& k) { return (v.alpha.array() >= k.alpha.array()).all(); });
    kept.push_back(std::move(v));
  }
  if (stats != nullptr) {
    stats->candidates += static_cast<int>(vectors.size());
    stats->dominated += static_cast<int>(vectors.size() - kept.size());
  }
  return kept;
}

std::vector<AlphaVector> prune(std::vector<AlphaVector> vectors, double tolerance,
                               PruneStats* stats) {
  const std::size_t given = vectors.size();
  std::vector<AlphaVector> frontier = prune_dominated(std::move(vectors), stats);
  if (stats != nullptr) stats->candidates -= static_cast<int>(given);  // counted once, below
  std::vector<AlphaVector> kept;
  const int after_dominance = static_cast<int>(frontier.size());
  // Lark's filter: take a vector of the frontier; if some belief prefers it to everything kept,
  // keep the frontier's best vector at that belief (which may be another one), else drop it.
  while (!frontier.empty()) {
    const Witness w = find_witness(frontier.front().alpha, kept);
    if (stats != nullptr) stats->lps += kept.empty() ? 0 : 1;
    if (!(w.delta > tolerance)) {
      frontier.erase(frontier.begin());
      continue;
    }
    // The best at the witness; ties go to the lexicographically largest vector, so that exactly
    // one of several vectors equal at b is chosen whatever their order.
    std::size_t best = 0;
    double best_value = frontier[0].alpha.dot(w.belief);
    for (std::size_t i = 1; i < frontier.size(); ++i) {
      const double v = frontier[i].alpha.dot(w.belief);
      const bool tie = std::abs(v - best_value) <= 1e-12 * (1.0 + std::abs(best_value));
      if ((!tie && v > best_value) ||
          (tie && std::lexicographical_compare(
                      frontier[best].alpha.data(), frontier[best].alpha.data() + w.belief.size(),
                      frontier[i].alpha.data(), frontier[i].alpha.data() + w.belief.size()))) {
        best = i;
        best_value = v;
      }
    }
    kept.push_back(std::move(frontier[best]));
    frontier.erase(frontier.begin() + static_cast<std::ptrdiff_t>(best));
  }
  if (stats != nullptr) {
    stats->candidates += static_cast<int>(given);
    stats->filtered += after_dominance - static_cast<int>(kept.size());
  }
  return kept;
}

double max_difference(const ValueFunction& v, const ValueFunction& w) {
  double worst = 0.0;
  for (const AlphaVector& a : v.vectors)
    worst = std::max(worst, find_witness(a.alpha, w.vectors).delta);
  for (const AlphaVector& b : w.vectors)
    worst = std::max(worst, find_witness(b.alpha, v.vectors).delta);
  return worst;
}

std::vector<EnvelopePiece> envelope_on_segment(const ValueFunction& v, const Belief& from,
                                               const Belief& to) {
  // Along the segment each vector is the line α·from + t·α·(to − from).
  std::vector<double> c0(static_cast<std::size_t>(v.size()));
  std::vector<double> c1(static_cast<std::size_t>(v.size()));
  for (int i = 0; i < v.size(); ++i) {
    c0[static_cast<std::size_t>(i)] = v.vectors[static_cast<std::size_t>(i)].alpha.dot(from);
    c1[static_cast<std::size_t>(i)] = v.vectors[static_cast<std::size_t>(i)].alpha.dot(to - from);
  }
  const auto at = [&](int i, double t) {
    return c0[static_cast<std::size_t>(i)] + t * c1[static_cast<std::size_t>(i)];
  };
  // The best line at t; among equals the one that rises fastest (it stays best just after t).
  const auto best_at = [&](double t) {
    int best = 0;
    for (int i = 1; i < v.size(); ++i) {
      const double d = at(i, t) - at(best, t);
      if (d > 1e-12 ||
          (d >= -1e-12 && c1[static_cast<std::size_t>(i)] > c1[static_cast<std::size_t>(best)])) {
        best = i;
      }
    }
    return best;
  };
  std::vector<EnvelopePiece> pieces;
  double t = 0.0;
  int current = best_at(0.0);
  while (t < 1.0) {
    // The first line that overtakes `current` after t.
    double next_t = 1.0;
    int next = -1;
    for (int i = 0; i < v.size(); ++i) {
      const double rise = c1[static_cast<std::size_t>(i)] - c1[static_cast<std::size_t>(current)];
      if (rise <= 1e-15) continue;
      const double cross =
          (c0[static_cast<std::size_t>(current)] - c0[static_cast<std::size_t>(i)]) / rise;
      if (cross > t + 1e-12 && cross < next_t) {
        next_t = cross;
        next = i;
      }
    }
    const Action action = v.vectors[static_cast<std::size_t>(current)].action;
    if (!pieces.empty() && pieces.back().action == action) {
      pieces.back().end = next_t;  // a new vector with the same action: the same region
    } else {
      pieces.push_back({t, next_t, current, action});
    }
    if (next < 0) break;
    t = next_t;
    current = best_at(t);
  }
  return pieces;
}

}  // namespace rl::pomdp
