// Bindings of harmonav::control.
#include "common.hpp"
#include "harmonav/control/adaptive_controller.hpp"
#include "harmonav/control/controller_io.hpp"
#include "harmonav/error.hpp"
#include "harmonav/json.hpp"
#include "params.hpp"

namespace harmonav::python {

using namespace harmonav::control;

std::string repr(const fuzzy::TSSystem& s);  // bind_fuzzy.cpp

namespace {

std::string repr_matrix(const Eigen::MatrixXd& M) {
  std::string out = "[";
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    out += (i ? ", [" : "[");
    for (Eigen::Index j = 0; j < M.cols(); ++j) out += (j ? ", " : "") + pyrepr_double(M(i, j));
    out += "]";
  }
  return out + "]";
}

std::string repr(const ErrorDynamics& d) {
  return repr_call("ErrorDynamics", {{"k", repr_vector(d.k())}, {"Q", repr_matrix(d.Q())}});
}

std::string repr(const AdaptiveFuzzyController& c) {
  std::string inputs = "[";
  for (std::size_t i = 0; i < c.inputs().size(); ++i) inputs += (i ? ", " : "") + pyrepr(c.inputs()[i]);
  inputs += "]";
  return repr_call("AdaptiveFuzzyController", {{"fuzzy", python::repr(c.fuzzy())},
                                               {"error_dynamics", repr(c.error_dynamics())},
                                               {"inputs", inputs},
                                               {"adaptation", pyrepr(c.adaptation())},
                                               {"supervisory", pyrepr(c.supervisory())},
                                               {"fuzzy_enabled", c.fuzzy_enabled() ? "True" : "False"},
                                               {"name", pyrepr(c.name())}});
}

}  // namespace

void bind_control(py::module_& m) {
  py::enum_<Signal>(m, "Signal", "Which signal feeds a fuzzy input")
      .value("state", Signal::state, "q^(d), a plant state")
      .value("error", Signal::error, "e^(d) = r_m^(d) - q^(d)")
      .value("reference", Signal::reference, "r_m^(d)");

  ParamsBinder<InputSource>(m, "InputSource", "One fuzzy input: a signal and its derivative order")
      .field("signal", &InputSource::signal, "the Signal (state q, error e or reference r_m).")
      .field("derivative", &InputSource::derivative, "its derivative order d (0: the signal itself).")
      .done();

  py::enum_<AdaptationMode>(m, "AdaptationMode", "How eq. 9 is integrated")
      .value("per_step", AdaptationMode::per_step, "once per sampling step, control held (Algorithm 1)")
      .value("continuous", AdaptationMode::continuous, "inside every RK4 stage, with the plant (Wang)");

  ParamsBinder<AdaptationParams>(m, "AdaptationParams", "eq. (9): theta' = nu e^T p_n xi")
      .field("enabled", &AdaptationParams::enabled, "whether theta adapts.")
      .field("gain", &AdaptationParams::gain, "nu, the adaptation gain (> 0).")
      .field("mode", &AdaptationParams::mode,
             "how eq. 9 is integrated (AdaptationMode: per step, or continuous with the plant).")
      .field("theta_bound", &AdaptationParams::theta_bound, "a bound on |theta_l| kept by projection (inf: none).")
      .done();

  ParamsBinder<SupervisoryParams>(m, "SupervisoryParams",
                                  "eq. (8): u_s = I* sgn(e^T P b_c) [|u_c| + (f^U + |r_m^(n)| + |k^T e|) / b_L]")
      .field("enabled", &SupervisoryParams::enabled, "whether u_s acts.")
      .field("v_bar", &SupervisoryParams::v_bar, "V-bar, u_s acts when V_e = e^T P e / 2 exceeds it.")
      .field("f_upper", &SupervisoryParams::f_upper, "f^U, a bound on |f(q)| of the plant.")
      .field("b_lower", &SupervisoryParams::b_lower, "b_L, a lower bound of the plant's b (0 < b_L <= b).")
      .done();

  py::class_<ControlSignal>(m, "ControlSignal", "The values of one control evaluation")
      .def_readonly("u", &ControlSignal::u)
      .def_readonly("u_c", &ControlSignal::u_c)
      .def_readonly("u_s", &ControlSignal::u_s)
      .def_readonly("v_e", &ControlSignal::v_e)
      .def_readonly("e", &ControlSignal::e)
      .def_readonly("ep", &ControlSignal::ep, "e^T p_n")
      .def_readonly("ok", &ControlSignal::ok)
      .def("__repr__", [](const ControlSignal& s) {
        return repr_call("ControlSignal", {{"u", pyrepr_double(s.u)},
                                           {"u_c", pyrepr_double(s.u_c)},
                                           {"u_s", pyrepr_double(s.u_s)},
                                           {"v_e", pyrepr_double(s.v_e)},
                                           {"e", pyrepr_double(s.e)},
                                           {"ep", pyrepr_double(s.ep)},
                                           {"ok", s.ok ? "True" : "False"}});
      });

  py::class_<ErrorDynamics>(m, "ErrorDynamics",
                            "Desired error dynamics e^(n) + k_n e^(n-1) + ... + k_1 e = 0 and P solving\n"
                            "Lambda^T P + P Lambda = -Q")
      .def(py::init<Eigen::VectorXd, Eigen::MatrixXd>(), py::kw_only(), py::arg("k"), py::arg("Q"),
           "Args:\n"
           "    k: (k_1, ..., k_n), the coefficients of a Hurwitz polynomial (eq. 5).\n"
           "    Q: a symmetric positive definite (n, n) matrix; P solves Lambda^T P + P Lambda = -Q.\n\n"
           "Raises:\n"
           "    ConfigError: k not Hurwitz, Q not symmetric positive definite or of the wrong size.")
      .def_static("from_P", &ErrorDynamics::from_P, py::kw_only(), py::arg("k"), py::arg("P"),
                  "Error dynamics with a given P (Q follows from it).\n\n"
                  "Args:\n"
                  "    k: (k_1, ..., k_n), the coefficients of a Hurwitz polynomial (eq. 5).\n"
                  "    P: the symmetric positive definite (n, n) Lyapunov matrix.")
      .def_static("gains_for_repeated_pole", &ErrorDynamics::gains_for_repeated_pole, py::kw_only(), py::arg("n"),
                  py::arg("pole"), "k for (s + pole)^n")
      .def_property_readonly("order", &ErrorDynamics::order)
      .def_property_readonly("k", &ErrorDynamics::k)
      .def_property_readonly("Q", &ErrorDynamics::Q)
      .def_property_readonly("P", &ErrorDynamics::P)
      .def_property_readonly("p_n", &ErrorDynamics::p_n, "last column of P (eq. 9)")
      .def_property_readonly("companion", &ErrorDynamics::companion)
      .def("residual", &ErrorDynamics::residual, "||Lambda^T P + P Lambda + Q|| / ||Q||")
      .def("poles", &ErrorDynamics::poles, "roots as (n, 2) real and imaginary parts")
      .def(
          "lyapunov_value",
          [](const ErrorDynamics& d, const Eigen::Ref<const Eigen::VectorXd>& e) {
            require(e.size() == d.order(), "e", "needs " + std::to_string(d.order()) + " values");
            Eigen::VectorXd c = e;
            return d.lyapunov_value(c.data());
          },
          py::arg("e"), "V_e = e^T P e / 2")
      .def("__repr__", [](const ErrorDynamics& d) { return repr(d); });

  py::class_<AdaptiveFuzzyController>(m, "AdaptiveFuzzyController",
                                      "u = u_c(x | theta) + u_s(q) with theta adapted by eq. 9 (sect. 2).\n"
                                      "Its calls hold the GIL: threads sharing one controller take turns, and step()\n"
                                      "adapts the one theta they share. sim.simulate() only reads it (its own theta\n"
                                      "per run), so simulations of one controller in threads go in parallel.")
      .def(py::init<fuzzy::TSSystem, ErrorDynamics, std::vector<InputSource>, AdaptationParams, SupervisoryParams, bool,
                    std::string>(),
           py::kw_only(), py::arg("fuzzy"), py::arg("error_dynamics"), py::arg("inputs"),
           py::arg("adaptation") = AdaptationParams{}, py::arg("supervisory") = SupervisoryParams{},
           py::arg("fuzzy_enabled") = true, py::arg("name") = std::string(),
           "A stable adaptive fuzzy tracking controller, u = u_c + u_s (eq. 6).\n\n"
           "Args:\n"
           "    fuzzy: the zero-order Takagi-Sugeno system u_c(x | theta) (eq. 7); its singletons are theta's start.\n"
           "    error_dynamics: k of the Hurwitz polynomial (eq. 5) with Q and the Lyapunov P.\n"
           "    inputs: what feeds each fuzzy input (InputSource: state, error or reference, and a derivative).\n"
           "    adaptation: the adaptation law of eq. 9 (gain nu, per step or continuous, optional bound).\n"
           "    supervisory: the supervisory control of eq. 8 (V-bar, f^U, b_L).\n"
           "    fuzzy_enabled: False leaves the supervisory control alone (u_c = 0).\n"
           "    name: free text, kept in controller files.\n\n"
           "Raises:\n"
           "    ConfigError: inputs that do not match the fuzzy system or the plant order.")
      .def_property_readonly("order", &AdaptiveFuzzyController::order)
      .def_property_readonly("fuzzy", &AdaptiveFuzzyController::fuzzy, py::return_value_policy::copy)
      .def_property_readonly("error_dynamics", &AdaptiveFuzzyController::error_dynamics, py::return_value_policy::copy)
      .def_property_readonly("inputs", &AdaptiveFuzzyController::inputs)
      .def_property_readonly("adaptation", &AdaptiveFuzzyController::adaptation, py::return_value_policy::copy)
      .def_property_readonly("supervisory", &AdaptiveFuzzyController::supervisory, py::return_value_policy::copy)
      .def_property_readonly("fuzzy_enabled", &AdaptiveFuzzyController::fuzzy_enabled)
      .def_property_readonly("name", &AdaptiveFuzzyController::name)
      .def_property("metadata_json", &AdaptiveFuzzyController::metadata, &AdaptiveFuzzyController::set_metadata,
                    "free-form JSON object text stored with the controller; checked when set (ConfigError unless\n"
                    "it is a JSON object), kept compact with sorted keys")
      .def_property_readonly("theta", &AdaptiveFuzzyController::theta,
                             "the working (adapted) singletons; saved, pickled, copied and compared with the\n"
                             "controller (the file's \"theta\", when it differs from the designed singletons)")
      .def("set_theta", &AdaptiveFuzzyController::set_theta, py::arg("theta"),
           "Sets the working singletons theta (one per rule).")
      .def("reset", &AdaptiveFuzzyController::reset, "restore theta to the fuzzy system's singletons")
      .def("with_adaptation", &AdaptiveFuzzyController::with_adaptation, py::arg("adaptation"),
           "A copy with another adaptation law (AdaptationParams).")
      .def("with_supervisory", &AdaptiveFuzzyController::with_supervisory, py::arg("supervisory"),
           "A copy with another supervisory control (SupervisoryParams).")
      .def("with_fuzzy_enabled", &AdaptiveFuzzyController::with_fuzzy_enabled, py::arg("enabled"),
           "A copy with the fuzzy control u_c enabled or not (False: u_c = 0).")
      .def("with_singletons", &AdaptiveFuzzyController::with_singletons, py::arg("theta"),
           "A copy whose fuzzy system has the singletons theta (one per rule).")
      .def(
          "step",
          [](AdaptiveFuzzyController& c, const Eigen::Ref<const Eigen::VectorXd>& q,
             const Eigen::Ref<const Eigen::VectorXd>& r, double dt) { return c.step(q, r, dt); },
          py::arg("q"), py::arg("r"), py::arg("dt"),
          "u at one sampling instant from plant state q (n) and reference r (n + 1 values:\n"
          "r_m and its n derivatives), then theta adapted over dt (per-step law)")
      .def(
          "evaluate",
          [](const AdaptiveFuzzyController& c, const Eigen::Ref<const Eigen::VectorXd>& q,
             const Eigen::Ref<const Eigen::VectorXd>& r) {
            require(q.size() == c.order(), "q", "needs " + std::to_string(c.order()) + " values");
            require(r.size() == c.order() + 1, "r", "needs " + std::to_string(c.order() + 1) + " values");
            ControllerWorkspace ws = c.make_workspace();
            Eigen::VectorXd qc = q, rc = r;
            return c.evaluate(qc.data(), rc.data(), c.theta().data(), ws);
          },
          py::arg("q"), py::arg("r"),
          "The control law with the current theta, without adapting: q, the plant state (n values);\n"
          "r, the reference r_m and its n derivatives (n + 1 values). Returns a ControlSignal.")
      .def("to_json", &controller_to_json, py::kw_only(), py::arg("indent") = 2,
           "The controller file's text (docs/controller-format.md); indent: spaces (-1: one line).")
      .def_static("from_json", &controller_from_json, py::arg("text"), py::arg("source") = "",
                  "Parses a controller file's text; `source` names it in errors.")
      .def_static("load", &load_controller, py::arg("path"), "Reads the controller file at `path`.")
      .def(
          "save", [](const AdaptiveFuzzyController& c, const std::string& path) { save_controller(c, path); },
          py::arg("path"), "Writes the controller file to `path`, atomically.")
      .def(py::self == py::self)
      .def("__copy__", [](const AdaptiveFuzzyController& c) { return c; })
      .def(
          "__deepcopy__", [](const AdaptiveFuzzyController& c, py::dict) { return c; }, py::arg("memo"))
      .def(py::pickle([](const AdaptiveFuzzyController& c) { return controller_to_json(c, -1); },
                      [](const std::string& s) { return controller_from_json(s); }))
      .def("__repr__", [](const AdaptiveFuzzyController& c) { return repr(c); });

  py::class_<ControllerPair>(m, "ControllerPair", "The robot's x- and y-direction controllers (sect. 4.4)")
      .def(py::init([](AdaptiveFuzzyController x, AdaptiveFuzzyController y, const std::string& metadata) {
             return ControllerPair{std::move(x), std::move(y), json::canonical_object(metadata, "metadata_json")};
           }),
           py::kw_only(), py::arg("x"), py::arg("y"), py::arg("metadata_json") = std::string("{}"),
           "Args:\n"
           "    x: the x-direction controller.\n"
           "    y: the y-direction controller.\n"
           "    metadata_json: a JSON object's text kept with the pair (what it was designed for).")
      .def_readwrite("x", &ControllerPair::x)
      .def_readwrite("y", &ControllerPair::y)
      .def_readonly("metadata_json", &ControllerPair::metadata)
      .def("to_json", &controller_pair_to_json, py::kw_only(), py::arg("indent") = 2,
           "The pair file's text; indent: spaces (-1: one line).")
      .def_static("from_json", &controller_pair_from_json, py::arg("text"), py::arg("source") = "",
                  "Parses a pair file's text; `source` names it in errors.")
      .def_static("load", &load_controller_pair, py::arg("path"), "Reads the pair file at `path`.")
      .def(
          "save", [](const ControllerPair& p, const std::string& path) { save_controller_pair(p, path); },
          py::arg("path"), "Writes the pair file to `path`, atomically.")
      .def(py::pickle([](const ControllerPair& p) { return controller_pair_to_json(p, -1); },
                      [](const std::string& s) { return controller_pair_from_json(s); }))
      .def("__repr__", [](const ControllerPair& p) {
        return repr_call("ControllerPair", {{"x", repr(p.x)}, {"y", repr(p.y)}, {"metadata_json", pyrepr(p.metadata)}});
      });

  m.def(
      "ideal_control",
      [](double f, double b, const Eigen::Ref<const Eigen::VectorXd>& r, const Eigen::Ref<const Eigen::VectorXd>& e,
         const Eigen::VectorXd& k) {
        require(e.size() == k.size(), "e", "needs one value per gain");
        require(r.size() == k.size() + 1, "r", "needs n + 1 values");
        Eigen::VectorXd rc = r, ec = e;
        return ideal_control(f, b, rc.data(), ec.data(), k);
      },
      py::kw_only(), py::arg("f"), py::arg("b"), py::arg("r"), py::arg("e"), py::arg("k"),
      "eq. (5): u* = (-f + r_m^(n) + k^T e) / b.\n\n"
      "Args:\n"
      "    f: f(q), the plant's drift at the state.\n"
      "    b: b(q), the plant's input gain.\n"
      "    r: r_m and its n derivatives (n + 1 values).\n"
      "    e: the error and its n - 1 derivatives (n values).\n"
      "    k: (k_1, ..., k_n) of eq. 5.");
  m.attr("CONTROLLER_FORMAT_VERSION") = kControllerFormatVersion;
}

}  // namespace harmonav::python
