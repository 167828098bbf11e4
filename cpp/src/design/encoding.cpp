#include "harmonav/design/encoding.hpp"

#include <algorithm>
#include <cmath>

#include "harmonav/error.hpp"
#include "harmonav/names.hpp"

namespace harmonav::design {

using control::InputSource;
using control::Signal;
using harmonav::detail::to_text;

namespace {
constexpr NameTable<Structure, 2> structure_names{{{{Structure::fixed, "fixed"}, {Structure::variable, "variable"}}}};
}  // namespace

std::string to_string(Structure v) { return structure_names.name(v); }

Structure structure_from_string(const std::string& name) {
  return structure_names.parse(name, "structure", "structure");
}

std::pair<double, double> default_gain_range(const InputSource& s) {
  if (s.signal == Signal::error && s.derivative == 0) return {0.5, 20.0};      // e [m]
  if (s.signal == Signal::reference && s.derivative == 1) return {1.0, 50.0};  // r_m' [m/s]
  if ((s.signal == Signal::state || s.signal == Signal::reference) && s.derivative == 0) return {0.02, 2.0};  // [m]
  return {0.1, 10.0};
}

void EncodingParams::validate() const {
  require(fixed_inner_mfs >= 0 && fixed_inner_mfs <= 20, "fixed_inner_mfs",
          "must lie in [0, 20], got " + std::to_string(fixed_inner_mfs));
  require(max_inner_mfs >= 0 && max_inner_mfs <= 20, "max_inner_mfs",
          "must lie in [0, 20], got " + std::to_string(max_inner_mfs));
  require_positive(min_gap, "min_gap");
  const int inner = structure == Structure::fixed ? fixed_inner_mfs : max_inner_mfs;
  require((inner + 1) * min_gap < 2.0, "min_gap",
          "too large for " + std::to_string(inner) + " inner MFs on [-1, 1]: " + to_text(min_gap));
  require(input_gain_min.size() == input_gain_max.size(), "input_gain_min", "needs as many values as input_gain_max");
  for (std::size_t i = 0; i < input_gain_min.size(); ++i) {
    require_positive(input_gain_min[i], indexed("input_gain_min", static_cast<long>(i)));
    require_positive(input_gain_max[i], indexed("input_gain_max", static_cast<long>(i)));
    require(input_gain_min[i] <= input_gain_max[i], indexed("input_gain_min", static_cast<long>(i)),
            "is " + to_text(input_gain_min[i]) + ", above input_gain_max = " + to_text(input_gain_max[i]));
  }
  require_positive(output_gain_min, "output_gain_min");
  require_positive(output_gain_max, "output_gain_max");
  require(output_gain_min <= output_gain_max, "output_gain_min",
          "is " + to_text(output_gain_min) + ", above output_gain_max = " + to_text(output_gain_max));
  require_positive(theta_limit, "theta_limit");
}

HarmonyEncoding::HarmonyEncoding(std::vector<InputSource> inputs, EncodingParams params)
    : inputs_(std::move(inputs)), params_(std::move(params)) {
  params_.validate();
  const int r = input_count();
  require(r >= 1, "inputs", "a controller needs at least one fuzzy input");
  require(r <= 4, "inputs", "at most 4 fuzzy inputs can be designed, got " + std::to_string(r));
  if (params_.input_gain_min.empty()) {
    for (const auto& s : inputs_) {
      const auto [lo, hi] = default_gain_range(s);
      gain_min_.push_back(lo);
      gain_max_.push_back(hi);
    }
  } else {
    require(static_cast<int>(params_.input_gain_min.size()) == r, "input_gain_min",
            "needs one value per input: " + std::to_string(r) + " inputs, " +
                std::to_string(params_.input_gain_min.size()) + " values");
    gain_min_ = params_.input_gain_min;
    gain_max_ = params_.input_gain_max;
  }
  inner_ = params_.structure == Structure::fixed ? params_.fixed_inner_mfs : params_.max_inner_mfs;
  long rules = 1;
  for (int i = 0; i < r; ++i) rules *= inner_ + 2;
  require(rules <= 100000, "inputs", "the complete rule base would have " + std::to_string(rules) + " rules");
  rules_ = static_cast<int>(rules);
  const int flags = has_flags() ? r * inner_ : 0;
  centre_offset_ = flags;
  gain_offset_ = centre_offset_ + r * inner_;
  theta_offset_ = gain_offset_ + r + 1;
  dimension_ = theta_offset_ + rules_;
  bounds_ = make_bounds();
}

optim::Bounds HarmonyEncoding::make_bounds() const {
  Eigen::VectorXd lo(dimension_), hi(dimension_);
  const int r = input_count();
  auto enc = [&](double g) { return params_.log_gains ? std::log10(g) : g; };
  if (has_flags()) {
    lo.head(r * inner_).setZero();
    hi.head(r * inner_).setOnes();
  }
  lo.segment(centre_offset_, r * inner_).setConstant(-1.0 + params_.min_gap);
  hi.segment(centre_offset_, r * inner_).setConstant(1.0 - params_.min_gap);
  for (int i = 0; i < r; ++i) {
    lo[gain_offset_ + i] = enc(gain_min_[i]);
    hi[gain_offset_ + i] = enc(gain_max_[i]);
  }
  lo[gain_offset_ + r] = enc(params_.output_gain_min);
  hi[gain_offset_ + r] = enc(params_.output_gain_max);
  lo.tail(rules_).setConstant(-params_.theta_limit);
  hi.tail(rules_).setConstant(params_.theta_limit);
  return optim::Bounds(lo, hi);
}

std::vector<std::string> HarmonyEncoding::variable_names() const {
  std::vector<std::string> names;
  names.reserve(dimension_);
  const int r = input_count();
  if (has_flags())
    for (int i = 0; i < r; ++i)
      for (int k = 0; k < inner_; ++k) names.push_back("flag[" + std::to_string(i) + "][" + std::to_string(k) + "]");
  for (int i = 0; i < r; ++i)
    for (int k = 0; k < inner_; ++k) names.push_back("centre[" + std::to_string(i) + "][" + std::to_string(k) + "]");
  for (int i = 0; i < r; ++i) names.push_back("gain[" + std::to_string(i) + "]");
  names.push_back("output_gain");
  for (int l = 0; l < rules_; ++l) names.push_back("theta[" + std::to_string(l) + "]");
  return names;
}

void HarmonyEncoding::sorted_peaks(const double* z, int input, double* peaks, double* flags) const {
  const double gap = params_.min_gap;
  for (int k = 0; k < inner_; ++k) {
    double c = z[centre_offset_ + input * inner_ + k];
    if (!std::isfinite(c)) c = 0.0;
    peaks[k] = std::clamp(c, -1.0 + gap, 1.0 - gap);
    if (has_flags()) {
      const double f = z[input * inner_ + k];
      flags[k] = std::isfinite(f) ? std::clamp(f, 0.0, 1.0) : 0.0;
    } else {
      flags[k] = 1.0;
    }
  }
  // the k-th flag goes with the k-th smallest centre
  std::sort(peaks, peaks + inner_);
  // at least min_gap between neighbours and from the outer peaks at -1 and 1
  for (int k = 0; k < inner_; ++k) peaks[k] = std::max(peaks[k], (k ? peaks[k - 1] : -1.0) + gap);
  for (int k = inner_ - 1; k >= 0; --k) peaks[k] = std::min(peaks[k], (k + 1 < inner_ ? peaks[k + 1] : 1.0) - gap);
}

double HarmonyEncoding::decoded_gain(const double* z, int k) const {
  const optim::Bounds& b = bounds_;
  const double v = std::isfinite(z[k]) ? std::clamp(z[k], b.lower[k], b.upper[k]) : b.lower[k];
  return params_.log_gains ? std::pow(10.0, v) : v;
}

fuzzy::TSSystem HarmonyEncoding::decode(const double* z) const {
  const int r = input_count();
  std::vector<fuzzy::Partition> parts;
  parts.reserve(r);
  double peaks[kMaxInner], flags[kMaxInner];
  for (int i = 0; i < r; ++i) {
    sorted_peaks(z, i, peaks, flags);
    parts.push_back(fuzzy::Partition::triangular(std::vector<double>(peaks, peaks + inner_),
                                                 std::vector<double>(flags, flags + inner_)));
  }
  Eigen::VectorXd gains(r);
  for (int i = 0; i < r; ++i) gains[i] = decoded_gain(z, gain_offset_ + i);
  const double output_gain = decoded_gain(z, gain_offset_ + r);
  Eigen::VectorXd theta(rules_);
  const double L = params_.theta_limit;
  for (int l = 0; l < rules_; ++l) {
    const double v = z[theta_offset_ + l];
    theta[l] = std::isfinite(v) ? std::clamp(v, -L, L) : 0.0;
  }
  return fuzzy::TSSystem(std::move(parts), std::move(theta), std::move(gains), output_gain);
}

void HarmonyEncoding::decode_into(const double* z, fuzzy::TSSystem& system) const {
  const int r = input_count();
  if (system.input_count() != r || system.rule_count() != rules_)
    throw ConfigError("system", "does not have this encoding's shape");
  double peaks[kMaxInner], flags[kMaxInner], gains[4];  // at most 4 inputs (the constructor's check)
  for (int i = 0; i < r; ++i) {
    sorted_peaks(z, i, peaks, flags);
    system.assign_triangular_input(i, peaks, flags);
  }
  for (int i = 0; i < r; ++i) gains[i] = decoded_gain(z, gain_offset_ + i);
  system.set_input_gains(gains);
  system.set_output_gain(decoded_gain(z, gain_offset_ + r));
  double* theta = system.singletons_data();
  const double L = params_.theta_limit;
  for (int l = 0; l < rules_; ++l) {
    const double v = z[theta_offset_ + l];
    theta[l] = std::isfinite(v) ? std::clamp(v, -L, L) : 0.0;
  }
}

fuzzy::TSSystem HarmonyEncoding::decode(const Eigen::Ref<const Eigen::VectorXd>& z) const {
  require(z.size() == dimension_, "harmony",
          "needs " + std::to_string(dimension_) + " values, got " + std::to_string(z.size()));
  const Eigen::VectorXd copy = z;
  return decode(copy.data());
}

control::AdaptiveFuzzyController HarmonyEncoding::decode_controller(
    const Eigen::Ref<const Eigen::VectorXd>& z, const control::AdaptiveFuzzyController& base) const {
  require(base.inputs() == inputs_, "base", "feeds its fuzzy system from other signals than this encoding");
  return control::AdaptiveFuzzyController(decode(z), base.error_dynamics(), base.inputs(), base.adaptation(),
                                          base.supervisory(), base.fuzzy_enabled(), base.name());
}

Eigen::VectorXd HarmonyEncoding::encode(const fuzzy::TSSystem& s) const {
  const int r = input_count();
  require(s.input_count() == r, "system",
          "has " + std::to_string(s.input_count()) + " inputs, the encoding " + std::to_string(r));
  const optim::Bounds& b = bounds_;
  Eigen::VectorXd z(dimension_);
  for (int i = 0; i < r; ++i) {
    const fuzzy::Partition& p = s.input(i);
    require(p.is_triangular() && p.size() == inner_ + 2, indexed("system.inputs", i),
            "needs a triangular partition of " + std::to_string(inner_ + 2) + " MFs");
    const std::vector<double> peaks = p.inner_peaks();
    for (int k = 0; k < inner_; ++k) {
      z[centre_offset_ + i * inner_ + k] = peaks[k];
      if (has_flags()) z[i * inner_ + k] = p.inner_flags()[k] >= 0.5 ? 1.0 : 0.0;
    }
  }
  auto enc = [&](double g) { return params_.log_gains ? std::log10(g) : g; };
  for (int i = 0; i < r; ++i) z[gain_offset_ + i] = enc(s.input_gains()[i]);
  require(s.output_gain() > 0.0, "system.output_gain", "must be > 0 to be encoded");
  z[gain_offset_ + r] = enc(s.output_gain());
  z.tail(rules_) = s.singletons();
  return z.cwiseMax(b.lower).cwiseMin(b.upper);
}

std::vector<int> HarmonyEncoding::mf_counts(const Eigen::Ref<const Eigen::VectorXd>& z) const {
  require(z.size() == dimension_, "harmony",
          "needs " + std::to_string(dimension_) + " values, got " + std::to_string(z.size()));
  std::vector<int> counts(input_count(), inner_ + 2);
  if (!has_flags()) return counts;
  for (int i = 0; i < input_count(); ++i) {
    int n = 2;
    for (int k = 0; k < inner_; ++k) n += z[i * inner_ + k] >= 0.5 ? 1 : 0;
    counts[i] = n;
  }
  return counts;
}

}  // namespace harmonav::design
