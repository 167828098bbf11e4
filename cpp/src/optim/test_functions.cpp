#include "harmonav/optim/test_functions.hpp"

#include <cmath>

#include "harmonav/error.hpp"
#include "harmonav/names.hpp"

namespace harmonav::optim {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

namespace {
constexpr NameTable<TestFunction, 5> test_function_names{{{{TestFunction::sphere, "sphere"},
                                                           {TestFunction::rosenbrock, "rosenbrock"},
                                                           {TestFunction::rastrigin, "rastrigin"},
                                                           {TestFunction::griewank, "griewank"},
                                                           {TestFunction::ackley, "ackley"}}}};
}  // namespace

std::string to_string(TestFunction v) { return test_function_names.name(v); }

TestFunction test_function_from_string(const std::string& name) {
  return test_function_names.parse(name, "function", "test function");
}

Bounds default_bounds(TestFunction f, int dimension) {
  switch (f) {
    case TestFunction::sphere:
    case TestFunction::rastrigin:
      return Bounds::uniform(dimension, -5.12, 5.12);
    case TestFunction::rosenbrock:
      return Bounds::uniform(dimension, -5.0, 10.0);
    case TestFunction::griewank:
      return Bounds::uniform(dimension, -600.0, 600.0);
    case TestFunction::ackley:
      return Bounds::uniform(dimension, -32.768, 32.768);
  }
  return Bounds::uniform(dimension, -1.0, 1.0);
}

double evaluate_test_function(TestFunction f, const double* x, int d) noexcept {
  double s = 0.0;
  switch (f) {
    case TestFunction::sphere:
      for (int i = 0; i < d; ++i) s += x[i] * x[i];
      return s;
    case TestFunction::rosenbrock:
      for (int i = 0; i + 1 < d; ++i) {
        const double a = x[i + 1] - x[i] * x[i], b = 1.0 - x[i];
        s += 100.0 * a * a + b * b;
      }
      return s;
    case TestFunction::rastrigin:
      for (int i = 0; i < d; ++i) s += x[i] * x[i] - 10.0 * std::cos(2.0 * kPi * x[i]);
      return 10.0 * d + s;
    case TestFunction::griewank: {
      double p = 1.0;
      for (int i = 0; i < d; ++i) {
        s += x[i] * x[i];
        p *= std::cos(x[i] / std::sqrt(static_cast<double>(i + 1)));
      }
      return 1.0 + s / 4000.0 - p;
    }
    case TestFunction::ackley: {
      double c = 0.0;
      for (int i = 0; i < d; ++i) {
        s += x[i] * x[i];
        c += std::cos(2.0 * kPi * x[i]);
      }
      const double v = -20.0 * std::exp(-0.2 * std::sqrt(s / d)) - std::exp(c / d) + 20.0 + std::exp(1.0);
      return v < 0.0 ? 0.0 : v;  // rounding can give -4e-16 at the optimum
    }
  }
  return 0.0;
}

TestProblem::TestProblem(TestFunction function, int dimension, Bounds bounds)
    : function_(function), dimension_(dimension), bounds_(std::move(bounds)) {
  require(dimension >= 1, "dimension", "must be >= 1, got " + std::to_string(dimension));
  require(function != TestFunction::rosenbrock || dimension >= 2, "dimension",
          "Rosenbrock needs at least 2 variables, got " + std::to_string(dimension));
  if (bounds_.lower.size() == 0 && bounds_.upper.size() == 0) bounds_ = default_bounds(function, dimension);
  bounds_.validate();
  require(bounds_.dimension() == dimension, "bounds",
          "have " + std::to_string(bounds_.dimension()) + " variables, the function " + std::to_string(dimension));
}

void TestProblem::cost(const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::Ref<Eigen::VectorXd> out) const {
  require(X.rows() == dimension_, "X", "needs " + std::to_string(dimension_) + " rows");
  for (Eigen::Index c = 0; c < X.cols(); ++c) {
    if (X.innerStride() == 1) {
      out[c] = evaluate_test_function(function_, X.col(c).data(), dimension_);
    } else {
      const Eigen::VectorXd x = X.col(c);
      out[c] = evaluate_test_function(function_, x.data(), dimension_);
    }
  }
}

std::string TestProblem::name() const { return to_string(function_) + "-" + std::to_string(dimension_); }

}  // namespace harmonav::optim
