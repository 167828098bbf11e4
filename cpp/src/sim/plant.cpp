#include "harmonav/sim/plant.hpp"

#include <cmath>

#include "harmonav/error.hpp"

namespace harmonav::sim {

double Duffing::f(const double* q, double t) const noexcept {
  return -damping * q[1] - linear * q[0] - cubic * q[0] * q[0] * q[0] + amplitude * std::cos(omega * t);
}

double CartPole::f(const double* q, double) const noexcept {
  const double m = pole_mass, mt = cart_mass + pole_mass, l = half_length;
  const double c = std::cos(q[0]), s = std::sin(q[0]);
  const double den = l * (4.0 / 3.0 - m * c * c / mt);
  return (gravity * s - m * l * q[1] * q[1] * c * s / mt) / den;
}

double CartPole::b(const double* q, double) const noexcept {
  const double m = pole_mass, mt = cart_mass + pole_mass, l = half_length;
  const double c = std::cos(q[0]);
  const double den = l * (4.0 / 3.0 - m * c * c / mt);
  return (c / mt) / den;
}

Plant Plant::linear(Eigen::VectorXd a, double b) {
  require(a.size() >= 1, "a", "a linear plant needs at least one coefficient");
  for (Eigen::Index i = 0; i < a.size(); ++i) require_finite(a[i], indexed("a", i));
  require_finite(b, "b");
  require(b != 0.0, "b", "must be non-zero");
  return Plant(LinearPlant{std::move(a), b});
}

Plant Plant::duffing(Duffing p) {
  require_finite(p.damping, "damping");
  require_finite(p.linear, "linear");
  require_finite(p.cubic, "cubic");
  require_finite(p.amplitude, "amplitude");
  require_finite(p.omega, "omega");
  return Plant(p);
}

Plant Plant::cart_pole(CartPole p) {
  require_positive(p.gravity, "gravity");
  require_positive(p.cart_mass, "cart_mass");
  require_positive(p.pole_mass, "pole_mass");
  require_positive(p.half_length, "half_length");
  return Plant(p);
}

Plant Plant::custom(int order, std::function<double(const double*, double)> f,
                    std::function<double(const double*, double)> b, std::string label) {
  require(order >= 1 && order <= 64, "order", "must be in 1..64, got " + std::to_string(order));
  require(static_cast<bool>(f), "f", "must be callable");
  require(static_cast<bool>(b), "b", "must be callable");
  return Plant(CustomPlant{order, std::move(f), std::move(b), std::move(label)});
}

int Plant::order() const noexcept {
  return std::visit([](const auto& m) { return m.order(); }, model_);
}

std::string Plant::name() const {
  struct {
    std::string operator()(const Integrator&) const { return "integrator"; }
    std::string operator()(const DoubleIntegrator&) const { return "double_integrator"; }
    std::string operator()(const LinearPlant&) const { return "linear"; }
    std::string operator()(const Duffing&) const { return "duffing"; }
    std::string operator()(const CartPole&) const { return "cart_pole"; }
    std::string operator()(const CustomPlant& c) const { return c.label; }
  } namer;
  return std::visit(namer, model_);
}

double Plant::f(const double* q, double t) const {
  return std::visit([&](const auto& m) { return m.f(q, t); }, model_);
}

double Plant::b(const double* q, double t) const {
  return std::visit([&](const auto& m) { return m.b(q, t); }, model_);
}

void Plant::derivative(const double* q, double t, double u, double* dq) const {
  std::visit(
      [&](const auto& m) {
        const int n = m.order();
        for (int i = 0; i + 1 < n; ++i) dq[i] = q[i + 1];
        dq[n - 1] = m.f(q, t) + m.b(q, t) * u;
      },
      model_);
}

}  // namespace harmonav::sim
