// Internal: the machinery every optimiser shares (batch evaluation on threads,
// stopping rules, history).
#pragma once

#include <chrono>
#include <memory>
#include <optional>

#include "harmonav/optim/operators.hpp"
#include "harmonav/optim/optimizer.hpp"
#include "harmonav/optim/thread_pool.hpp"
#include "harmonav/rng.hpp"

namespace harmonav::optim::detail {

class Run {
 public:
  Run(std::string optimizer, const Problem& problem, const Termination& termination, const RunOptions& options);

  const Bounds& bounds() const noexcept { return bounds_; }
  int dimension() const noexcept { return bounds_.dimension(); }
  const Eigen::VectorXd& range() const noexcept { return range_; }
  //! An independent generator for the k-th candidate drawn in this run.
  Rng candidate_rng() noexcept { return Rng::stream(options_.seed, next_stream_++); }

  //! Evaluates the columns of X (possibly rewriting them), costs into out (NaN -> inf).
  void evaluate(Eigen::Ref<Eigen::MatrixXd> X, Eigen::Ref<Eigen::VectorXd> out);

  //! Records iteration `g` (costs of the memory / population) and tells whether to stop.
  bool record(long g, const Eigen::Ref<const Eigen::VectorXd>& costs, double best, IterationRecord params);

  //! Fills the common fields of the result.
  Result finish(const Eigen::Ref<const Eigen::MatrixXd>& population, const Eigen::Ref<const Eigen::VectorXd>& costs,
                const Eigen::Ref<const Eigen::VectorXd>& best_x, double best_cost);

  long iterations() const noexcept { return termination_.iterations; }

 private:
  std::string optimizer_;
  const Problem& problem_;
  Termination termination_;
  RunOptions options_;
  Bounds bounds_;
  Eigen::VectorXd range_;
  std::unique_ptr<ThreadPool> pool_;
  bool parallel_{false};
  std::uint64_t next_stream_{0};
  long evaluations_{0};
  long candidates_{0};
  long completed_{0};
  StopReason reason_{StopReason::iterations};
  std::vector<IterationRecord> history_;
  std::chrono::steady_clock::time_point start_;
};

//! Clips x into [lo, hi].
using ops::clip;

//! Linear schedule from a to b at iteration g of iter_max (g = 1 .. iter_max): a + (b - a) g / iter_max.
inline double linear(double a, double b, long g, long iter_max) noexcept {
  return a + (b - a) / static_cast<double>(iter_max) * static_cast<double>(g);
}

}  // namespace harmonav::optim::detail
