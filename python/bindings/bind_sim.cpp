// Bindings of harmonav::sim.
#include <pybind11/typing.h>

#include "common.hpp"
#include "harmonav/error.hpp"
#include "harmonav/sim/plant.hpp"
#include "harmonav/sim/reference.hpp"
#include "harmonav/sim/simulation.hpp"
#include "harmonav/sim/unicycle.hpp"
#include "interrupt.hpp"
#include "params.hpp"

namespace harmonav::python {

using namespace harmonav::sim;

namespace {

// A Python callable f(q: ndarray, t: float) -> float, callable from any thread.
std::function<double(const double*, double)> plant_function(py::function fn, int order) {
  auto holder = std::make_shared<py::function>(std::move(fn));
  return [holder, order](const double* q, double t) {
    py::gil_scoped_acquire gil;
    py::array_t<double> qa(order, q);
    return (*holder)(qa, t).cast<double>();
  };
}

Reference::Function reference_function(py::function fn) {
  auto holder = std::make_shared<py::function>(std::move(fn));
  return [holder](double t, int nd, double* out) {
    py::gil_scoped_acquire gil;
    py::object v = (*holder)(t, nd);
    py::array_t<double, py::array::c_style | py::array::forcecast> a(v);
    if (a.ndim() != 1 || a.shape(0) < nd + 1)
      throw ConfigError("reference", "the function must return at least " + std::to_string(nd + 1) +
                                         " values (r_m and its derivatives up to order " + std::to_string(nd) + ")");
    for (int d = 0; d <= nd; ++d) out[d] = a.at(d);
  };
}

}  // namespace

void bind_sim(py::module_& m) {
  ParamsBinder<Duffing>(m, "Duffing", "q'' = -damping q' - linear q - cubic q^3 + amplitude cos(omega t) + u")
      .field("damping", &Duffing::damping, "the coefficient of q'.")
      .field("linear", &Duffing::linear, "the coefficient of q.")
      .field("cubic", &Duffing::cubic, "the coefficient of q^3.")
      .field("amplitude", &Duffing::amplitude, "the forcing's amplitude.")
      .field("omega", &Duffing::omega, "the forcing's angular frequency [rad/s].")
      .done();

  ParamsBinder<CartPole>(m, "CartPole", "Inverted pendulum on a cart (Wang), q = (angle, angular rate)")
      .field("gravity", &CartPole::gravity, "g [m/s^2].")
      .field("cart_mass", &CartPole::cart_mass, "m_c [kg].")
      .field("pole_mass", &CartPole::pole_mass, "m [kg].")
      .field("half_length", &CartPole::half_length, "l, half the pole's length [m].")
      .done();

  py::class_<Plant>(m, "Plant", "An n-th order SISO plant q^(n) = f(q, t) + b(q, t) u (eq. 4)")
      .def_static("integrator", &Plant::integrator, "q' = u: one robot axis (eq. 23)")
      .def_static("double_integrator", &Plant::double_integrator, "q'' = u")
      .def_static("linear", &Plant::linear, py::kw_only(), py::arg("a"), py::arg("b") = 1.0,
                  "q^(n) = a^T q + b u; a: the n coefficients (the order is its length), b: the input gain.")
      .def_static("duffing", &Plant::duffing, py::arg("params") = Duffing{},
                  "The forced Duffing oscillator; params: its coefficients (Duffing).")
      .def_static("cart_pole", &Plant::cart_pole, py::arg("params") = CartPole{},
                  "The inverted pendulum on a cart; params: its masses and length (CartPole).")
      .def_static(
          "custom",
          [](int order, py::function f, py::function b, std::string label) {
            return Plant::custom(order, plant_function(std::move(f), order), plant_function(std::move(b), order),
                                 std::move(label));
          },
          py::kw_only(), py::arg("order"), py::arg("f"), py::arg("b"), py::arg("label") = "custom",
          "A plant of any order from Python callables.\n\n"
          "Args:\n"
          "    order: n, the plant's order (q has n values).\n"
          "    f: f(q, t), called with an ndarray q and a float t, returning a float.\n"
          "    b: b(q, t), the input gain, likewise.\n"
          "    label: the plant's name (in reprs and results).")
      .def_property_readonly("order", &Plant::order)
      .def_property_readonly("name", &Plant::name)
      .def(
          "f",
          [](const Plant& p, const Eigen::Ref<const Eigen::VectorXd>& q, double t) {
            require(q.size() == p.order(), "q", "needs " + std::to_string(p.order()) + " values");
            Eigen::VectorXd c = q;
            return p.f(c.data(), t);
          },
          py::arg("q"), py::arg("t") = 0.0, "f(q, t) of eq. 4 at the state q (n values) and the time t [s].")
      .def(
          "b",
          [](const Plant& p, const Eigen::Ref<const Eigen::VectorXd>& q, double t) {
            require(q.size() == p.order(), "q", "needs " + std::to_string(p.order()) + " values");
            Eigen::VectorXd c = q;
            return p.b(c.data(), t);
          },
          py::arg("q"), py::arg("t") = 0.0, "b(q, t) of eq. 4 at the state q (n values) and the time t [s].")
      .def("__repr__", [](const Plant& p) {
        struct {
          std::string operator()(const Integrator&) const { return "Plant.integrator()"; }
          std::string operator()(const DoubleIntegrator&) const { return "Plant.double_integrator()"; }
          std::string operator()(const LinearPlant& l) const {
            return "Plant.linear(a=" + repr_vector(l.a) + ", b=" + pyrepr_double(l.gain) + ")";
          }
          std::string operator()(const Duffing& d) const { return "Plant.duffing(" + pyrepr(d) + ")"; }
          std::string operator()(const CartPole& c) const { return "Plant.cart_pole(" + pyrepr(c) + ")"; }
          std::string operator()(const CustomPlant& c) const {
            return "Plant.custom(order=" + std::to_string(c.n) + ", label=" + pyrepr(c.label) + ")";
          }
        } v;
        return std::visit(v, p.model());
      });

  py::enum_<Interpolation>(m, "Interpolation")
      .value("linear", Interpolation::linear)
      .value("cubic", Interpolation::cubic);

  py::class_<Reference>(m, "Reference", "A reference r_m(t) with its derivatives")
      .def_static("constant", &Reference::constant, py::kw_only(), py::arg("value"),
                  "r_m(t) = value (its derivatives 0).")
      .def_static("sine", &Reference::sine, py::kw_only(), py::arg("amplitude"), py::arg("omega"),
                  py::arg("phase") = 0.0, py::arg("offset") = 0.0, "offset + amplitude sin(omega t + phase)")
      .def_static("multisine", &Reference::multisine, py::kw_only(), py::arg("amplitudes"), py::arg("omegas"),
                  py::arg("phases") = std::vector<double>{}, py::arg("offset") = 0.0,
                  "offset + sum_i amplitudes[i] sin(omegas[i] t + phases[i]).\n\n"
                  "Args:\n"
                  "    amplitudes: one amplitude per sine.\n"
                  "    omegas: their angular frequencies [rad/s].\n"
                  "    phases: their phases [rad] (default all 0).\n"
                  "    offset: a constant added.")
      .def_static("polynomial", &Reference::polynomial, py::kw_only(), py::arg("coefficients"),
                  "c_0 + c_1 t + c_2 t^2 + ...; coefficients: (c_0, c_1, ...).")
      .def_static("samples", &Reference::samples, py::kw_only(), py::arg("t"), py::arg("values"),
                  py::arg("interpolation") = Interpolation::cubic,
                  "A reference through samples.\n\n"
                  "Args:\n"
                  "    t: the sample times [s], strictly increasing, at least 2.\n"
                  "    values: r_m at each time.\n"
                  "    interpolation: linear (r' piecewise constant) or cubic (a natural spline: r, r', r''\n"
                  "        continuous).")
      .def_static("samples_with_derivatives", &Reference::samples_with_derivatives, py::kw_only(), py::arg("t"),
                  py::arg("values"),
                  "A reference through samples of r_m and its derivatives, each interpolated linearly.\n\n"
                  "Args:\n"
                  "    t: the sample times [s], strictly increasing, at least 2.\n"
                  "    values: (len(t), k) columns r_m, r_m', r_m'', ...")
      .def_static(
          "function",
          [](py::function fn, std::string label) {
            return Reference::function(reference_function(std::move(fn)), label);
          },
          py::kw_only(), py::arg("fn"), py::arg("label") = "function",
          "A reference from a Python callable.\n\n"
          "Args:\n"
          "    fn: fn(t, max_derivative) returning a sequence of r_m(t) and its first max_derivative\n"
          "        derivatives.\n"
          "    label: the reference's name (in reprs).")
      .def("evaluate", py::overload_cast<double, int>(&Reference::evaluate, py::const_), py::arg("t"),
           py::arg("max_derivative") = 1, "r_m(t) and its derivatives up to max_derivative, at the time t [s].")
      .def(
          "evaluate_many",
          [](const Reference& r, const Eigen::Ref<const Eigen::VectorXd>& t, int nd) {
            Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> out(t.size(), nd + 1);
            for (Eigen::Index i = 0; i < t.size(); ++i) r.evaluate(t[i], nd, out.row(i).data());
            return out;
          },
          py::arg("t"), py::arg("max_derivative") = 1,
          "r_m and its derivatives up to max_derivative at every time of t: (len(t), max_derivative + 1).")
      .def("__repr__", [](const Reference& r) { return "Reference." + r.describe(); });

  py::class_<ReferenceTable>(m, "ReferenceTable", "A reference evaluated once on a simulation's time grid")
      .def(py::init<const Reference&, int, double, long, int>(), py::kw_only(), py::arg("reference"), py::arg("order"),
           py::arg("dt"), py::arg("steps"), py::arg("points_per_step") = 1,
           "Args:\n"
           "    reference: the Reference sampled.\n"
           "    order: n, the plant's order (r_m and n derivatives are kept).\n"
           "    dt: the sampling time [s].\n"
           "    steps: the sampling steps (steps * points_per_step + 1 rows).\n"
           "    points_per_step: points per sampling step (1; 2 * substeps for continuous adaptation).")
      .def_property_readonly("order", &ReferenceTable::order)
      .def_property_readonly("dt", &ReferenceTable::dt)
      .def_property_readonly("steps", &ReferenceTable::steps)
      .def_property_readonly("points_per_step", &ReferenceTable::points_per_step)
      .def("matrix", &ReferenceTable::matrix);

  ParamsBinder<SimulationOptions>(m, "SimulationOptions", "Settings of one candidate controller simulation")
      .field("t_final", &SimulationOptions::t_final, "PST, the simulated time [s].")
      .field("dt", &SimulationOptions::dt, "the sampling time [s].")
      .field("substeps", &SimulationOptions::substeps, "RK4 steps per sampling step.")
      .field("record", &SimulationOptions::record, "keep the Traces of every sampling instant.")
      .property(
          "q0",
          py::cpp_function([](SimulationOptions& o) -> Eigen::VectorXd& { return o.q0; },
                           py::return_value_policy::reference_internal),
          [](SimulationOptions& o, std::optional<Eigen::VectorXd> q0) { o.q0 = q0 ? *q0 : Eigen::VectorXd(); },
          "the plant's initial state, n values (None or empty: all 0).")
      .field("divergence_bound", &SimulationOptions::divergence_bound, "|q_i| above this stops the run as diverged.")
      .done()
      .def_property_readonly("steps", &SimulationOptions::steps, "the sampling steps of t_final.");

  py::class_<Traces>(m, "Traces", "Signals at the sampling instants (numpy views, no copies)")
      .def_readonly("t", &Traces::t)
      .def_readonly("r", &Traces::r, "r_m and its derivatives, (N+1, n+1)")
      .def_readonly("q", &Traces::q, "plant state, (N+1, n)")
      .def_readonly("e", &Traces::e)
      .def_readonly("u", &Traces::u)
      .def_readonly("u_c", &Traces::u_c)
      .def_readonly("u_s", &Traces::u_s)
      .def_readonly("v_e", &Traces::v_e)
      .def_readonly("theta", &Traces::theta, "(N+1, rules)");

  py::class_<SimulationResult>(m, "SimulationResult")
      .def_readonly("iae", &SimulationResult::iae, "eq. (11); inf when diverged")
      .def_readonly("diverged", &SimulationResult::diverged)
      .def_readonly("diverged_step", &SimulationResult::diverged_step)
      .def_readonly("steps", &SimulationResult::steps)
      .def_readonly("theta", &SimulationResult::theta, "singletons at the end")
      .def_property_readonly(
          "traces",
          [](py::object self) -> py::typing::Optional<Traces> {
            auto& r = self.cast<SimulationResult&>();
            if (!r.traces) return py::none();
            return py::cast(&*r.traces, py::return_value_policy::reference_internal, self);
          },
          "the signals at every sampling instant when the simulation ran with record=True, else None")
      .def("__repr__", [](const SimulationResult& r) {
        return repr_call("SimulationResult", {{"iae", pyrepr_double(r.iae)},
                                              {"diverged", r.diverged ? "True" : "False"},
                                              {"diverged_step", std::to_string(r.diverged_step)},
                                              {"steps", std::to_string(r.steps)}});
      });

  m.def(
      "simulate",
      [](const control::AdaptiveFuzzyController& c, const Plant& p, const Reference& r, const SimulationOptions& o) {
        const control::AdaptiveFuzzyController own = c;  // with the GIL: another thread's step() may adapt c
        return interruptible([&] { return simulate(own, p, r, o); });
      },
      py::arg("controller"), py::arg("plant"), py::arg("reference"), py::arg("options") = SimulationOptions{},
      "Algorithm 1: simulates the controller on the plant tracking the reference; returns the IAE (eq. 11).\n\n"
      "Args:\n"
      "    controller: the adaptive fuzzy controller; it is copied, so its own theta is not adapted.\n"
      "    plant: the plant of eq. 1 (Plant.integrator(), Plant.linear(...), ...), integrated by RK4.\n"
      "    reference: r_m(t) and its derivatives (Reference.sine(...), Reference.table(...), ...), or a\n"
      "        ReferenceTable sampled beforehand by make_reference_table.\n"
      "    options: PST (t_final), the sampling time dt, RK4 substeps, q0, and record=True to keep Traces.\n\n"
      "Returns:\n"
      "    SimulationResult: the IAE, whether the run diverged, the final theta and, with record=True,\n"
      "    the traces.\n\n"
      "Raises:\n"
      "    ConfigError: a bad option, or a table or traces over their memory limits (docs/robustness.md).\n\n"
      "Releases the GIL: simulations in threads run in parallel (the controller, plant and reference are\n"
      "only read). Ctrl-C stops it (KeyboardInterrupt).");
  m.def(
      "simulate",
      [](const control::AdaptiveFuzzyController& c, const Plant& p, const ReferenceTable& r,
         const SimulationOptions& o) {
        const control::AdaptiveFuzzyController own = c;  // with the GIL: another thread's step() may adapt c
        return interruptible([&] { return simulate(own, p, r, o); });
      },
      py::arg("controller"), py::arg("plant"), py::arg("reference"), py::arg("options") = SimulationOptions{});
  m.def("make_reference_table", &make_reference_table, py::arg("controller"), py::arg("reference"),
        py::arg("options") = SimulationOptions{},
        "The reference sampled once for simulate(): the controller's order, the options' dt, steps and RK4\n"
        "stages; reuse it over many simulations of the same set-up.\n\n"
        "Args:\n"
        "    controller: gives the order n.\n"
        "    reference: the Reference.\n"
        "    options: the SimulationOptions of the simulations.");
  m.def(
      "simulate_ideal",
      [](const Plant& p, const Eigen::VectorXd& k, const Reference& r, const SimulationOptions& o) {
        return interruptible([&] { return simulate_ideal(p, k, r, o); });
      },
      py::arg("plant"), py::arg("k"), py::arg("reference"), py::arg("options") = SimulationOptions{},
      "The plant under the ideal control u* of eq. 5 (the best the controllers can approach).\n\n"
      "Args:\n"
      "    plant: the Plant.\n"
      "    k: (k_1, ..., k_n) of eq. 5.\n"
      "    reference: the Reference tracked.\n"
      "    options: the SimulationOptions.\n\n"
      "Releases the GIL: simulations in threads run in parallel (the plant and reference are only read).\n"
      "Ctrl-C stops it (KeyboardInterrupt).");

  ParamsBinder<Pose>(m, "Pose", "Robot pose: midpoint of the drive wheels and heading (eq. 1)")
      .field("x", &Pose::x, "[m].")
      .field("y", &Pose::y, "[m].")
      .field("phi", &Pose::phi, "the heading [rad], counterclockwise from the x axis.")
      .done();
  m.def("unicycle_step", &unicycle_step, py::arg("pose"), py::arg("v"), py::arg("omega"), py::arg("dt"),
        py::arg("substeps") = 1,
        "eq. (1) integrated by RK4 with v and omega held.\n\n"
        "Args:\n"
        "    pose: the Pose at the start.\n"
        "    v: the forward speed [m/s].\n"
        "    omega: the turn rate [rad/s].\n"
        "    dt: the time [s].\n"
        "    substeps: RK4 steps over dt.");
}

}  // namespace harmonav::python
