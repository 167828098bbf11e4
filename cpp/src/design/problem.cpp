#include "harmonav/design/problem.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>

#include "harmonav/error.hpp"
#include "harmonav/json.hpp"
#include "harmonav/names.hpp"
#include "harmonav/optim/thread_pool.hpp"

namespace harmonav::design {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

control::AdaptiveFuzzyController with_adaptation_enabled(const control::AdaptiveFuzzyController& c, bool enabled,
                                                         double theta_limit) {
  control::AdaptationParams a = c.adaptation();
  a.enabled = enabled;
  a.theta_bound = std::min(a.theta_bound, theta_limit);
  return c.with_adaptation(a);
}
}  // namespace

// What one thread needs to evaluate candidates without allocating: the decoded system, the
// two controllers the strategies simulate (fixed and adaptive theta) with a system of the
// encoding's shape, the simulation's buffers, and the theta carried between references.
struct ControllerDesignProblem::Workspace {
  fuzzy::TSSystem system;
  control::AdaptiveFuzzyController fixed, adaptive;
  sim::SimulationWorkspace sim;
  std::vector<double> carry;

  Workspace(const ControllerDesignProblem& p, fuzzy::TSSystem s)
      : system(std::move(s)),
        fixed(system, p.fixed_.error_dynamics(), p.fixed_.inputs(), p.fixed_.adaptation(), p.fixed_.supervisory(),
              p.fixed_.fuzzy_enabled()),
        adaptive(system, p.adaptive_.error_dynamics(), p.adaptive_.inputs(), p.adaptive_.adaptation(),
                 p.adaptive_.supervisory(), p.adaptive_.fuzzy_enabled()) {
    carry.reserve(static_cast<std::size_t>(system.rule_count()));
  }
};

// Workspaces not in use; a thread takes one for a batch and gives it back.
struct ControllerDesignProblem::WorkspacePool {
  std::mutex mutex;
  std::vector<std::unique_ptr<Workspace>> free;
};

namespace {

class Lease {
 public:
  template <class Make>
  Lease(ControllerDesignProblem::WorkspacePool& pool, const Make& make) : pool_(pool) {
    {
      std::lock_guard<std::mutex> lock(pool_.mutex);
      if (!pool_.free.empty()) {
        ws_ = std::move(pool_.free.back());
        pool_.free.pop_back();
      }
    }
    if (!ws_) ws_ = make();
  }
  ~Lease() {
    std::lock_guard<std::mutex> lock(pool_.mutex);
    pool_.free.push_back(std::move(ws_));
  }
  Lease(const Lease&) = delete;
  Lease& operator=(const Lease&) = delete;
  ControllerDesignProblem::Workspace& operator*() const { return *ws_; }

 private:
  ControllerDesignProblem::WorkspacePool& pool_;
  std::unique_ptr<ControllerDesignProblem::Workspace> ws_;
};

}  // namespace

namespace {
constexpr NameTable<Strategy, 3> strategy_names{
    {{{Strategy::ba, "ba"}, {Strategy::con, "con"}, {Strategy::pref, "pref"}}}};
}  // namespace

std::string to_string(Strategy v) { return strategy_names.name(v); }

Strategy strategy_from_string(const std::string& name) { return strategy_names.parse(name, "strategy", "strategy"); }

ControllerDesignProblem::ControllerDesignProblem(control::AdaptiveFuzzyController base, sim::Plant plant,
                                                 std::vector<TrainingCase> cases, HarmonyEncoding encoding,
                                                 Strategy strategy)
    : base_(std::move(base)),
      adaptive_(with_adaptation_enabled(base_, true, encoding.params().theta_limit)),
      fixed_(with_adaptation_enabled(base_, false, encoding.params().theta_limit)),
      plant_(std::move(plant)),
      cases_(std::move(cases)),
      encoding_(std::move(encoding)),
      strategy_(strategy),
      counter_(std::make_shared<std::atomic<long>>(0)),
      pool_(std::make_shared<WorkspacePool>()) {
  require(plant_.order() == base_.order(), "plant",
          "is of order " + std::to_string(plant_.order()) + " but the base controller is for order " +
              std::to_string(base_.order()));
  require(base_.inputs() == encoding_.inputs(), "encoding",
          "was made for other input signals than the base controller's");
  require(!cases_.empty(), "cases", "design needs at least one training reference");
  tables_.reserve(cases_.size());
  for (std::size_t c = 0; c < cases_.size(); ++c) {
    const std::string field = indexed("cases", static_cast<long>(c));
    try {
      cases_[c].options.record = false;
      cases_[c].options.validate();
      require_positive(cases_[c].weight, "weight");
      require(cases_[c].options.q0.size() == 0 || cases_[c].options.q0.size() == plant_.order(), "q0",
              "needs " + std::to_string(plant_.order()) + " values");
      tables_.push_back(sim::make_reference_table(adaptive_, cases_[c].reference, cases_[c].options));
    } catch (const ConfigError& e) {
      throw ConfigError(field + "." + e.field(), e.message(), e.source());
    }
  }
}

std::string ControllerDesignProblem::name() const {
  return "controller-design(" + to_string(strategy_) + ", " + to_string(encoding_.params().structure) + ")";
}

void ControllerDesignProblem::reserve_workspaces(int count) const {
  std::size_t have;
  {
    std::lock_guard<std::mutex> lock(pool_->mutex);
    have = pool_->free.size();
  }
  std::vector<std::unique_ptr<Workspace>> made;
  for (int i = static_cast<int>(have); i < count; ++i) {
    auto ws = new_workspace();
    // one sampling step sizes the simulation's buffers (they depend on the plant and the rules only)
    sim::SimulationOptions once = cases_.front().options;
    once.t_final = once.dt;
    sim::simulate_into(ws->sim, ws->adaptive, plant_, tables_.front(), once);
    made.push_back(std::move(ws));
  }
  std::lock_guard<std::mutex> lock(pool_->mutex);
  pool_->free.reserve(pool_->free.size() + made.size() + 1);
  for (auto& ws : made) pool_->free.push_back(std::move(ws));
}

std::unique_ptr<ControllerDesignProblem::Workspace> ControllerDesignProblem::new_workspace() const {
  // Any harmony gives a system of the encoding's shape; the upper bounds have every flag set, so
  // every MF is present and the copies of the system hold room for all of them (a candidate
  // with fewer present MFs then never makes them grow).
  return std::make_unique<Workspace>(*this, encoding_.decode(encoding_.bounds().upper.data()));
}

void ControllerDesignProblem::check_rows(Eigen::Index rows) const {
  if (rows != encoding_.dimension())
    throw ConfigError("X", "needs " + std::to_string(encoding_.dimension()) + " rows, got " + std::to_string(rows));
}

double ControllerDesignProblem::training_iae_in(Workspace& ws, const control::AdaptiveFuzzyController& controller,
                                                long& simulations) const {
  const bool adapting = controller.adaptation().enabled;
  const int rules = controller.fuzzy().rule_count();
  double total = 0.0;
  long sims = 0;
  for (std::size_t c = 0; c < cases_.size(); ++c) {
    // with adaptation on, theta is carried on from the previous training reference
    const double* theta0 = adapting && c > 0 ? ws.carry.data() : nullptr;
    const sim::SimulationSummary res =
        sim::simulate_into(ws.sim, controller, plant_, tables_[c], cases_[c].options, theta0);
    ++sims;
    if (res.diverged || !std::isfinite(res.iae)) {
      total = kInf;
      break;
    }
    total += cases_[c].weight * res.iae;  // eq. (11), summed over the training references
    if (adapting) ws.carry.assign(ws.sim.theta(), ws.sim.theta() + rules);
  }
  counter_->fetch_add(sims, std::memory_order_relaxed);
  simulations += sims;
  return total;
}

double ControllerDesignProblem::training_iae(const control::AdaptiveFuzzyController& controller,
                                             Eigen::VectorXd* theta_out, long* simulations) const {
  const Lease ws(*pool_, [this] { return new_workspace(); });
  long sims = 0;
  const double total = training_iae_in(*ws, controller, sims);
  if (simulations) *simulations += sims;
  if (theta_out) {
    if (controller.adaptation().enabled && std::isfinite(total))
      *theta_out = Eigen::Map<const Eigen::VectorXd>((*ws).carry.data(), controller.fuzzy().rule_count());
    else
      *theta_out = controller.fuzzy().singletons();
  }
  return total;
}

ControllerDesignProblem::Outcome ControllerDesignProblem::evaluate_in(Workspace& ws, const double* z, Strategy strategy,
                                                                      double* theta_out) const {
  Outcome o{0.0, kNaN, kNaN, false, 0};
  encoding_.decode_into(z, ws.system);
  if (strategy == Strategy::ba || strategy == Strategy::pref) {
    ws.fixed.assign_fuzzy(ws.system);
    o.iae_fixed = training_iae_in(ws, ws.fixed, o.simulations);
  }
  if (strategy == Strategy::con || strategy == Strategy::pref) {
    ws.adaptive.assign_fuzzy(ws.system);
    o.iae_adaptive = training_iae_in(ws, ws.adaptive, o.simulations);
    o.adapted = strategy == Strategy::con ? std::isfinite(o.iae_adaptive)
                                          : std::isfinite(o.iae_adaptive) && o.iae_adaptive < o.iae_fixed;
    if (o.adapted && theta_out) {
      const double L = encoding_.params().theta_limit;
      for (int l = 0; l < encoding_.rule_count(); ++l)
        theta_out[l] = std::clamp(ws.carry[static_cast<std::size_t>(l)], -L, L);
    }
  }
  switch (strategy) {
    case Strategy::ba:
      o.cost = o.iae_fixed;
      break;
    case Strategy::con:
      o.cost = o.iae_adaptive;
      break;
    case Strategy::pref:
      // the better of the two evaluations decides how the harmony is carried on
      o.cost = o.adapted ? o.iae_adaptive : o.iae_fixed;
      break;
  }
  return o;
}

CandidateEvaluation ControllerDesignProblem::evaluate_candidate(const Eigen::Ref<const Eigen::VectorXd>& z,
                                                                Strategy strategy) const {
  require(z.size() == encoding_.dimension(), "harmony",
          "needs " + std::to_string(encoding_.dimension()) + " values, got " + std::to_string(z.size()));
  const Eigen::VectorXd zc = z;
  const Lease ws(*pool_, [this] { return new_workspace(); });
  Eigen::VectorXd theta(encoding_.rule_count());
  const Outcome o = evaluate_in(*ws, zc.data(), strategy, theta.data());
  CandidateEvaluation ev;
  ev.cost = o.cost;
  ev.iae_fixed = o.iae_fixed;
  ev.iae_adaptive = o.iae_adaptive;
  ev.adapted = o.adapted;
  ev.simulations = o.simulations;
  ev.theta = o.adapted ? theta : (*ws).system.singletons();
  return ev;
}

void ControllerDesignProblem::cost(const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::Ref<Eigen::VectorXd> out) const {
  check_rows(X.rows());
  const Lease ws(*pool_, [this] { return new_workspace(); });
  for (Eigen::Index c = 0; c < X.cols(); ++c) out[c] = evaluate_in(*ws, X.col(c).data(), strategy_, nullptr).cost;
}

long ControllerDesignProblem::evaluate(Eigen::Ref<Eigen::MatrixXd> X, Eigen::Ref<Eigen::VectorXd> out) const {
  check_rows(X.rows());
  const Lease ws(*pool_, [this] { return new_workspace(); });
  const int off = encoding_.theta_offset();
  for (Eigen::Index c = 0; c < X.cols(); ++c) {
    double* z = X.col(c).data();
    // HASBA: the adapted theta written back into Z (after the candidate's evaluation has read it)
    out[c] = evaluate_in(*ws, z, strategy_, z + off).cost;
  }
  return static_cast<long>(X.cols()) * (strategy_ == Strategy::pref ? 2 : 1);
}

DesignResult design_controller(const ControllerDesignProblem& problem, const optim::Optimizer& optimizer,
                               const optim::RunOptions& run) {
  const long before = problem.simulations();
  DesignResult out{problem.fixed_base(), {}, 0.0, 0.0, true, {}, 0, 0, {}};
  problem.reserve_workspaces(optim::resolve_threads(run.threads));  // no workspace made mid-run
  out.optimization = optimizer.minimize(problem, run);
  out.harmony = out.optimization.best_x;
  out.cost = out.optimization.best_cost;
  const HarmonyEncoding& enc = problem.encoding();
  switch (problem.strategy()) {
    case Strategy::ba:
      out.adaptation_enabled = false;
      break;
    case Strategy::con:
      out.adaptation_enabled = true;
      break;
    case Strategy::pref: {
      const CandidateEvaluation ev = problem.evaluate_candidate(out.harmony, Strategy::pref);
      out.adaptation_enabled = ev.adapted;
      break;
    }
  }
  const control::AdaptiveFuzzyController& base =
      out.adaptation_enabled ? problem.adaptive_base() : problem.fixed_base();
  control::AdaptiveFuzzyController ctrl = enc.decode_controller(out.harmony, base);
  out.training_iae = problem.training_iae(ctrl);
  out.mf_counts = enc.mf_counts(out.harmony);
  out.active_rules = ctrl.fuzzy().active_rule_count();
  out.simulations = problem.simulations() - before;

  nlohmann::json meta = json::parse_object(problem.base().metadata(), "metadata");
  nlohmann::json d;
  d["optimizer"] = optimizer.name();
  d["strategy"] = to_string(problem.strategy());
  d["structure"] = to_string(enc.params().structure);
  d["seed"] = run.seed;
  d["cost"] = std::isfinite(out.cost) ? nlohmann::json(out.cost) : nlohmann::json(nullptr);
  d["training_iae"] = std::isfinite(out.training_iae) ? nlohmann::json(out.training_iae) : nlohmann::json(nullptr);
  d["adaptation_enabled"] = out.adaptation_enabled;
  d["mf_counts"] = out.mf_counts;
  d["active_rules"] = out.active_rules;
  d["iterations"] = out.optimization.iterations;
  d["evaluations"] = out.optimization.evaluations;
  d["simulations"] = out.simulations;
  d["training_references"] = problem.cases().size();
  meta["design"] = d;
  ctrl.set_metadata(meta.dump());
  out.controller = std::move(ctrl);
  return out;
}

}  // namespace harmonav::design
