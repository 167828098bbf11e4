// harmonav::sim: plants q^(n) = f(q, t) + b(q, t) u (eq. 4).
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>
#include <variant>

namespace harmonav::sim {

//! q' = u: one axis of the robot (eq. 23: f = 0, b = 1).
struct Integrator {
  int order() const noexcept { return 1; }
  double f(const double*, double) const noexcept { return 0.0; }
  double b(const double*, double) const noexcept { return 1.0; }
};

//! q'' = u.
struct DoubleIntegrator {
  int order() const noexcept { return 2; }
  double f(const double*, double) const noexcept { return 0.0; }
  double b(const double*, double) const noexcept { return 1.0; }
};

//! q^(n) = a^T q + b u with constant coefficients.
struct LinearPlant {
  Eigen::VectorXd a;
  double gain{1.0};
  int order() const noexcept { return static_cast<int>(a.size()); }
  double f(const double* q, double) const noexcept {
    double s = 0.0;
    for (Eigen::Index i = 0; i < a.size(); ++i) s += a[i] * q[i];
    return s;
  }
  double b(const double*, double) const noexcept { return gain; }
};

//! Forced Duffing oscillator (Wang's example):
//! q'' = -damping q' - linear q - cubic q^3 + amplitude cos(omega t) + u.
struct Duffing {
  double damping{0.1};
  double linear{0.0};
  double cubic{1.0};
  double amplitude{12.0};
  double omega{1.0};  //!< [rad/s]
  int order() const noexcept { return 2; }
  double f(const double* q, double t) const noexcept;
  double b(const double*, double) const noexcept { return 1.0; }
};

//! Inverted pendulum on a cart (Wang's textbook example), q = (angle [rad], angular rate [rad/s]):
//! f = (g sin q1 - m l q2^2 cos q1 sin q1 / (m_c + m)) / (l (4/3 - m cos^2 q1 / (m_c + m))),
//! b = (cos q1 / (m_c + m)) / (l (4/3 - m cos^2 q1 / (m_c + m))); u is the force on the cart [N].
struct CartPole {
  double gravity{9.8};      //!< [m/s^2]
  double cart_mass{1.0};    //!< [kg]
  double pole_mass{0.1};    //!< [kg]
  double half_length{0.5};  //!< [m]
  int order() const noexcept { return 2; }
  double f(const double* q, double t) const noexcept;
  double b(const double* q, double t) const noexcept;
};

//! f and b given as functions (from C++ or Python).
struct CustomPlant {
  int n{1};
  std::function<double(const double* q, double t)> f_fn;
  std::function<double(const double* q, double t)> b_fn;
  std::string label{"custom"};
  int order() const noexcept { return n; }
  double f(const double* q, double t) const { return f_fn(q, t); }
  double b(const double* q, double t) const { return b_fn(q, t); }
};

//! Any of the plants above.
class Plant {
 public:
  using Model = std::variant<Integrator, DoubleIntegrator, LinearPlant, Duffing, CartPole, CustomPlant>;

  static Plant integrator() { return Plant(Integrator{}); }
  static Plant double_integrator() { return Plant(DoubleIntegrator{}); }
  //! q^(n) = a^T q + b u; n = a.size() >= 1.
  static Plant linear(Eigen::VectorXd a, double b = 1.0);
  static Plant duffing(Duffing params = {});
  static Plant cart_pole(CartPole params = {});
  static Plant custom(int order, std::function<double(const double*, double)> f,
                      std::function<double(const double*, double)> b, std::string label = "custom");

  int order() const noexcept;
  std::string name() const;
  double f(const double* q, double t) const;
  double b(const double* q, double t) const;
  //! dq = (q_2, ..., q_n, f + b u)
  void derivative(const double* q, double t, double u, double* dq) const;
  const Model& model() const noexcept { return model_; }

 private:
  explicit Plant(Model m) : model_(std::move(m)) {}
  Model model_;
};

}  // namespace harmonav::sim
