// harmonav::optim: harmony search (Geem, eq. 11-14), improved harmony search
// (Mahdavi et al., eq. 15-16) and the paper's DyHS (sect. 3.2, eq. 17).
#pragma once

#include "harmonav/optim/optimizer.hpp"

namespace harmonav::optim {

//! Harmony search as Geem proposed it (eq. 11-14): a memory of HMS harmonies; one
//! new harmony per iteration, each variable taken from the memory with probability
//! HMCR (eq. 13) and then pitch-adjusted with probability PAR by bw * U(-1, 1)
//! (eq. 14), otherwise drawn uniformly from its range; the new harmony replaces the
//! worst one of the memory when it is better.
struct HSParams : Termination {
  int memory_size{10};     //!< HMS
  double hmcr{0.9};        //!< harmony memory considering rate, in [0, 1]
  double par{0.3};         //!< pitch adjusting rate, in [0, 1]
  double bandwidth{0.01};  //!< bw as a fraction of each variable's range (upper - lower)
  void validate() const;
};

//! Improved harmony search (Mahdavi et al. 2007): PAR rises linearly (eq. 15) and
//! bw falls exponentially from bw_max to bw_min (eq. 16); HMCR fixed.
struct IHSParams : Termination {
  int memory_size{10};
  double hmcr{0.9};
  double par_min{0.35};
  double par_max{0.99};
  double bandwidth_min{1e-5};  //!< bw_min, fraction of each variable's range
  double bandwidth_max{1.0};   //!< bw_max, fraction of each variable's range
  void validate() const;
};

//! How DyHS merges the HMS new harmonies of an iteration into the memory.
enum class MergeRule {
  best_of_union,  //!< the best HMS of the HMS old and HMS new harmonies (default)
  pairwise,       //!< new harmony i replaces memory harmony i when it is better
};
std::string to_string(MergeRule m);
MergeRule merge_rule_from_string(const std::string& name);

//! DyHS (sect. 3.2, eq. 17): HMCR and PAR both rise linearly from min to max, bw is
//! fixed, and the whole memory is improvised every iteration: HMS new harmonies,
//! each improvised from the memory as it stood at the start of the iteration, are
//! evaluated as one batch and then merged (MergeRule).
//!
//! Defaults (docs/design.md, "DyHS defaults"): HMS 10 (the paper's), HMCR 0.95 -> 0.999,
//! PAR 0.1 -> 0.9, bw 1e-4 of each range, best of the union; chosen on seeds 100-104 of the
//! five test functions at dimension 30 and 50,000 evaluations (docs/benchmarks.md). A fixed
//! bw suits one budget: for a few thousand evaluations, paper() (bw 1e-2).
struct DyHSParams : Termination {
  int memory_size{10};     //!< HMS (the paper: 10)
  double hmcr_min{0.95};   //!< HMCR at g = 0 (eq. 17)
  double hmcr_max{0.999};  //!< HMCR at g = iter_max
  double par_min{0.1};
  double par_max{0.9};
  double bandwidth{1e-4};  //!< fixed bw, fraction of each variable's range
  MergeRule merge{MergeRule::best_of_union};
  void validate() const;
  //! The settings of the paper's design protocol (sect. 4.4): HMS 10, 200 improvisations; the
  //! paper states neither the rates nor bw: HMCR 0.7 -> 0.99, PAR 0.1 -> 0.9, bw 0.01 (the
  //! values its design protocol has always used here, fitted to its 2,000 evaluations).
  static DyHSParams paper();
};

class HS : public Optimizer {
 public:
  explicit HS(HSParams params = {});
  const HSParams& params() const noexcept { return params_; }
  std::string name() const override { return "HS"; }
  Result minimize(const Problem& problem, const RunOptions& run = {}) const override;
  int batch_size() const override { return 1; }
  int initial_size() const override { return params_.memory_size; }
  std::unique_ptr<Optimizer> clone() const override { return std::make_unique<HS>(*this); }

 private:
  HSParams params_;
};

class IHS : public Optimizer {
 public:
  explicit IHS(IHSParams params = {});
  const IHSParams& params() const noexcept { return params_; }
  std::string name() const override { return "IHS"; }
  Result minimize(const Problem& problem, const RunOptions& run = {}) const override;
  int batch_size() const override { return 1; }
  int initial_size() const override { return params_.memory_size; }
  std::unique_ptr<Optimizer> clone() const override { return std::make_unique<IHS>(*this); }
  //! eq. (15): PAR(g) and eq. (16): bw(g), for g = 1..iterations.
  double par_at(long g) const noexcept;
  double bandwidth_at(long g) const noexcept;

 private:
  IHSParams params_;
};

class DyHS : public Optimizer {
 public:
  explicit DyHS(DyHSParams params = {});
  const DyHSParams& params() const noexcept { return params_; }
  std::string name() const override { return "DyHS"; }
  Result minimize(const Problem& problem, const RunOptions& run = {}) const override;
  int batch_size() const override { return params_.memory_size; }
  int initial_size() const override { return params_.memory_size; }
  std::unique_ptr<Optimizer> clone() const override { return std::make_unique<DyHS>(*this); }
  //! eq. (17): HMCR(g) and PAR(g), for g = 1..iterations.
  double hmcr_at(long g) const noexcept;
  double par_at(long g) const noexcept;

 private:
  DyHSParams params_;
};

}  // namespace harmonav::optim
