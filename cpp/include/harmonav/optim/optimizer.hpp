// harmonav::optim: what every optimiser shares: termination, run options,
// the per-iteration history and the result.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "harmonav/optim/problem.hpp"

namespace harmonav::optim {

//! When a run stops (sect. 3.1 step vii): whichever comes first.
struct Termination {
  long iterations{200};  //!< iter_max: number of iterations; also the horizon of every parameter schedule
  double target_cost{-std::numeric_limits<double>::infinity()};  //!< stop once the best cost is <= this
  double max_seconds{std::numeric_limits<double>::infinity()};   //!< wall-time budget [s]
  long max_evaluations{0};  //!< stop once this many evaluations are spent (0: no limit)
  void validate() const;
};

enum class StopReason { iterations, target_cost, time, evaluations, callback };
std::string to_string(StopReason r);

//! One iteration of a run (iteration 0: the initial memory or population).
struct IterationRecord {
  long iteration{0};
  long evaluations{0};  //!< evaluations spent so far (as counted by Problem::evaluate)
  double seconds{0.0};  //!< wall time since the start [s]
  double best{0.0};     //!< best cost in the memory / population (PSO: the global best)
  double mean{0.0};     //!< mean cost of the memory / population (inf if any candidate is inf)
  double worst{0.0};    //!< worst cost of the memory / population
  //! The parameters that vary, as used in this iteration; NaN where the optimiser has none.
  double hmcr{std::numeric_limits<double>::quiet_NaN()};
  double par{std::numeric_limits<double>::quiet_NaN()};
  double bandwidth{std::numeric_limits<double>::quiet_NaN()};  //!< relative to each variable's range
  double inertia{std::numeric_limits<double>::quiet_NaN()};    //!< PSO inertia weight
};

//! How a run is carried out (not what is optimised).
struct RunOptions {
  std::uint64_t seed{0};  //!< same seed, same result, whatever the thread count
  int threads{1};         //!< threads evaluating the candidates of one iteration (0: hardware concurrency)
  bool record_history{true};
  //! Called after every iteration (and after the initialisation); return false to stop.
  std::function<bool(const IterationRecord&)> callback;
  void validate() const;
};

struct Result {
  std::string optimizer;
  Eigen::VectorXd best_x;
  double best_cost{std::numeric_limits<double>::infinity()};
  long iterations{0};   //!< iterations completed (initialisation not counted)
  long evaluations{0};  //!< function evaluations (Problem::evaluate's count)
  long candidates{0};   //!< candidate vectors evaluated
  double seconds{0.0};  //!< wall time [s]
  StopReason stop_reason{StopReason::iterations};
  std::vector<IterationRecord> history;
  Eigen::MatrixXd population;  //!< final memory / population, one candidate per column, best first
  Eigen::VectorXd costs;       //!< their costs
};

//! A minimiser of a Problem.
class Optimizer {
 public:
  virtual ~Optimizer() = default;
  virtual std::string name() const = 0;
  //! Throws ConfigError for bad settings or bounds.
  virtual Result minimize(const Problem& problem, const RunOptions& run = {}) const = 0;
  //! Candidates evaluated per iteration (for budgets).
  virtual int batch_size() const = 0;
  //! Candidates evaluated to initialise.
  virtual int initial_size() const = 0;
  virtual std::unique_ptr<Optimizer> clone() const = 0;
};

}  // namespace harmonav::optim
