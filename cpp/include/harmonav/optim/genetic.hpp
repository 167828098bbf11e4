// harmonav::optim: a real-coded genetic algorithm.
#pragma once

#include "harmonav/optim/optimizer.hpp"

namespace harmonav::optim {

//! Real-coded GA: tournament selection, simulated binary crossover (SBX, Deb and
//! Agrawal), polynomial mutation (Deb), elitism. Each generation makes
//! population_size children; the elite_count best parents then replace the worst
//! children when they are better.
struct GAParams : Termination {
  int population_size{10};
  int tournament_size{2};
  double crossover_rate{0.9};  //!< probability that a pair of parents is crossed
  double crossover_eta{15.0};  //!< SBX distribution index eta_c
  double mutation_rate{-1.0};  //!< per-variable mutation probability; < 0: 1 / dimension
  double mutation_eta{20.0};   //!< polynomial mutation distribution index eta_m
  int elite_count{1};
  void validate() const;
};

class GA : public Optimizer {
 public:
  explicit GA(GAParams params = {});
  const GAParams& params() const noexcept { return params_; }
  std::string name() const override { return "GA"; }
  Result minimize(const Problem& problem, const RunOptions& run = {}) const override;
  int batch_size() const override { return params_.population_size; }
  int initial_size() const override { return params_.population_size; }
  std::unique_ptr<Optimizer> clone() const override { return std::make_unique<GA>(*this); }

 private:
  GAParams params_;
};

}  // namespace harmonav::optim
