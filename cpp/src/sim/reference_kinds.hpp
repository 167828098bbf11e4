// harmonav::sim (private): the kinds of reference and their evaluation, shared by
// Reference::evaluate and the simulation loop (which evaluates a reference row by row
// without building a table, with the same arithmetic).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <string>
#include <variant>
#include <vector>

#include "harmonav/error.hpp"
#include "harmonav/sim/reference.hpp"

namespace harmonav::sim {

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

struct Reference::Impl {
  std::variant<Multisine, Polynomial, Linear, Cubic, Columns, Callable> kind;
};

// Index i with t[i] <= x < t[i+1], for t[0] <= x < t[last].
inline Eigen::Index sample_segment(const Eigen::VectorXd& t, double x) {
  const double* begin = t.data();
  const double* end = t.data() + t.size();
  Eigen::Index i = std::upper_bound(begin, end, x) - begin - 1;
  return std::clamp<Eigen::Index>(i, 0, t.size() - 2);
}

//! Throws the error of a reference that is not finite at t (derivative d).
[[noreturn]] inline void reference_not_finite(double t, int d) {
  throw ConfigError("reference",
                    "is not finite at t = " + harmonav::detail::to_text(t) + " (derivative " + std::to_string(d) + ")");
}

//! Checks one row of r_m^(0..nd) at t.
inline void check_row(const double* out, int nd, double t) {
  for (int d = 0; d <= nd; ++d)
    if (!std::isfinite(out[d])) reference_not_finite(t, d);
}

// r_m^(0..nd)(t) into out, for each kind.

inline void evaluate_kind(const Multisine& s, double t, int nd, double* out) {
  for (int d = 0; d <= nd; ++d) out[d] = 0.0;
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

// Rows of a sine sum on the grid t_i = i h, in aligned blocks of kSineBlock rows: the first
// row of a block by std::sin and std::cos exactly as evaluate_kind computes it, the others by
// rotating the previous row's (sin, cos) by the angle omega h. A row's values depend only on
// its index (not on which rows were asked for before), and lie within a few 1e-15 (relative to
// the amplitudes) of evaluate_kind's at the same t: one sine and cosine per block instead of
// one per row.
constexpr int kSineBlock = 8;

//! cos and sin of omega_i h for each component, into rot (2 values per component).
inline void multisine_rotations(const Multisine& s, double h, double* rot) {
  for (std::size_t i = 0; i < s.omega.size(); ++i) {
    const double a = s.omega[i] * h;
    rot[2 * i] = std::cos(a);
    rot[2 * i + 1] = std::sin(a);
  }
}

//! The block of rows first .. first + kSineBlock - 1 (first a multiple of kSineBlock) into
//! out, nd + 1 values per row.
inline void multisine_block(const Multisine& s, double h, long first, int nd, const double* rot, double* out) {
  const int width = nd + 1;
  for (int k = 0; k < kSineBlock * width; ++k) out[k] = 0.0;
  const double t = static_cast<double>(first) * h;
  for (std::size_t i = 0; i < s.amplitude.size(); ++i) {
    const double arg = s.omega[i] * t + s.phase[i];
    double sn = std::sin(arg), cs = std::cos(arg);
    const double rc = rot[2 * i], rs = rot[2 * i + 1];
    for (int j = 0; j < kSineBlock; ++j) {
      double* o = out + j * width;
      double scale = s.amplitude[i];
      for (int d = 0; d <= nd; ++d) {
        // d-th derivative of sin: sin, cos, -sin, -cos, ...
        const double base = (d % 4 == 0) ? sn : (d % 4 == 1) ? cs : (d % 4 == 2) ? -sn : -cs;
        o[d] += scale * base;
        scale *= s.omega[i];
      }
      const double next_sn = sn * rc + cs * rs;
      cs = cs * rc - sn * rs;
      sn = next_sn;
    }
  }
  for (int j = 0; j < kSineBlock; ++j) out[j * width] += s.offset;
}

inline void evaluate_kind(const Polynomial& p, double t, int nd, double* out) {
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

//! Sampled references before the first and after the last sample: the value held, derivatives 0
//! (true, out written); inside: out[0..nd] zeroed for the caller to fill (false).
template <class Samples>
bool held_outside(const Samples& s, double t, int nd, double* out) {
  for (int d = 0; d <= nd; ++d) out[d] = 0.0;
  const Eigen::Index last = s.t.size() - 1;
  if (t <= s.t[0]) {
    out[0] = s.v[0];
    return true;
  }
  if (t >= s.t[last]) {
    out[0] = s.v[last];
    return true;
  }
  return false;
}

inline void evaluate_kind(const Linear& s, double t, int nd, double* out) {
  if (held_outside(s, t, nd, out)) return;
  const Eigen::Index i = sample_segment(s.t, t);
  const double slope = (s.v[i + 1] - s.v[i]) / (s.t[i + 1] - s.t[i]);
  out[0] = s.v[i] + slope * (t - s.t[i]);
  if (nd >= 1) out[1] = slope;
}

inline void evaluate_kind(const Cubic& s, double t, int nd, double* out) {
  if (held_outside(s, t, nd, out)) return;
  const Eigen::Index i = sample_segment(s.t, t);
  const double h = s.t[i + 1] - s.t[i];
  const double A = (s.t[i + 1] - t) / h, B = (t - s.t[i]) / h;
  const double m0 = s.m[i], m1 = s.m[i + 1];
  out[0] = A * s.v[i] + B * s.v[i + 1] + ((A * A * A - A) * m0 + (B * B * B - B) * m1) * h * h / 6.0;
  if (nd >= 1)
    out[1] = (s.v[i + 1] - s.v[i]) / h - (3.0 * A * A - 1.0) / 6.0 * h * m0 + (3.0 * B * B - 1.0) / 6.0 * h * m1;
  if (nd >= 2) out[2] = A * m0 + B * m1;
  if (nd >= 3) out[3] = (m1 - m0) / h;
}

inline void evaluate_kind(const Columns& s, double t, int nd, double* out) {
  for (int d = 0; d <= nd; ++d) out[d] = 0.0;
  const Eigen::Index last = s.t.size() - 1;
  const int cols = static_cast<int>(s.v.cols());
  const int upto = std::min(nd, cols - 1);
  if (t <= s.t[0] || t >= s.t[last]) {
    const Eigen::Index i = t <= s.t[0] ? 0 : last;
    out[0] = s.v(i, 0);
    return;
  }
  const Eigen::Index i = sample_segment(s.t, t);
  const double w = (t - s.t[i]) / (s.t[i + 1] - s.t[i]);
  for (int d = 0; d <= upto; ++d) out[d] = (1.0 - w) * s.v(i, d) + w * s.v(i + 1, d);
}

inline void evaluate_kind(const Callable& c, double t, int nd, double* out) {
  for (int d = 0; d <= nd; ++d) out[d] = 0.0;
  c.fn(t, nd, out);
}

}  // namespace harmonav::sim
