#include "harmonav/optim/harmony_search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "harmonav/error.hpp"
#include "harmonav/names.hpp"
#include "run.hpp"

namespace harmonav::optim {

namespace {

using harmonav::detail::to_text;

void check_rate(double v, const std::string& field) { require_in_range(v, 0.0, 1.0, field); }

void check_min_max(double lo, double hi, const std::string& lo_field, const std::string& hi_field) {
  require(lo <= hi, lo_field, "is " + to_text(lo) + ", above " + hi_field + " = " + to_text(hi));
}

//! A rate rising from name_min to name_max: both in [0, 1], min <= max.
void check_rate_range(double lo, double hi, const std::string& name) {
  check_rate(lo, name + "_min");
  check_rate(hi, name + "_max");
  check_min_max(lo, hi, name + "_min", name + "_max");
}

void check_memory(int hms) { require(hms >= 1, "memory_size", "must be >= 1, got " + std::to_string(hms)); }

//! The parameters of one improvisation step.
struct Step {
  double hmcr, par, bandwidth;
};

//! One new harmony from the memory HM (eq. 13-14), into z.
inline void improvise(const Eigen::MatrixXd& HM, int hms, const Step& s, const detail::Run& run, Rng& rng,
                      double* z) noexcept {
  const int d = run.dimension();
  const double* lo = run.bounds().lower.data();
  const double* hi = run.bounds().upper.data();
  const double* range = run.range().data();
  for (int j = 0; j < d; ++j) {
    double v;
    if (rng.uniform() < s.hmcr) {
      v = HM(j, static_cast<Eigen::Index>(rng.below(static_cast<std::uint64_t>(hms))));  // eq. (13), from memory
      if (rng.uniform() < s.par) {
        v += s.bandwidth * range[j] * (2.0 * rng.uniform() - 1.0);  // eq. (14): z + bw * ud(-1, 1)
        v = detail::clip(v, lo[j], hi[j]);
      }
    } else {
      v = lo[j] + range[j] * rng.uniform();  // eq. (13), anywhere in Z_j
    }
    z[j] = v;
  }
}

//! The harmony search family: HMS harmonies; `batch` new ones per iteration;
//! schedule(g) gives HMCR, PAR, bw of iteration g.
template <class Schedule>
Result harmony_search(const std::string& name, const Problem& problem, const Termination& term, const RunOptions& opt,
                      int hms, int batch, MergeRule merge, Schedule&& schedule) {
  detail::Run run(name, problem, term, opt);
  const int d = run.dimension();
  const double nan = std::numeric_limits<double>::quiet_NaN();

  // (ii) the initial memory, eq. (12)
  Eigen::MatrixXd HM(d, hms);
  Eigen::VectorXd cost(hms);
  for (int c = 0; c < hms; ++c) {
    Rng rng = run.candidate_rng();
    for (int j = 0; j < d; ++j) HM(j, c) = run.bounds().lower[j] + run.range()[j] * rng.uniform();
  }
  run.evaluate(HM, cost);
  auto best_index = [&] {
    Eigen::Index b = 0;
    for (Eigen::Index i = 1; i < cost.size(); ++i)
      if (cost[i] < cost[b]) b = i;
    return b;
  };
  bool stop = run.record(0, cost, cost[best_index()], IterationRecord{0, 0, 0, 0, 0, 0, nan, nan, nan, nan});

  Eigen::MatrixXd NEW(d, batch);
  Eigen::VectorXd new_cost(batch);
  Eigen::MatrixXd merged(d, hms);
  Eigen::VectorXd merged_cost(hms);
  std::vector<int> order(static_cast<std::size_t>(hms + batch));

  for (long g = 1; !stop; ++g) {
    const Step s = schedule(g);
    // (v) improvise; every harmony of this iteration from the memory as it stands now
    for (int c = 0; c < batch; ++c) {
      Rng rng = run.candidate_rng();
      improvise(HM, hms, s, run, rng, NEW.col(c).data());
    }
    run.evaluate(NEW, new_cost);
    // (vi) update the memory
    if (batch == 1) {
      Eigen::Index worst = 0;
      for (Eigen::Index i = 1; i < cost.size(); ++i)
        if (cost[i] > cost[worst]) worst = i;
      if (new_cost[0] < cost[worst]) {
        HM.col(worst) = NEW.col(0);
        cost[worst] = new_cost[0];
      }
    } else if (merge == MergeRule::pairwise) {
      for (int c = 0; c < batch; ++c) {
        const int i = c % hms;
        if (new_cost[c] < cost[i]) {
          HM.col(i) = NEW.col(c);
          cost[i] = new_cost[c];
        }
      }
    } else {
      // best HMS of the union; ties prefer the harmony already in memory
      std::iota(order.begin(), order.end(), 0);
      auto value = [&](int k) { return k < hms ? cost[k] : new_cost[k - hms]; };
      std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return value(a) < value(b); });
      for (int i = 0; i < hms; ++i) {
        const int k = order[static_cast<std::size_t>(i)];
        merged.col(i) = k < hms ? HM.col(k) : NEW.col(k - hms);
        merged_cost[i] = value(k);
      }
      HM.swap(merged);
      cost.swap(merged_cost);
    }
    stop = run.record(g, cost, cost[best_index()], IterationRecord{0, 0, 0, 0, 0, 0, s.hmcr, s.par, s.bandwidth, nan});
  }
  const Eigen::Index b = best_index();
  return run.finish(HM, cost, HM.col(b), cost[b]);
}

}  // namespace

namespace {
constexpr NameTable<MergeRule, 2> merge_rule_names{
    {{{MergeRule::best_of_union, "best_of_union"}, {MergeRule::pairwise, "pairwise"}}}};
}  // namespace

std::string to_string(MergeRule v) { return merge_rule_names.name(v); }

MergeRule merge_rule_from_string(const std::string& name) {
  return merge_rule_names.parse(name, "merge", "merge rule");
}

// ------------------------------------------------------------------ HS

void HSParams::validate() const {
  Termination::validate();
  check_memory(memory_size);
  check_rate(hmcr, "hmcr");
  check_rate(par, "par");
  require_non_negative(bandwidth, "bandwidth");
}

HS::HS(HSParams params) : params_(params) { params_.validate(); }

Result HS::minimize(const Problem& problem, const RunOptions& run) const {
  const Step s{params_.hmcr, params_.par, params_.bandwidth};
  return harmony_search("HS", problem, params_, run, params_.memory_size, 1, MergeRule::best_of_union,
                        [&](long) { return s; });
}

// ------------------------------------------------------------------ IHS

void IHSParams::validate() const {
  Termination::validate();
  check_memory(memory_size);
  check_rate(hmcr, "hmcr");
  check_rate_range(par_min, par_max, "par");
  require_positive(bandwidth_min, "bandwidth_min");
  require_positive(bandwidth_max, "bandwidth_max");
  check_min_max(bandwidth_min, bandwidth_max, "bandwidth_min", "bandwidth_max");
}

IHS::IHS(IHSParams params) : params_(params) { params_.validate(); }

double IHS::par_at(long g) const noexcept {
  return detail::linear(params_.par_min, params_.par_max, g, params_.iterations);  // eq. (15)
}

double IHS::bandwidth_at(long g) const noexcept {
  // eq. (16): bw(g) = bw_max exp(c g), c = ln(bw_min / bw_max) / iter_max
  const double c = std::log(params_.bandwidth_min / params_.bandwidth_max) / static_cast<double>(params_.iterations);
  return params_.bandwidth_max * std::exp(c * static_cast<double>(g));
}

Result IHS::minimize(const Problem& problem, const RunOptions& run) const {
  return harmony_search("IHS", problem, params_, run, params_.memory_size, 1, MergeRule::best_of_union, [&](long g) {
    return Step{params_.hmcr, par_at(g), bandwidth_at(g)};
  });
}

// ------------------------------------------------------------------ DyHS

void DyHSParams::validate() const {
  Termination::validate();
  check_memory(memory_size);
  check_rate_range(hmcr_min, hmcr_max, "hmcr");
  check_rate_range(par_min, par_max, "par");
  require_non_negative(bandwidth, "bandwidth");
}

DyHSParams DyHSParams::paper() {
  DyHSParams p;
  p.memory_size = 10;
  p.iterations = 200;
  p.hmcr_min = 0.7;
  p.hmcr_max = 0.99;
  p.par_min = 0.1;
  p.par_max = 0.9;
  p.bandwidth = 0.01;
  p.merge = MergeRule::best_of_union;
  return p;
}

DyHS::DyHS(DyHSParams params) : params_(params) { params_.validate(); }

double DyHS::hmcr_at(long g) const noexcept {
  return detail::linear(params_.hmcr_min, params_.hmcr_max, g, params_.iterations);  // eq. (17)
}

double DyHS::par_at(long g) const noexcept {
  return detail::linear(params_.par_min, params_.par_max, g, params_.iterations);  // eq. (17)
}

Result DyHS::minimize(const Problem& problem, const RunOptions& run) const {
  return harmony_search("DyHS", problem, params_, run, params_.memory_size, params_.memory_size, params_.merge,
                        [&](long g) {
                          return Step{hmcr_at(g), par_at(g), params_.bandwidth};
                        });
}

}  // namespace harmonav::optim
