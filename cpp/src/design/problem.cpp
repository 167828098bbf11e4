#include "harmonav/design/problem.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "harmonav/error.hpp"
#include "harmonav/json.hpp"
#include "harmonav/names.hpp"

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
      counter_(std::make_shared<std::atomic<long>>(0)) {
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

double ControllerDesignProblem::training_iae(const control::AdaptiveFuzzyController& controller,
                                             Eigen::VectorXd* theta_out, long* simulations) const {
  const bool adapting = controller.adaptation().enabled;
  double total = 0.0;
  long sims = 0;
  Eigen::VectorXd theta;
  for (std::size_t c = 0; c < cases_.size(); ++c) {
    sim::SimulationResult res;
    if (adapting && c > 0) {
      // theta carried on from the previous training reference
      res = sim::simulate(controller.with_singletons(theta), plant_, tables_[c], cases_[c].options);
    } else {
      res = sim::simulate(controller, plant_, tables_[c], cases_[c].options);
    }
    ++sims;
    if (res.diverged || !std::isfinite(res.iae)) {
      total = kInf;
      break;
    }
    total += cases_[c].weight * res.iae;  // eq. (11), summed over the training references
    if (adapting) theta = std::move(res.theta);
  }
  counter_->fetch_add(sims, std::memory_order_relaxed);
  if (simulations) *simulations += sims;
  if (theta_out) *theta_out = adapting && std::isfinite(total) ? theta : controller.fuzzy().singletons();
  return total;
}

CandidateEvaluation ControllerDesignProblem::evaluate_candidate(const Eigen::Ref<const Eigen::VectorXd>& z,
                                                                Strategy strategy) const {
  require(z.size() == encoding_.dimension(), "harmony",
          "needs " + std::to_string(encoding_.dimension()) + " values, got " + std::to_string(z.size()));
  CandidateEvaluation ev;
  ev.iae_fixed = kNaN;
  ev.iae_adaptive = kNaN;
  const Eigen::VectorXd zc = z;
  fuzzy::TSSystem system = encoding_.decode(zc.data());
  ev.theta = system.singletons();
  if (strategy == Strategy::ba || strategy == Strategy::pref) {
    const control::AdaptiveFuzzyController ctrl(system, fixed_.error_dynamics(), fixed_.inputs(), fixed_.adaptation(),
                                                fixed_.supervisory(), fixed_.fuzzy_enabled());
    ev.iae_fixed = training_iae(ctrl, nullptr, &ev.simulations);
  }
  if (strategy == Strategy::con || strategy == Strategy::pref) {
    const control::AdaptiveFuzzyController ctrl(std::move(system), adaptive_.error_dynamics(), adaptive_.inputs(),
                                                adaptive_.adaptation(), adaptive_.supervisory(),
                                                adaptive_.fuzzy_enabled());
    Eigen::VectorXd theta;
    ev.iae_adaptive = training_iae(ctrl, &theta, &ev.simulations);
    const bool use_adapted = strategy == Strategy::con
                                 ? std::isfinite(ev.iae_adaptive)
                                 : std::isfinite(ev.iae_adaptive) && ev.iae_adaptive < ev.iae_fixed;
    if (use_adapted) {
      ev.adapted = true;
      const double L = encoding_.params().theta_limit;
      ev.theta = theta.cwiseMax(-L).cwiseMin(L);
    }
  }
  switch (strategy) {
    case Strategy::ba:
      ev.cost = ev.iae_fixed;
      break;
    case Strategy::con:
      ev.cost = ev.iae_adaptive;
      break;
    case Strategy::pref:
      // the better of the two evaluations decides how the harmony is carried on
      ev.cost = ev.adapted ? ev.iae_adaptive : ev.iae_fixed;
      break;
  }
  return ev;
}

void ControllerDesignProblem::cost(const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::Ref<Eigen::VectorXd> out) const {
  require(X.rows() == encoding_.dimension(), "X", "needs " + std::to_string(encoding_.dimension()) + " rows");
  for (Eigen::Index c = 0; c < X.cols(); ++c) out[c] = evaluate_candidate(X.col(c), strategy_).cost;
}

long ControllerDesignProblem::evaluate(Eigen::Ref<Eigen::MatrixXd> X, Eigen::Ref<Eigen::VectorXd> out) const {
  require(X.rows() == encoding_.dimension(), "X", "needs " + std::to_string(encoding_.dimension()) + " rows");
  const int off = encoding_.theta_offset(), R = encoding_.rule_count();
  for (Eigen::Index c = 0; c < X.cols(); ++c) {
    CandidateEvaluation ev = evaluate_candidate(X.col(c), strategy_);
    out[c] = ev.cost;
    if (ev.adapted) X.col(c).segment(off, R) = ev.theta;  // HASBA: the adapted theta written back into Z
  }
  return static_cast<long>(X.cols()) * (strategy_ == Strategy::pref ? 2 : 1);
}

DesignResult design_controller(const ControllerDesignProblem& problem, const optim::Optimizer& optimizer,
                               const optim::RunOptions& run) {
  const long before = problem.simulations();
  DesignResult out{problem.fixed_base(), {}, 0.0, 0.0, true, {}, 0, 0, {}};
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
