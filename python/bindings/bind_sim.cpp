// Bindings of harmonav::sim.
#include <pybind11/typing.h>

#include "common.hpp"
#include "harmonav/error.hpp"
#include "harmonav/sim/plant.hpp"
#include "harmonav/sim/reference.hpp"
#include "harmonav/sim/simulation.hpp"
#include "harmonav/sim/unicycle.hpp"
#include "interrupt.hpp"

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

std::string repr(const SimulationOptions& o) {
  return repr_call("SimulationOptions", {{"t_final", pyrepr_double(o.t_final)},
                                         {"dt", pyrepr_double(o.dt)},
                                         {"substeps", std::to_string(o.substeps)},
                                         {"record", o.record ? "True" : "False"},
                                         {"q0", repr_vector(o.q0)},
                                         {"divergence_bound", pyrepr_double(o.divergence_bound)}});
}

}  // namespace

void bind_sim(py::module_& m) {
  const Duffing dd;
  py::class_<Duffing>(m, "Duffing", "q'' = -damping q' - linear q - cubic q^3 + amplitude cos(omega t) + u")
      .def(py::init([](double damping, double linear, double cubic, double amplitude, double omega) {
             return Duffing{damping, linear, cubic, amplitude, omega};
           }),
           py::kw_only(), py::arg("damping") = dd.damping, py::arg("linear") = dd.linear, py::arg("cubic") = dd.cubic,
           py::arg("amplitude") = dd.amplitude, py::arg("omega") = dd.omega)
      .def_readwrite("damping", &Duffing::damping)
      .def_readwrite("linear", &Duffing::linear)
      .def_readwrite("cubic", &Duffing::cubic)
      .def_readwrite("amplitude", &Duffing::amplitude)
      .def_readwrite("omega", &Duffing::omega)
      .def("__repr__", [](const Duffing& d) {
        return repr_call("Duffing", {{"damping", pyrepr_double(d.damping)},
                                     {"linear", pyrepr_double(d.linear)},
                                     {"cubic", pyrepr_double(d.cubic)},
                                     {"amplitude", pyrepr_double(d.amplitude)},
                                     {"omega", pyrepr_double(d.omega)}});
      });

  const CartPole dc;
  py::class_<CartPole>(m, "CartPole", "Inverted pendulum on a cart (Wang), q = (angle, angular rate)")
      .def(py::init([](double g, double mc, double mp, double l) {
             return CartPole{g, mc, mp, l};
           }),
           py::kw_only(), py::arg("gravity") = dc.gravity, py::arg("cart_mass") = dc.cart_mass,
           py::arg("pole_mass") = dc.pole_mass, py::arg("half_length") = dc.half_length)
      .def_readwrite("gravity", &CartPole::gravity)
      .def_readwrite("cart_mass", &CartPole::cart_mass)
      .def_readwrite("pole_mass", &CartPole::pole_mass)
      .def_readwrite("half_length", &CartPole::half_length)
      .def("__repr__", [](const CartPole& c) {
        return repr_call("CartPole", {{"gravity", pyrepr_double(c.gravity)},
                                      {"cart_mass", pyrepr_double(c.cart_mass)},
                                      {"pole_mass", pyrepr_double(c.pole_mass)},
                                      {"half_length", pyrepr_double(c.half_length)}});
      });

  py::class_<Plant>(m, "Plant", "An n-th order SISO plant q^(n) = f(q, t) + b(q, t) u (eq. 4)")
      .def_static("integrator", &Plant::integrator, "q' = u: one robot axis (eq. 23)")
      .def_static("double_integrator", &Plant::double_integrator, "q'' = u")
      .def_static("linear", &Plant::linear, py::kw_only(), py::arg("a"), py::arg("b") = 1.0, "q^(n) = a^T q + b u")
      .def_static("duffing", &Plant::duffing, py::arg("params") = Duffing{})
      .def_static("cart_pole", &Plant::cart_pole, py::arg("params") = CartPole{})
      .def_static(
          "custom",
          [](int order, py::function f, py::function b, std::string label) {
            return Plant::custom(order, plant_function(std::move(f), order), plant_function(std::move(b), order),
                                 std::move(label));
          },
          py::kw_only(), py::arg("order"), py::arg("f"), py::arg("b"), py::arg("label") = "custom",
          "f(q, t) and b(q, t) from Python callables taking (ndarray q, float t)")
      .def_property_readonly("order", &Plant::order)
      .def_property_readonly("name", &Plant::name)
      .def(
          "f",
          [](const Plant& p, const Eigen::Ref<const Eigen::VectorXd>& q, double t) {
            require(q.size() == p.order(), "q", "needs " + std::to_string(p.order()) + " values");
            Eigen::VectorXd c = q;
            return p.f(c.data(), t);
          },
          py::arg("q"), py::arg("t") = 0.0)
      .def(
          "b",
          [](const Plant& p, const Eigen::Ref<const Eigen::VectorXd>& q, double t) {
            require(q.size() == p.order(), "q", "needs " + std::to_string(p.order()) + " values");
            Eigen::VectorXd c = q;
            return p.b(c.data(), t);
          },
          py::arg("q"), py::arg("t") = 0.0)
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
      .def_static("constant", &Reference::constant, py::kw_only(), py::arg("value"))
      .def_static("sine", &Reference::sine, py::kw_only(), py::arg("amplitude"), py::arg("omega"),
                  py::arg("phase") = 0.0, py::arg("offset") = 0.0, "offset + amplitude sin(omega t + phase)")
      .def_static("multisine", &Reference::multisine, py::kw_only(), py::arg("amplitudes"), py::arg("omegas"),
                  py::arg("phases") = std::vector<double>{}, py::arg("offset") = 0.0)
      .def_static("polynomial", &Reference::polynomial, py::kw_only(), py::arg("coefficients"))
      .def_static("samples", &Reference::samples, py::kw_only(), py::arg("t"), py::arg("values"),
                  py::arg("interpolation") = Interpolation::cubic)
      .def_static("samples_with_derivatives", &Reference::samples_with_derivatives, py::kw_only(), py::arg("t"),
                  py::arg("values"))
      .def_static(
          "function",
          [](py::function fn, std::string label) {
            return Reference::function(reference_function(std::move(fn)), label);
          },
          py::kw_only(), py::arg("fn"), py::arg("label") = "function",
          "fn(t, max_derivative) -> sequence of r_m and its derivatives")
      .def("evaluate", py::overload_cast<double, int>(&Reference::evaluate, py::const_), py::arg("t"),
           py::arg("max_derivative") = 1)
      .def(
          "evaluate_many",
          [](const Reference& r, const Eigen::Ref<const Eigen::VectorXd>& t, int nd) {
            Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> out(t.size(), nd + 1);
            for (Eigen::Index i = 0; i < t.size(); ++i) r.evaluate(t[i], nd, out.row(i).data());
            return out;
          },
          py::arg("t"), py::arg("max_derivative") = 1)
      .def("__repr__", [](const Reference& r) { return "Reference." + r.describe(); });

  py::class_<ReferenceTable>(m, "ReferenceTable", "A reference evaluated once on a simulation's time grid")
      .def(py::init<const Reference&, int, double, long, int>(), py::kw_only(), py::arg("reference"), py::arg("order"),
           py::arg("dt"), py::arg("steps"), py::arg("points_per_step") = 1)
      .def_property_readonly("order", &ReferenceTable::order)
      .def_property_readonly("dt", &ReferenceTable::dt)
      .def_property_readonly("steps", &ReferenceTable::steps)
      .def_property_readonly("points_per_step", &ReferenceTable::points_per_step)
      .def("matrix", &ReferenceTable::matrix);

  const SimulationOptions dso;
  py::class_<SimulationOptions>(m, "SimulationOptions", "Settings of one candidate controller simulation")
      .def(py::init([](double t_final, double dt, int substeps, bool record, std::optional<Eigen::VectorXd> q0,
                       double bound) {
             SimulationOptions o{t_final, dt, substeps, record, q0 ? *q0 : Eigen::VectorXd(), bound};
             o.validate();
             return o;
           }),
           py::kw_only(), py::arg("t_final") = dso.t_final, py::arg("dt") = dso.dt, py::arg("substeps") = dso.substeps,
           py::arg("record") = dso.record, py::arg("q0") = py::none(),
           py::arg("divergence_bound") = dso.divergence_bound)
      .def_readwrite("t_final", &SimulationOptions::t_final, "plant simulation time PST [s]")
      .def_readwrite("dt", &SimulationOptions::dt, "sampling time [s]")
      .def_readwrite("substeps", &SimulationOptions::substeps, "RK4 steps per sampling step")
      .def_readwrite("record", &SimulationOptions::record)
      .def_readwrite("q0", &SimulationOptions::q0)
      .def_readwrite("divergence_bound", &SimulationOptions::divergence_bound)
      .def_property_readonly("steps", &SimulationOptions::steps)
      .def("__repr__", [](const SimulationOptions& o) { return repr(o); });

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
        return interruptible([&] { return simulate(c, p, r, o); });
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
         const SimulationOptions& o) { return interruptible([&] { return simulate(c, p, r, o); }); },
      py::arg("controller"), py::arg("plant"), py::arg("reference"), py::arg("options") = SimulationOptions{});
  m.def("make_reference_table", &make_reference_table, py::arg("controller"), py::arg("reference"),
        py::arg("options") = SimulationOptions{});
  m.def(
      "simulate_ideal",
      [](const Plant& p, const Eigen::VectorXd& k, const Reference& r, const SimulationOptions& o) {
        return interruptible([&] { return simulate_ideal(p, k, r, o); });
      },
      py::arg("plant"), py::arg("k"), py::arg("reference"), py::arg("options") = SimulationOptions{},
      "the plant under the ideal control u* of eq. 5");

  py::class_<Pose>(m, "Pose", "Robot pose: midpoint of the drive wheels and heading (eq. 1)")
      .def(py::init([](double x, double y, double phi) {
             return Pose{x, y, phi};
           }),
           py::kw_only(), py::arg("x") = 0.0, py::arg("y") = 0.0, py::arg("phi") = 0.0)
      .def_readwrite("x", &Pose::x)
      .def_readwrite("y", &Pose::y)
      .def_readwrite("phi", &Pose::phi)
      .def("__repr__", [](const Pose& p) {
        return repr_call("Pose", {{"x", pyrepr_double(p.x)}, {"y", pyrepr_double(p.y)}, {"phi", pyrepr_double(p.phi)}});
      });
  m.def("unicycle_step", &unicycle_step, py::arg("pose"), py::arg("v"), py::arg("omega"), py::arg("dt"),
        py::arg("substeps") = 1, "eq. (1) integrated by RK4 with v and omega held");
}

}  // namespace harmonav::python
