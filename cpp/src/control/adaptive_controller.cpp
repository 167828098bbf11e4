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
  prepare_workspace(ws);
  return ws;
}

void AdaptiveFuzzyController::prepare_workspace(ControllerWorkspace& ws) const {
  fuzzy_.prepare_firing(ws.firing);
  ws.e.assign(static_cast<std::size_t>(order()), 0.0);
  ws.x.assign(static_cast<std::size_t>(fuzzy_.input_count()), 0.0);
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

void AdaptiveFuzzyController::assign_fuzzy(const fuzzy::TSSystem& system) {
  bool same = system.input_count() == fuzzy_.input_count() && system.rule_count() == fuzzy_.rule_count();
  for (int i = 0; same && i < system.input_count(); ++i)
    same = system.inputs()[i].size() == fuzzy_.inputs()[i].size() &&
           system.inputs()[i].is_triangular() == fuzzy_.inputs()[i].is_triangular();
  if (!same) throw ConfigError("fuzzy", "must have the shape of the controller's fuzzy system");
  fuzzy_ = system;  // same sizes: the vectors keep their storage
  theta_ = fuzzy_.singletons();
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
