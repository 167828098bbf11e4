#include "harmonav/sim/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <type_traits>

#include "harmonav/cancel.hpp"
#include "harmonav/error.hpp"
#include "harmonav/sim/rk4.hpp"
#include "reference_kinds.hpp"

namespace harmonav::sim {

using control::AdaptationMode;
using control::AdaptiveFuzzyController;
using control::ControlSignal;

void SimulationOptions::validate() const {
  // Runs before every simulation: the checks build no strings unless one fails.
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(t_final)) require_positive(t_final, "t_final");
  if (!positive(dt)) require_positive(dt, "dt");
  if (substeps < 1) throw ConfigError("substeps", "must be >= 1, got " + std::to_string(substeps));
  if (!positive(divergence_bound)) require_positive(divergence_bound, "divergence_bound");
  for (Eigen::Index i = 0; i < q0.size(); ++i)
    if (!std::isfinite(q0[i])) require_finite(q0[i], indexed("q0", i));
  if (!(t_final / dt <= 1e9)) throw ConfigError("t_final", "more than 1e9 sampling steps");
  // with dt > t_final no step would be simulated and the IAE of eq. 11 would be 0
  if (steps() < 1)
    throw ConfigError("dt", "must be <= t_final (" + detail::to_text(t_final) +
                                " s) for one sampling step at least, got " + detail::to_text(dt));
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

// Keeps the rows recorded before the step at which a diverged run was stopped.
void truncate_traces(Traces& tr, long k) {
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

void finish_diverged(SimulationResult& res, long k) {
  res.diverged = true;
  res.diverged_step = k;
  res.iae = kInf;
  if (res.traces) truncate_traces(*res.traces, k);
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

// The reference rows a simulation reads: a prebuilt table, or the reference itself evaluated
// row by row (row i at t = i * dt / points_per_step, as ReferenceTable computes it).
struct TableRows {
  const ReferenceTable& table;
  const double* row(long i) const noexcept { return table.row(i); }
};

template <class Kind>
struct KindRows {
  const Kind& kind;
  double h;
  int order;
  double* out;  // order + 1 values
  const double* row(long i) const {
    const double t = static_cast<double>(i) * h;
    evaluate_kind(kind, t, order, out);
    check_row(out, order, t);
    return out;
  }
};

// Sine sums in the blocks of ReferenceTable (the same values).
template <>
struct KindRows<Multisine> {
  const Multisine& kind;
  double h;
  int order;
  double* out;  // kSineBlock rows of order + 1 values, then 2 per component
  mutable long block{-1};
  const double* row(long i) const {
    const long b = i / kSineBlock;
    const int width = order + 1;
    if (b != block) {
      double* rot = out + kSineBlock * width;
      if (block < 0) multisine_rotations(kind, h, rot);
      multisine_block(kind, h, b * kSineBlock, order, rot, out);
      block = b;
      for (int j = 0; j < kSineBlock; ++j)
        check_row(out + j * width, order, static_cast<double>(b * kSineBlock + j) * h);
    }
    return out + (i - b * kSineBlock) * width;
  }
};

}  // namespace

// Access to the workspace's buffers from the simulation loops.
struct WorkspaceAccess {
  static SimulationWorkspace& get(SimulationWorkspace& ws) { return ws; }
  static std::vector<double>& state(SimulationWorkspace& ws) { return ws.state_; }
  static std::vector<double>& theta(SimulationWorkspace& ws) { return ws.theta_; }
  static std::vector<double>& row(SimulationWorkspace& ws) { return ws.row_; }
  static Rk4Scratch& rk4(SimulationWorkspace& ws) { return ws.rk4_; }
  static control::ControllerWorkspace& controller(SimulationWorkspace& ws) { return ws.controller_; }
};

namespace {

// Algorithm 1. Traces are recorded when tr is given (made for N + 1 rows).
template <int Order, class Model, class Rows>
SimulationSummary run_order(const Model& m, const AdaptiveFuzzyController& ctrl, const Rows& ref, int pps,
                            const SimulationOptions& opt, SimulationWorkspace& ws, const double* theta0, Traces* tr) {
  const int n = ctrl.order();
  const int rules = ctrl.fuzzy().rule_count();
  const long N = opt.steps();
  const double dt = opt.dt;
  const bool continuous = ctrl.adaptation().mode == AdaptationMode::continuous;

  std::vector<double>& state_store = WorkspaceAccess::state(ws);
  std::vector<double>& theta_store = WorkspaceAccess::theta(ws);
  state_store.assign(static_cast<std::size_t>(n + (continuous ? rules : 0)), 0.0);
  double* q = state_store.data();
  for (int i = 0; i < n && i < opt.q0.size(); ++i) q[i] = opt.q0[i];
  const double* start = theta0 ? theta0 : ctrl.fuzzy().singletons().data();
  theta_store.assign(start, start + rules);
  double* theta = continuous ? state_store.data() + n : theta_store.data();
  if (continuous) std::copy(theta_store.begin(), theta_store.end(), theta);

  control::ControllerWorkspace& cws = WorkspaceAccess::controller(ws);
  ctrl.prepare_workspace(cws);
  Rk4Scratch& scratch = WorkspaceAccess::rk4(ws);
  scratch.resize(static_cast<int>(state_store.size()));
  const double bound = ctrl.adaptation().theta_bound;
  const double q_bound = opt.divergence_bound;

  SimulationSummary res;
  auto diverged = [&](long k) {
    res.diverged = true;
    res.diverged_step = k;
    res.iae = kInf;
    if (tr) truncate_traces(*tr, k);
  };
  double iae = 0.0;
  for (long k = 0;; ++k) {
    if ((k & 63) == 0) cancel::check();  // Ctrl-C (harmonav/cancel.hpp)
    const double* r = ref.row(k * pps);
    const ControlSignal s = ctrl.template evaluate_order<Order>(q, r, theta, cws);
    if (!s.ok) {
      diverged(k);
      break;
    }
    iae += std::abs(s.e) * dt;  // eq. (11)
    if (tr) record(*tr, k, static_cast<double>(k) * dt, r, q, n, s, theta, rules);
    res.steps = k;
    if (k == N) break;

    const double t = static_cast<double>(k) * dt;
    if (!continuous) {
      ctrl.adapt(s, cws, dt, theta);  // eq. (9), once per sampling step
      integrate_held(m, n, q, t, dt, opt.substeps, s.u, scratch);
    } else {
      // controller, plant and eq. (9) together inside every RK4 stage
      const double h = dt / opt.substeps;
      const int size = static_cast<int>(state_store.size());
      for (int j = 0; j < opt.substeps; ++j) {
        const long base = k * pps + 2L * j;  // table rows at stage times t, t + h/2, t + h
        auto deriv = [&](double tt, const double* y, double* dy) {
          const double frac = (tt - (t + j * h)) / h;  // 0, 0.5 or 1
          const long row = base + static_cast<long>(std::lround(frac * 2.0));
          const double* rs = ref.row(row);
          const ControlSignal st = ctrl.evaluate(y, rs, y + n, cws);
          for (int i = 0; i + 1 < n; ++i) dy[i] = y[i + 1];
          dy[n - 1] = m.f(y, tt) + m.b(y, tt) * st.u;
          ctrl.theta_rate(st, cws, dy + n);
        };
        rk4_step(deriv, t + j * h, h, state_store.data(), size, scratch);
        for (int l = 0; l < rules; ++l) theta[l] = std::clamp(theta[l], -bound, bound);
      }
    }
    if (!state_ok(q, n, q_bound)) {
      res.steps = k + 1;
      diverged(k + 1);
      break;
    }
  }
  if (!res.diverged) res.iae = iae;
  if (continuous) std::copy(theta, theta + rules, theta_store.begin());
  return res;
}

// ------------------------------------------------------------------ the axis loop
// Algorithm 1 for the controllers of the paper's robot axes and of every design: order 1,
// per-step adaptation, one or two fuzzy inputs with triangular partitions. The controller is
// flattened into the struct below and each step is written out; the arithmetic is that of
// AdaptiveFuzzyController::evaluate and adapt (the same operations in the same order, so the
// same results to the bit), with the bookkeeping of the general loop left out.

constexpr int kAxisMaxPeaks = 16;  // more present MFs per input: the general loop

struct AxisInput {
  int signal{0};      // Signal: 0 state q, 1 error e, 2 reference r_m^(derivative)
  int derivative{0};  // for the reference: 0 or 1
  double gain{1.0};
  int last{1};                 // index of the last present peak
  int top{0};                  // rule offset of the last MF (saturated above)
  const double* peak{};        // present peaks
  const double* inv_gap{};     // 1 / gaps between them
  int index[kAxisMaxPeaks]{};  // rule offsets of the present MFs (MF index * stride)
};

struct AxisKernel {
  int inputs{0};
  AxisInput in[2];
  double output_gain{1.0};
  double p{1.0}, k{1.0};  // P (1 x 1) and k_1
  bool supervisory{false};
  double v_bar{0.0}, f_upper{0.0}, b_lower{1.0};
  bool adapt{false};
  double gain{0.0}, bound{0.0};  // nu and the theta bound
};

bool make_axis_kernel(const AdaptiveFuzzyController& c, AxisKernel& kern) {
  const fuzzy::TSSystem& fz = c.fuzzy();
  if (c.order() != 1 || c.adaptation().mode != AdaptationMode::per_step || !c.fuzzy_enabled()) return false;
  const int m = fz.input_count();
  if (m < 1 || m > 2) return false;
  kern.inputs = m;
  for (int i = 0; i < m; ++i) {
    const fuzzy::Partition& p = fz.inputs()[static_cast<std::size_t>(i)];
    if (!p.is_triangular() || p.active_count() > kAxisMaxPeaks) return false;
    AxisInput& a = kern.in[i];
    a.signal = static_cast<int>(c.inputs()[static_cast<std::size_t>(i)].signal);
    a.derivative = c.inputs()[static_cast<std::size_t>(i)].derivative;
    a.gain = fz.input_gains()[i];
    a.last = p.active_count() - 1;
    a.top = (p.size() - 1) * fz.stride(i);
    a.peak = p.active_peaks().data();
    a.inv_gap = p.inverse_gaps().data();
    for (int j = 0; j < p.active_count(); ++j)
      a.index[j] = p.active_indices()[static_cast<std::size_t>(j)] * fz.stride(i);
  }
  kern.output_gain = fz.output_gain();
  kern.p = c.error_dynamics().P()(0, 0);
  kern.k = c.error_dynamics().k()[0];
  const control::SupervisoryParams& sp = c.supervisory();
  kern.supervisory = sp.enabled;
  kern.v_bar = sp.v_bar;
  kern.f_upper = sp.f_upper;
  kern.b_lower = sp.b_lower;
  kern.adapt = c.adaptation().enabled;
  kern.gain = c.adaptation().gain;
  kern.bound = c.adaptation().theta_bound;
  return true;
}

// One input's fired MFs (as TSSystem::fire_input); false when the scaled input is not finite.
HARMONAV_HOT_INLINE bool axis_fire(const AxisInput& a, double x, int& ia, int& ib, double& left, double& right) {
  const double v = a.gain * x;
  if (!std::isfinite(v)) return false;
  if (v <= -1.0) {
    ia = a.index[0];
    right = 0.0;
    return true;
  }
  if (v >= 1.0) {
    ia = a.top;
    right = 0.0;
    return true;
  }
  int j = 0;
  while (j < a.last - 1 && v >= a.peak[j + 1]) ++j;
  right = (v - a.peak[j]) * a.inv_gap[j];
  left = 1.0 - right;
  ia = a.index[j];
  ib = a.index[j + 1];
  return true;
}

template <class Model, class Rows>
SimulationSummary run_axis(const Model& m, const AxisKernel& K, const Rows& ref, const SimulationOptions& opt,
                           double* theta, double q0, Rk4Scratch& scratch) {
  const long N = opt.steps();
  const double dt = opt.dt;
  const double q_bound = opt.divergence_bound;
  const double adapt_scale = dt * K.gain;  // scale * nu of eq. 9, as adapt() forms it
  double q = q0;
  double iae = 0.0;
  SimulationSummary res;
  auto stop = [&](long k) {
    res.diverged = true;
    res.diverged_step = k;
    res.iae = kInf;
    return res;
  };
  for (long k = 0;; ++k) {
    if ((k & 63) == 0) cancel::check();  // Ctrl-C (harmonav/cancel.hpp)
    const double* r = ref.row(k);
    const double e = r[0] - q;
    // fuzzy control u_c (eq. 7): the fired rules R0..R3 with their normalised strengths X0..X3
    int count, R0, R1 = 0, R2 = 0, R3 = 0;
    double X0, X1 = 0.0, X2 = 0.0, X3 = 0.0;
    const double s0 = K.in[0].signal == 0 ? q : (K.in[0].signal == 1 ? e : r[K.in[0].derivative]);
    int a0 = 0, b0 = 0;
    double l0 = 1.0, r0 = 0.0;
    bool finite = axis_fire(K.in[0], s0, a0, b0, l0, r0);
    if (K.inputs == 1) {
      if (r0 > 0.0) {
        const double inv = 1.0 / (l0 + r0);
        R0 = a0;
        R1 = b0;
        X0 = l0 * inv;
        X1 = r0 * inv;
        count = 2;
      } else {
        R0 = a0;
        X0 = 1.0;
        count = 1;
      }
    } else {
      const double s1 = K.in[1].signal == 0 ? q : (K.in[1].signal == 1 ? e : r[K.in[1].derivative]);
      int a1 = 0, b1 = 0;
      double l1 = 1.0, r1 = 0.0;
      finite = axis_fire(K.in[1], s1, a1, b1, l1, r1) && finite;
      if (r0 > 0.0 && r1 > 0.0) {
        R0 = a0 + a1;
        R1 = a0 + b1;
        R2 = b0 + a1;
        R3 = b0 + b1;
        X0 = l0 * l1;
        X1 = l0 * r1;
        X2 = r0 * l1;
        X3 = r0 * r1;
        const double inv = 1.0 / (((X0 + X1) + X2) + X3);
        X0 *= inv;
        X1 *= inv;
        X2 *= inv;
        X3 *= inv;
        count = 4;
      } else if (r0 > 0.0 || r1 > 0.0) {
        const bool first = r0 > 0.0;
        const int other = first ? a1 : a0;
        const double pl = first ? l0 : l1, pr = first ? r0 : r1;
        R0 = (first ? a0 : a1) + other;
        R1 = (first ? b0 : b1) + other;
        const double inv = 1.0 / (pl + pr);
        X0 = pl * inv;
        X1 = pr * inv;
        count = 2;
      } else {
        R0 = a0 + a1;
        X0 = 1.0;
        count = 1;
      }
    }
    if (!finite) return stop(k);  // an input was not finite: evaluate() reports the step as not ok
    double u = theta[R0] * X0;
    if (count >= 2) u += theta[R1] * X1;
    if (count == 4) u = (u + theta[R2] * X2) + theta[R3] * X3;
    const double u_c = K.output_gain * u;
    // V_e = e P e / 2, e p_n, supervisory control u_s (eq. 8)
    const double ep = e * K.p;
    const double v_e = 0.5 * (0.0 + e * K.p * e);
    double u_s = 0.0;
    if (K.supervisory && v_e > K.v_bar) {
      const double sign = ep > 0.0 ? 1.0 : (ep < 0.0 ? -1.0 : 0.0);
      u_s = sign * (std::abs(u_c) + (K.f_upper + std::abs(r[1]) + std::abs(K.k * e)) / K.b_lower);
    }
    const double u_all = u_c + u_s;
    if (!(std::isfinite(u_all) && std::isfinite(v_e))) return stop(k);
    iae += std::abs(e) * dt;  // eq. (11)
    res.steps = k;
    if (k == N) break;
    if (K.adapt) {  // eq. (9), once per sampling step, then the projection
      const double factor = adapt_scale * ep;
      const double lo = -K.bound, hi = K.bound;
      theta[R0] = std::clamp(theta[R0] + factor * X0, lo, hi);
      if (count >= 2) theta[R1] = std::clamp(theta[R1] + factor * X1, lo, hi);
      if (count == 4) {
        theta[R2] = std::clamp(theta[R2] + factor * X2, lo, hi);
        theta[R3] = std::clamp(theta[R3] + factor * X3, lo, hi);
      }
    }
    integrate_held(m, 1, &q, static_cast<double>(k) * dt, dt, opt.substeps, u_all, scratch);
    if (!(std::abs(q) <= q_bound)) {
      res.steps = k + 1;
      return stop(k + 1);
    }
  }
  res.iae = iae;
  return res;
}

// The loop compiled for first-order plants (the robot's axes) and for any order.
template <class Model, class Rows>
SimulationSummary run(const Model& m, const AdaptiveFuzzyController& ctrl, const Rows& ref, int pps,
                      const SimulationOptions& opt, SimulationWorkspace& ws, const double* theta0, Traces* tr) {
  AxisKernel kernel;
  if (!tr && pps == 1 && make_axis_kernel(ctrl, kernel)) {
    const int rules = ctrl.fuzzy().rule_count();
    std::vector<double>& theta = WorkspaceAccess::theta(ws);
    const double* start = theta0 ? theta0 : ctrl.fuzzy().singletons().data();
    theta.assign(start, start + rules);
    Rk4Scratch& scratch = WorkspaceAccess::rk4(ws);
    scratch.resize(1);
    return run_axis(m, kernel, ref, opt, theta.data(), opt.q0.size() ? opt.q0[0] : 0.0, scratch);
  }
  if (ctrl.order() == 1) return run_order<1>(m, ctrl, ref, pps, opt, ws, theta0, tr);
  return run_order<0>(m, ctrl, ref, pps, opt, ws, theta0, tr);
}

void check_options(const AdaptiveFuzzyController& ctrl, const Plant& plant, const SimulationOptions& opt) {
  // Called once per simulation (thousands of times in a design run): messages are built only on failure.
  opt.validate();
  if (plant.order() != ctrl.order())
    throw ConfigError("plant", "is of order " + std::to_string(plant.order()) + " but the controller is for order " +
                                   std::to_string(ctrl.order()));
  if (opt.q0.size() != 0 && opt.q0.size() != plant.order())
    throw ConfigError("q0", "needs " + std::to_string(plant.order()) + " values, got " + std::to_string(opt.q0.size()));
}

int points_per_step(const AdaptiveFuzzyController& ctrl, const SimulationOptions& opt) {
  return ctrl.adaptation().mode == AdaptationMode::continuous ? 2 * opt.substeps : 1;
}

void check_table(const AdaptiveFuzzyController& ctrl, const ReferenceTable& ref, const SimulationOptions& opt) {
  if (ref.order() < ctrl.order())
    throw ConfigError("reference", "the table must hold the reference's first n derivatives");
  if (std::abs(ref.dt() - opt.dt) > 1e-12 * opt.dt) throw ConfigError("reference", "table built for another dt");
  if (ref.steps() < opt.steps()) throw ConfigError("reference", "table shorter than the simulation");
  const int need = points_per_step(ctrl, opt);
  if (ref.points_per_step() != need)
    throw ConfigError("reference", "table has " + std::to_string(ref.points_per_step()) +
                                       " points per step, this simulation needs " + std::to_string(need));
}

SimulationSummary run_table(SimulationWorkspace& ws, const AdaptiveFuzzyController& ctrl, const Plant& plant,
                            const ReferenceTable& ref, const SimulationOptions& opt, const double* theta0, Traces* tr) {
  check_options(ctrl, plant, opt);
  check_table(ctrl, ref, opt);
  const TableRows rows{ref};
  return std::visit([&](const auto& m) { return run(m, ctrl, rows, ref.points_per_step(), opt, ws, theta0, tr); },
                    plant.model());
}

SimulationSummary run_reference(SimulationWorkspace& ws, const AdaptiveFuzzyController& ctrl, const Plant& plant,
                                const Reference& ref, const SimulationOptions& opt, const double* theta0, Traces* tr) {
  check_options(ctrl, plant, opt);
  const int pps = points_per_step(ctrl, opt);
  const int order = ctrl.order();
  std::vector<double>& out = WorkspaceAccess::row(ws);
  std::size_t need = static_cast<std::size_t>(order) + 1;
  if (const auto* sines = std::get_if<Multisine>(&ref.impl().kind))
    need = static_cast<std::size_t>(kSineBlock) * need + 2 * sines->omega.size();
  out.resize(need);
  const double h = opt.dt / pps;
  return std::visit(
      [&](const auto& kind) {
        const KindRows<std::decay_t<decltype(kind)>> rows{kind, h, order, out.data()};
        return std::visit([&](const auto& m) { return run(m, ctrl, rows, pps, opt, ws, theta0, tr); }, plant.model());
      },
      ref.impl().kind);
}

SimulationResult result_of(const SimulationSummary& s, const SimulationWorkspace& ws, std::optional<Traces> traces) {
  SimulationResult res;
  res.iae = s.iae;
  res.diverged = s.diverged;
  res.diverged_step = s.diverged_step;
  res.steps = s.steps;
  res.theta = Eigen::Map<const Eigen::VectorXd>(ws.theta(), ws.rule_count());
  res.traces = std::move(traces);
  return res;
}

//! A simulation with its own workspace, traced when options.record: simulate() for either source
//! of the reference (run_table or run_reference).
template <class Ref>
SimulationResult simulate_recorded(const AdaptiveFuzzyController& controller, const Plant& plant, const Ref& reference,
                                   const SimulationOptions& options) {
  SimulationWorkspace ws;
  std::optional<Traces> traces;
  check_options(controller, plant, options);
  if (options.record) traces = make_traces(options.steps(), controller.order(), controller.fuzzy().rule_count());
  Traces* tr = traces ? &*traces : nullptr;
  SimulationSummary s;
  if constexpr (std::is_same_v<Ref, ReferenceTable>)
    s = run_table(ws, controller, plant, reference, options, nullptr, tr);
  else
    s = run_reference(ws, controller, plant, reference, options, nullptr, tr);
  return result_of(s, ws, std::move(traces));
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
  return simulate_recorded(controller, plant, reference, options);
}

SimulationResult simulate(const AdaptiveFuzzyController& controller, const Plant& plant, const Reference& reference,
                          const SimulationOptions& options) {
  return simulate_recorded(controller, plant, reference, options);
}

SimulationSummary simulate_into(SimulationWorkspace& ws, const AdaptiveFuzzyController& controller, const Plant& plant,
                                const Reference& reference, const SimulationOptions& options, const double* theta0) {
  return run_reference(ws, controller, plant, reference, options, theta0, nullptr);
}

SimulationSummary simulate_into(SimulationWorkspace& ws, const AdaptiveFuzzyController& controller, const Plant& plant,
                                const ReferenceTable& reference, const SimulationOptions& options,
                                const double* theta0) {
  return run_table(ws, controller, plant, reference, options, theta0, nullptr);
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
