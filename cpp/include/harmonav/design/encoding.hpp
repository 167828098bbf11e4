// harmonav::design: the harmony encoding of a fuzzy controller (eq. 10, 18-19).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "harmonav/control/adaptive_controller.hpp"
#include "harmonav/fuzzy/ts_system.hpp"
#include "harmonav/optim/problem.hpp"

namespace harmonav::design {

//! Fixed structure: every input has fixed_inner_mfs inner MFs, all present (the
//! paper's 5 MFs). Variable structure: max_inner_mfs inner MFs per input, each with
//! a free structural flag (sect. 3.1).
enum class Structure { fixed, variable };
std::string to_string(Structure s);
Structure structure_from_string(const std::string& name);

//! The default range [lower, upper] of the scaling gain of an input fed by `source`
//! (gains map raw signals onto the fuzzy universe [-1, 1]): error e [0.5, 20] 1/m,
//! reference velocity r_m' [1, 50] s/m, state q or reference r_m [0.02, 2] 1/m,
//! any other derivative [0.1, 10].
std::pair<double, double> default_gain_range(const control::InputSource& source);

struct EncodingParams {
  Structure structure{Structure::fixed};
  int fixed_inner_mfs{3};  //!< inner MFs per input with the fixed structure (3: 5 MFs in all)
  int max_inner_mfs{4};    //!< inner MFs per input with the variable structure (4: 2 to 6 MFs)
  double min_gap{0.02};    //!< smallest distance between neighbouring peaks after decoding (scaled units)
  //! Input scaling gain ranges, one per input (empty: default_gain_range of each input's signal).
  std::vector<double> input_gain_min, input_gain_max;
  double output_gain_min{0.02};  //!< range of the output scaling gain g_u
  double output_gain_max{2.0};
  double theta_limit{1.0};  //!< singletons in [-theta_limit, theta_limit]
  bool log_gains{true};     //!< gains encoded as log10(gain) (they span decades)
  void validate() const;
};

//! Z = [psi | theta] (eq. 18-19), psi = [structural flags | inner MF centres |
//! scaling gains] (eq. 10), theta = the singletons of the complete rule base:
//!
//!   flags    r * M values in [0, 1] (variable structure only; flag >= 0.5: MF present)
//!   centres  r * M values in [-1 + min_gap, 1 - min_gap] (the inner peaks of each input)
//!   gains    r input gains, then the output gain (log10 when log_gains)
//!   theta    (M + 2)^r singletons in [-theta_limit, theta_limit], rules row-major
//!
//! with r inputs and M inner MFs per input. Decoding sorts each input's centres
//! (a triangular partition needs strictly increasing peaks), keeps flag k with the
//! k-th smallest centre, and pushes neighbouring peaks at least min_gap apart.
class HarmonyEncoding {
 public:
  HarmonyEncoding(std::vector<control::InputSource> inputs, EncodingParams params = {});

  const EncodingParams& params() const noexcept { return params_; }
  const std::vector<control::InputSource>& inputs() const noexcept { return inputs_; }
  int input_count() const noexcept { return static_cast<int>(inputs_.size()); }
  int inner_per_input() const noexcept { return inner_; }
  int mf_per_input() const noexcept { return inner_ + 2; }
  int rule_count() const noexcept { return rules_; }
  int dimension() const noexcept { return dimension_; }
  bool has_flags() const noexcept { return params_.structure == Structure::variable; }

  //! Offsets of the parts in Z (flag_offset is -1 with the fixed structure).
  int flag_offset() const noexcept { return has_flags() ? 0 : -1; }
  int centre_offset() const noexcept { return centre_offset_; }
  int gain_offset() const noexcept { return gain_offset_; }  //!< r input gains, then the output gain
  int theta_offset() const noexcept { return theta_offset_; }
  //! psi is Z[0 : theta_offset), theta is Z[theta_offset : dimension).

  const optim::Bounds& bounds() const noexcept { return bounds_; }
  //! A name for each entry of Z: "flag[i][k]", "centre[i][k]", "gain[i]", "output_gain", "theta[l]".
  std::vector<std::string> variable_names() const;

  //! The fuzzy system of harmony z (dimension() values; values outside the bounds are clipped).
  fuzzy::TSSystem decode(const double* z) const;
  fuzzy::TSSystem decode(const Eigen::Ref<const Eigen::VectorXd>& z) const;
  //! The same into `system`, a system of this encoding's shape (one that decode() made),
  //! in place and without allocating: what a design does for every candidate.
  void decode_into(const double* z, fuzzy::TSSystem& system) const;
  //! The controller of harmony z: its fuzzy system with everything else from `base`.
  control::AdaptiveFuzzyController decode_controller(const Eigen::Ref<const Eigen::VectorXd>& z,
                                                     const control::AdaptiveFuzzyController& base) const;
  //! The harmony of a fuzzy system of this shape (triangular partitions with M inner MFs,
  //! rule_count() singletons); values outside the bounds are clipped. Throws ConfigError otherwise.
  Eigen::VectorXd encode(const fuzzy::TSSystem& system) const;
  //! Present MFs per input in harmony z.
  std::vector<int> mf_counts(const Eigen::Ref<const Eigen::VectorXd>& z) const;

 private:
  static constexpr int kMaxInner = 20;  // EncodingParams::validate's limit on inner MFs
  //! Input i's inner peaks and flags of harmony z, decoded (inner_per_input() values each).
  void sorted_peaks(const double* z, int input, double* peaks, double* flags) const;
  double decoded_gain(const double* z, int k) const;
  std::vector<control::InputSource> inputs_;
  EncodingParams params_;
  std::vector<double> gain_min_, gain_max_;
  int inner_{3};
  int rules_{1};
  int dimension_{0};
  int centre_offset_{0}, gain_offset_{0}, theta_offset_{0};
  optim::Bounds bounds_;
  optim::Bounds make_bounds() const;
};

}  // namespace harmonav::design
