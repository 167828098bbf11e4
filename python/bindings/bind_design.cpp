// Bindings of harmonav::design.
#include "common.hpp"
#include "harmonav/design/axis.hpp"
#include "harmonav/design/encoding.hpp"
#include "harmonav/design/problem.hpp"
#include "harmonav/design/training.hpp"
#include "harmonav/error.hpp"
#include "interrupt.hpp"
#include "params.hpp"

namespace harmonav::python {

using namespace harmonav::design;

void bind_design(py::module_& m) {
  py::enum_<Structure>(m, "Structure", "Fixed (5 MFs per input, all present) or variable (free structural flags)")
      .value("fixed", Structure::fixed)
      .value("variable", Structure::variable);
  py::enum_<Strategy>(m, "Strategy", "The strategies of sect. 3.3")
      .value("ba", Strategy::ba, "the optimiser alone, theta fixed during each simulation")
      .value("con", Strategy::con, "HASBA-Con: adapted by eq. 9, the adapted theta written back")
      .value("pref", Strategy::pref, "HASBA-Pref: with and without adaptation, the better decides");
  py::enum_<AxisInputs>(m, "AxisInputs", "Signals feeding an axis controller's fuzzy system")
      .value("error_reference", AxisInputs::error_reference, "(e, r_m')")
      .value("state", AxisInputs::state, "q alone (the paper's state feedback)")
      .value("error", AxisInputs::error, "e alone");

  ParamsBinder<EncodingParams>(m, "EncodingParams", "Settings of the harmony encoding (eq. 10, 18-19)")
      .field("structure", &EncodingParams::structure,
             "fixed (fixed_inner_mfs inner MFs per input) or variable (structural flags decide).")
      .field("fixed_inner_mfs", &EncodingParams::fixed_inner_mfs,
             "inner MFs per input with the fixed structure (3: 5 MFs in all).")
      .field("max_inner_mfs", &EncodingParams::max_inner_mfs,
             "inner MFs per input with the variable structure (4: 2 to 6 MFs).")
      .field("min_gap", &EncodingParams::min_gap,
             "the smallest distance between neighbouring peaks after decoding (scaled units).")
      .field("input_gain_min", &EncodingParams::input_gain_min,
             "the lower end of each input's scaling gain range (empty: default_gain_range).")
      .field("input_gain_max", &EncodingParams::input_gain_max,
             "the upper end of each input's range (empty: default_gain_range).")
      .field("output_gain_min", &EncodingParams::output_gain_min, "the lower end of the output gain g_u's range.")
      .field("output_gain_max", &EncodingParams::output_gain_max, "the upper end of g_u's range.")
      .field("theta_limit", &EncodingParams::theta_limit, "singletons in [-theta_limit, theta_limit].")
      .field("log_gains", &EncodingParams::log_gains, "gains encoded as log10(gain) (they span decades).")
      .done();

  m.def("default_gain_range", &default_gain_range, py::arg("source"),
        "The (min, max) scaling gain range of an input fed by `source` (an InputSource): error e [0.5, 20] 1/m,\n"
        "reference velocity r_m' [1, 50] s/m, state q or reference r_m [0.02, 2] 1/m, else [0.1, 10].");

  py::class_<HarmonyEncoding>(m, "HarmonyEncoding",
                              "Z = [flags | centres | gains | singletons] (eq. 10, 18-19) and its decoding")
      .def(py::init<std::vector<control::InputSource>, EncodingParams>(), py::kw_only(), py::arg("inputs"),
           py::arg("params") = EncodingParams{},
           "inputs: what feeds each fuzzy input (InputSource); params: the encoding's settings.")
      .def_property_readonly("params", &HarmonyEncoding::params, py::return_value_policy::copy)
      .def_property_readonly("inputs", &HarmonyEncoding::inputs)
      .def_property_readonly("input_count", &HarmonyEncoding::input_count)
      .def_property_readonly("inner_per_input", &HarmonyEncoding::inner_per_input)
      .def_property_readonly("mf_per_input", &HarmonyEncoding::mf_per_input)
      .def_property_readonly("rule_count", &HarmonyEncoding::rule_count)
      .def_property_readonly("dimension", &HarmonyEncoding::dimension)
      .def_property_readonly("flag_offset", &HarmonyEncoding::flag_offset)
      .def_property_readonly("centre_offset", &HarmonyEncoding::centre_offset)
      .def_property_readonly("gain_offset", &HarmonyEncoding::gain_offset)
      .def_property_readonly("theta_offset", &HarmonyEncoding::theta_offset)
      .def_property_readonly("bounds", &HarmonyEncoding::bounds)
      .def_property_readonly("variable_names", &HarmonyEncoding::variable_names)
      .def("decode", py::overload_cast<const Eigen::Ref<const Eigen::VectorXd>&>(&HarmonyEncoding::decode, py::const_),
           py::arg("z"), "the fuzzy system of harmony z")
      .def("decode_controller", &HarmonyEncoding::decode_controller, py::arg("z"), py::arg("base"),
           "the controller of harmony z, everything else from base")
      .def("encode", &HarmonyEncoding::encode, py::arg("system"), "The harmony of the TSSystem `system`.")
      .def("mf_counts", &HarmonyEncoding::mf_counts, py::arg("z"), "The MFs present per input in harmony z.")
      .def("__repr__", [](const HarmonyEncoding& e) {
        return repr_call("HarmonyEncoding", {{"inputs", std::to_string(e.input_count()) + " inputs"},
                                             {"params", pyrepr(e.params())},
                                             {"dimension", std::to_string(e.dimension())}});
      });

  py::enum_<AxisSingletons>(m, "AxisSingletons", "where an axis controller's singletons start")
      .value("ideal", AxisSingletons::ideal, "the ideal control u* = r_m' + k_1 e of eq. 5 at the rule peaks")
      .value("zeros", AxisSingletons::zeros, "zero: left to adaptation or design");
  ParamsBinder<AxisControllerParams> axis(m, "AxisControllerParams", "Settings of one robot axis's controller");
  axis.field("inputs", &AxisControllerParams::inputs, "the fuzzy inputs (AxisInputs).")
      .field("pole", &AxisControllerParams::pole, "k_1 of the error dynamics [1/s].")
      .field("adaptation_gain", &AxisControllerParams::adaptation_gain, "nu of eq. 9 (0: adaptation off).")
      .field("adaptation_mode", &AxisControllerParams::adaptation_mode, "how eq. 9 is integrated.")
      .field("supervisory", &AxisControllerParams::supervisory, "whether u_s of eq. 8 acts.")
      .field("v_bar", &AxisControllerParams::v_bar, "V-bar of eq. 8.")
      .field("name", &AxisControllerParams::name, "free text, kept in controller files.")
      .field("mf_count", &AxisControllerParams::mf_count, "uniform MFs per input.")
      .field("error_range", &AxisControllerParams::error_range, "e [m] mapped onto [-1, 1] (gain 1 / range).")
      .field("rate_range", &AxisControllerParams::rate_range, "r_m' [m/s] mapped onto [-1, 1].")
      .field("state_range", &AxisControllerParams::state_range, "q [m] mapped onto [-1, 1].")
      .field("singletons", &AxisControllerParams::singletons,
             "where the singletons start (the ideal control of eq. 5, or zero).");
  axis.done();
  m.def("paper_axis_params", &paper_axis_params, py::arg("axis"),
        "The paper's settings of the x- or y-direction controller (sect. 4.4): AxisControllerParams()\n"
        "named \"x\" or \"y\" with adaptation gain nu_x = 0.01 or nu_y = 0.1.\n\n"
        "Args:\n"
        "    axis: \"x\" or \"y\".\n\n"
        "Raises:\n"
        "    ConfigError: another axis (field axis).");
  // both builders take the fields of AxisControllerParams as keywords, their defaults from a default-built one
  const std::string controller = "harmonav._core.control.AdaptiveFuzzyController";
  axis.def_function(
      m, "axis_controller", [](const AxisControllerParams& p) { return axis_controller(p); },
      "A controller for one robot axis q' = u (eq. 23).", controller);
  axis.def_function(
      m, "axis_base_controller", [](const AxisControllerParams& p) { return axis_base_controller(p); },
      "The base controller a design replaces the fuzzy system of: axis_controller with zero singletons.", controller);

  ParamsBinder<TrainingPathParams>(m, "TrainingPathParams", "Settings of the training reference generator")
      .field("speed", &TrainingPathParams::speed, "the robot's speed along the path [m/s].")
      .field("planned_length", &TrainingPathParams::planned_length, "the length of one planned path [m].")
      .field("fraction", &TrainingPathParams::fraction,
             "the fraction of each planned path tracked before replanning (sect. 4.2).")
      .field("segments", &TrainingPathParams::segments, "planned paths (tracked fractions) in one reference.")
      .field("max_curvature", &TrainingPathParams::max_curvature, "the largest path curvature [1/m].")
      .field("goal_heading", &TrainingPathParams::goal_heading, "the direction of the goal [rad].")
      .field("goal_pull", &TrainingPathParams::goal_pull,
             "curvature per radian of heading error turning the path toward the goal [1/m].")
      .field("replan_jump", &TrainingPathParams::replan_jump,
             "the largest offset between a segment's end and the next one's start [m].")
      .field("start_offset", &TrainingPathParams::start_offset, "the robot starts this far behind the first point [m].")
      .field("dt", &TrainingPathParams::dt, "the sampling time [s].")
      .done();

  py::class_<TrainingPath>(m, "TrainingPath", "A sampled reference pair (x_r(t), y_r(t)) with velocities")
      .def(py::init([](Eigen::VectorXd t, Eigen::VectorXd x, Eigen::VectorXd y, Eigen::VectorXd vx, Eigen::VectorXd vy,
                       double x0, double y0) {
             require(t.size() >= 2, "t", "needs at least 2 samples");
             require(x.size() == t.size() && y.size() == t.size() && vx.size() == t.size() && vy.size() == t.size(),
                     "x", "t, x, y, vx and vy need the same length");
             return TrainingPath{std::move(t), std::move(x), std::move(y), std::move(vx), std::move(vy), x0, y0};
           }),
           py::kw_only(), py::arg("t"), py::arg("x"), py::arg("y"), py::arg("vx"), py::arg("vy"), py::arg("x0"),
           py::arg("y0"),
           "t: the sample times [s] (>= 2); x, y: the reference positions [m]; vx, vy: their velocities\n"
           "[m/s]; x0, y0: the robot's start [m].")
      .def_readonly("t", &TrainingPath::t)
      .def_readonly("x", &TrainingPath::x)
      .def_readonly("y", &TrainingPath::y)
      .def_readonly("vx", &TrainingPath::vx)
      .def_readonly("vy", &TrainingPath::vy)
      .def_readonly("x0", &TrainingPath::x0)
      .def_readonly("y0", &TrainingPath::y0)
      .def_property_readonly("duration", &TrainingPath::duration)
      .def("x_reference", &TrainingPath::x_reference)
      .def("y_reference", &TrainingPath::y_reference)
      .def("__repr__", [](const TrainingPath& p) {
        return "TrainingPath(" + std::to_string(p.t.size()) + " samples, duration=" + pyrepr_double(p.duration()) + ")";
      });
  m.def("generate_training_path", &generate_training_path, py::arg("params") = TrainingPathParams{}, py::kw_only(),
        py::arg("seed") = 0,
        "A reference pair like the image-plane planner's: params, its settings; seed, the random seed.");

  py::class_<TrainingCase>(m, "TrainingCase", "One training reference with its simulation settings")
      .def(py::init([](sim::Reference r, sim::SimulationOptions o, double w) {
             return TrainingCase{r, o, w};
           }),
           py::kw_only(), py::arg("reference"), py::arg("options"), py::arg("weight") = 1.0,
           "reference: the sim.Reference tracked; options: its SimulationOptions; weight: its share of the cost.")
      .def_readwrite("reference", &TrainingCase::reference)
      .def_readwrite("options", &TrainingCase::options)
      .def_readwrite("weight", &TrainingCase::weight);

  py::class_<CandidateEvaluation>(m, "CandidateEvaluation", "One candidate under one strategy")
      .def_readonly("cost", &CandidateEvaluation::cost)
      .def_readonly("iae_fixed", &CandidateEvaluation::iae_fixed)
      .def_readonly("iae_adaptive", &CandidateEvaluation::iae_adaptive)
      .def_readonly("adapted", &CandidateEvaluation::adapted)
      .def_readonly("theta", &CandidateEvaluation::theta)
      .def_readonly("simulations", &CandidateEvaluation::simulations)
      .def("__repr__", [](const CandidateEvaluation& e) {
        return repr_call("CandidateEvaluation", {{"cost", pyrepr_double(e.cost)},
                                                 {"iae_fixed", pyrepr_double(e.iae_fixed)},
                                                 {"iae_adaptive", pyrepr_double(e.iae_adaptive)},
                                                 {"adapted", e.adapted ? "True" : "False"}});
      });

  py::class_<ControllerDesignProblem, optim::Problem>(
      m, "ControllerDesignProblem",
      "Design of one controller as an optim.Problem: harmony -> controller -> simulations -> IAE.\n"
      "Its calls release the GIL and are safe from many threads (the simulation counter is atomic).")
      .def(py::init<control::AdaptiveFuzzyController, sim::Plant, std::vector<TrainingCase>, HarmonyEncoding,
                    Strategy>(),
           py::kw_only(), py::arg("base"), py::arg("plant"), py::arg("cases"), py::arg("encoding"), py::arg("strategy"),
           "Args:\n"
           "    base: the controller whose fuzzy system each harmony replaces.\n"
           "    plant: the sim.Plant simulated.\n"
           "    cases: the TrainingCase list (references and options).\n"
           "    encoding: the HarmonyEncoding of the candidates.\n"
           "    strategy: BA, HASBA-Con or HASBA-Pref (Strategy).")
      .def_property_readonly("encoding", &ControllerDesignProblem::encoding, py::return_value_policy::copy)
      .def_property_readonly("strategy", &ControllerDesignProblem::strategy)
      .def_property_readonly("base", &ControllerDesignProblem::base)
      .def_property_readonly("adaptive_base", &ControllerDesignProblem::adaptive_base)
      .def_property_readonly("fixed_base", &ControllerDesignProblem::fixed_base)
      .def_property_readonly("simulations", &ControllerDesignProblem::simulations)
      .def(
          "evaluate_candidate",
          [](const ControllerDesignProblem& p, const Eigen::VectorXd& z, std::optional<Strategy> s) {
            return interruptible([&] { return p.evaluate_candidate(z, s ? *s : p.strategy()); });
          },
          py::arg("z"), py::arg("strategy") = py::none(),
          "The CandidateEvaluation of harmony z under `strategy` (default: the problem's).")
      .def(
          "evaluate",
          [](const ControllerDesignProblem& p, Eigen::MatrixXd X) {
            // X: (m, d); returns (costs, rewritten X)
            Eigen::MatrixXd cols = X.transpose();
            Eigen::VectorXd out(cols.cols());
            const long spent = interruptible([&] { return p.evaluate(cols, out); });
            return py::make_tuple(out, Eigen::MatrixXd(cols.transpose()), spent);
          },
          py::arg("X"), "the strategy on the rows of X: (costs, X with written-back theta, evaluations)")
      .def(
          "training_iae",
          [](const ControllerDesignProblem& p, const control::AdaptiveFuzzyController& c) {
            return interruptible([&] { return p.training_iae(c); });
          },
          py::arg("controller"), "The weighted training IAE of `controller` over the cases.");

  py::class_<DesignResult>(m, "DesignResult", "A designed controller")
      .def_readonly("controller", &DesignResult::controller)
      .def_readonly("harmony", &DesignResult::harmony)
      .def_readonly("cost", &DesignResult::cost)
      .def_readonly("training_iae", &DesignResult::training_iae)
      .def_readonly("adaptation_enabled", &DesignResult::adaptation_enabled)
      .def_readonly("mf_counts", &DesignResult::mf_counts)
      .def_readonly("active_rules", &DesignResult::active_rules)
      .def_readonly("simulations", &DesignResult::simulations)
      .def_readonly("optimization", &DesignResult::optimization)
      .def("__repr__", [](const DesignResult& r) {
        return repr_call("DesignResult", {{"cost", pyrepr_double(r.cost)},
                                          {"training_iae", pyrepr_double(r.training_iae)},
                                          {"adaptation_enabled", r.adaptation_enabled ? "True" : "False"},
                                          {"mf_counts", pyrepr_list(r.mf_counts)},
                                          {"simulations", std::to_string(r.simulations)}});
      });

  m.def(
      "design_controller",
      [](const ControllerDesignProblem& p, const optim::Optimizer& opt, std::uint64_t seed, int threads, bool history) {
        optim::RunOptions run;
        run.seed = seed;
        run.threads = threads;
        run.record_history = history;
        return interruptible([&] { return design_controller(p, opt, run); });
      },
      py::arg("problem"), py::arg("optimizer"), py::kw_only(), py::arg("seed") = 0, py::arg("threads") = 1,
      py::arg("record_history") = true,
      "Runs the optimiser on the design problem and delivers the controller.\n\n"
      "Args:\n"
      "    problem: the ControllerDesignProblem.\n"
      "    optimizer: the optim.Optimizer (DyHS, HS, IHS, GA, PSO).\n"
      "    seed: the random seed.\n"
      "    threads: threads evaluating the candidates (0: one per core).\n"
      "    record_history: keep the optimiser's history in the result.");

  m.def("strategy_from_string", &strategy_from_string, py::arg("name"), "The Strategy of that `name`.");
  m.def("structure_from_string", &structure_from_string, py::arg("name"), "The Structure of that `name`.");
}

}  // namespace harmonav::python
