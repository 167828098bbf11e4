#include "harmonav/sim/reference.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <variant>

#include "harmonav/cancel.hpp"
#include "harmonav/error.hpp"
#include "reference_kinds.hpp"

namespace harmonav::sim {

namespace {

void check_knots(const Eigen::VectorXd& t, Eigen::Index values) {
  require(t.size() >= 2, "t", "needs at least 2 samples, got " + std::to_string(t.size()));
  require(
      values == t.size(), "values",
      "needs one value per sample time: " + std::to_string(t.size()) + " times, " + std::to_string(values) + " values");
  for (Eigen::Index i = 0; i < t.size(); ++i) {
    require_finite(t[i], indexed("t", i));
    if (i > 0)
      require(t[i] > t[i - 1], indexed("t", i),
              "sample times must be strictly increasing, got " + detail::to_text(t[i]) + " after " +
                  detail::to_text(t[i - 1]));
  }
}

}  // namespace

Reference Reference::constant(double value) {
  require_finite(value, "value");
  return Reference(std::make_shared<Impl>(Impl{Polynomial{{value}}}));
}

Reference Reference::sine(double amplitude, double omega, double phase, double offset) {
  return multisine({amplitude}, {omega}, {phase}, offset);
}

Reference Reference::multisine(std::vector<double> amplitudes, std::vector<double> omegas, std::vector<double> phases,
                               double offset) {
  require(!amplitudes.empty(), "amplitudes", "needs at least one component");
  require(omegas.size() == amplitudes.size(), "omegas", "needs one frequency per amplitude");
  if (phases.empty()) phases.assign(amplitudes.size(), 0.0);
  require(phases.size() == amplitudes.size(), "phases", "needs one phase per amplitude");
  for (std::size_t i = 0; i < amplitudes.size(); ++i) {
    require_finite(amplitudes[i], indexed("amplitudes", static_cast<long>(i)));
    require_finite(omegas[i], indexed("omegas", static_cast<long>(i)));
    require_finite(phases[i], indexed("phases", static_cast<long>(i)));
  }
  require_finite(offset, "offset");
  return Reference(
      std::make_shared<Impl>(Impl{Multisine{std::move(amplitudes), std::move(omegas), std::move(phases), offset}}));
}

Reference Reference::polynomial(std::vector<double> coefficients) {
  require(!coefficients.empty(), "coefficients", "needs at least one coefficient");
  for (std::size_t i = 0; i < coefficients.size(); ++i)
    require_finite(coefficients[i], indexed("coefficients", static_cast<long>(i)));
  return Reference(std::make_shared<Impl>(Impl{Polynomial{std::move(coefficients)}}));
}

Reference Reference::samples(Eigen::VectorXd t, Eigen::VectorXd values, Interpolation interpolation) {
  check_knots(t, values.size());
  for (Eigen::Index i = 0; i < values.size(); ++i) require_finite(values[i], indexed("values", i));
  if (interpolation == Interpolation::linear)
    return Reference(std::make_shared<Impl>(Impl{Linear{std::move(t), std::move(values)}}));
  // natural cubic spline: tridiagonal system for the second derivatives
  const Eigen::Index n = t.size();
  Eigen::VectorXd m = Eigen::VectorXd::Zero(n);
  if (n > 2) {
    Eigen::VectorXd a(n), b(n), c(n), d(n);
    for (Eigen::Index i = 1; i + 1 < n; ++i) {
      const double h0 = t[i] - t[i - 1], h1 = t[i + 1] - t[i];
      a[i] = h0;
      b[i] = 2.0 * (h0 + h1);
      c[i] = h1;
      d[i] = 6.0 * ((values[i + 1] - values[i]) / h1 - (values[i] - values[i - 1]) / h0);
    }
    // Thomas algorithm on rows 1..n-2
    for (Eigen::Index i = 2; i + 1 < n; ++i) {
      const double w = a[i] / b[i - 1];
      b[i] -= w * c[i - 1];
      d[i] -= w * d[i - 1];
    }
    m[n - 2] = d[n - 2] / b[n - 2];
    for (Eigen::Index i = n - 3; i >= 1; --i) m[i] = (d[i] - c[i] * m[i + 1]) / b[i];
  }
  return Reference(std::make_shared<Impl>(Impl{Cubic{std::move(t), std::move(values), std::move(m)}}));
}

Reference Reference::samples_with_derivatives(Eigen::VectorXd t, Eigen::MatrixXd values) {
  check_knots(t, values.rows());
  require(values.cols() >= 1, "values", "needs at least one column");
  for (Eigen::Index i = 0; i < values.rows(); ++i)
    for (Eigen::Index j = 0; j < values.cols(); ++j)
      require_finite(values(i, j), "values[" + std::to_string(i) + "][" + std::to_string(j) + "]");
  return Reference(std::make_shared<Impl>(Impl{Columns{std::move(t), std::move(values)}}));
}

Reference Reference::function(Function fn, std::string label) {
  require(static_cast<bool>(fn), "fn", "must be callable");
  return Reference(std::make_shared<Impl>(Impl{Callable{std::move(fn), std::move(label)}}));
}

void Reference::evaluate(double t, int nd, double* out) const {
  std::visit([&](const auto& kind) { evaluate_kind(kind, t, nd, out); }, impl_->kind);
}

Eigen::VectorXd Reference::evaluate(double t, int max_derivative) const {
  require(max_derivative >= 0, "max_derivative", "must be >= 0");
  Eigen::VectorXd out(max_derivative + 1);
  evaluate(t, max_derivative, out.data());
  return out;
}

std::string Reference::describe() const {
  auto list = [](const std::vector<double>& v) {
    std::string out = "[";
    for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + detail::to_text(v[i]);
    return out + "]";
  };
  struct {
    decltype(list)& fmt;
    std::string operator()(const Multisine& s) const {
      if (s.amplitude.size() == 1)
        return "sine(amplitude=" + detail::to_text(s.amplitude[0]) + ", omega=" + detail::to_text(s.omega[0]) +
               ", phase=" + detail::to_text(s.phase[0]) + ", offset=" + detail::to_text(s.offset) + ")";
      return "multisine(amplitudes=" + fmt(s.amplitude) + ", omegas=" + fmt(s.omega) + ", phases=" + fmt(s.phase) +
             ", offset=" + detail::to_text(s.offset) + ")";
    }
    std::string operator()(const Polynomial& p) const {
      return p.c.size() == 1 ? "constant(value=" + detail::to_text(p.c[0]) + ")"
                             : "polynomial(coefficients=" + fmt(p.c) + ")";
    }
    std::string operator()(const Linear& s) const {
      return "samples(n=" + std::to_string(s.t.size()) + ", t=[" + detail::to_text(s.t[0]) + ", ..., " +
             detail::to_text(s.t[s.t.size() - 1]) + "], interpolation=linear)";
    }
    std::string operator()(const Cubic& s) const {
      return "samples(n=" + std::to_string(s.t.size()) + ", t=[" + detail::to_text(s.t[0]) + ", ..., " +
             detail::to_text(s.t[s.t.size() - 1]) + "], interpolation=cubic)";
    }
    std::string operator()(const Columns& s) const {
      return "samples_with_derivatives(n=" + std::to_string(s.t.size()) +
             ", derivatives=" + std::to_string(s.v.cols() - 1) + ")";
    }
    std::string operator()(const Callable& c) const { return "function(label=" + c.label + ")"; }
  } v{list};
  return std::visit(v, impl_->kind);
}

// ------------------------------------------------------------------ table

ReferenceTable::ReferenceTable(const Reference& reference, int order, double dt, long steps, int points_per_step)
    : order_(order), dt_(dt), steps_(steps), points_per_step_(points_per_step) {
  require(order >= 0, "order", "must be >= 0");
  require_positive(dt, "dt");
  require(steps >= 0, "steps", "must be >= 0");
  require(points_per_step >= 1, "points_per_step", "must be >= 1");
  require_memory(reference_table_bytes(order, steps, points_per_step), kMaxReferenceTableBytes, "steps",
                 "a reference table of " + std::to_string(steps) + " steps");
  const long rows = steps * points_per_step + 1;
  const int width = order + 1;
  data_.reserve(static_cast<std::size_t>(rows) * width);  // filled chunk by chunk: Ctrl-C does not wait for it
  const double h = dt / points_per_step;
  const auto* sines = std::get_if<Multisine>(&reference.impl().kind);
  std::vector<double> rot, block;
  if (sines) {  // in blocks, as the simulation evaluates it row by row (reference_kinds.hpp)
    rot.resize(2 * sines->omega.size());
    block.resize(static_cast<std::size_t>(kSineBlock) * width);
    multisine_rotations(*sines, h, rot.data());
  }
  constexpr long kChunk = 4096;
  static_assert(kChunk % kSineBlock == 0, "chunks hold whole blocks");
  for (long first = 0; first < rows; first += kChunk) {
    cancel::check();  // Ctrl-C (harmonav/cancel.hpp)
    const long end = std::min(rows, first + kChunk);
    data_.resize(static_cast<std::size_t>(end) * width);
    if (sines) {
      for (long b = first; b < end; b += kSineBlock) {
        multisine_block(*sines, h, b, order, rot.data(), block.data());
        const long n = std::min<long>(kSineBlock, end - b);
        std::copy(block.begin(), block.begin() + n * width, data_.begin() + b * width);
      }
    } else {
      for (long i = first; i < end; ++i)
        reference.evaluate(static_cast<double>(i) * h, order, data_.data() + i * width);
    }
    for (long i = first; i < end; ++i) check_row(data_.data() + i * width, order, static_cast<double>(i) * h);
  }
}

ReferenceTable::ReferenceTable(Eigen::MatrixXd rows, double dt, int points_per_step)
    : order_(static_cast<int>(rows.cols()) - 1), dt_(dt), points_per_step_(points_per_step) {
  require(rows.cols() >= 1 && rows.rows() >= 1, "rows", "must not be empty");
  require_positive(dt, "dt");
  require(points_per_step >= 1, "points_per_step", "must be >= 1");
  require((rows.rows() - 1) % points_per_step == 0, "rows",
          "needs steps * points_per_step + 1 rows, got " + std::to_string(rows.rows()));
  steps_ = (rows.rows() - 1) / points_per_step;
  data_.resize(static_cast<std::size_t>(rows.size()));
  for (Eigen::Index i = 0; i < rows.rows(); ++i)
    for (Eigen::Index j = 0; j < rows.cols(); ++j) {
      require_finite(rows(i, j), "rows[" + std::to_string(i) + "][" + std::to_string(j) + "]");
      data_[static_cast<std::size_t>(i * rows.cols() + j)] = rows(i, j);
    }
}

Eigen::MatrixXd ReferenceTable::matrix() const {
  const long rows = steps_ * points_per_step_ + 1;
  Eigen::MatrixXd m(rows, order_ + 1);
  for (long i = 0; i < rows; ++i)
    for (int d = 0; d <= order_; ++d) m(i, d) = data_[static_cast<std::size_t>(i * (order_ + 1) + d)];
  return m;
}

}  // namespace harmonav::sim
