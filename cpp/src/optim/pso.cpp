#include "harmonav/optim/pso.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "harmonav/error.hpp"
#include "harmonav/optim/operators.hpp"
#include "run.hpp"

namespace harmonav::optim {

void PSOParams::validate() const {
  Termination::validate();
  require(swarm_size >= 1, "swarm_size", "must be >= 1, got " + std::to_string(swarm_size));
  require_finite(inertia_max, "inertia_max");
  require_finite(inertia_min, "inertia_min");
  require(inertia_min <= inertia_max, "inertia_min",
          "is " + harmonav::detail::to_text(inertia_min) +
              ", above inertia_max = " + harmonav::detail::to_text(inertia_max));
  require_non_negative(cognitive, "cognitive");
  require_non_negative(social, "social");
  require_positive(velocity_clamp, "velocity_clamp");
}

PSO::PSO(PSOParams params) : params_(params) { params_.validate(); }

double PSO::inertia_at(long g) const noexcept {
  return detail::linear(params_.inertia_max, params_.inertia_min, g, params_.iterations);
}

Result PSO::minimize(const Problem& problem, const RunOptions& options) const {
  detail::Run run("PSO", problem, params_, options);
  const int d = run.dimension();
  const int N = params_.swarm_size;
  const double* lo = run.bounds().lower.data();
  const double* hi = run.bounds().upper.data();
  const double* range = run.range().data();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Eigen::VectorXd vmax = params_.velocity_clamp * run.range();

  Eigen::MatrixXd X(d, N), V(d, N);
  Eigen::VectorXd cost(N);
  for (int c = 0; c < N; ++c) {
    Rng rng = run.candidate_rng();
    for (int j = 0; j < d; ++j) {
      X(j, c) = lo[j] + range[j] * rng.uniform();
      V(j, c) = vmax[j] * (2.0 * rng.uniform() - 1.0);
    }
  }
  run.evaluate(X, cost);
  Eigen::MatrixXd pbest = X;
  Eigen::VectorXd pcost = cost;
  Eigen::Index gbest = 0;
  for (Eigen::Index i = 1; i < N; ++i)
    if (pcost[i] < pcost[gbest]) gbest = i;
  bool stop = run.record(0, cost, pcost[gbest], IterationRecord{0, 0, 0, 0, 0, 0, nan, nan, nan, nan});

  Eigen::VectorXd g_x = pbest.col(gbest);
  for (long g = 1; !stop; ++g) {
    const double w = inertia_at(g);
    for (int c = 0; c < N; ++c) {
      Rng rng = run.candidate_rng();
      for (int j = 0; j < d; ++j) {
        const double r1 = rng.uniform(), r2 = rng.uniform();
        const ops::ParticleMove m = ops::pso_move(X(j, c), V(j, c), pbest(j, c), g_x[j], w, params_.cognitive, r1,
                                                  params_.social, r2, vmax[j], lo[j], hi[j]);
        X(j, c) = m.x;
        V(j, c) = m.v;
      }
    }
    run.evaluate(X, cost);
    for (int c = 0; c < N; ++c)
      if (cost[c] < pcost[c]) {
        pcost[c] = cost[c];
        pbest.col(c) = X.col(c);
      }
    for (Eigen::Index i = 0; i < N; ++i)
      if (pcost[i] < pcost[gbest]) gbest = i;
    g_x = pbest.col(gbest);
    stop = run.record(g, cost, pcost[gbest], IterationRecord{0, 0, 0, 0, 0, 0, nan, nan, nan, w});
  }
  return run.finish(pbest, pcost, pbest.col(gbest), pcost[gbest]);
}

}  // namespace harmonav::optim
