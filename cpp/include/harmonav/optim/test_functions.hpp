// harmonav::optim: standard test functions, at any dimension.
#pragma once

#include <string>

#include "harmonav/optim/problem.hpp"

namespace harmonav::optim {

//! Standard test functions; the global minimum is 0 for each.
enum class TestFunction {
  sphere,      //!< sum x_i^2, minimum at 0
  rosenbrock,  //!< sum 100 (x_{i+1} - x_i^2)^2 + (1 - x_i)^2, minimum at (1, ..., 1); dimension >= 2
  rastrigin,   //!< 10 d + sum x_i^2 - 10 cos(2 pi x_i), minimum at 0
  griewank,    //!< 1 + sum x_i^2 / 4000 - prod cos(x_i / sqrt(i)), minimum at 0
  ackley,      //!< -20 exp(-0.2 sqrt(mean x_i^2)) - exp(mean cos(2 pi x_i)) + 20 + e, minimum at 0
};
std::string to_string(TestFunction f);
TestFunction test_function_from_string(const std::string& name);  //!< throws ConfigError

//! The usual search box of each function: sphere [-5.12, 5.12], rosenbrock [-5, 10],
//! rastrigin [-5.12, 5.12], griewank [-600, 600], ackley [-32.768, 32.768] in every variable.
Bounds default_bounds(TestFunction f, int dimension);

//! f(x) for x of `dimension` values.
double evaluate_test_function(TestFunction f, const double* x, int dimension) noexcept;

//! A test function as a Problem.
class TestProblem : public Problem {
 public:
  //! Throws ConfigError for dimension < 1 (< 2 for Rosenbrock).
  explicit TestProblem(TestFunction function, int dimension, Bounds bounds = {});
  TestFunction function() const noexcept { return function_; }
  int dimension() const noexcept { return dimension_; }
  Bounds bounds() const override { return bounds_; }
  void cost(const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::Ref<Eigen::VectorXd> out) const override;
  std::string name() const override;

 private:
  TestFunction function_;
  int dimension_;
  Bounds bounds_;
};

}  // namespace harmonav::optim
