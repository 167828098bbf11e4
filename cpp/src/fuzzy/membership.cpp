#include "harmonav/fuzzy/membership.hpp"

#include <algorithm>
#include <cmath>

#include "harmonav/error.hpp"
#include "harmonav/names.hpp"

namespace harmonav::fuzzy {

namespace {
constexpr NameTable<MFType, 3> m_f_type_names{
    {{{MFType::triangle, "triangle"}, {MFType::gaussian, "gaussian"}, {MFType::sigmoid, "sigmoid"}}}};
}  // namespace

std::string to_string(MFType v) { return m_f_type_names.name(v); }

MFType mf_type_from_string(const std::string& name) {
  return m_f_type_names.parse(name, "type", "membership function");
}

MembershipFunction MembershipFunction::triangle(double a, double b, double c) {
  require_finite(a, "a");
  require_finite(b, "b");
  require_finite(c, "c");
  require(a <= b && b <= c && a < c, "triangle",
          "needs a <= b <= c and a < c, got (" + detail::to_text(a) + ", " + detail::to_text(b) + ", " +
              detail::to_text(c) + ")");
  return MembershipFunction(MFType::triangle, {a, b, c});
}

MembershipFunction MembershipFunction::gaussian(double center, double sigma) {
  require_finite(center, "center");
  require_positive(sigma, "sigma");
  return MembershipFunction(MFType::gaussian, {center, sigma, 0.0});
}

MembershipFunction MembershipFunction::sigmoid(double slope, double center) {
  require_finite(slope, "slope");
  require_finite(center, "center");
  require(slope != 0.0, "slope", "must be non-zero");
  return MembershipFunction(MFType::sigmoid, {slope, center, 0.0});
}

double MembershipFunction::operator()(double x) const noexcept {
  switch (type_) {
    case MFType::triangle: {
      const double a = p_[0], b = p_[1], c = p_[2];
      if (x < a || x > c) return 0.0;
      if (x < b) return (x - a) / (b - a);
      if (x > b) return (c - x) / (c - b);
      return 1.0;
    }
    case MFType::gaussian: {
      const double z = (x - p_[0]) / p_[1];
      return std::exp(-0.5 * z * z);
    }
    case MFType::sigmoid:
      return 1.0 / (1.0 + std::exp(-p_[0] * (x - p_[1])));
  }
  return 0.0;
}

// ------------------------------------------------------------------ Partition

Partition Partition::triangular(std::vector<double> inner_peaks, std::vector<double> inner_flags) {
  require(inner_peaks.size() + 2 <= static_cast<std::size_t>(kMaxMfsPerInput), "inner_peaks",
          std::to_string(inner_peaks.size()) + " inner peaks make more than the limit of " +
              std::to_string(kMaxMfsPerInput) + " MFs per input");
  if (inner_flags.empty()) inner_flags.assign(inner_peaks.size(), 1.0);
  require(inner_flags.size() == inner_peaks.size(), "inner_flags",
          "needs one flag per inner peak: " + std::to_string(inner_peaks.size()) + " peaks, " +
              std::to_string(inner_flags.size()) + " flags");
  Partition p;
  p.assign_triangular(inner_peaks.data(), inner_flags.data(), static_cast<int>(inner_peaks.size()));
  return p;
}

void Partition::assign_triangular(const double* inner_peaks, const double* inner_flags, int inner) {
  // Checked before anything changes; the messages are built only on failure (this runs once per
  // candidate in a design).
  double previous = -1.0;
  for (int j = 0; j < inner; ++j) {
    const double v = inner_peaks[j];
    if (!std::isfinite(v)) throw ConfigError(indexed("inner_peaks", j), "must be finite, got " + detail::to_text(v));
    if (!(v > -1.0 && v < 1.0))
      throw ConfigError(indexed("inner_peaks", j), "must lie strictly inside (-1, 1), got " + detail::to_text(v));
    if (!(v > previous))
      throw ConfigError(indexed("inner_peaks", j), "peaks must be strictly increasing, got " + detail::to_text(v) +
                                                       " after " + detail::to_text(previous));
    previous = v;
    const double f = inner_flags ? inner_flags[j] : 1.0;
    if (!std::isfinite(f)) throw ConfigError(indexed("inner_flags", j), "must be finite, got " + detail::to_text(f));
  }
  triangular_ = true;
  size_ = inner + 2;
  functions_.clear();
  peaks_.resize(static_cast<std::size_t>(size_));
  peaks_[0] = -1.0;
  std::copy(inner_peaks, inner_peaks + inner, peaks_.begin() + 1);
  peaks_[static_cast<std::size_t>(size_) - 1] = 1.0;
  if (inner_flags)
    inner_flags_.assign(inner_flags, inner_flags + inner);
  else
    inner_flags_.assign(static_cast<std::size_t>(inner), 1.0);
  index_active();
}

void Partition::index_active() {
  active_index_.clear();
  active_peak_.clear();
  inv_gap_.clear();
  active_index_.reserve(static_cast<std::size_t>(size_));
  active_peak_.reserve(static_cast<std::size_t>(size_));
  inv_gap_.reserve(static_cast<std::size_t>(size_));
  for (int j = 0; j < size_; ++j) {
    const bool present = (j == 0 || j == size_ - 1) || inner_flags_[j - 1] >= 0.5;
    if (present) {
      active_index_.push_back(j);
      active_peak_.push_back(peaks_[j]);
    }
  }
  for (std::size_t i = 0; i + 1 < active_peak_.size(); ++i)
    inv_gap_.push_back(1.0 / (active_peak_[i + 1] - active_peak_[i]));
}

Partition Partition::uniform(int mf_count) {
  require(mf_count >= 2 && mf_count <= kMaxMfsPerInput, "mf_count",
          "must lie in [2, " + std::to_string(kMaxMfsPerInput) + "] (MFs per input), got " + std::to_string(mf_count));
  std::vector<double> inner;
  for (int j = 1; j + 1 < mf_count; ++j) inner.push_back(-1.0 + 2.0 * j / (mf_count - 1));
  return triangular(std::move(inner));
}

Partition Partition::from_functions(std::vector<MembershipFunction> functions) {
  require(!functions.empty(), "functions", "needs at least one membership function");
  require(functions.size() <= static_cast<std::size_t>(kMaxMfsPerInput), "functions",
          std::to_string(functions.size()) + " MFs, more than the limit of " + std::to_string(kMaxMfsPerInput) +
              " per input");
  Partition p;
  p.triangular_ = false;
  p.size_ = static_cast<int>(functions.size());
  p.functions_ = std::move(functions);
  for (int j = 0; j < p.size_; ++j) p.active_index_.push_back(j);
  return p;
}

bool Partition::active(int j) const {
  require(j >= 0 && j < size_, "mf", "index " + std::to_string(j) + " out of range [0, " + std::to_string(size_) + ")");
  if (!triangular_ || j == 0 || j == size_ - 1) return true;
  return inner_flags_[j - 1] >= 0.5;
}

std::vector<double> Partition::inner_peaks() const {
  if (!triangular_) return {};
  return std::vector<double>(peaks_.begin() + 1, peaks_.end() - 1);
}

std::array<double, 3> Partition::support(int j) const {
  require(triangular_, "support", "only triangular partitions have supports from neighbours");
  require(j >= 0 && j < size_, "mf", "index " + std::to_string(j) + " out of range");
  const double peak = peaks_[j];
  double left = -1.0, right = 1.0;
  for (int i = j - 1; i >= 0; --i)
    if (active(i)) {
      left = peaks_[i];
      break;
    }
  for (int i = j + 1; i < size_; ++i)
    if (active(i)) {
      right = peaks_[i];
      break;
    }
  if (j == 0) left = -1.0;
  if (j == size_ - 1) right = 1.0;
  return {left, peak, right};
}

double Partition::membership(int j, double x) const noexcept {
  if (j < 0 || j >= size_) return 0.0;
  if (!triangular_) return functions_[j](x);
  int index[2];
  double degree[2];
  const int n = fire(x, index, degree);
  for (int i = 0; i < n; ++i)
    if (index[i] == j) return degree[i];
  return 0.0;
}

int Partition::fire(double x, int* index, double* degree) const noexcept {
  if (!std::isfinite(x)) return -1;
  if (!triangular_) {
    int n = 0;
    for (int j = 0; j < size_; ++j) {
      const double mu = functions_[j](x);
      if (mu > 0.0) {
        index[n] = j;
        degree[n] = mu;
        ++n;
      }
    }
    return n;
  }
  // Saturate, then find the present peaks that bracket x.
  if (x <= -1.0) {
    index[0] = 0;
    degree[0] = 1.0;
    return 1;
  }
  if (x >= 1.0) {
    index[0] = size_ - 1;
    degree[0] = 1.0;
    return 1;
  }
  const int last = static_cast<int>(active_peak_.size()) - 1;
  int i = 0;
  while (i < last - 1 && x >= active_peak_[i + 1]) ++i;
  // now active_peak_[i] <= x < active_peak_[i + 1]
  const double right = (x - active_peak_[i]) * inv_gap_[i];
  if (right <= 0.0) {
    index[0] = active_index_[i];
    degree[0] = 1.0;
    return 1;
  }
  index[0] = active_index_[i];
  degree[0] = 1.0 - right;
  index[1] = active_index_[i + 1];
  degree[1] = right;
  return 2;
}

bool Partition::operator==(const Partition& o) const noexcept {
  return triangular_ == o.triangular_ && size_ == o.size_ && peaks_ == o.peaks_ && inner_flags_ == o.inner_flags_ &&
         functions_ == o.functions_;
}

}  // namespace harmonav::fuzzy
