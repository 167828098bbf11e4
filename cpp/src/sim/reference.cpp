#include "harmonav/sim/reference.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <variant>

#include "harmonav/cancel.hpp"
#include "harmonav/error.hpp"

namespace harmonav::sim {

namespace {

struct Multisine {
  std::vector<double> amplitude, omega, phase;
  double offset{0.0};
};

struct Polynomial {
  std::vector<double> c;
};

struct Linear {
  Eigen::VectorXd t, v;
};

struct Cubic {
  Eigen::VectorXd t, v, m;  // m: second derivatives at the knots (natural spline)
};

struct Columns {
  Eigen::VectorXd t;
  Eigen::MatrixXd v;
};

struct Callable {
  Reference::Function fn;
  std::string label;
};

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

// Index i with t[i] <= x < t[i+1], for t[0] <= x < t[last].
Eigen::Index segment(const Eigen::VectorXd& t, double x) {
  const double* begin = t.data();
  const double* end = t.data() + t.size();
  Eigen::Index i = std::upper_bound(begin, end, x) - begin - 1;
  return std::clamp<Eigen::Index>(i, 0, t.size() - 2);
}

}  // namespace

struct Reference::Impl {
  std::variant<Multisine, Polynomial, Linear, Cubic, Columns, Callable> kind;
};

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
  for (int d = 0; d <= nd; ++d) out[d] = 0.0;
  struct Visitor {
    double t;
    int nd;
    double* out;
    void operator()(const Multisine& s) const {
      for (std::size_t i = 0; i < s.amplitude.size(); ++i) {
        const double arg = s.omega[i] * t + s.phase[i];
        const double sn = std::sin(arg), cs = std::cos(arg);
        double scale = s.amplitude[i];
        for (int d = 0; d <= nd; ++d) {
          // d-th derivative of sin: sin, cos, -sin, -cos, ...
          const double base = (d % 4 == 0) ? sn : (d % 4 == 1) ? cs : (d % 4 == 2) ? -sn : -cs;
          out[d] += scale * base;
          scale *= s.omega[i];
        }
      }
      out[0] += s.offset;
    }
    void operator()(const Polynomial& p) const {
      const int n = static_cast<int>(p.c.size());
      for (int d = 0; d <= nd; ++d) {
        double acc = 0.0;
        for (int j = n - 1; j >= d; --j) {
          double coef = p.c[j];
          for (int k = 0; k < d; ++k) coef *= (j - k);
          acc = acc * t + coef;
        }
        out[d] = acc;
      }
    }
    void operator()(const Linear& s) const {
      const Eigen::Index last = s.t.size() - 1;
      if (t <= s.t[0]) {
        out[0] = s.v[0];
        return;
      }
      if (t >= s.t[last]) {
        out[0] = s.v[last];
        return;
      }
      const Eigen::Index i = segment(s.t, t);
      const double slope = (s.v[i + 1] - s.v[i]) / (s.t[i + 1] - s.t[i]);
      out[0] = s.v[i] + slope * (t - s.t[i]);
      if (nd >= 1) out[1] = slope;
    }
    void operator()(const Cubic& s) const {
      const Eigen::Index last = s.t.size() - 1;
      if (t <= s.t[0]) {
        out[0] = s.v[0];
        return;
      }
      if (t >= s.t[last]) {
        out[0] = s.v[last];
        return;
      }
      const Eigen::Index i = segment(s.t, t);
      const double h = s.t[i + 1] - s.t[i];
      const double A = (s.t[i + 1] - t) / h, B = (t - s.t[i]) / h;
      const double m0 = s.m[i], m1 = s.m[i + 1];
      out[0] = A * s.v[i] + B * s.v[i + 1] + ((A * A * A - A) * m0 + (B * B * B - B) * m1) * h * h / 6.0;
      if (nd >= 1)
        out[1] = (s.v[i + 1] - s.v[i]) / h - (3.0 * A * A - 1.0) / 6.0 * h * m0 + (3.0 * B * B - 1.0) / 6.0 * h * m1;
      if (nd >= 2) out[2] = A * m0 + B * m1;
      if (nd >= 3) out[3] = (m1 - m0) / h;
    }
    void operator()(const Columns& s) const {
      const Eigen::Index last = s.t.size() - 1;
      const int cols = static_cast<int>(s.v.cols());
      const int upto = std::min(nd, cols - 1);
      if (t <= s.t[0] || t >= s.t[last]) {
        const Eigen::Index i = t <= s.t[0] ? 0 : last;
        out[0] = s.v(i, 0);
        return;
      }
      const Eigen::Index i = segment(s.t, t);
      const double w = (t - s.t[i]) / (s.t[i + 1] - s.t[i]);
      for (int d = 0; d <= upto; ++d) out[d] = (1.0 - w) * s.v(i, d) + w * s.v(i + 1, d);
    }
    void operator()(const Callable& c) const { c.fn(t, nd, out); }
  };
  std::visit(Visitor{t, nd, out}, impl_->kind);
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
  const std::size_t width = static_cast<std::size_t>(order) + 1;
  data_.reserve(static_cast<std::size_t>(rows) * width);  // filled block by block: Ctrl-C does not wait for it
  const double h = dt / points_per_step;
  for (long i = 0; i < rows; ++i) {
    if ((i & 4095) == 0) {
      cancel::check();  // Ctrl-C (harmonav/cancel.hpp)
      data_.resize(std::min<std::size_t>(static_cast<std::size_t>(rows), static_cast<std::size_t>(i) + 4096) * width);
    }
    double* out = data_.data() + i * (order + 1);
    reference.evaluate(static_cast<double>(i) * h, order, out);
    for (int d = 0; d <= order; ++d)
      if (!std::isfinite(out[d]))
        throw ConfigError("reference", "is not finite at t = " + detail::to_text(static_cast<double>(i) * h) +
                                           " (derivative " + std::to_string(d) + ")");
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
