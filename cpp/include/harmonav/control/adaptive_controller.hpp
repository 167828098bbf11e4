// harmonav::control: the stable adaptive fuzzy tracking controller (sect. 2, eq. 5-9).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "harmonav/control/error_dynamics.hpp"
#include "harmonav/fuzzy/ts_system.hpp"

namespace harmonav::control {

//! Which signal feeds one input of the fuzzy system.
enum class Signal {
  state,      //!< q^(d), a plant state (d < n)
  error,      //!< e^(d) = r_m^(d) - q^(d) (d < n)
  reference,  //!< r_m^(d), the reference or one of its derivatives (d <= n)
};
std::string to_string(Signal s);
Signal signal_from_string(const std::string& name);  //!< throws ConfigError

struct InputSource {
  Signal signal{Signal::error};
  int derivative{0};
  bool operator==(const InputSource& o) const noexcept { return signal == o.signal && derivative == o.derivative; }
};

//! How the adaptation law of eq. 9 is integrated.
enum class AdaptationMode {
  per_step,    //!< once per sampling step, Euler, with the control held over the step (Algorithm 1)
  continuous,  //!< theta integrated with the plant inside every RK4 stage, the control re-evaluated at each stage
               //!< (Wang)
};
std::string to_string(AdaptationMode m);
AdaptationMode adaptation_mode_from_string(const std::string& name);

//! eq. (9): theta' = nu e^T p_n xi
struct AdaptationParams {
  bool enabled{true};
  double gain{0.01};  //!< nu > 0, the adaptation gain
  AdaptationMode mode{AdaptationMode::per_step};
  //! |theta_l| is kept below this bound (projection by clipping); infinity: no bound.
  double theta_bound{std::numeric_limits<double>::infinity()};
  void validate() const;
};

//! eq. (8): u_s = I* sgn(e^T P b_c) [ |u_c| + (f^U + |r_m^(n)| + |k^T e|) / b_L ]
struct SupervisoryParams {
  bool enabled{true};
  double v_bar{1.0};    //!< the bound V-bar on V_e above which u_s acts (I* = 1)
  double f_upper{0.0};  //!< f^U >= |f(q)|
  double b_lower{1.0};  //!< 0 < b_L <= b
  void validate() const;
};

//! The values of one control evaluation.
struct ControlSignal {
  double u{0.0};    //!< u = u_c + u_s (eq. 6)
  double u_c{0.0};  //!< fuzzy control (eq. 7)
  double u_s{0.0};  //!< supervisory control (eq. 8)
  double v_e{0.0};  //!< V_e = e^T P e / 2
  double e{0.0};    //!< tracking error e = r_m - q
  double ep{0.0};   //!< e^T p_n, the scalar driving eq. 9
  bool ok{false};   //!< false when an input was not finite (u is then 0)
};

//! Scratch space for evaluations; one per thread.
struct ControllerWorkspace {
  fuzzy::Firing firing;
  std::vector<double> e;
  std::vector<double> x;
};

//! u = u_c(x | theta) + u_s(q) with theta adapted by eq. 9.
//!
//! The controller keeps a working copy of theta (its state), initialised from
//! the fuzzy system's singletons; `reset()` restores it.
class AdaptiveFuzzyController {
 public:
  AdaptiveFuzzyController(fuzzy::TSSystem fuzzy, ErrorDynamics error_dynamics, std::vector<InputSource> inputs,
                          AdaptationParams adaptation = {}, SupervisoryParams supervisory = {},
                          bool fuzzy_enabled = true, std::string name = {});

  int order() const noexcept { return dynamics_.order(); }
  const fuzzy::TSSystem& fuzzy() const noexcept { return fuzzy_; }
  const ErrorDynamics& error_dynamics() const noexcept { return dynamics_; }
  const std::vector<InputSource>& inputs() const noexcept { return inputs_; }
  const AdaptationParams& adaptation() const noexcept { return adaptation_; }
  const SupervisoryParams& supervisory() const noexcept { return supervisory_; }
  bool fuzzy_enabled() const noexcept { return fuzzy_enabled_; }
  const std::string& name() const noexcept { return name_; }
  //! Free-form JSON object text kept with the controller (design settings, scores, ...),
  //! compact and with sorted keys.
  const std::string& metadata() const noexcept { return metadata_; }
  //! Throws ConfigError("metadata", ...) unless the text is a JSON object (harmonav/json.hpp rules).
  void set_metadata(const std::string& json_object);

  //! Copies with one part changed (the rest as is).
  AdaptiveFuzzyController with_adaptation(AdaptationParams p) const;
  AdaptiveFuzzyController with_supervisory(SupervisoryParams p) const;
  AdaptiveFuzzyController with_fuzzy_enabled(bool enabled) const;
  AdaptiveFuzzyController with_singletons(const Eigen::Ref<const Eigen::VectorXd>& theta) const;

  ControllerWorkspace make_workspace() const;
  //! Sizes ws for this controller (no allocation when it held as much before).
  void prepare_workspace(ControllerWorkspace& ws) const;

  //! The control law at one instant. q: n plant states; r: r_m and its first n
  //! derivatives (n + 1 values); theta: rule_count() singletons. Fills ws.firing
  //! with the fired rules for a following adapt(). Never throws.
  ControlSignal evaluate(const double* q, const double* r, const double* theta, ControllerWorkspace& ws) const noexcept;
  //! evaluate() for a controller of order N (order() == N), or of any order (N = 0).
  template <int N>
  ControlSignal evaluate_order(const double* q, const double* r, const double* theta,
                               ControllerWorkspace& ws) const noexcept;

  //! eq. (9) over a step: theta_l += scale * nu * ep * xi_l for the rules fired in
  //! the last evaluate() on ws, then the projection. No-op when adaptation is off.
  void adapt(const ControlSignal& s, const ControllerWorkspace& ws, double scale, double* theta) const noexcept;

  //! theta' of eq. 9 into rate (rule_count() values, zero where no rule fired).
  void theta_rate(const ControlSignal& s, const ControllerWorkspace& ws, double* rate) const noexcept;

  //! Stateful use at a sampling instant (on the robot): u from the current
  //! theta, then theta adapted over dt (per-step law). Never throws.
  ControlSignal step(const double* q, const double* r, double dt) noexcept;
  ControlSignal step(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& r, double dt);
  const Eigen::VectorXd& theta() const noexcept { return theta_; }
  void set_theta(const Eigen::Ref<const Eigen::VectorXd>& theta);
  void reset() { theta_ = fuzzy_.singletons(); }

  //! Every part compared, the working theta and the metadata included.
  bool operator==(const AdaptiveFuzzyController& o) const noexcept;

  //! Replaces the fuzzy system by one of the same shape (inputs, MFs per input, rules), and
  //! theta by its singletons, without allocating; throws ConfigError for another shape.
  void assign_fuzzy(const fuzzy::TSSystem& system);

 private:
  fuzzy::TSSystem fuzzy_;
  ErrorDynamics dynamics_;
  std::vector<InputSource> inputs_;
  AdaptationParams adaptation_;
  SupervisoryParams supervisory_;
  bool fuzzy_enabled_{true};
  std::string name_;
  std::string metadata_{"{}"};
  Eigen::VectorXd theta_;
  ControllerWorkspace ws_;
};

//! eq. (5): u* = (-f(q) + r_m^(n) + k^T e) / b, the ideal control when f and b
//! are known. r: r_m and its n derivatives; e: the n error components.
double ideal_control(double f, double b, const double* r, const double* e, const Eigen::VectorXd& k) noexcept;

// ------------------------------------------------------------------ the hot path, inline
// (once per sampling step in a simulation and on the robot).

HARMONAV_HOT_INLINE ControlSignal AdaptiveFuzzyController::evaluate(const double* q, const double* r,
                                                                    const double* theta,
                                                                    ControllerWorkspace& ws) const noexcept {
  return order() == 1 ? evaluate_order<1>(q, r, theta, ws) : evaluate_order<0>(q, r, theta, ws);
}

// evaluate() for plants of order N (0: order() known at run time only).
template <int N>
HARMONAV_HOT_INLINE ControlSignal AdaptiveFuzzyController::evaluate_order(const double* q, const double* r,
                                                                          const double* theta,
                                                                          ControllerWorkspace& ws) const noexcept {
  ControlSignal s;
  const int n = N > 0 ? N : order();
  double* e = ws.e.data();
  for (int i = 0; i < n; ++i) e[i] = r[i] - q[i];
  s.e = e[0];

  // fuzzy control u_c (eq. 7)
  ws.firing.count = 0;
  if (fuzzy_enabled_) {
    const int m = fuzzy_.input_count();
    double* x = ws.x.data();
    const double* signals[3] = {q, e, r};  // in the order of Signal
    for (int i = 0; i < m; ++i) {
      const InputSource& src = inputs_[static_cast<std::size_t>(i)];
      x[i] = signals[static_cast<int>(src.signal)][src.derivative];
    }
    s.u_c = fuzzy_.evaluate(x, theta, ws.firing);
  }

  // V_e = e^T P e / 2 and e^T p_n
  const double* P = dynamics_.P().data();  // column-major n x n
  const double* pn = P + static_cast<std::ptrdiff_t>(n - 1) * n;
  double ep = e[0] * pn[0];
  for (int i = 1; i < n; ++i) ep += e[i] * pn[i];
  s.ep = ep;
  double v = 0.0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) v += e[i] * P[i + static_cast<std::ptrdiff_t>(j) * n] * e[j];
  s.v_e = 0.5 * v;

  // supervisory control u_s (eq. 8); b_c = (0, ..., 0, b) with b > 0, so sgn(e^T P b_c) = sgn(e^T p_n)
  if (supervisory_.enabled && s.v_e > supervisory_.v_bar) {
    const double* k = dynamics_.k().data();
    double ke = k[0] * e[0];
    for (int i = 1; i < n; ++i) ke += k[i] * e[i];
    const double sign = ep > 0.0 ? 1.0 : (ep < 0.0 ? -1.0 : 0.0);
    s.u_s = sign * (std::abs(s.u_c) + (supervisory_.f_upper + std::abs(r[n]) + std::abs(ke)) / supervisory_.b_lower);
  }
  s.u = s.u_c + s.u_s;
  s.ok = std::isfinite(s.u) && std::isfinite(s.v_e);
  if (!s.ok) {
    s.u = s.u_c = s.u_s = 0.0;
    ws.firing.count = 0;
  }
  return s;
}

HARMONAV_HOT_INLINE void AdaptiveFuzzyController::adapt(const ControlSignal& s, const ControllerWorkspace& ws,
                                                        double scale, double* theta) const noexcept {
  if (!adaptation_.enabled || !fuzzy_enabled_ || !s.ok) return;
  // eq. (9): theta' = nu e^T p_n xi
  const double factor = scale * adaptation_.gain * s.ep;
  const double bound = adaptation_.theta_bound;
  const fuzzy::Firing& f = ws.firing;
  const int* rule = f.rule.data();
  const double* xi = f.xi.data();
  for (int k = 0; k < f.count; ++k) {
    double& t = theta[rule[k]];
    t += factor * xi[k];
    t = std::clamp(t, -bound, bound);
  }
}

}  // namespace harmonav::control
