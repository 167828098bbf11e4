#include "harmonav/sim/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "harmonav/cancel.hpp"
#include "harmonav/error.hpp"
#include "harmonav/sim/rk4.hpp"

namespace harmonav::sim {

using control::AdaptationMode;
using control::AdaptiveFuzzyController;
using control::ControlSignal;

void SimulationOptions::validate() const {
  require_positive(t_final, "t_final");
  require_positive(dt, "dt");
  if (substeps < 1) throw ConfigError("substeps", "must be >= 1, got " + std::to_string(substeps));
  require_positive(divergence_bound, "divergence_bound");
  for (Eigen::Index i = 0; i < q0.size(); ++i) require_finite(q0[i], indexed("q0", i));
  require(t_final / dt <= 1e9, "t_final", "more than 1e9 sampling steps");
  // with dt > t_final no step would be simulated and the IAE of eq. 11 would be 0
  require(steps() >= 1, "dt",
          "must be <= t_final (" + detail::to_text(t_final) + " s) for one sampling step at least, got " +
              detail::to_text(dt));
}

long SimulationOptions::steps() const { return static_cast<long>(std::floor(t_final / dt + 1e-9)); }

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

bool state_ok(const double* q, int n, double bound) noexcept {
  for (int i = 0; i < n; ++i)
    if (!(std::abs(q[i]) <= bound)) return false;  // false for NaN too
  return true;
}

Traces make_traces(long steps, int n, int rules) {
  const Eigen::Index rows = steps + 1;
  // t, r (n + 1), q (n), e, u, u_c, u_s, v_e and theta (rules) per row
  require_memory(static_cast<double>(rows) * (2.0 * n + 7.0 + rules) * sizeof(double), kMaxTraceBytes, "record",
                 "the traces of " + std::to_string(rows) + " steps (t_final / dt; record=False keeps the IAE only)");
  Traces tr;
  tr.t.setZero(rows);
  tr.r.setZero(rows, n + 1);
  tr.q.setZero(rows, n);
  tr.e.setZero(rows);
  tr.u.setZero(rows);
  tr.u_c.setZero(rows);
  tr.u_s.setZero(rows);
  tr.v_e.setZero(rows);
  tr.theta.setZero(rows, rules);
  return tr;
}

void record(Traces& tr, long k, double t, const double* r, const double* q, int n, const ControlSignal& s,
            const double* theta, int rules) {
  tr.t[k] = t;
  for (int d = 0; d <= n; ++d) tr.r(k, d) = r[d];
  for (int i = 0; i < n; ++i) tr.q(k, i) = q[i];
  tr.e[k] = s.e;
  tr.u[k] = s.u;
  tr.u_c[k] = s.u_c;
  tr.u_s[k] = s.u_s;
  tr.v_e[k] = s.v_e;
  for (int l = 0; l < rules; ++l) tr.theta(k, l) = theta[l];
}

void finish_diverged(SimulationResult& res, long k) {
  res.diverged = true;
  res.diverged_step = k;
  res.iae = kInf;
  if (res.traces) {
    // keep the rows recorded before the step at which the run was stopped
    Traces& tr = *res.traces;
    const Eigen::Index rows = std::min<Eigen::Index>(k, tr.t.size());
    tr.t.conservativeResize(rows);
    tr.r.conservativeResize(rows, Eigen::NoChange);
    tr.q.conservativeResize(rows, Eigen::NoChange);
    tr.e.conservativeResize(rows);
    tr.u.conservativeResize(rows);
    tr.u_c.conservativeResize(rows);
    tr.u_s.conservativeResize(rows);
    tr.v_e.conservativeResize(rows);
    tr.theta.conservativeResize(rows, Eigen::NoChange);
  }
}

// Zero-order hold: u held over [t, t + dt], the plant integrated by `substeps` RK4 steps.
template <class Model>
void integrate_held(const Model& m, int n, double* q, double t, double dt, int substeps, double u, Rk4Scratch& s) {
  const double h = dt / substeps;
  auto deriv = [&](double tt, const double* y, double* dy) {
    for (int i = 0; i + 1 < n; ++i) dy[i] = y[i + 1];
    dy[n - 1] = m.f(y, tt) + m.b(y, tt) * u;
  };
  for (int j = 0; j < substeps; ++j) rk4_step(deriv, t + j * h, h, q, n, s);
}

// Specialisation for q' = u: RK4 with a held control is exact.
void integrate_held(const Integrator&, int, double* q, double, double dt, int, double u, Rk4Scratch&) {
  q[0] += dt * u;
}

template <class Model>
SimulationResult run(const Model& m, const AdaptiveFuzzyController& ctrl, const ReferenceTable& ref,
                     const SimulationOptions& opt) {
  const int n = ctrl.order();
  const int rules = ctrl.fuzzy().rule_count();
  const long N = opt.steps();
  const double dt = opt.dt;
  const bool continuous = ctrl.adaptation().mode == AdaptationMode::continuous;
  const int pps = ref.points_per_step();

  SimulationResult res;
  if (opt.record) res.traces = make_traces(N, n, rules);

  std::vector<double> state(static_cast<std::size_t>(n + (continuous ? rules : 0)), 0.0);
  double* q = state.data();
  for (int i = 0; i < n && i < opt.q0.size(); ++i) q[i] = opt.q0[i];
  std::vector<double> theta_store(ctrl.fuzzy().singletons().data(), ctrl.fuzzy().singletons().data() + rules);
  double* theta = continuous ? state.data() + n : theta_store.data();
  if (continuous) std::copy(theta_store.begin(), theta_store.end(), theta);

  control::ControllerWorkspace ws = ctrl.make_workspace();
  Rk4Scratch scratch(static_cast<int>(state.size()));
  std::vector<double> rate(static_cast<std::size_t>(rules), 0.0);
  const double bound = ctrl.adaptation().theta_bound;

  double iae = 0.0;
  for (long k = 0;; ++k) {
    if ((k & 63) == 0) cancel::check();  // Ctrl-C (harmonav/cancel.hpp)
    const double t = static_cast<double>(k) * dt;
    const double* r = ref.row(k * pps);
    const ControlSignal s = ctrl.evaluate(q, r, theta, ws);
    if (!s.ok) {
      finish_diverged(res, k);
      break;
    }
    iae += std::abs(s.e) * dt;  // eq. (11)
    if (res.traces) record(*res.traces, k, t, r, q, n, s, theta, rules);
    res.steps = k;
    if (k == N) break;

    if (!continuous) {
      ctrl.adapt(s, ws, dt, theta);  // eq. (9), once per sampling step
      integrate_held(m, n, q, t, dt, opt.substeps, s.u, scratch);
    } else {
      // controller, plant and eq. (9) together inside every RK4 stage
      const double h = dt / opt.substeps;
      const int size = static_cast<int>(state.size());
      for (int j = 0; j < opt.substeps; ++j) {
        const long base = k * pps + 2L * j;  // table rows at stage times t, t + h/2, t + h
        auto deriv = [&](double tt, const double* y, double* dy) {
          const double frac = (tt - (t + j * h)) / h;  // 0, 0.5 or 1
          const long row = base + static_cast<long>(std::lround(frac * 2.0));
          const double* rs = ref.row(row);
          const ControlSignal st = ctrl.evaluate(y, rs, y + n, ws);
          for (int i = 0; i + 1 < n; ++i) dy[i] = y[i + 1];
          dy[n - 1] = m.f(y, tt) + m.b(y, tt) * st.u;
          ctrl.theta_rate(st, ws, dy + n);
        };
        rk4_step(deriv, t + j * h, h, state.data(), size, scratch);
        for (int l = 0; l < rules; ++l) theta[l] = std::clamp(theta[l], -bound, bound);
      }
    }
    if (!state_ok(q, n, opt.divergence_bound)) {
      res.steps = k + 1;
      finish_diverged(res, k + 1);
      break;
    }
  }
  if (!res.diverged) res.iae = iae;
  res.theta = Eigen::Map<const Eigen::VectorXd>(theta, rules);
  return res;
}

void check_compatible(const AdaptiveFuzzyController& ctrl, const Plant& plant, const ReferenceTable& ref,
                      const SimulationOptions& opt) {
  // Called once per simulation (thousands of times in a design run): messages are built only on failure.
  opt.validate();
  if (plant.order() != ctrl.order())
    throw ConfigError("plant", "is of order " + std::to_string(plant.order()) + " but the controller is for order " +
                                   std::to_string(ctrl.order()));
  if (opt.q0.size() != 0 && opt.q0.size() != plant.order())
    throw ConfigError("q0", "needs " + std::to_string(plant.order()) + " values, got " + std::to_string(opt.q0.size()));
  if (ref.order() < ctrl.order())
    throw ConfigError("reference", "the table must hold the reference's first n derivatives");
  if (std::abs(ref.dt() - opt.dt) > 1e-12 * opt.dt) throw ConfigError("reference", "table built for another dt");
  if (ref.steps() < opt.steps()) throw ConfigError("reference", "table shorter than the simulation");
  const int need = ctrl.adaptation().mode == AdaptationMode::continuous ? 2 * opt.substeps : 1;
  if (ref.points_per_step() != need)
    throw ConfigError("reference", "table has " + std::to_string(ref.points_per_step()) +
                                       " points per step, this simulation needs " + std::to_string(need));
}

}  // namespace

ReferenceTable make_reference_table(const AdaptiveFuzzyController& controller, const Reference& reference,
                                    const SimulationOptions& options) {
  options.validate();
  const int pps = controller.adaptation().mode == AdaptationMode::continuous ? 2 * options.substeps : 1;
  require_memory(reference_table_bytes(controller.order(), options.steps(), pps), kMaxReferenceTableBytes, "t_final",
                 "the reference table of " + std::to_string(options.steps()) + " steps (t_final / dt)");
  return ReferenceTable(reference, controller.order(), options.dt, options.steps(), pps);
}

SimulationResult simulate(const AdaptiveFuzzyController& controller, const Plant& plant,
                          const ReferenceTable& reference, const SimulationOptions& options) {
  check_compatible(controller, plant, reference, options);
  return std::visit([&](const auto& m) { return run(m, controller, reference, options); }, plant.model());
}

SimulationResult simulate(const AdaptiveFuzzyController& controller, const Plant& plant, const Reference& reference,
                          const SimulationOptions& options) {
  return simulate(controller, plant, make_reference_table(controller, reference, options), options);
}

SimulationResult simulate_ideal(const Plant& plant, const Eigen::VectorXd& k, const Reference& reference,
                                const SimulationOptions& opt) {
  opt.validate();
  const int n = plant.order();
  require(k.size() == n, "k", "needs " + std::to_string(n) + " gains, got " + std::to_string(k.size()));
  require(opt.q0.size() == 0 || opt.q0.size() == n, "q0", "needs " + std::to_string(n) + " values");
  require_memory(reference_table_bytes(n, opt.steps(), 1), kMaxReferenceTableBytes, "t_final",
                 "the reference table of " + std::to_string(opt.steps()) + " steps (t_final / dt)");
  const ReferenceTable ref(reference, n, opt.dt, opt.steps(), 1);
  const long N = opt.steps();
  SimulationResult res;
  if (opt.record) res.traces = make_traces(N, n, 0);
  std::vector<double> q(static_cast<std::size_t>(n), 0.0), e(static_cast<std::size_t>(n));
  for (int i = 0; i < n && i < opt.q0.size(); ++i) q[i] = opt.q0[i];
  Rk4Scratch scratch(n);
  double iae = 0.0;
  for (long s = 0;; ++s) {
    if ((s & 63) == 0) cancel::check();  // Ctrl-C (harmonav/cancel.hpp)
    const double t = static_cast<double>(s) * opt.dt;
    const double* r = ref.row(s);
    for (int i = 0; i < n; ++i) e[i] = r[i] - q[i];
    ControlSignal sig;
    sig.e = e[0];
    sig.u = sig.u_c = control::ideal_control(plant.f(q.data(), t), plant.b(q.data(), t), r, e.data(), k);
    sig.ok = std::isfinite(sig.u);
    if (!sig.ok) {
      finish_diverged(res, s);
      break;
    }
    iae += std::abs(e[0]) * opt.dt;
    if (res.traces) record(*res.traces, s, t, r, q.data(), n, sig, nullptr, 0);
    res.steps = s;
    if (s == N) break;
    std::visit([&](const auto& m) { integrate_held(m, n, q.data(), t, opt.dt, opt.substeps, sig.u, scratch); },
               plant.model());
    if (!state_ok(q.data(), n, opt.divergence_bound)) {
      finish_diverged(res, s + 1);
      break;
    }
  }
  if (!res.diverged) res.iae = iae;
  return res;
}

}  // namespace harmonav::sim
