// harmonav::sim: candidate controller simulation (Algorithm 1) and the IAE (eq. 11).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "harmonav/control/adaptive_controller.hpp"
#include "harmonav/sim/plant.hpp"
#include "harmonav/sim/reference.hpp"
#include "harmonav/sim/rk4.hpp"

namespace harmonav::sim {

//! The most memory the traces of one simulation may take (record=true), checked before they are allocated.
constexpr double kMaxTraceBytes = 1024.0 * 1024.0 * 1024.0;  //!< [bytes]

struct SimulationOptions {
  double t_final{100.0};         //!< plant simulation time PST [s]
  double dt{1.0};                //!< sampling time Delta t [s]
  int substeps{1};               //!< RK4 steps per sampling step
  bool record{false};            //!< keep the traces
  Eigen::VectorXd q0;            //!< initial plant state (n values; empty: zeros)
  double divergence_bound{1e9};  //!< |q_i| above this stops the run as diverged
  void validate() const;
  long steps() const;  //!< number of sampling steps N = PST / dt
};

//! Every signal at the sampling instants t_k = k dt, k = 0..N (rows).
struct Traces {
  Eigen::VectorXd t;
  Eigen::MatrixXd r;  //!< r_m and its n derivatives (N+1 x n+1)
  Eigen::MatrixXd q;  //!< plant state (N+1 x n)
  Eigen::VectorXd e;  //!< tracking error r_m - q
  Eigen::VectorXd u;  //!< control applied over [t_k, t_k+1)
  Eigen::VectorXd u_c;
  Eigen::VectorXd u_s;
  Eigen::VectorXd v_e;    //!< V_e = e^T P e / 2
  Eigen::MatrixXd theta;  //!< singletons at t_k (N+1 x rules)
};

struct SimulationResult {
  //! eq. (11): IAE = sum_{k=0}^{N} |e(t_k)| dt; infinity when the run diverged.
  double iae{0.0};
  bool diverged{false};
  long diverged_step{-1};  //!< sampling step at which the run was stopped, -1 when it did not diverge
  long steps{0};           //!< sampling steps simulated
  Eigen::VectorXd theta;   //!< the singletons at the end (adapted)
  std::optional<Traces> traces;
};

//! The outcome of a simulation without traces (simulate_into).
struct SimulationSummary {
  double iae{0.0};  //!< eq. (11); infinity when the run diverged
  bool diverged{false};
  long diverged_step{-1};
  long steps{0};
};

//! Buffers of simulate_into, reused from one simulation to the next: once a workspace has
//! run a simulation of a given size (plant order, rules), later ones allocate nothing.
//! One per thread.
class SimulationWorkspace {
 public:
  //! The singletons at the end of the last simulation (adapted), rule_count() values.
  const double* theta() const noexcept { return theta_.data(); }
  int rule_count() const noexcept { return static_cast<int>(theta_.size()); }

 private:
  friend struct WorkspaceAccess;
  std::vector<double> state_, theta_, row_;
  Rk4Scratch rk4_;
  control::ControllerWorkspace controller_;
};

//! Algorithm 1: simulates `controller` on `plant` tracking `reference` for
//! options.t_final seconds and returns the IAE (eq. 11). The reference is evaluated at
//! each sampling instant as it is reached (no table is built first). The controller's
//! adaptation mode decides how eq. 9 is integrated: per_step (control held over
//! each sampling step, theta updated once per step) or continuous (control and
//! theta inside every RK4 stage). Never hangs: a run whose state leaves the
//! divergence bound or becomes NaN stops with iae = inf.
SimulationResult simulate(const control::AdaptiveFuzzyController& controller, const Plant& plant,
                          const Reference& reference, const SimulationOptions& options = {});
//! The same on a precomputed reference table (points_per_step 1 for per_step
//! controllers, 2 * substeps for continuous ones).
SimulationResult simulate(const control::AdaptiveFuzzyController& controller, const Plant& plant,
                          const ReferenceTable& reference, const SimulationOptions& options = {});
//! Algorithm 1 into a workspace, for loops that simulate many times (a design): no traces
//! (options.record is ignored), the final theta in ws.theta(). theta0: the singletons to
//! start from (rule_count() values; nullptr: the controller's own). The reference is
//! evaluated step by step, with the arithmetic of a ReferenceTable (the same results);
//! a reference that is not finite at a sampling instant reached throws ConfigError.
SimulationSummary simulate_into(SimulationWorkspace& ws, const control::AdaptiveFuzzyController& controller,
                                const Plant& plant, const Reference& reference, const SimulationOptions& options,
                                const double* theta0 = nullptr);
//! The same on a precomputed table.
SimulationSummary simulate_into(SimulationWorkspace& ws, const control::AdaptiveFuzzyController& controller,
                                const Plant& plant, const ReferenceTable& reference, const SimulationOptions& options,
                                const double* theta0 = nullptr);
//! The table a simulation needs.
ReferenceTable make_reference_table(const control::AdaptiveFuzzyController& controller, const Reference& reference,
                                    const SimulationOptions& options);

//! The plant under the ideal control u* of eq. 5 (f and b known), for comparison;
//! traces have u_c = u*, u_s = 0, theta empty.
SimulationResult simulate_ideal(const Plant& plant, const Eigen::VectorXd& k, const Reference& reference,
                                const SimulationOptions& options = {});

}  // namespace harmonav::sim
