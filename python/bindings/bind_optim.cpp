// Bindings of harmonav::optim.
#include <limits>

#include "common.hpp"
#include "harmonav/error.hpp"
#include "harmonav/optim/genetic.hpp"
#include "harmonav/optim/harmony_search.hpp"
#include "harmonav/optim/pso.hpp"
#include "harmonav/optim/test_functions.hpp"
#include "interrupt.hpp"
#include "params.hpp"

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

//! The termination settings every optimiser takes, as fields of its parameter class.
template <class P>
ParamsBinder<P>& termination_fields(ParamsBinder<P>& params) {
  return params
      .field("iterations", &Termination::iterations,
             "iter_max, the iterations to run; also the horizon of every schedule\n"
             "(HMCR, PAR, bw, inertia rise or fall over it).")
      .field("target_cost", &Termination::target_cost, "stop once the best cost is <= this (default: -inf, never).")
      .field("max_seconds", &Termination::max_seconds,
             "stop after this much wall-clock time [s] (default: inf, no limit).")
      .field("max_evaluations", &Termination::max_evaluations,
             "stop once this many cost evaluations are spent (0: no limit).");
}

//! An optimiser class whose keyword constructor, its docstring and the repr come from the fields
//! of its parameter class `params` (bound before): `Opt(field=value, ...)` builds the parameters
//! as `P(field=value, ...)` does, then the optimiser; `opt.params` gives them back.
template <class Opt, class P>
py::class_<Opt, Optimizer> bind_optimizer(py::module_& m, const char* name, const char* doc,
                                          const ParamsBinder<P>& params, const std::string& init_head) {
  py::class_<Opt, Optimizer> cls(m, name, doc);
  const auto names = params.names();
  const std::string cls_name = name;
  const std::string init_doc =
      params.signature() + "\n\n" + init_head + "\n\n" + params.args_doc() +
      "\n\nRaises:\n    ConfigError: a setting out of its range, naming the field and the value.";
  {
    py::options options;
    options.disable_function_signatures();  // the docstring's first line is the signature, defaults shown
    cls.def(py::init([names, cls_name](py::kwargs kwargs) {
              return Opt(ParamsBinder<P>::from_kwargs(*names, cls_name, kwargs));
            }),
            init_doc.c_str());
  }
  cls.def("__repr__", [names, cls_name](const Opt& o) {
    return ParamsBinder<P>::repr_fields(cls_name, py::cast(o.params()), *names);
  });
  cls.def_property_readonly("params", &Opt::params, py::return_value_policy::copy, "the settings (a copy)");
  return cls;
}

}  // namespace

void bind_optim(py::module_& m) {
  py::class_<Bounds>(m, "Bounds", "The box lower <= x <= upper")
      .def(py::init([](Eigen::VectorXd lo, Eigen::VectorXd hi) {
             Bounds b(std::move(lo), std::move(hi));
             b.validate();
             return b;
           }),
           py::kw_only(), py::arg("lower"), py::arg("upper"),
           "The box lower <= x <= upper.\n\n"
           "Args:\n"
           "    lower: the lower bound of each variable (d,).\n"
           "    upper: the upper bound of each variable (d,), each >= its lower bound.\n\n"
           "Raises:\n"
           "    ConfigError: empty bounds, of different lengths, non-finite, or a lower above its upper.")
      .def_static("uniform", &Bounds::uniform, py::kw_only(), py::arg("dimension"), py::arg("lower"), py::arg("upper"),
                  "The same bounds for every variable.\n\n"
                  "Args:\n"
                  "    dimension: the number of variables d.\n"
                  "    lower: every variable's lower bound.\n"
                  "    upper: every variable's upper bound.")
      .def_readonly("lower", &Bounds::lower)
      .def_readonly("upper", &Bounds::upper)
      .def_property_readonly("dimension", &Bounds::dimension)
      .def("contains", &Bounds::contains, py::arg("x"), "Whether the point x (d,) lies in the box.")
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
           py::arg("batch") = false, py::arg("name") = "function",
           "A problem over `bounds` with a Python cost.\n\n"
           "Args:\n"
           "    bounds: the box (Bounds).\n"
           "    cost: f(X) of an (m, d) array returning m costs (batch=True), or f(x) of one (d,) array\n"
           "        returning a float (batch=False); called with the GIL, one candidate or batch at a time.\n"
           "    batch: whether cost takes a batch of candidates.\n"
           "    name: the problem's name (in results and reprs).");

  py::enum_<TestFunction>(m, "TestFunction", "Standard test functions (global minimum 0)")
      .value("sphere", TestFunction::sphere)
      .value("rosenbrock", TestFunction::rosenbrock)
      .value("rastrigin", TestFunction::rastrigin)
      .value("griewank", TestFunction::griewank)
      .value("ackley", TestFunction::ackley);
  m.def("default_bounds", &default_bounds, py::arg("function"), py::arg("dimension"),
        "The usual search box of a test function (e.g. [-5.12, 5.12] for rastrigin).\n\n"
        "Args:\n"
        "    function: the TestFunction.\n"
        "    dimension: the number of variables d.");

  py::class_<TestProblem, Problem>(m, "TestProblem", "A standard test function at any dimension")
      .def(
          py::init([](TestFunction f, int d, std::optional<Bounds> b) { return TestProblem(f, d, b ? *b : Bounds()); }),
          py::kw_only(), py::arg("function"), py::arg("dimension"), py::arg("bounds") = py::none(),
          "A test function as a problem.\n\n"
          "Args:\n"
          "    function: the TestFunction.\n"
          "    dimension: the number of variables d (>= 1).\n"
          "    bounds: the search box (default: default_bounds(function, dimension)).")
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

  ParamsBinder<HSParams> hsp(m, "HSParams", "Harmony search settings (eq. 11-14)");
  hsp.field("memory_size", &HSParams::memory_size, "HMS, the harmonies in the memory (>= 1).")
      .field("hmcr", &HSParams::hmcr, "HMCR, the probability of taking a variable from the memory, in [0, 1].")
      .field("par", &HSParams::par, "PAR, the probability of pitch-adjusting a value taken from the memory, in [0, 1].")
      .field("bandwidth", &HSParams::bandwidth,
             "bw, the pitch adjustment's largest step, as a fraction of each\nvariable's range (upper - lower).");
  termination_fields(hsp).done();
  bind_optimizer<HS>(m, "HS", "Harmony search as Geem proposed it (eq. 11-14)", hsp,
                     "Harmony search with the given settings (eq. 11-14).");

  ParamsBinder<IHSParams> ihsp(m, "IHSParams", "Improved harmony search settings (eq. 15-16)");
  ihsp.field("memory_size", &IHSParams::memory_size, "HMS, the harmonies in the memory (>= 1).")
      .field("hmcr", &IHSParams::hmcr, "HMCR, the probability of taking a variable from the memory, in [0, 1].")
      .field("par_min", &IHSParams::par_min, "PAR at the first iteration; it rises linearly to par_max (eq. 15).")
      .field("par_max", &IHSParams::par_max, "PAR at the last iteration.")
      .field("bandwidth_min", &IHSParams::bandwidth_min,
             "bw at the last iteration, as a fraction of each variable's range;\n"
             "bw falls exponentially from bandwidth_max to it (eq. 16).")
      .field("bandwidth_max", &IHSParams::bandwidth_max,
             "bw at the first iteration, as a fraction of each variable's range.");
  termination_fields(ihsp).done();
  bind_optimizer<IHS>(m, "IHS", "Improved harmony search (Mahdavi et al. 2007, eq. 15-16)", ihsp,
                      "Improved harmony search with the given settings (eq. 15-16).")
      .def("par_at", &IHS::par_at, py::arg("g"), "PAR at iteration g (eq. 15); g: the iteration, 0 to iterations.")
      .def("bandwidth_at", &IHS::bandwidth_at, py::arg("g"),
           "bw at iteration g (eq. 16), a fraction of each variable's range; g: the iteration, 0 to iterations.");

  ParamsBinder<DyHSParams> dyp(m, "DyHSParams", "DyHS settings (sect. 3.2, eq. 17)");
  dyp.field("memory_size", &DyHSParams::memory_size, "HMS, the harmonies in the memory.")
      .field("hmcr_min", &DyHSParams::hmcr_min, "HMCR at the first iteration; it rises linearly to hmcr_max (eq. 17).")
      .field("hmcr_max", &DyHSParams::hmcr_max, "HMCR at the last iteration.")
      .field("par_min", &DyHSParams::par_min, "PAR at the first iteration; it rises linearly to par_max (eq. 17).")
      .field("par_max", &DyHSParams::par_max, "PAR at the last iteration.")
      .field("bandwidth", &DyHSParams::bandwidth, "bw, the pitch adjustment's step, relative to each variable's range.")
      .field("merge", &DyHSParams::merge, "how an iteration's new harmonies enter the memory (MergeRule).");
  termination_fields(dyp).done().def_static(
      "paper", &DyHSParams::paper,
      "the paper's design protocol: HMS 10, 200 improvisations, HMCR 0.7 -> 0.99, PAR 0.1 -> 0.9, bw 0.01");
  bind_optimizer<DyHS>(m, "DyHS",
                       "DyHS, the paper's harmony search (sect. 3.2, eq. 17): HMCR and PAR rise linearly, "
                       "bw fixed,\nthe whole memory improvised every iteration",
                       dyp, "DyHS with the given settings (DyHSParams.paper(): the paper's).")
      .def("hmcr_at", &DyHS::hmcr_at, py::arg("g"), "HMCR at iteration g (eq. 17); g: the iteration, 0 to iterations.")
      .def("par_at", &DyHS::par_at, py::arg("g"), "PAR at iteration g (eq. 17); g: the iteration, 0 to iterations.");

  ParamsBinder<GAParams> gap(m, "GAParams", "Real-coded GA settings");
  gap.field("population_size", &GAParams::population_size, "individuals per generation (>= 2).")
      .field("tournament_size", &GAParams::tournament_size,
             "individuals drawn for each tournament (1 to population_size).")
      .field("crossover_rate", &GAParams::crossover_rate,
             "probability that a pair of parents is crossed (SBX), in [0, 1].")
      .field("crossover_eta", &GAParams::crossover_eta,
             "SBX distribution index eta_c (larger: children nearer their parents).")
      .field("mutation_rate", &GAParams::mutation_rate,
             "per-variable probability of polynomial mutation, in [0, 1];\n< 0 (the default): 1 / dimension.")
      .field("mutation_eta", &GAParams::mutation_eta,
             "polynomial mutation distribution index eta_m (larger: smaller steps).")
      .field("elite_count", &GAParams::elite_count,
             "the best individuals carried over unchanged each generation\n(0 to population_size - 1).");
  termination_fields(gap).done();
  bind_optimizer<GA>(m, "GA",
                     "Real-coded genetic algorithm: tournament selection, SBX crossover, polynomial "
                     "mutation, elitism",
                     gap, "A real-coded genetic algorithm with the given settings.");

  ParamsBinder<PSOParams> psop(m, "PSOParams", "PSO settings");
  psop.field("swarm_size", &PSOParams::swarm_size, "particles (>= 1).")
      .field("inertia_max", &PSOParams::inertia_max,
             "inertia weight w at the first iteration; it falls linearly to inertia_min.")
      .field("inertia_min", &PSOParams::inertia_min, "inertia weight at the last iteration.")
      .field("cognitive", &PSOParams::cognitive, "c1, the pull toward each particle's own best.")
      .field("social", &PSOParams::social, "c2, the pull toward the swarm's best.")
      .field("velocity_clamp", &PSOParams::velocity_clamp,
             "v_max, the largest velocity, as a fraction of each variable's range.");
  termination_fields(psop).done();
  bind_optimizer<PSO>(m, "PSO",
                      "Particle swarm optimisation: linearly falling inertia weight, cognitive and social "
                      "terms, velocity clamping",
                      psop, "Particle swarm optimisation with the given settings.")
      .def("inertia_at", &PSO::inertia_at, py::arg("g"),
           "The inertia weight at iteration g (linear from inertia_max to inertia_min); g: the iteration, 0 to "
           "iterations.");
}

}  // namespace harmonav::python
