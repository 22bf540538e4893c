// lesson-geometric: the discounted return of a constant reward, G = Σ_k γ^k r = r / (1 − γ)
// (Sutton & Barto eq. 3.10), summed term by term until it settles, printed as a table.
#include <cmath>
#include <string>

#include <fmt/core.h>

#include "lessons/cli/lesson_app.hpp"
#include "lessons/cli/registry.hpp"
#include "lessons/text/table.hpp"

namespace {

struct Sums {
  double gamma = 0.0;
  int terms = 0;
  double sum = 0.0;
  double closed_form = 0.0;
};

Sums compute(double gamma, double reward) {
  Sums s{.gamma = gamma, .closed_form = reward / (1.0 - gamma)};
  for (double term = reward; std::abs(term) > 1e-9; term *= gamma, ++s.terms) s.sum += term;
  return s;
}

int run(int argc, char** argv) {
  rl::cli::LessonApp app("lesson-geometric", "The discounted return of a constant reward");
  double reward = 1.0;
  app.add_real("--reward", reward, "The reward of every step", -100.0, 100.0);
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;
  rl::cli::Output& out = app.out();
  out.heading("G = sum_k gamma^k r = r / (1 - gamma)", "Sutton & Barto, eq. 3.10");
  rl::text::Table table;
  table.title = fmt::format("r = {:g}", reward);
  table.columns = {"gamma", "terms", "sum", "r / (1 - gamma)"};
  table.precision = {2, 0, 6, 6};
  for (const double gamma : {0.5, 0.9, 0.99}) {
    const Sums s = compute(gamma, reward);
    table.add_row({s.gamma, static_cast<double>(s.terms), s.sum, s.closed_form});
  }
  out.table(table);
  return 0;
}

const rl::cli::Registrar registrar{{.name = "lesson-geometric",
                                    .summary = "The discounted return of a constant reward",
                                    .figure = "S&B eq. 3.10",
                                    .run = run}};

}  // namespace

int main(int argc, char** argv) {
  return rl::cli::run_lesson("lesson-geometric", argc, argv);
}
