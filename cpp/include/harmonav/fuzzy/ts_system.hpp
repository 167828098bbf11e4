// harmonav::fuzzy: zero-order Takagi-Sugeno fuzzy system (eq. 7).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "harmonav/fuzzy/membership.hpp"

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
  const Eigen::VectorXd& input_gains() const noexcept { return gains_; }
  double output_gain() const noexcept { return output_gain_; }

  //! Whether rule l can fire (every antecedent MF present).
  bool rule_active(int rule) const;
  //! The antecedent MF index of rule l for each input.
  std::vector<int> rule_antecedents(int rule) const;
  //! The rule with the given antecedent MF indices.
  int rule_index(const std::vector<int>& mf_indices) const;

  //! A reusable Firing with room for the most rules that can fire at once.
  Firing make_firing() const;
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
  std::vector<Partition> inputs_;
  Eigen::VectorXd theta_;
  Eigen::VectorXd gains_;
  double output_gain_{1.0};
  int rule_count_{1};
  std::vector<int> stride_;
  int max_fired_{1};
};

}  // namespace harmonav::fuzzy
