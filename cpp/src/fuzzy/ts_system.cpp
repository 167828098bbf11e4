#include "harmonav/fuzzy/ts_system.hpp"

#include <cmath>
#include <limits>

#include "harmonav/error.hpp"

namespace harmonav::fuzzy {

TSSystem::TSSystem(std::vector<Partition> inputs, Eigen::VectorXd singletons, Eigen::VectorXd input_gains,
                   double output_gain)
    : inputs_(std::move(inputs)), gains_(std::move(input_gains)), output_gain_(output_gain) {
  require(!inputs_.empty(), "inputs", "a fuzzy system needs at least one input");
  require(inputs_.size() <= static_cast<std::size_t>(kMaxInputs), "inputs",
          "at most " + std::to_string(kMaxInputs) + " inputs, got " + std::to_string(inputs_.size()));
  const int r = input_count();
  stride_.assign(r, 1);
  long rules = 1;
  max_fired_ = 1;
  for (int i = r - 1; i >= 0; --i) {
    stride_[i] = static_cast<int>(rules);
    rules *= inputs_[i].size();
    max_fired_ *= inputs_[i].max_fired();
    require(rules <= kMaxRules, "inputs",
            "the complete rule base would have more than the limit of " + std::to_string(kMaxRules) + " rules");
  }
  rule_count_ = static_cast<int>(rules);
  all_triangular_ = true;
  for (const auto& p : inputs_) all_triangular_ = all_triangular_ && p.is_triangular();
  if (gains_.size() == 0) gains_ = Eigen::VectorXd::Ones(r);
  require(gains_.size() == r, "input_gains",
          "needs one gain per input: " + std::to_string(r) + " inputs, " + std::to_string(gains_.size()) + " gains");
  for (int i = 0; i < r; ++i) require_positive(gains_[i], indexed("input_gains", i));
  require_finite(output_gain_, "output_gain");
  require(output_gain_ != 0.0, "output_gain", "must be non-zero");
  set_singletons(singletons);
}

const Partition& TSSystem::input(int i) const {
  if (i < 0 || i >= input_count()) throw ConfigError("input", "index " + std::to_string(i) + " out of range");
  return inputs_[i];
}

void TSSystem::set_singletons(const Eigen::Ref<const Eigen::VectorXd>& theta) {
  require(theta.size() == rule_count_, "singletons",
          "needs one singleton per rule: " + std::to_string(rule_count_) + " rules, " + std::to_string(theta.size()) +
              " singletons");
  for (Eigen::Index l = 0; l < theta.size(); ++l) require_finite(theta[l], indexed("singletons", l));
  theta_ = theta;
}

void TSSystem::assign_singletons(const double* theta) {
  for (int l = 0; l < rule_count_; ++l)
    if (!std::isfinite(theta[l]))
      throw ConfigError(indexed("singletons", l), "must be finite, got " + detail::to_text(theta[l]));
  std::copy(theta, theta + rule_count_, theta_.data());
}

void TSSystem::set_input_gains(const double* gains) {
  for (int i = 0; i < input_count(); ++i)
    if (!(std::isfinite(gains[i]) && gains[i] > 0.0))
      throw ConfigError(indexed("input_gains", i), "must be finite and > 0, got " + detail::to_text(gains[i]));
  std::copy(gains, gains + input_count(), gains_.data());
}

void TSSystem::set_output_gain(double gain) {
  if (!std::isfinite(gain) || gain == 0.0)
    throw ConfigError("output_gain", "must be finite and non-zero, got " + detail::to_text(gain));
  output_gain_ = gain;
}

void TSSystem::assign_triangular_input(int i, const double* inner_peaks, const double* inner_flags) {
  if (i < 0 || i >= input_count()) throw ConfigError("input", "index " + std::to_string(i) + " out of range");
  Partition& p = inputs_[static_cast<std::size_t>(i)];
  if (!p.is_triangular()) throw ConfigError(indexed("inputs", i), "is not a triangular partition");
  p.assign_triangular(inner_peaks, inner_flags, p.size() - 2);
}

int TSSystem::active_rule_count() const noexcept {
  int n = 1;
  for (const auto& p : inputs_) n *= p.active_count();
  return n;
}

bool TSSystem::rule_active(int rule) const {
  const auto mfs = rule_antecedents(rule);
  for (int i = 0; i < input_count(); ++i)
    if (!inputs_[i].active(mfs[i])) return false;
  return true;
}

std::vector<int> TSSystem::rule_antecedents(int rule) const {
  require(rule >= 0 && rule < rule_count_, "rule", "index " + std::to_string(rule) + " out of range");
  std::vector<int> mfs(input_count());
  for (int i = 0; i < input_count(); ++i) {
    mfs[i] = rule / stride_[i];
    rule %= stride_[i];
  }
  return mfs;
}

int TSSystem::rule_index(const std::vector<int>& mf_indices) const {
  require(static_cast<int>(mf_indices.size()) == input_count(), "mf_indices", "needs one MF index per input");
  int rule = 0;
  for (int i = 0; i < input_count(); ++i) {
    require(mf_indices[i] >= 0 && mf_indices[i] < inputs_[i].size(), indexed("mf_indices", i), "out of range");
    rule += mf_indices[i] * stride_[i];
  }
  return rule;
}

Firing TSSystem::make_firing() const {
  Firing f;
  prepare_firing(f);
  return f;
}

void TSSystem::prepare_firing(Firing& f) const {
  f.count = 0;
  f.rule.resize(static_cast<std::size_t>(max_fired_));
  f.xi.resize(static_cast<std::size_t>(max_fired_));
  int scratch = 0;
  for (const auto& p : inputs_) scratch += p.max_fired();
  f.mf_index.resize(static_cast<std::size_t>(scratch));
  f.mf_degree.resize(static_cast<std::size_t>(scratch));
  f.mf_count.resize(inputs_.size());
}

int TSSystem::fire_general(const double* x, Firing& f) const noexcept {
  const int r = input_count();
  // Memberships of each input.
  int offset = 0;
  for (int i = 0; i < r; ++i) {
    const int n = inputs_[i].fire(gains_[i] * x[i], &f.mf_index[offset], &f.mf_degree[offset]);
    if (n < 0) {
      f.count = 0;
      return -1;
    }
    f.mf_count[i] = n;
    offset += inputs_[i].max_fired();
  }
  // Product t-norm over the tensor grid of fired MFs.
  int count = 1;
  f.rule[0] = 0;
  f.xi[0] = 1.0;
  offset = 0;
  for (int i = 0; i < r; ++i) {
    const int n = f.mf_count[i];
    const int* idx = &f.mf_index[offset];
    const double* mu = &f.mf_degree[offset];
    if (n == 1) {
      const int add = idx[0] * stride_[i];
      for (int k = 0; k < count; ++k) {
        f.rule[k] += add;
        f.xi[k] *= mu[0];
      }
    } else {
      // expand backwards so that entries are not overwritten before use
      for (int k = count - 1; k >= 0; --k) {
        const int base = f.rule[k];
        const double w = f.xi[k];
        for (int j = n - 1; j >= 0; --j) {
          f.rule[k * n + j] = base + idx[j] * stride_[i];
          f.xi[k * n + j] = w * mu[j];
        }
      }
      count *= n;
    }
    offset += inputs_[i].max_fired();
    if (count == 0) break;
  }
  double sum = 0.0;
  for (int k = 0; k < count; ++k) sum += f.xi[k];
  if (!(sum > 0.0) || !std::isfinite(sum)) {
    f.count = 0;
    return 0;
  }
  const double inv = 1.0 / sum;
  for (int k = 0; k < count; ++k) f.xi[k] *= inv;
  f.count = count;
  return count;
}

double TSSystem::evaluate(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  require(x.size() == input_count(), "x",
          "needs " + std::to_string(input_count()) + " inputs, got " + std::to_string(x.size()));
  Firing f = make_firing();
  Eigen::VectorXd xc = x;
  return evaluate(xc.data(), f);
}

double TSSystem::evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> xi) const {
  require(x.size() == input_count(), "x",
          "needs " + std::to_string(input_count()) + " inputs, got " + std::to_string(x.size()));
  require(xi.size() == rule_count_, "xi", "needs room for " + std::to_string(rule_count_) + " rules");
  Firing f = make_firing();
  Eigen::VectorXd xc = x;
  const double u = evaluate(xc.data(), f);
  xi.setZero();
  for (int k = 0; k < f.count; ++k) xi[f.rule[k]] += f.xi[k];
  return u;
}

bool TSSystem::operator==(const TSSystem& o) const noexcept {
  return inputs_ == o.inputs_ && theta_ == o.theta_ && gains_ == o.gains_ && output_gain_ == o.output_gain_;
}

}  // namespace harmonav::fuzzy
