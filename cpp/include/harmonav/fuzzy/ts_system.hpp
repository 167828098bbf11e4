// harmonav::fuzzy: zero-order Takagi-Sugeno fuzzy system (eq. 7).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <vector>

#include "harmonav/fuzzy/membership.hpp"

//! Inlined into the closed-loop simulation whatever the compiler's size heuristics say.
#if defined(__GNUC__)
#define HARMONAV_HOT_INLINE inline __attribute__((always_inline))
#else
#define HARMONAV_HOT_INLINE inline
#endif

namespace harmonav::fuzzy {

//! The rules fired at one input: rule indices and normalised firing strengths xi.
//! Made by TSSystem::make_firing(); reused across calls without allocating.
struct Firing {
  int count{0};            //!< number of fired rules (0 when nothing fired or the input was bad)
  std::vector<int> rule;   //!< indices of the fired rules
  std::vector<double> xi;  //!< their normalised firing strengths, summing to 1
  // scratch, one block per input
  std::vector<int> mf_index;
  std::vector<double> mf_degree;
  std::vector<int> mf_count;
};

//! The most rules a complete rule base may have (the product of the inputs' MF counts).
constexpr long kMaxRules = 1000000;
//! The most inputs a fuzzy system may have.
constexpr int kMaxInputs = 16;

//! u_c(x | theta) = g_u * sum_l theta_l alpha_l(g .* x) / sum_l alpha_l(g .* x)  (eq. 7)
//!
//! Complete rule base: one rule per combination of MFs, absent MFs included, so
//! that the singleton vector has a fixed length (prod of partition sizes). Rules
//! are numbered row-major: the first input's MF index varies slowest. A rule with
//! an absent antecedent MF never fires, and its singleton has no effect.
//! alpha_l is the product t-norm of the antecedent memberships. Inputs are
//! multiplied by their gains g before fuzzification; the output by g_u.
class TSSystem {
 public:
  TSSystem(std::vector<Partition> inputs, Eigen::VectorXd singletons, Eigen::VectorXd input_gains = {},
           double output_gain = 1.0);

  int input_count() const noexcept { return static_cast<int>(inputs_.size()); }
  int rule_count() const noexcept { return rule_count_; }
  int active_rule_count() const noexcept;
  const std::vector<Partition>& inputs() const noexcept { return inputs_; }
  const Partition& input(int i) const;
  const Eigen::VectorXd& singletons() const noexcept { return theta_; }
  void set_singletons(const Eigen::Ref<const Eigen::VectorXd>& theta);
  //! The same from rule_count() values (no allocation).
  void assign_singletons(const double* theta);
  //! The singletons, writable in place (rule_count() values; the caller keeps them finite).
  double* singletons_data() noexcept { return theta_.data(); }
  const Eigen::VectorXd& input_gains() const noexcept { return gains_; }
  //! input_count() gains, each > 0 (no allocation).
  void set_input_gains(const double* gains);
  double output_gain() const noexcept { return output_gain_; }
  //! Finite and non-zero.
  void set_output_gain(double gain);
  //! Input i's triangular partition given new inner peaks and flags (the same number of
  //! MFs, so the rule base keeps its shape), in place: see Partition::assign_triangular.
  void assign_triangular_input(int i, const double* inner_peaks, const double* inner_flags);

  //! Rule-number stride of input i: rule = sum_i (MF index of input i) * stride(i).
  int stride(int i) const noexcept { return stride_[static_cast<std::size_t>(i)]; }
  //! Whether rule l can fire (every antecedent MF present).
  bool rule_active(int rule) const;
  //! The antecedent MF index of rule l for each input.
  std::vector<int> rule_antecedents(int rule) const;
  //! The rule with the given antecedent MF indices.
  int rule_index(const std::vector<int>& mf_indices) const;

  //! A reusable Firing with room for the most rules that can fire at once.
  Firing make_firing() const;
  //! Sizes f for this system (no allocation when it held as much before).
  void prepare_firing(Firing& f) const;
  //! Fires the rules at input x (input_count() values, unscaled). Returns the
  //! number of fired rules, or -1 (and count 0) when an input is not finite.
  int fire(const double* x, Firing& firing) const noexcept;

  //! u_c with the system's own singletons; NaN when an input is not finite.
  double evaluate(const double* x, Firing& firing) const noexcept;
  //! u_c with the given singletons (rule_count() values).
  double evaluate(const double* x, const double* theta, Firing& firing) const noexcept;
  //! Convenience (allocates): u_c at x.
  double evaluate(const Eigen::Ref<const Eigen::VectorXd>& x) const;
  //! Dense xi (rule_count() values) at x, and u_c.
  double evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> xi) const;

  bool operator==(const TSSystem& o) const noexcept;

 private:
  // The fired MFs of one triangular input: MF a alone (degree 1), or a and b with degrees
  // left = 1 - right and right. Indices are multiplied by the input's rule stride.
  struct FiredPair {
    int a, b;
    double left, right;
    bool two;
  };
  int fire_triangular(const double* x, Firing& firing) const noexcept;
  bool fire_input(int i, double x, FiredPair& out) const noexcept;
  int fire_general(const double* x, Firing& firing) const noexcept;
  std::vector<Partition> inputs_;
  Eigen::VectorXd theta_;
  Eigen::VectorXd gains_;
  double output_gain_{1.0};
  int rule_count_{1};
  std::vector<int> stride_;
  int max_fired_{1};
  bool all_triangular_{false};  // every input a triangular partition: fire_triangular
};

// ------------------------------------------------------------------ the hot path, inline
// (a controller step and the closed-loop simulation call these once or four times a step).

HARMONAV_HOT_INLINE int TSSystem::fire(const double* x, Firing& f) const noexcept {
  return all_triangular_ ? fire_triangular(x, f) : fire_general(x, f);
}

// One input of fire_triangular; false when the scaled input is not finite.
HARMONAV_HOT_INLINE bool TSSystem::fire_input(int i, double x, FiredPair& out) const noexcept {
  const double v = gains_.data()[i] * x;
  if (!std::isfinite(v)) return false;
  const Partition& p = inputs_[static_cast<std::size_t>(i)];
  const int stride = stride_[static_cast<std::size_t>(i)];
  out.two = false;
  if (v <= -1.0) {  // saturated: the outer MFs are shoulders
    out.a = 0;
    return true;
  }
  if (v >= 1.0) {
    out.a = (p.size_ - 1) * stride;
    return true;
  }
  const double* peak = p.active_peak_.data();
  const int last = static_cast<int>(p.active_peak_.size()) - 1;
  // j with peak[j] <= v < peak[j + 1], counted without branches (the peaks increase; an
  // error hovering at a peak would make a search's branches unpredictable)
  int j = 0;
  for (int m = 1; m < last; ++m) j += v >= peak[m] ? 1 : 0;
  const double right = (v - peak[j]) * p.inv_gap_[static_cast<std::size_t>(j)];
  out.a = p.active_index_[static_cast<std::size_t>(j)] * stride;
  out.b = p.active_index_[static_cast<std::size_t>(j) + 1] * stride;
  out.right = right;
  out.left = 1.0 - right;
  out.two = right > 0.0;
  return true;
}

// The same computation as fire_general for triangular partitions, with what it does not
// need left out: a single fired MF has degree 1 (its products are exact copies), and the
// rules are expanded in the same order (the first input's MF varying slowest), so the
// sums that normalise xi add the same terms in the same order.
HARMONAV_HOT_INLINE int TSSystem::fire_triangular(const double* x, Firing& f) const noexcept {
  int* rule = f.rule.data();
  double* xi = f.xi.data();
  const int r = input_count();
  FiredPair in;
  int count = 1;
  if (r == 2) {  // the paper's controllers (e and r_m')
    FiredPair in1;
    if (!fire_input(0, x[0], in) || !fire_input(1, x[1], in1)) {
      f.count = 0;
      return -1;
    }
    if (in.two && in1.two) {
      rule[0] = in.a + in1.a;
      rule[1] = in.a + in1.b;
      rule[2] = in.b + in1.a;
      rule[3] = in.b + in1.b;
      xi[0] = in.left * in1.left;
      xi[1] = in.left * in1.right;
      xi[2] = in.right * in1.left;
      xi[3] = in.right * in1.right;
      const double inv = 1.0 / (((xi[0] + xi[1]) + xi[2]) + xi[3]);
      xi[0] *= inv;
      xi[1] *= inv;
      xi[2] *= inv;
      xi[3] *= inv;
      f.count = 4;
      return 4;
    }
    if (in.two || in1.two) {
      const FiredPair& p = in.two ? in : in1;
      const int other = in.two ? in1.a : in.a;
      rule[0] = p.a + other;
      rule[1] = p.b + other;
      const double inv = 1.0 / (p.left + p.right);
      xi[0] = p.left * inv;
      xi[1] = p.right * inv;
      f.count = 2;
      return 2;
    }
    rule[0] = in.a + in1.a;
    xi[0] = 1.0;
    f.count = 1;
    return 1;
  }
  rule[0] = 0;
  xi[0] = 1.0;
  for (int i = 0; i < r; ++i) {
    if (!fire_input(i, x[i], in)) {
      f.count = 0;
      return -1;
    }
    if (in.two) {
      for (int k = count - 1; k >= 0; --k) {  // backwards: entries are read before they are overwritten
        const int base = rule[k];
        const double w = xi[k];
        rule[2 * k] = base + in.a;
        xi[2 * k] = w * in.left;
        rule[2 * k + 1] = base + in.b;
        xi[2 * k + 1] = w * in.right;
      }
      count *= 2;
    } else {
      for (int k = 0; k < count; ++k) rule[k] += in.a;
    }
  }
  double sum = xi[0];
  for (int k = 1; k < count; ++k) sum += xi[k];
  if (!(sum > 0.0) || !std::isfinite(sum)) {
    f.count = 0;
    return 0;
  }
  const double inv = 1.0 / sum;
  for (int k = 0; k < count; ++k) xi[k] *= inv;
  f.count = count;
  return count;
}

HARMONAV_HOT_INLINE double TSSystem::evaluate(const double* x, const double* theta, Firing& f) const noexcept {
  if (fire(x, f) < 0) return std::numeric_limits<double>::quiet_NaN();
  if (f.count == 0) return output_gain_ * 0.0;
  const int* rule = f.rule.data();
  const double* xi = f.xi.data();
  double u;
  if (f.count == 4) {  // two inputs, each between two peaks: the common case
    u = ((theta[rule[0]] * xi[0] + theta[rule[1]] * xi[1]) + theta[rule[2]] * xi[2]) + theta[rule[3]] * xi[3];
  } else {
    u = theta[rule[0]] * xi[0];
    for (int k = 1; k < f.count; ++k) u += theta[rule[k]] * xi[k];
  }
  return output_gain_ * u;
}

inline double TSSystem::evaluate(const double* x, Firing& firing) const noexcept {
  return evaluate(x, theta_.data(), firing);
}

}  // namespace harmonav::fuzzy
