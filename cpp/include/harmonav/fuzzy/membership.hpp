// harmonav::fuzzy: membership functions and fuzzy partitions of one input.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace harmonav::fuzzy {

enum class MFType { triangle, gaussian, sigmoid };

std::string to_string(MFType type);
MFType mf_type_from_string(const std::string& name);  //!< throws ConfigError

//! One membership function mu(x) in [0, 1].
//!   triangle(a, b, c): 0 outside (a, c), 1 at the peak b, linear in between;
//!   gaussian(c, s):    exp(-((x - c) / s)^2 / 2);
//!   sigmoid(a, c):     1 / (1 + exp(-a (x - c))).
class MembershipFunction {
 public:
  static MembershipFunction triangle(double a, double b, double c);
  static MembershipFunction gaussian(double center, double sigma);
  static MembershipFunction sigmoid(double slope, double center);

  MFType type() const noexcept { return type_; }
  //! (a, b, c) for a triangle, (center, sigma, 0) for a Gaussian, (slope, center, 0) for a sigmoid.
  const std::array<double, 3>& parameters() const noexcept { return p_; }

  double operator()(double x) const noexcept;
  bool operator==(const MembershipFunction& o) const noexcept { return type_ == o.type_ && p_ == o.p_; }

 private:
  MembershipFunction(MFType type, std::array<double, 3> p) : type_(type), p_(p) {}
  MFType type_;
  std::array<double, 3> p_;
};

//! The most membership functions one input's partition may hold.
constexpr int kMaxMfsPerInput = 1000;

//! The fuzzy partition of one (scaled) input.
//!
//! Either a triangular partition of [-1, 1] as in sect. 3.1 of the paper, or a
//! list of arbitrary membership functions (for textbook controllers).
//!
//! Triangular partition: the outer peaks are fixed at -1 and 1 and always
//! present; each inner MF has a free peak in (-1, 1) and a structural flag
//! (flag >= 0.5: present). The support of every present MF reaches the peaks of
//! its nearest present neighbours, so the present MFs form a partition of unity;
//! inputs outside [-1, 1] saturate. The outer MFs are shoulders: the MF at -1 is
//! 1 for every x <= -1, the MF at 1 is 1 for every x >= 1.
class Partition {
 public:
  //! A triangular partition; `inner_peaks` strictly increasing in (-1, 1),
  //! `inner_flags` one per inner peak (empty: all present).
  static Partition triangular(std::vector<double> inner_peaks, std::vector<double> inner_flags = {});
  //! `mf_count` >= 2 evenly spaced triangular MFs on [-1, 1], all present.
  static Partition uniform(int mf_count);
  //! Arbitrary membership functions, all present.
  static Partition from_functions(std::vector<MembershipFunction> functions);

  bool is_triangular() const noexcept { return triangular_; }
  int size() const noexcept { return size_; }  //!< number of MFs, absent ones included
  int active_count() const noexcept { return static_cast<int>(active_index_.size()); }
  bool active(int j) const;
  //! Triangular: all peaks, -1 and 1 included (size() entries).
  const std::vector<double>& peaks() const noexcept { return peaks_; }
  //! Triangular: the inner peaks only.
  std::vector<double> inner_peaks() const;
  //! Triangular: the raw structural flag values of the inner MFs.
  const std::vector<double>& inner_flags() const noexcept { return inner_flags_; }
  //! Triangular: the present MFs' indices and peaks (increasing), and 1 / the gap between
  //! neighbouring present peaks (what fire() computes the degrees with).
  const std::vector<int>& active_indices() const noexcept { return active_index_; }
  const std::vector<double>& active_peaks() const noexcept { return active_peak_; }
  const std::vector<double>& inverse_gaps() const noexcept { return inv_gap_; }
  //! Function form: the membership functions.
  const std::vector<MembershipFunction>& functions() const noexcept { return functions_; }

  //! MF j as a triangle (left foot, peak, right foot) reaching the nearest
  //! present neighbours (triangular partitions only; the outer feet lie at -1 and 1).
  std::array<double, 3> support(int j) const;
  //! mu_j(x); 0 for an absent MF.
  double membership(int j, double x) const noexcept;
  //! Largest number of MFs that can be non-zero at one x (2 for triangular partitions).
  int max_fired() const noexcept { return triangular_ ? 2 : size_; }
  //! The MFs with non-zero degree at x: writes their indices and degrees (at
  //! most max_fired() of each) and returns their number; -1 when x is not finite.
  int fire(double x, int* index, double* degree) const noexcept;

  //! Triangular partitions: new inner peaks and flags, as triangular() would make them,
  //! in place (no allocation once the partition has held this many MFs). The count of
  //! inner MFs may change. Throws ConfigError as triangular() does.
  void assign_triangular(const double* inner_peaks, const double* inner_flags, int inner_count);

  bool operator==(const Partition& o) const noexcept;

 private:
  friend class TSSystem;  // its triangular fast path reads the active peaks directly
  Partition() = default;
  void index_active();  // active_index_, active_peak_, inv_gap_ from peaks_ and inner_flags_
  bool triangular_{true};
  int size_{0};
  std::vector<double> peaks_;        // triangular: every peak
  std::vector<double> inner_flags_;  // triangular: raw flags of the inner MFs
  std::vector<MembershipFunction> functions_;
  std::vector<int> active_index_;    // indices of present MFs, increasing
  std::vector<double> active_peak_;  // their peaks (triangular)
  std::vector<double> inv_gap_;      // 1 / (active_peak_[i+1] - active_peak_[i])
};

}  // namespace harmonav::fuzzy
