// harmonav::design: controller design as an optim::Problem, with the hybrid
// strategies of sect. 3.3 (BA, HASBA-Con, HASBA-Pref).
#pragma once

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "harmonav/control/adaptive_controller.hpp"
#include "harmonav/design/encoding.hpp"
#include "harmonav/optim/optimizer.hpp"
#include "harmonav/sim/plant.hpp"
#include "harmonav/sim/reference.hpp"
#include "harmonav/sim/simulation.hpp"

namespace harmonav::design {

//! The strategies of sect. 3.3.
enum class Strategy {
  ba,    //!< the optimiser alone (DyHSBA, PSOBA, GABA): theta fixed during each simulation
  con,   //!< HASBA-Con: each candidate adapted by eq. 9 during its simulation, the adapted theta written back
  pref,  //!< HASBA-Pref: each candidate simulated with and without adaptation; the better one decides
};
std::string to_string(Strategy s);
Strategy strategy_from_string(const std::string& name);

//! One training reference with its simulation settings (t_final, dt, q0, ...).
struct TrainingCase {
  sim::Reference reference;
  sim::SimulationOptions options;
  double weight{1.0};  //!< the case's IAE counts this many times in the cost
};

//! The outcome of one candidate under one strategy.
struct CandidateEvaluation {
  double cost{0.0};          //!< what the optimiser sees
  double iae_fixed{0.0};     //!< sum of weighted IAE with theta fixed (NaN when not simulated)
  double iae_adaptive{0.0};  //!< sum of weighted IAE with eq. 9 on (NaN when not simulated)
  bool adapted{false};       //!< whether the harmony carries the adapted theta on
  Eigen::VectorXd theta;     //!< the singletons the harmony carries on
  long simulations{0};
};

//! Design of one controller: harmony -> controller -> simulations on the training
//! cases -> cost = sum of weighted IAE (eq. 11). Thread-safe: each thread evaluating a
//! batch takes a workspace of its own (a controller it decodes every candidate into, in
//! place, and the simulation's buffers) from a pool, so that cost() and evaluate()
//! allocate nothing once every thread has had one; the reference tables are built once
//! and shared.
class ControllerDesignProblem : public optim::Problem {
 public:
  //! `base` gives everything the harmony does not: error dynamics, input signals,
  //! adaptation gain nu and mode, supervisory settings. The plant's order must match.
  ControllerDesignProblem(control::AdaptiveFuzzyController base, sim::Plant plant, std::vector<TrainingCase> cases,
                          HarmonyEncoding encoding, Strategy strategy);

  const HarmonyEncoding& encoding() const noexcept { return encoding_; }
  Strategy strategy() const noexcept { return strategy_; }
  const control::AdaptiveFuzzyController& base() const noexcept { return base_; }
  const sim::Plant& plant() const noexcept { return plant_; }
  const std::vector<TrainingCase>& cases() const noexcept { return cases_; }
  //! The base controller as the design simulates it: adaptation on, |theta| <= theta_limit.
  const control::AdaptiveFuzzyController& adaptive_base() const noexcept { return adaptive_; }
  //! The same with adaptation off (theta fixed).
  const control::AdaptiveFuzzyController& fixed_base() const noexcept { return fixed_; }

  optim::Bounds bounds() const override { return encoding_.bounds(); }
  //! Costs without rewriting the candidates (the cost evaluate() would give).
  void cost(const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::Ref<Eigen::VectorXd> out) const override;
  //! The strategy: Con and Pref may write the adapted theta into the candidate.
  //! Returns the simulations spent counted as evaluations: BA and Con 1, Pref 2 per candidate.
  long evaluate(Eigen::Ref<Eigen::MatrixXd> X, Eigen::Ref<Eigen::VectorXd> out) const override;
  std::string name() const override;

  //! One candidate under `strategy`.
  CandidateEvaluation evaluate_candidate(const Eigen::Ref<const Eigen::VectorXd>& z, Strategy strategy) const;
  //! Sum of weighted IAE of a controller over the training cases. With adaptation on,
  //! theta is carried from one case to the next (the final theta is returned in theta_out).
  double training_iae(const control::AdaptiveFuzzyController& controller, Eigen::VectorXd* theta_out = nullptr,
                      long* simulations = nullptr) const;
  //! Simulations run so far by this problem (all threads).
  long simulations() const noexcept { return counter_->load(); }
  //! Makes workspaces until `count` are free: evaluations on up to `count` threads at once then
  //! allocate nothing from their first batch on (design_controller reserves one per thread).
  void reserve_workspaces(int count) const;

  struct Workspace;
  struct WorkspacePool;

 private:
  struct Outcome {
    double cost, iae_fixed, iae_adaptive;
    bool adapted;
    long simulations;
  };
  //! One candidate in a workspace; theta_out (rule_count() values, may be null) gets the
  //! adapted theta the harmony carries on when `adapted`.
  Outcome evaluate_in(Workspace& ws, const double* z, Strategy strategy, double* theta_out) const;
  //! training_iae in a workspace: with adaptation on, the final theta is left in the workspace.
  double training_iae_in(Workspace& ws, const control::AdaptiveFuzzyController& controller, long& simulations) const;
  void check_rows(Eigen::Index rows) const;
  std::unique_ptr<Workspace> new_workspace() const;
  control::AdaptiveFuzzyController base_, adaptive_, fixed_;
  sim::Plant plant_;
  std::vector<TrainingCase> cases_;
  std::vector<sim::ReferenceTable> tables_;
  HarmonyEncoding encoding_;
  Strategy strategy_;
  std::shared_ptr<std::atomic<long>> counter_;
  std::shared_ptr<WorkspacePool> pool_;
};

//! A designed controller.
struct DesignResult {
  control::AdaptiveFuzzyController controller;  //!< ready to use: adaptation on or off as decided below
  Eigen::VectorXd harmony;                      //!< the best harmony Z (with its carried-on theta)
  double cost{0.0};                             //!< the optimiser's best cost
  double training_iae{0.0};                     //!< the controller as delivered, re-simulated on the training cases
  bool adaptation_enabled{true};                //!< BA: off; Con: on; Pref: the better of the two on the training cases
  std::vector<int> mf_counts;                   //!< present MFs per input
  int active_rules{0};
  long simulations{0};  //!< simulations spent by the design (optimiser and final decision)
  optim::Result optimization;
};

//! Runs the optimiser on the problem and delivers the controller. Its metadata
//! (JSON object) records optimiser, strategy, structure, seed, cost and MF counts.
DesignResult design_controller(const ControllerDesignProblem& problem, const optim::Optimizer& optimizer,
                               const optim::RunOptions& run = {});

}  // namespace harmonav::design
