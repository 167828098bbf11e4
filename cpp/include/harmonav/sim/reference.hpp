// harmonav::sim: reference signals r_m(t) with their derivatives.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace harmonav::sim {

enum class Interpolation { linear, cubic };

//! A reference r_m(t) and its derivatives r_m', r_m'', ...
//! Sampled references hold their last value (derivatives 0) after the last
//! sample and their first value before the first.
class Reference {
 public:
  //! fn(t, max_derivative, out) writes r_m^(0..max_derivative)(t) into out.
  using Function = std::function<void(double t, int max_derivative, double* out)>;

  static Reference constant(double value);
  //! offset + amplitude sin(omega t + phase); omega [rad/s].
  static Reference sine(double amplitude, double omega, double phase = 0.0, double offset = 0.0);
  //! offset + sum_i amplitudes[i] sin(omegas[i] t + phases[i]).
  static Reference multisine(std::vector<double> amplitudes, std::vector<double> omegas,
                             std::vector<double> phases = {}, double offset = 0.0);
  //! c_0 + c_1 t + c_2 t^2 + ...
  static Reference polynomial(std::vector<double> coefficients);
  //! Samples (t strictly increasing, at least 2): linear (r' piecewise constant) or
  //! natural cubic spline (r, r', r'' continuous, r''' piecewise constant).
  static Reference samples(Eigen::VectorXd t, Eigen::VectorXd values,
                           Interpolation interpolation = Interpolation::cubic);
  //! Samples of r and its derivatives (columns r, r', r'', ...), each interpolated linearly.
  static Reference samples_with_derivatives(Eigen::VectorXd t, Eigen::MatrixXd values);
  static Reference function(Function fn, std::string label = "function");

  //! Writes r_m^(0..max_derivative)(t) into out.
  void evaluate(double t, int max_derivative, double* out) const;
  //! Convenience: the values as a vector.
  Eigen::VectorXd evaluate(double t, int max_derivative) const;
  std::string describe() const;

  struct Impl;
  //! The kind of reference and its data (for the simulation loop).
  const Impl& impl() const noexcept { return *impl_; }

 private:
  explicit Reference(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}
  std::shared_ptr<const Impl> impl_;
};

//! The most memory one reference table may take, checked before it is allocated.
constexpr double kMaxReferenceTableBytes = 1024.0 * 1024.0 * 1024.0;  //!< [bytes]
//! The bytes of a table of `steps` sampling steps for a plant of order `order`.
inline double reference_table_bytes(int order, long steps, int points_per_step) {
  return (static_cast<double>(steps) * points_per_step + 1.0) * (order + 1.0) * static_cast<double>(sizeof(double));
}

//! A reference evaluated once on a simulation's time grid: row i holds
//! r_m^(0..order)(i * dt / points_per_step), for i = 0 .. steps * points_per_step.
//! Build one per reference and reuse it across many simulations.
class ReferenceTable {
 public:
  ReferenceTable(const Reference& reference, int order, double dt, long steps, int points_per_step = 1);
  //! Directly from rows (steps * points_per_step + 1 rows, order + 1 columns).
  ReferenceTable(Eigen::MatrixXd rows, double dt, int points_per_step = 1);

  int order() const noexcept { return order_; }
  double dt() const noexcept { return dt_; }
  long steps() const noexcept { return steps_; }
  int points_per_step() const noexcept { return points_per_step_; }
  const double* row(long i) const noexcept { return data_.data() + i * (order_ + 1); }
  //! The table as a (rows x (order + 1)) matrix.
  Eigen::MatrixXd matrix() const;

 private:
  int order_{1};
  double dt_{1.0};
  long steps_{0};
  int points_per_step_{1};
  std::vector<double> data_;  // row-major
};

}  // namespace harmonav::sim
