// harmonav::sim: the classical fixed-step fourth-order Runge-Kutta method.
#pragma once

#include <vector>

namespace harmonav::sim {

//! Scratch for rk4_step on states of size m.
struct Rk4Scratch {
  explicit Rk4Scratch(int m = 0) : k1(m), k2(m), k3(m), k4(m), y(m) {}
  //! Room for states of size m (no allocation when it had it before).
  void resize(int m) {
    for (auto* v : {&k1, &k2, &k3, &k4, &y}) v->resize(static_cast<std::size_t>(m));
  }
  std::vector<double> k1, k2, k3, k4, y;
};

//! One RK4 step of y' = deriv(t, y) over [t, t + h], in place; deriv(t, y, dy).
template <class Deriv>
void rk4_step(Deriv&& deriv, double t, double h, double* y, int m, Rk4Scratch& s) {
  double* k1 = s.k1.data();
  double* k2 = s.k2.data();
  double* k3 = s.k3.data();
  double* k4 = s.k4.data();
  double* yt = s.y.data();
  deriv(t, y, k1);
  for (int i = 0; i < m; ++i) yt[i] = y[i] + 0.5 * h * k1[i];
  deriv(t + 0.5 * h, yt, k2);
  for (int i = 0; i < m; ++i) yt[i] = y[i] + 0.5 * h * k2[i];
  deriv(t + 0.5 * h, yt, k3);
  for (int i = 0; i < m; ++i) yt[i] = y[i] + h * k3[i];
  deriv(t + h, yt, k4);
  for (int i = 0; i < m; ++i) y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
}

}  // namespace harmonav::sim
