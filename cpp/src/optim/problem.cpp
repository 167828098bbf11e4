#include "harmonav/optim/problem.hpp"

#include <cmath>

#include "harmonav/error.hpp"

namespace harmonav::optim {

Bounds Bounds::uniform(int dimension, double lo, double hi) {
  require(dimension >= 1, "dimension", "must be >= 1, got " + std::to_string(dimension));
  return Bounds(Eigen::VectorXd::Constant(dimension, lo), Eigen::VectorXd::Constant(dimension, hi));
}

void Bounds::validate() const {
  require(lower.size() > 0, "bounds", "are empty: the problem needs at least one variable");
  require(lower.size() == upper.size(), "bounds",
          "lower has " + std::to_string(lower.size()) + " values but upper has " + std::to_string(upper.size()));
  for (Eigen::Index i = 0; i < lower.size(); ++i) {
    require_finite(lower[i], indexed("bounds.lower", i));
    require_finite(upper[i], indexed("bounds.upper", i));
    require(lower[i] <= upper[i], indexed("bounds", i),
            "lower " + detail::to_text(lower[i]) + " is above upper " + detail::to_text(upper[i]));
  }
}

bool Bounds::contains(const Eigen::Ref<const Eigen::VectorXd>& x) const noexcept {
  if (x.size() != lower.size()) return false;
  for (Eigen::Index i = 0; i < x.size(); ++i)
    if (!(x[i] >= lower[i] && x[i] <= upper[i])) return false;
  return true;
}

double Problem::cost_of(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  Eigen::MatrixXd X = x;
  Eigen::VectorXd out(1);
  cost(X, out);
  return out[0];
}

FunctionProblem::FunctionProblem(Bounds bounds, Single f, bool thread_safe, std::string name)
    : bounds_(std::move(bounds)), single_(std::move(f)), thread_safe_(thread_safe), name_(std::move(name)) {
  bounds_.validate();
  require(static_cast<bool>(single_), "function", "is empty");
}

FunctionProblem FunctionProblem::batch(Bounds bounds, Batch f, bool thread_safe, std::string name) {
  bounds.validate();
  require(static_cast<bool>(f), "function", "is empty");
  FunctionProblem p;
  p.bounds_ = std::move(bounds);
  p.batch_ = std::move(f);
  p.thread_safe_ = thread_safe;
  p.name_ = std::move(name);
  return p;
}

void FunctionProblem::cost(const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::Ref<Eigen::VectorXd> out) const {
  if (batch_) {
    batch_(X, out);
    return;
  }
  for (Eigen::Index c = 0; c < X.cols(); ++c) out[c] = single_(X.col(c));
}

}  // namespace harmonav::optim
