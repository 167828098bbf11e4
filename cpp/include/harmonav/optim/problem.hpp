// harmonav::optim: a minimisation problem over a box (bounds + batch cost).
//
// optim is generic: it knows nothing of fuzzy systems or control. A problem
// is its bounds and the cost of a batch of candidates; harmonav::design adapts
// controller design to this interface.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>

namespace harmonav::optim {

//! The box lower <= x <= upper (eq. 11: z_i in Z_i).
struct Bounds {
  Eigen::VectorXd lower;
  Eigen::VectorXd upper;

  Bounds() = default;
  Bounds(Eigen::VectorXd lower_, Eigen::VectorXd upper_) : lower(std::move(lower_)), upper(std::move(upper_)) {}
  //! The same interval [lo, hi] for each of `dimension` variables.
  static Bounds uniform(int dimension, double lo, double hi);

  int dimension() const noexcept { return static_cast<int>(lower.size()); }
  //! upper - lower.
  Eigen::VectorXd range() const { return upper - lower; }
  //! Throws ConfigError: empty bounds, sizes that differ, non-finite values, lower above upper.
  void validate() const;
  //! Whether x lies in the box (and has the right size).
  bool contains(const Eigen::Ref<const Eigen::VectorXd>& x) const noexcept;
};

//! Minimise cost(x) subject to x in bounds().
//!
//! Candidates come in batches: the columns of X (dimension x m, column-major,
//! so each candidate is contiguous; from Python the same memory is an (m, d)
//! row-per-candidate array). cost() must be deterministic: the same x gives the
//! same cost. A problem that is thread_safe() may be asked to evaluate disjoint
//! batches from several threads at once.
class Problem {
 public:
  virtual ~Problem() = default;

  virtual Bounds bounds() const = 0;
  //! Writes the cost of each column of X into out (X.cols() values). A cost that
  //! cannot be computed (a diverged simulation) is +infinity; NaN is read as +infinity.
  virtual void cost(const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::Ref<Eigen::VectorXd> out) const = 0;
  //! What the optimisers call. The default is cost(X, out) and returns X.cols().
  //! A problem with a local search of its own (Lamarckian learning, repair) may
  //! overwrite a column of X with the candidate its cost belongs to (the optimiser
  //! then carries the rewritten candidate on), and returns the number of function
  //! evaluations spent, which may exceed X.cols() (so budgets count fairly).
  virtual long evaluate(Eigen::Ref<Eigen::MatrixXd> X, Eigen::Ref<Eigen::VectorXd> out) const {
    cost(X, out);
    return static_cast<long>(X.cols());
  }
  //! Whether evaluate() may run on several threads at once (on disjoint batches).
  virtual bool thread_safe() const { return true; }
  virtual std::string name() const { return "problem"; }
  //! Convenience: the cost of one candidate.
  double cost_of(const Eigen::Ref<const Eigen::VectorXd>& x) const;
};

//! A problem from a function of one candidate (or of a batch).
class FunctionProblem : public Problem {
 public:
  using Single = std::function<double(const Eigen::Ref<const Eigen::VectorXd>& x)>;
  using Batch = std::function<void(const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::Ref<Eigen::VectorXd> out)>;

  //! f(x) for one candidate; thread_safe tells whether f may be called from several threads at once.
  FunctionProblem(Bounds bounds, Single f, bool thread_safe = true, std::string name = "function");
  //! f(X, out) for a batch.
  static FunctionProblem batch(Bounds bounds, Batch f, bool thread_safe = true, std::string name = "function");

  Bounds bounds() const override { return bounds_; }
  void cost(const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::Ref<Eigen::VectorXd> out) const override;
  bool thread_safe() const override { return thread_safe_; }
  std::string name() const override { return name_; }

 private:
  FunctionProblem() = default;
  Bounds bounds_;
  Single single_;
  Batch batch_;
  bool thread_safe_{true};
  std::string name_;
};

}  // namespace harmonav::optim
