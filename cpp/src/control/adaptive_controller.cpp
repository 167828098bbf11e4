#include "harmonav/control/adaptive_controller.hpp"

#include <algorithm>
#include <cmath>

#include "harmonav/error.hpp"
#include "harmonav/json.hpp"
#include "harmonav/names.hpp"

namespace harmonav::control {

namespace {
constexpr NameTable<Signal, 3> signal_names{
    {{{Signal::state, "state"}, {Signal::error, "error"}, {Signal::reference, "reference"}}}};
constexpr NameTable<AdaptationMode, 2> adaptation_mode_names{
    {{{AdaptationMode::per_step, "per_step"}, {AdaptationMode::continuous, "continuous"}}}};
}  // namespace

std::string to_string(Signal v) { return signal_names.name(v); }

Signal signal_from_string(const std::string& name) { return signal_names.parse(name, "signal", "signal"); }

std::string to_string(AdaptationMode v) { return adaptation_mode_names.name(v); }

AdaptationMode adaptation_mode_from_string(const std::string& name) {
  return adaptation_mode_names.parse(name, "mode", "adaptation mode");
}

void AdaptationParams::validate() const {
  require_positive(gain, "adaptation.gain");
  require(theta_bound > 0.0, "adaptation.theta_bound",
          "must be > 0 (infinity: no bound), got " + detail::to_text(theta_bound));
  require(!std::isnan(theta_bound), "adaptation.theta_bound", "must not be NaN");
}

void SupervisoryParams::validate() const {
  require_non_negative(v_bar, "supervisory.v_bar");
  require_non_negative(f_upper, "supervisory.f_upper");
  require_positive(b_lower, "supervisory.b_lower");
}

AdaptiveFuzzyController::AdaptiveFuzzyController(fuzzy::TSSystem fuzzy, ErrorDynamics error_dynamics,
                                                 std::vector<InputSource> inputs, AdaptationParams adaptation,
                                                 SupervisoryParams supervisory, bool fuzzy_enabled, std::string name)
    : fuzzy_(std::move(fuzzy)),
      dynamics_(std::move(error_dynamics)),
      inputs_(std::move(inputs)),
      adaptation_(adaptation),
      supervisory_(supervisory),
      fuzzy_enabled_(fuzzy_enabled),
      name_(std::move(name)) {
  const int n = order();
  require(static_cast<int>(inputs_.size()) == fuzzy_.input_count(), "inputs",
          "the fuzzy system has " + std::to_string(fuzzy_.input_count()) + " inputs but " +
              std::to_string(inputs_.size()) + " input signals are given");
  for (std::size_t i = 0; i < inputs_.size(); ++i) {
    const auto& src = inputs_[i];
    const int max_d = src.signal == Signal::reference ? n : n - 1;
    require(src.derivative >= 0 && src.derivative <= max_d, indexed("inputs", static_cast<long>(i)) + ".derivative",
            "a " + to_string(src.signal) + " input of a plant of order " + std::to_string(n) +
                " takes derivatives 0.." + std::to_string(max_d) + ", got " + std::to_string(src.derivative));
  }
  adaptation_.validate();
  supervisory_.validate();
  theta_ = fuzzy_.singletons();
  ws_ = make_workspace();
}

void AdaptiveFuzzyController::set_metadata(const std::string& json_object) {
  metadata_ = json::canonical_object(json_object, "metadata");
}

AdaptiveFuzzyController AdaptiveFuzzyController::with_adaptation(AdaptationParams p) const {
  p.validate();
  AdaptiveFuzzyController c = *this;
  c.adaptation_ = p;
  return c;
}

AdaptiveFuzzyController AdaptiveFuzzyController::with_supervisory(SupervisoryParams p) const {
  p.validate();
  AdaptiveFuzzyController c = *this;
  c.supervisory_ = p;
  return c;
}

AdaptiveFuzzyController AdaptiveFuzzyController::with_fuzzy_enabled(bool enabled) const {
  AdaptiveFuzzyController c = *this;
  c.fuzzy_enabled_ = enabled;
  return c;
}

AdaptiveFuzzyController AdaptiveFuzzyController::with_singletons(const Eigen::Ref<const Eigen::VectorXd>& theta) const {
  AdaptiveFuzzyController c = *this;
  c.fuzzy_.set_singletons(theta);
  c.theta_ = c.fuzzy_.singletons();
  return c;
}

ControllerWorkspace AdaptiveFuzzyController::make_workspace() const {
  ControllerWorkspace ws;
  ws.firing = fuzzy_.make_firing();
  ws.e.assign(order(), 0.0);
  ws.x.assign(fuzzy_.input_count(), 0.0);
  return ws;
}

ControlSignal AdaptiveFuzzyController::evaluate(const double* q, const double* r, const double* theta,
                                                ControllerWorkspace& ws) const noexcept {
  ControlSignal s;
  const int n = order();
  double* e = ws.e.data();
  for (int i = 0; i < n; ++i) e[i] = r[i] - q[i];
  s.e = e[0];

  // fuzzy control u_c (eq. 7)
  ws.firing.count = 0;
  if (fuzzy_enabled_) {
    const int m = fuzzy_.input_count();
    for (int i = 0; i < m; ++i) {
      const InputSource& src = inputs_[i];
      switch (src.signal) {
        case Signal::state:
          ws.x[i] = q[src.derivative];
          break;
        case Signal::error:
          ws.x[i] = e[src.derivative];
          break;
        case Signal::reference:
          ws.x[i] = r[src.derivative];
          break;
      }
    }
    s.u_c = fuzzy_.evaluate(ws.x.data(), theta, ws.firing);
  }

  // V_e and e^T p_n
  const Eigen::VectorXd& pn = dynamics_.p_n();
  double ep = 0.0;
  for (int i = 0; i < n; ++i) ep += e[i] * pn[i];
  s.ep = ep;
  s.v_e = dynamics_.lyapunov_value(e);

  // supervisory control u_s (eq. 8); b_c = (0, ..., 0, b) with b > 0, so sgn(e^T P b_c) = sgn(e^T p_n)
  if (supervisory_.enabled && s.v_e > supervisory_.v_bar) {
    double ke = 0.0;
    const Eigen::VectorXd& k = dynamics_.k();
    for (int i = 0; i < n; ++i) ke += k[i] * e[i];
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

void AdaptiveFuzzyController::adapt(const ControlSignal& s, const ControllerWorkspace& ws, double scale,
                                    double* theta) const noexcept {
  if (!adaptation_.enabled || !fuzzy_enabled_ || !s.ok) return;
  // eq. (9): theta' = nu e^T p_n xi
  const double factor = scale * adaptation_.gain * s.ep;
  const double bound = adaptation_.theta_bound;
  const fuzzy::Firing& f = ws.firing;
  for (int k = 0; k < f.count; ++k) {
    double& t = theta[f.rule[k]];
    t += factor * f.xi[k];
    t = std::clamp(t, -bound, bound);
  }
}

void AdaptiveFuzzyController::theta_rate(const ControlSignal& s, const ControllerWorkspace& ws,
                                         double* rate) const noexcept {
  const int R = fuzzy_.rule_count();
  std::fill(rate, rate + R, 0.0);
  if (!adaptation_.enabled || !fuzzy_enabled_ || !s.ok) return;
  const double factor = adaptation_.gain * s.ep;
  const fuzzy::Firing& f = ws.firing;
  for (int k = 0; k < f.count; ++k) rate[f.rule[k]] += factor * f.xi[k];
}

ControlSignal AdaptiveFuzzyController::step(const double* q, const double* r, double dt) noexcept {
  const ControlSignal s = evaluate(q, r, theta_.data(), ws_);
  if (std::isfinite(dt) && dt > 0.0) adapt(s, ws_, dt, theta_.data());
  return s;
}

ControlSignal AdaptiveFuzzyController::step(const Eigen::Ref<const Eigen::VectorXd>& q,
                                            const Eigen::Ref<const Eigen::VectorXd>& r, double dt) {
  require(q.size() == order(), "q",
          "needs " + std::to_string(order()) + " plant states, got " + std::to_string(q.size()));
  require(r.size() == order() + 1, "r",
          "needs the reference and its " + std::to_string(order()) + " derivatives (" + std::to_string(order() + 1) +
              " values), got " + std::to_string(r.size()));
  require(std::isfinite(dt) && dt >= 0.0, "dt", "must be finite and >= 0, got " + detail::to_text(dt));
  const Eigen::VectorXd qc = q, rc = r;
  return step(qc.data(), rc.data(), dt);
}

void AdaptiveFuzzyController::set_theta(const Eigen::Ref<const Eigen::VectorXd>& theta) {
  require(theta.size() == fuzzy_.rule_count(), "theta",
          "needs " + std::to_string(fuzzy_.rule_count()) + " values, got " + std::to_string(theta.size()));
  for (Eigen::Index l = 0; l < theta.size(); ++l) require_finite(theta[l], indexed("theta", l));
  theta_ = theta;
}

bool AdaptiveFuzzyController::operator==(const AdaptiveFuzzyController& o) const noexcept {
  return fuzzy_ == o.fuzzy_ && dynamics_.k() == o.dynamics_.k() && dynamics_.Q() == o.dynamics_.Q() &&
         inputs_ == o.inputs_ && adaptation_.enabled == o.adaptation_.enabled &&
         adaptation_.gain == o.adaptation_.gain && adaptation_.mode == o.adaptation_.mode &&
         adaptation_.theta_bound == o.adaptation_.theta_bound && supervisory_.enabled == o.supervisory_.enabled &&
         supervisory_.v_bar == o.supervisory_.v_bar && supervisory_.f_upper == o.supervisory_.f_upper &&
         supervisory_.b_lower == o.supervisory_.b_lower && fuzzy_enabled_ == o.fuzzy_enabled_ && name_ == o.name_ &&
         theta_ == o.theta_ && metadata_ == o.metadata_;
}

double ideal_control(double f, double b, const double* r, const double* e, const Eigen::VectorXd& k) noexcept {
  const Eigen::Index n = k.size();
  double ke = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) ke += k[i] * e[i];
  return (-f + r[n] + ke) / b;  // eq. (5)
}

}  // namespace harmonav::control
