// Bindings of harmonav::optim.
#include <limits>

#include "common.hpp"
#include "harmonav/error.hpp"
#include "harmonav/optim/genetic.hpp"
#include "harmonav/optim/harmony_search.hpp"
#include "harmonav/optim/pso.hpp"
#include "harmonav/optim/test_functions.hpp"
#include "interrupt.hpp"

namespace harmonav::python {

using namespace harmonav::optim;

namespace {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using Candidates = py::array_t<double, py::array::c_style | py::array::forcecast>;

//! (m, d) C-contiguous numpy array -> the d x m column-major view the optimisers use (no copy).
Eigen::Map<const Eigen::MatrixXd> as_columns(const Candidates& X, int dimension) {
  if (X.ndim() == 1) {
    require(X.shape(0) == dimension, "X", "needs " + std::to_string(dimension) + " values");
    return {X.data(), dimension, 1};
  }
  require(X.ndim() == 2, "X", "must be an (m, d) array, one candidate per row");
  require(X.shape(1) == dimension, "X",
          "has " + std::to_string(X.shape(1)) + " columns, the problem " + std::to_string(dimension) + " variables");
  return {X.data(), dimension, static_cast<Eigen::Index>(X.shape(0))};
}

//! A problem whose cost is a Python callable: f(X) on an (m, d) array -> m costs
//! (batch=True), or f(x) on one (d,) array -> a float. Evaluated on one thread, with the GIL.
class PyProblem : public Problem {
 public:
  PyProblem(Bounds bounds, py::function fn, bool batch, std::string name)
      : bounds_(std::move(bounds)), fn_(std::move(fn)), batch_(batch), name_(std::move(name)) {
    bounds_.validate();
  }
  Bounds bounds() const override { return bounds_; }
  void cost(const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::Ref<Eigen::VectorXd> out) const override {
    py::gil_scoped_acquire gil;
    const Eigen::MatrixXd copy = X;  // contiguous (d, m) == row-major (m, d)
    const py::ssize_t m = copy.cols(), d = copy.rows();
    if (batch_) {
      py::array_t<double> arr({m, d},
                              {static_cast<py::ssize_t>(sizeof(double) * d), static_cast<py::ssize_t>(sizeof(double))},
                              copy.data());
      py::array_t<double, py::array::c_style | py::array::forcecast> res(fn_(arr));
      require(res.ndim() <= 1 && res.size() == m, "cost",
              "the function must return " + std::to_string(m) + " costs for " + std::to_string(m) + " candidates");
      for (py::ssize_t i = 0; i < m; ++i) out[i] = res.data()[i];
    } else {
      for (py::ssize_t c = 0; c < m; ++c) {
        py::array_t<double> x(d, copy.col(c).data());
        out[c] = fn_(x).cast<double>();
      }
    }
  }
  bool thread_safe() const override { return false; }
  std::string name() const override { return name_; }

 private:
  Bounds bounds_;
  py::function fn_;
  bool batch_;
  std::string name_;
};

std::string repr_termination(const Termination& t) {
  return "iterations=" + std::to_string(t.iterations) + ", target_cost=" + pyrepr_double(t.target_cost) +
         ", max_seconds=" + pyrepr_double(t.max_seconds) + ", max_evaluations=" + std::to_string(t.max_evaluations);
}

py::dict history_dict(const Result& r) {
  const Eigen::Index n = static_cast<Eigen::Index>(r.history.size());
  Eigen::VectorXd it(n), ev(n), sec(n), best(n), mean(n), worst(n), hmcr(n), par(n), bw(n), w(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto& h = r.history[static_cast<std::size_t>(i)];
    it[i] = static_cast<double>(h.iteration);
    ev[i] = static_cast<double>(h.evaluations);
    sec[i] = h.seconds;
    best[i] = h.best;
    mean[i] = h.mean;
    worst[i] = h.worst;
    hmcr[i] = h.hmcr;
    par[i] = h.par;
    bw[i] = h.bandwidth;
    w[i] = h.inertia;
  }
  py::dict d;
  d["iteration"] = it;
  d["evaluations"] = ev;
  d["seconds"] = sec;
  d["best"] = best;
  d["mean"] = mean;
  d["worst"] = worst;
  d["hmcr"] = hmcr;
  d["par"] = par;
  d["bandwidth"] = bw;
  d["inertia"] = w;
  return d;
}

Result run_minimize(const Optimizer& opt, const Problem& problem, std::uint64_t seed, int threads, bool history,
                    std::optional<py::function> callback) {
  RunOptions run;
  run.seed = seed;
  run.threads = threads;
  run.record_history = history;
  if (callback) {
    auto holder = std::make_shared<py::function>(*callback);
    run.callback = [holder](const IterationRecord& r) {
      py::gil_scoped_acquire gil;
      py::object v = (*holder)(r);
      return v.is_none() ? true : v.cast<bool>();
    };
  }
  return interruptible([&] { return opt.minimize(problem, run); });
}

//! The termination settings every optimiser's keyword constructor takes.
void set_termination(Termination& p, long iterations, double target, double seconds, long evals) {
  p.iterations = iterations;
  p.target_cost = target;
  p.max_seconds = seconds;
  p.max_evaluations = evals;
}

template <class Cls>
void def_termination(Cls& cls) {
  using T = typename Cls::type;
  cls.def_readwrite("iterations", &T::iterations, "iter_max; also the horizon of every schedule")
      .def_readwrite("target_cost", &T::target_cost, "stop once the best cost is <= this")
      .def_readwrite("max_seconds", &T::max_seconds, "wall-time budget [s]")
      .def_readwrite("max_evaluations", &T::max_evaluations, "evaluation budget (0: none)");
}

template <class Opt>
void def_optimizer_common(py::class_<Opt, Optimizer>& cls) {
  cls.def_property_readonly("params", &Opt::params);
}

}  // namespace

void bind_optim(py::module_& m) {
  py::class_<Bounds>(m, "Bounds", "The box lower <= x <= upper")
      .def(py::init([](Eigen::VectorXd lo, Eigen::VectorXd hi) {
             Bounds b(std::move(lo), std::move(hi));
             b.validate();
             return b;
           }),
           py::kw_only(), py::arg("lower"), py::arg("upper"))
      .def_static("uniform", &Bounds::uniform, py::kw_only(), py::arg("dimension"), py::arg("lower"), py::arg("upper"))
      .def_readonly("lower", &Bounds::lower)
      .def_readonly("upper", &Bounds::upper)
      .def_property_readonly("dimension", &Bounds::dimension)
      .def("contains", &Bounds::contains, py::arg("x"))
      .def("__repr__", [](const Bounds& b) {
        return repr_call("Bounds", {{"lower", repr_vector(b.lower)}, {"upper", repr_vector(b.upper)}});
      });

  py::class_<Problem>(m, "Problem",
                      "A minimisation problem over a box: bounds and a batch cost. cost() releases the GIL; the\n"
                      "bound problems are safe to share between threads (a FunctionProblem calls its Python\n"
                      "function with the GIL, one call at a time).")
      .def_property_readonly("bounds", &Problem::bounds)
      .def_property_readonly("dimension", [](const Problem& p) { return p.bounds().dimension(); })
      .def_property_readonly("name", &Problem::name)
      .def_property_readonly("thread_safe", &Problem::thread_safe)
      .def(
          "cost",
          [](const Problem& p, const Candidates& X) -> py::object {
            const int d = p.bounds().dimension();
            const auto cols = as_columns(X, d);
            Eigen::VectorXd out(cols.cols());
            interruptible([&] { p.cost(cols, out); });
            if (X.ndim() == 1) return py::float_(out[0]);
            return py::cast(out);
          },
          py::arg("X"), "costs of the rows of X (m, d), or the cost of one candidate (d,)");

  py::class_<PyProblem, Problem>(m, "FunctionProblem",
                                 "A problem whose cost is a Python function: f(X) of an (m, d) array returning m "
                                 "costs (batch=True) or f(x) of one (d,) array returning a float")
      .def(py::init<Bounds, py::function, bool, std::string>(), py::kw_only(), py::arg("bounds"), py::arg("cost"),
           py::arg("batch") = false, py::arg("name") = "function");

  py::enum_<TestFunction>(m, "TestFunction", "Standard test functions (global minimum 0)")
      .value("sphere", TestFunction::sphere)
      .value("rosenbrock", TestFunction::rosenbrock)
      .value("rastrigin", TestFunction::rastrigin)
      .value("griewank", TestFunction::griewank)
      .value("ackley", TestFunction::ackley);
  m.def("default_bounds", &default_bounds, py::arg("function"), py::arg("dimension"));

  py::class_<TestProblem, Problem>(m, "TestProblem", "A standard test function at any dimension")
      .def(
          py::init([](TestFunction f, int d, std::optional<Bounds> b) { return TestProblem(f, d, b ? *b : Bounds()); }),
          py::kw_only(), py::arg("function"), py::arg("dimension"), py::arg("bounds") = py::none())
      .def_property_readonly("function", &TestProblem::function)
      .def("__repr__", [](const TestProblem& p) {
        return repr_call("TestProblem", {{"function", "TestFunction." + to_string(p.function())},
                                         {"dimension", std::to_string(p.dimension())}});
      });

  py::class_<IterationRecord>(m, "IterationRecord", "One iteration of a run (0: the initialisation)")
      .def_readonly("iteration", &IterationRecord::iteration)
      .def_readonly("evaluations", &IterationRecord::evaluations)
      .def_readonly("seconds", &IterationRecord::seconds)
      .def_readonly("best", &IterationRecord::best)
      .def_readonly("mean", &IterationRecord::mean)
      .def_readonly("worst", &IterationRecord::worst)
      .def_readonly("hmcr", &IterationRecord::hmcr)
      .def_readonly("par", &IterationRecord::par)
      .def_readonly("bandwidth", &IterationRecord::bandwidth)
      .def_readonly("inertia", &IterationRecord::inertia)
      .def("__repr__", [](const IterationRecord& r) {
        return repr_call("IterationRecord", {{"iteration", std::to_string(r.iteration)},
                                             {"evaluations", std::to_string(r.evaluations)},
                                             {"best", pyrepr_double(r.best)},
                                             {"mean", pyrepr_double(r.mean)},
                                             {"worst", pyrepr_double(r.worst)},
                                             {"hmcr", pyrepr_double(r.hmcr)},
                                             {"par", pyrepr_double(r.par)},
                                             {"bandwidth", pyrepr_double(r.bandwidth)},
                                             {"inertia", pyrepr_double(r.inertia)}});
      });

  py::class_<Result>(m, "Result", "The outcome of a run")
      .def_readonly("optimizer", &Result::optimizer)
      .def_readonly("best_x", &Result::best_x)
      .def_readonly("best_cost", &Result::best_cost)
      .def_readonly("iterations", &Result::iterations)
      .def_readonly("evaluations", &Result::evaluations)
      .def_readonly("candidates", &Result::candidates)
      .def_readonly("seconds", &Result::seconds)
      .def_property_readonly("stop_reason", [](const Result& r) { return to_string(r.stop_reason); })
      .def_readonly("records", &Result::history, "the history as IterationRecord objects")
      .def_property_readonly("history", &history_dict,
                             "the history as numpy arrays: iteration, evaluations, seconds, best, mean, worst, "
                             "hmcr, par, bandwidth, inertia")
      .def_property_readonly(
          "population", [](const Result& r) { return Eigen::MatrixXd(r.population.transpose()); },
          "final memory / population (m, d), best first")
      .def_readonly("costs", &Result::costs)
      .def("__repr__", [](const Result& r) {
        return repr_call("Result", {{"optimizer", pyrepr(r.optimizer)},
                                    {"best_cost", pyrepr_double(r.best_cost)},
                                    {"iterations", std::to_string(r.iterations)},
                                    {"evaluations", std::to_string(r.evaluations)},
                                    {"stop_reason", pyrepr(to_string(r.stop_reason))},
                                    {"seconds", pyrepr_double(r.seconds)}});
      });

  py::class_<Optimizer>(m, "Optimizer",
                        "A minimiser of a Problem. An optimiser holds only its settings: minimize() releases the\n"
                        "GIL and runs from several threads go in parallel, each as it would alone. Ctrl-C stops a\n"
                        "run within an iteration (KeyboardInterrupt); the optimiser and the problem stay usable.")
      .def_property_readonly("name", &Optimizer::name)
      .def_property_readonly("batch_size", &Optimizer::batch_size, "candidates evaluated per iteration")
      .def_property_readonly("initial_size", &Optimizer::initial_size, "candidates evaluated to initialise")
      .def("minimize", &run_minimize, py::arg("problem"), py::kw_only(), py::arg("seed") = 0, py::arg("threads") = 1,
           py::arg("record_history") = true, py::arg("callback") = py::none(),
           "Minimises the problem. Same seed, same result, whatever the thread count.\n\n"
           "Args:\n"
           "    problem: the bounds and the batch cost (a Problem, FunctionProblem or a design problem).\n"
           "    seed: the random seed.\n"
           "    threads: threads evaluating each iteration's candidates (0: one per core).\n"
           "    record_history: keep the best cost of every iteration in the result's history.\n"
           "    callback: called with an IterationRecord after every iteration; returning False stops the run.\n\n"
           "Returns:\n"
           "    Result: the best vector, its cost, the evaluations used, why the run stopped, the history.");

  py::enum_<MergeRule>(m, "MergeRule", "How DyHS merges an iteration's new harmonies into the memory")
      .value("best_of_union", MergeRule::best_of_union, "the best HMS of old and new harmonies")
      .value("pairwise", MergeRule::pairwise, "new harmony i replaces memory harmony i when better");

  const Termination dt;
  const HSParams dhs;
  py::class_<HSParams> hsp(m, "HSParams", "Harmony search settings (eq. 11-14)");
  hsp.def_readwrite("memory_size", &HSParams::memory_size, "HMS")
      .def_readwrite("hmcr", &HSParams::hmcr)
      .def_readwrite("par", &HSParams::par)
      .def_readwrite("bandwidth", &HSParams::bandwidth, "bw as a fraction of each variable's range")
      .def("validate", &HSParams::validate)
      .def("__repr__", [](const HSParams& p) {
        return "HSParams(memory_size=" + std::to_string(p.memory_size) + ", hmcr=" + pyrepr_double(p.hmcr) +
               ", par=" + pyrepr_double(p.par) + ", bandwidth=" + pyrepr_double(p.bandwidth) + ", " +
               repr_termination(p) + ")";
      });
  def_termination(hsp);
  py::class_<HS, Optimizer> hs(m, "HS", "Harmony search as Geem proposed it (eq. 11-14)");
  hs.def(py::init([](int memory_size, double hmcr, double par, double bandwidth, long iterations, double target,
                     double seconds, long evals) {
           HSParams p;
           p.memory_size = memory_size;
           p.hmcr = hmcr;
           p.par = par;
           p.bandwidth = bandwidth;
           set_termination(p, iterations, target, seconds, evals);
           return HS(p);
         }),
         py::kw_only(), py::arg("memory_size") = dhs.memory_size, py::arg("hmcr") = dhs.hmcr, py::arg("par") = dhs.par,
         py::arg("bandwidth") = dhs.bandwidth, py::arg("iterations") = dt.iterations,
         py::arg("target_cost") = dt.target_cost, py::arg("max_seconds") = dt.max_seconds,
         py::arg("max_evaluations") = dt.max_evaluations)
      .def("__repr__", [](const HS& o) {
        const auto& p = o.params();
        return "HS(memory_size=" + std::to_string(p.memory_size) + ", hmcr=" + pyrepr_double(p.hmcr) +
               ", par=" + pyrepr_double(p.par) + ", bandwidth=" + pyrepr_double(p.bandwidth) + ", " +
               repr_termination(p) + ")";
      });
  def_optimizer_common(hs);

  const IHSParams dihs;
  py::class_<IHSParams> ihsp(m, "IHSParams", "Improved harmony search settings (eq. 15-16)");
  ihsp.def_readwrite("memory_size", &IHSParams::memory_size)
      .def_readwrite("hmcr", &IHSParams::hmcr)
      .def_readwrite("par_min", &IHSParams::par_min)
      .def_readwrite("par_max", &IHSParams::par_max)
      .def_readwrite("bandwidth_min", &IHSParams::bandwidth_min)
      .def_readwrite("bandwidth_max", &IHSParams::bandwidth_max)
      .def("validate", &IHSParams::validate);
  def_termination(ihsp);
  py::class_<IHS, Optimizer> ihs(m, "IHS", "Improved harmony search (Mahdavi et al. 2007, eq. 15-16)");
  ihs.def(py::init([](int memory_size, double hmcr, double par_min, double par_max, double bw_min, double bw_max,
                      long iterations, double target, double seconds, long evals) {
            IHSParams p;
            p.memory_size = memory_size;
            p.hmcr = hmcr;
            p.par_min = par_min;
            p.par_max = par_max;
            p.bandwidth_min = bw_min;
            p.bandwidth_max = bw_max;
            set_termination(p, iterations, target, seconds, evals);
            return IHS(p);
          }),
          py::kw_only(), py::arg("memory_size") = dihs.memory_size, py::arg("hmcr") = dihs.hmcr,
          py::arg("par_min") = dihs.par_min, py::arg("par_max") = dihs.par_max,
          py::arg("bandwidth_min") = dihs.bandwidth_min, py::arg("bandwidth_max") = dihs.bandwidth_max,
          py::arg("iterations") = dt.iterations, py::arg("target_cost") = dt.target_cost,
          py::arg("max_seconds") = dt.max_seconds, py::arg("max_evaluations") = dt.max_evaluations)
      .def("par_at", &IHS::par_at, py::arg("g"), "eq. (15)")
      .def("bandwidth_at", &IHS::bandwidth_at, py::arg("g"), "eq. (16)")
      .def("__repr__", [](const IHS& o) {
        const auto& p = o.params();
        return "IHS(memory_size=" + std::to_string(p.memory_size) + ", hmcr=" + pyrepr_double(p.hmcr) +
               ", par_min=" + pyrepr_double(p.par_min) + ", par_max=" + pyrepr_double(p.par_max) +
               ", bandwidth_min=" + pyrepr_double(p.bandwidth_min) +
               ", bandwidth_max=" + pyrepr_double(p.bandwidth_max) + ", " + repr_termination(p) + ")";
      });
  def_optimizer_common(ihs);

  const DyHSParams ddy;
  py::class_<DyHSParams> dyp(m, "DyHSParams", "DyHS settings (sect. 3.2, eq. 17)");
  dyp.def_readwrite("memory_size", &DyHSParams::memory_size)
      .def_readwrite("hmcr_min", &DyHSParams::hmcr_min)
      .def_readwrite("hmcr_max", &DyHSParams::hmcr_max)
      .def_readwrite("par_min", &DyHSParams::par_min)
      .def_readwrite("par_max", &DyHSParams::par_max)
      .def_readwrite("bandwidth", &DyHSParams::bandwidth)
      .def_readwrite("merge", &DyHSParams::merge)
      .def("validate", &DyHSParams::validate)
      .def_static("paper", &DyHSParams::paper,
                  "the paper's design protocol: HMS 10, 200 improvisations, HMCR 0.7 -> 0.99, PAR 0.1 -> 0.9, bw 0.01");
  def_termination(dyp);
  py::class_<DyHS, Optimizer> dyhs(m, "DyHS",
                                   "DyHS, the paper's harmony search (sect. 3.2, eq. 17): HMCR and PAR rise linearly, "
                                   "bw fixed,\nthe whole memory improvised every iteration");
  dyhs.def(py::init([](int memory_size, double hmcr_min, double hmcr_max, double par_min, double par_max, double bw,
                       MergeRule merge, long iterations, double target, double seconds, long evals) {
             DyHSParams p;
             p.memory_size = memory_size;
             p.hmcr_min = hmcr_min;
             p.hmcr_max = hmcr_max;
             p.par_min = par_min;
             p.par_max = par_max;
             p.bandwidth = bw;
             p.merge = merge;
             set_termination(p, iterations, target, seconds, evals);
             return DyHS(p);
           }),
           py::kw_only(), py::arg("memory_size") = ddy.memory_size, py::arg("hmcr_min") = ddy.hmcr_min,
           py::arg("hmcr_max") = ddy.hmcr_max, py::arg("par_min") = ddy.par_min, py::arg("par_max") = ddy.par_max,
           py::arg("bandwidth") = ddy.bandwidth, py::arg("merge") = ddy.merge, py::arg("iterations") = dt.iterations,
           py::arg("target_cost") = dt.target_cost, py::arg("max_seconds") = dt.max_seconds,
           py::arg("max_evaluations") = dt.max_evaluations,
           "DyHS with the given settings (the defaults: the paper's).\n\n"
           "Args:\n"
           "    memory_size: HMS, the harmonies in the memory.\n"
           "    hmcr_min: HMCR at the first iteration; it rises linearly to hmcr_max (eq. 17).\n"
           "    hmcr_max: HMCR at the last iteration.\n"
           "    par_min: PAR at the first iteration; it rises linearly to par_max (eq. 17).\n"
           "    par_max: PAR at the last iteration.\n"
           "    bandwidth: bw, the pitch adjustment's step, relative to each variable's range.\n"
           "    merge: how an iteration's new harmonies enter the memory (MergeRule).\n"
           "    iterations: improvisations (iterations) to run.\n"
           "    target_cost: stop when the best cost reaches it.\n"
           "    max_seconds: stop after this much wall-clock time [s] (default: no limit).\n"
           "    max_evaluations: stop after this many cost evaluations (0: no limit).")
      .def("hmcr_at", &DyHS::hmcr_at, py::arg("g"), "eq. (17)")
      .def("par_at", &DyHS::par_at, py::arg("g"), "eq. (17)")
      .def("__repr__", [](const DyHS& o) {
        const auto& p = o.params();
        return "DyHS(memory_size=" + std::to_string(p.memory_size) + ", hmcr_min=" + pyrepr_double(p.hmcr_min) +
               ", hmcr_max=" + pyrepr_double(p.hmcr_max) + ", par_min=" + pyrepr_double(p.par_min) +
               ", par_max=" + pyrepr_double(p.par_max) + ", bandwidth=" + pyrepr_double(p.bandwidth) +
               ", merge=MergeRule." + to_string(p.merge) + ", " + repr_termination(p) + ")";
      });
  def_optimizer_common(dyhs);

  const GAParams dga;
  py::class_<GAParams> gap(m, "GAParams", "Real-coded GA settings");
  gap.def_readwrite("population_size", &GAParams::population_size)
      .def_readwrite("tournament_size", &GAParams::tournament_size)
      .def_readwrite("crossover_rate", &GAParams::crossover_rate)
      .def_readwrite("crossover_eta", &GAParams::crossover_eta)
      .def_readwrite("mutation_rate", &GAParams::mutation_rate)
      .def_readwrite("mutation_eta", &GAParams::mutation_eta)
      .def_readwrite("elite_count", &GAParams::elite_count)
      .def("validate", &GAParams::validate);
  def_termination(gap);
  py::class_<GA, Optimizer> ga(m, "GA",
                               "Real-coded genetic algorithm: tournament selection, SBX crossover, polynomial "
                               "mutation, elitism");
  ga.def(py::init([](int n, int k, double pc, double eta_c, double pm, double eta_m, int elite, long iterations,
                     double target, double seconds, long evals) {
           GAParams p;
           p.population_size = n;
           p.tournament_size = k;
           p.crossover_rate = pc;
           p.crossover_eta = eta_c;
           p.mutation_rate = pm;
           p.mutation_eta = eta_m;
           p.elite_count = elite;
           set_termination(p, iterations, target, seconds, evals);
           return GA(p);
         }),
         py::kw_only(), py::arg("population_size") = dga.population_size,
         py::arg("tournament_size") = dga.tournament_size, py::arg("crossover_rate") = dga.crossover_rate,
         py::arg("crossover_eta") = dga.crossover_eta, py::arg("mutation_rate") = dga.mutation_rate,
         py::arg("mutation_eta") = dga.mutation_eta, py::arg("elite_count") = dga.elite_count,
         py::arg("iterations") = dt.iterations, py::arg("target_cost") = dt.target_cost,
         py::arg("max_seconds") = dt.max_seconds, py::arg("max_evaluations") = dt.max_evaluations)
      .def("__repr__", [](const GA& o) {
        const auto& p = o.params();
        return "GA(population_size=" + std::to_string(p.population_size) +
               ", tournament_size=" + std::to_string(p.tournament_size) +
               ", crossover_rate=" + pyrepr_double(p.crossover_rate) +
               ", crossover_eta=" + pyrepr_double(p.crossover_eta) +
               ", mutation_rate=" + pyrepr_double(p.mutation_rate) + ", mutation_eta=" + pyrepr_double(p.mutation_eta) +
               ", elite_count=" + std::to_string(p.elite_count) + ", " + repr_termination(p) + ")";
      });
  def_optimizer_common(ga);

  const PSOParams dpso;
  py::class_<PSOParams> psop(m, "PSOParams", "PSO settings");
  psop.def_readwrite("swarm_size", &PSOParams::swarm_size)
      .def_readwrite("inertia_max", &PSOParams::inertia_max)
      .def_readwrite("inertia_min", &PSOParams::inertia_min)
      .def_readwrite("cognitive", &PSOParams::cognitive)
      .def_readwrite("social", &PSOParams::social)
      .def_readwrite("velocity_clamp", &PSOParams::velocity_clamp)
      .def("validate", &PSOParams::validate);
  def_termination(psop);
  py::class_<PSO, Optimizer> pso(m, "PSO",
                                 "Particle swarm optimisation: linearly falling inertia weight, cognitive and social "
                                 "terms, velocity clamping");
  pso.def(py::init([](int n, double wmax, double wmin, double c1, double c2, double clamp, long iterations,
                      double target, double seconds, long evals) {
            PSOParams p;
            p.swarm_size = n;
            p.inertia_max = wmax;
            p.inertia_min = wmin;
            p.cognitive = c1;
            p.social = c2;
            p.velocity_clamp = clamp;
            set_termination(p, iterations, target, seconds, evals);
            return PSO(p);
          }),
          py::kw_only(), py::arg("swarm_size") = dpso.swarm_size, py::arg("inertia_max") = dpso.inertia_max,
          py::arg("inertia_min") = dpso.inertia_min, py::arg("cognitive") = dpso.cognitive,
          py::arg("social") = dpso.social, py::arg("velocity_clamp") = dpso.velocity_clamp,
          py::arg("iterations") = dt.iterations, py::arg("target_cost") = dt.target_cost,
          py::arg("max_seconds") = dt.max_seconds, py::arg("max_evaluations") = dt.max_evaluations)
      .def("inertia_at", &PSO::inertia_at, py::arg("g"))
      .def("__repr__", [](const PSO& o) {
        const auto& p = o.params();
        return "PSO(swarm_size=" + std::to_string(p.swarm_size) + ", inertia_max=" + pyrepr_double(p.inertia_max) +
               ", inertia_min=" + pyrepr_double(p.inertia_min) + ", cognitive=" + pyrepr_double(p.cognitive) +
               ", social=" + pyrepr_double(p.social) + ", velocity_clamp=" + pyrepr_double(p.velocity_clamp) + ", " +
               repr_termination(p) + ")";
      });
  def_optimizer_common(pso);
}

}  // namespace harmonav::python
