#include "harmonav/optim/genetic.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <tuple>

#include "harmonav/error.hpp"
#include "harmonav/optim/operators.hpp"
#include "run.hpp"

namespace harmonav::optim {

void GAParams::validate() const {
  Termination::validate();
  require(population_size >= 2, "population_size", "must be >= 2, got " + std::to_string(population_size));
  require(tournament_size >= 1 && tournament_size <= population_size, "tournament_size",
          "must lie in [1, population_size], got " + std::to_string(tournament_size));
  require_in_range(crossover_rate, 0.0, 1.0, "crossover_rate");
  require_non_negative(crossover_eta, "crossover_eta");
  require(std::isfinite(mutation_rate) && mutation_rate <= 1.0, "mutation_rate",
          "must be <= 1 (< 0: 1 / dimension), got " + harmonav::detail::to_text(mutation_rate));
  require_non_negative(mutation_eta, "mutation_eta");
  require(elite_count >= 0 && elite_count < population_size, "elite_count",
          "must lie in [0, population_size), got " + std::to_string(elite_count));
}

GA::GA(GAParams params) : params_(params) { params_.validate(); }

Result GA::minimize(const Problem& problem, const RunOptions& options) const {
  detail::Run run("GA", problem, params_, options);
  const int d = run.dimension();
  const int N = params_.population_size;
  const double* lo = run.bounds().lower.data();
  const double* hi = run.bounds().upper.data();
  const double* range = run.range().data();
  const double pm = params_.mutation_rate < 0.0 ? 1.0 / d : params_.mutation_rate;
  const double nan = std::numeric_limits<double>::quiet_NaN();

  Eigen::MatrixXd P(d, N), C(d, N);
  Eigen::VectorXd cost(N), child_cost(N);
  for (int c = 0; c < N; ++c) {
    Rng rng = run.candidate_rng();
    for (int j = 0; j < d; ++j) P(j, c) = lo[j] + range[j] * rng.uniform();
  }
  run.evaluate(P, cost);
  auto best_index = [](const Eigen::VectorXd& v) {
    Eigen::Index b = 0;
    for (Eigen::Index i = 1; i < v.size(); ++i)
      if (v[i] < v[b]) b = i;
    return b;
  };
  bool stop = run.record(0, cost, cost[best_index(cost)], IterationRecord{0, 0, 0, 0, 0, 0, nan, nan, nan, nan});

  std::vector<int> order(static_cast<std::size_t>(N)), child_order(static_cast<std::size_t>(N));
  for (long g = 1; !stop; ++g) {
    for (int pair = 0; 2 * pair < N; ++pair) {
      Rng rng = run.candidate_rng();
      const int a = ops::tournament(cost, params_.tournament_size, rng);
      const int b = ops::tournament(cost, params_.tournament_size, rng);
      const int c1 = 2 * pair, c2 = std::min(2 * pair + 1, N - 1);
      const bool cross = rng.uniform() < params_.crossover_rate;
      for (int j = 0; j < d; ++j) {
        double x1 = P(j, a), x2 = P(j, b);
        if (cross && rng.uniform() < 0.5 && std::abs(x1 - x2) > 1e-14)
          std::tie(x1, x2) = ops::sbx(x1, x2, ops::sbx_beta(rng.uniform(), params_.crossover_eta), lo[j], hi[j]);
        for (double* x : {&x1, &x2})
          if (rng.uniform() < pm)
            *x = ops::polynomial_mutation(*x, rng.uniform(), params_.mutation_eta, range[j], lo[j], hi[j]);
        C(j, c1) = x1;
        if (c2 != c1) C(j, c2) = x2;
      }
    }
    run.evaluate(C, child_cost);
    // elitism: the best parents replace the worst children when they are better
    if (params_.elite_count > 0) {
      std::iota(order.begin(), order.end(), 0);
      std::stable_sort(order.begin(), order.end(), [&](int x, int y) { return cost[x] < cost[y]; });
      std::iota(child_order.begin(), child_order.end(), 0);
      std::stable_sort(child_order.begin(), child_order.end(),
                       [&](int x, int y) { return child_cost[x] > child_cost[y]; });
      for (int e = 0; e < params_.elite_count; ++e) {
        const int parent = order[static_cast<std::size_t>(e)];
        const int child = child_order[static_cast<std::size_t>(e)];
        if (cost[parent] < child_cost[child]) {
          C.col(child) = P.col(parent);
          child_cost[child] = cost[parent];
        }
      }
    }
    P.swap(C);
    cost.swap(child_cost);
    stop = run.record(g, cost, cost[best_index(cost)], IterationRecord{0, 0, 0, 0, 0, 0, nan, nan, nan, nan});
  }
  const Eigen::Index b = best_index(cost);
  return run.finish(P, cost, P.col(b), cost[b]);
}

}  // namespace harmonav::optim
