// harmonav::optim: the variation operators of the GA and PSO, one function each, so that
// each can be checked on its own (tests/cpp/test_optim.cpp, Operators). Random numbers are
// drawn by the caller, in the order the optimisers use them, or passed in (u).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include "harmonav/rng.hpp"

namespace harmonav::optim::ops {

//! x clipped into [lo, hi].
inline double clip(double x, double lo, double hi) noexcept { return x < lo ? lo : (x > hi ? hi : x); }

//! Tournament selection: the best of `size` members drawn uniformly with replacement
//! (the first draw wins ties).
inline int tournament(const Eigen::VectorXd& cost, int size, Rng& rng) {
  const auto n = static_cast<std::uint64_t>(cost.size());
  int best = static_cast<int>(rng.below(n));
  for (int k = 1; k < size; ++k) {
    const int other = static_cast<int>(rng.below(n));
    if (cost[other] < cost[best]) best = other;
  }
  return best;
}

//! The spread factor beta of simulated binary crossover (Deb and Agrawal 1995) for a uniform
//! u in [0, 1) and distribution index eta_c: (2u)^(1/(eta_c+1)) for u <= 0.5, else
//! (1 / (2 (1 - u)))^(1/(eta_c+1)). The children's mean is the parents' mean; their distance is
//! beta times the parents'.
inline double sbx_beta(double u, double eta_c) noexcept {
  const double e = 1.0 / (eta_c + 1.0);
  return u <= 0.5 ? std::pow(2.0 * u, e) : std::pow(1.0 / (2.0 * (1.0 - u)), e);
}

//! Two children of x1 and x2 by SBX with spread factor beta, each clipped into [lo, hi].
inline std::pair<double, double> sbx(double x1, double x2, double beta, double lo, double hi) noexcept {
  const double y1 = 0.5 * ((1.0 + beta) * x1 + (1.0 - beta) * x2);
  const double y2 = 0.5 * ((1.0 - beta) * x1 + (1.0 + beta) * x2);
  return {clip(y1, lo, hi), clip(y2, lo, hi)};
}

//! Polynomial mutation (Deb and Goyal 1996) of x for a uniform u in [0, 1) and distribution
//! index eta_m: delta = (2u)^(1/(eta_m+1)) - 1 for u < 0.5, else 1 - (2 (1 - u))^(1/(eta_m+1)),
//! so delta lies in (-1, 1); x + delta * range clipped into [lo, hi].
inline double polynomial_mutation(double x, double u, double eta_m, double range, double lo, double hi) noexcept {
  const double e = 1.0 / (eta_m + 1.0);
  const double delta = u < 0.5 ? std::pow(2.0 * u, e) - 1.0 : 1.0 - std::pow(2.0 * (1.0 - u), e);
  return clip(x + delta * range, lo, hi);
}

//! One particle coordinate's move: v' = w v + c1 r1 (p - x) + c2 r2 (g - x) clamped to
//! [-vmax, vmax], x' = x + v'; a move leaving [lo, hi] stops on the bound with v' = 0.
struct ParticleMove {
  double x, v;
};
inline ParticleMove pso_move(double x, double v, double pbest, double gbest, double w, double c1, double r1, double c2,
                             double r2, double vmax, double lo, double hi) noexcept {
  double nv = clip(w * v + c1 * r1 * (pbest - x) + c2 * r2 * (gbest - x), -vmax, vmax);
  double nx = x + nv;
  if (nx < lo) {
    nx = lo;
    nv = 0.0;
  } else if (nx > hi) {
    nx = hi;
    nv = 0.0;
  }
  return {nx, nv};
}

}  // namespace harmonav::optim::ops
