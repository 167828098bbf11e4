// harmonav::optim: particle swarm optimisation.
#pragma once

#include "harmonav/optim/optimizer.hpp"

namespace harmonav::optim {

//! Global-best PSO with an inertia weight falling linearly from inertia_max to
//! inertia_min (Shi and Eberhart):
//!   v <- w v + c1 r1 (pbest - x) + c2 r2 (gbest - x),  |v_j| <= velocity_clamp * range_j,
//!   x <- x + v, clipped to the bounds (the velocity component that hit a bound is zeroed).
struct PSOParams : Termination {
  int swarm_size{10};
  double inertia_max{0.9};
  double inertia_min{0.4};
  double cognitive{2.0};       //!< c1
  double social{2.0};          //!< c2
  double velocity_clamp{0.2};  //!< v_max as a fraction of each variable's range
  void validate() const;
};

class PSO : public Optimizer {
 public:
  explicit PSO(PSOParams params = {});
  const PSOParams& params() const noexcept { return params_; }
  std::string name() const override { return "PSO"; }
  Result minimize(const Problem& problem, const RunOptions& run = {}) const override;
  int batch_size() const override { return params_.swarm_size; }
  int initial_size() const override { return params_.swarm_size; }
  std::unique_ptr<Optimizer> clone() const override { return std::make_unique<PSO>(*this); }
  //! The inertia weight w(g) for g = 1..iterations.
  double inertia_at(long g) const noexcept;

 private:
  PSOParams params_;
};

}  // namespace harmonav::optim
