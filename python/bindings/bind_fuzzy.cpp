// Bindings of harmonav::fuzzy.
#include "common.hpp"
#include "harmonav/error.hpp"
#include "harmonav/fuzzy/export.hpp"
#include "harmonav/fuzzy/membership.hpp"
#include "harmonav/fuzzy/ts_system.hpp"

namespace harmonav::python {

using namespace harmonav::fuzzy;
using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

std::string repr(const MembershipFunction& f) {
  const auto& p = f.parameters();
  switch (f.type()) {
    case MFType::triangle:
      return repr_call("MembershipFunction.triangle",
                       {{"a", pyrepr_double(p[0])}, {"b", pyrepr_double(p[1])}, {"c", pyrepr_double(p[2])}});
    case MFType::gaussian:
      return repr_call("MembershipFunction.gaussian",
                       {{"center", pyrepr_double(p[0])}, {"sigma", pyrepr_double(p[1])}});
    case MFType::sigmoid:
      return repr_call("MembershipFunction.sigmoid", {{"slope", pyrepr_double(p[0])}, {"center", pyrepr_double(p[1])}});
  }
  return "MembershipFunction(?)";
}

std::string repr(const Partition& p) {
  if (p.is_triangular())
    return repr_call("Partition.triangular",
                     {{"inner_peaks", pyrepr_list(p.inner_peaks())}, {"inner_flags", pyrepr_list(p.inner_flags())}});
  std::string list = "[";
  for (std::size_t i = 0; i < p.functions().size(); ++i) list += (i ? ", " : "") + repr(p.functions()[i]);
  return repr_call("Partition.from_functions", {{"functions", list + "]"}});
}

std::string repr(const TSSystem& s) {
  std::string inputs = "[";
  for (int i = 0; i < s.input_count(); ++i) inputs += (i ? ", " : "") + repr(s.input(i));
  inputs += "]";
  return repr_call("TSSystem", {{"inputs", inputs},
                                {"singletons", repr_vector(s.singletons())},
                                {"input_gains", repr_vector(s.input_gains())},
                                {"output_gain", pyrepr_double(s.output_gain())}});
}

void bind_fuzzy(py::module_& m) {
  m.attr("MAX_MFS_PER_INPUT") = kMaxMfsPerInput;
  m.attr("MAX_RULES") = kMaxRules;
  py::enum_<MFType>(m, "MFType", "Kind of membership function")
      .value("triangle", MFType::triangle)
      .value("gaussian", MFType::gaussian)
      .value("sigmoid", MFType::sigmoid);

  py::class_<MembershipFunction>(m, "MembershipFunction",
                                 "A membership function mu(x) in [0, 1]: triangle, Gaussian or sigmoid")
      .def_static("triangle", &MembershipFunction::triangle, py::kw_only(), py::arg("a"), py::arg("b"), py::arg("c"),
                  "0 outside (a, c), 1 at the peak b, linear in between")
      .def_static("gaussian", &MembershipFunction::gaussian, py::kw_only(), py::arg("center"), py::arg("sigma"),
                  "exp(-((x - center) / sigma)^2 / 2)")
      .def_static("sigmoid", &MembershipFunction::sigmoid, py::kw_only(), py::arg("slope"), py::arg("center"),
                  "1 / (1 + exp(-slope (x - center)))")
      .def_property_readonly("type", &MembershipFunction::type)
      .def_property_readonly("parameters",
                             [](const MembershipFunction& f) {
                               const auto& p = f.parameters();
                               return std::vector<double>(p.begin(), p.end());
                             })
      .def(
          "__call__", [](const MembershipFunction& f, double x) { return f(x); }, py::arg("x"))
      .def(
          "__call__",
          [](const MembershipFunction& f, const Eigen::Ref<const Eigen::ArrayXd>& x) {
            Eigen::ArrayXd out(x.size());
            for (Eigen::Index i = 0; i < x.size(); ++i) out[i] = f(x[i]);
            return out;
          },
          py::arg("x"))
      .def(py::self == py::self)
      .def("__repr__", [](const MembershipFunction& f) { return repr(f); });

  py::class_<Partition>(m, "Partition",
                        "The fuzzy partition of one scaled input: a triangular partition of [-1, 1] with structural\n"
                        "flags (sect. 3.1), or a list of membership functions")
      .def_static("triangular", &Partition::triangular, py::kw_only(), py::arg("inner_peaks"),
                  py::arg("inner_flags") = std::vector<double>{},
                  "Outer peaks fixed at -1 and 1; inner peaks strictly increasing in (-1, 1); an inner MF is\n"
                  "present when its flag is >= 0.5. Each present MF reaches the peaks of its present neighbours.")
      .def_static("uniform", &Partition::uniform, py::kw_only(), py::arg("mf_count"),
                  "mf_count evenly spaced triangular MFs on [-1, 1]")
      .def_static("from_functions", &Partition::from_functions, py::kw_only(), py::arg("functions"))
      .def_property_readonly("is_triangular", &Partition::is_triangular)
      .def_property_readonly("size", &Partition::size, "number of MFs, absent ones included")
      .def_property_readonly("active_count", &Partition::active_count)
      .def("active", &Partition::active, py::arg("j"))
      .def_property_readonly("peaks", &Partition::peaks)
      .def_property_readonly("inner_peaks", &Partition::inner_peaks)
      .def_property_readonly("inner_flags", &Partition::inner_flags)
      .def_property_readonly("functions", &Partition::functions)
      .def("support", &Partition::support, py::arg("j"),
           "MF j as (left foot, peak, right foot), reaching the nearest present neighbours")
      .def("membership", &Partition::membership, py::arg("j"), py::arg("x"))
      .def(
          "membership",
          [](const Partition& p, int j, const Eigen::Ref<const Eigen::ArrayXd>& x) {
            Eigen::ArrayXd out(x.size());
            for (Eigen::Index i = 0; i < x.size(); ++i) out[i] = p.membership(j, x[i]);
            return out;
          },
          py::arg("j"), py::arg("x"))
      .def(py::self == py::self)
      .def("__len__", &Partition::size)
      .def("__repr__", [](const Partition& p) { return repr(p); });

  py::class_<TSSystem>(m, "TSSystem",
                       "Zero-order Takagi-Sugeno fuzzy system (eq. 7): u = g_u * theta^T xi(g .* x), product\n"
                       "t-norm, complete rule base numbered row-major (first input slowest).\n"
                       "Immutable once built: evaluate_many() releases the GIL and is safe from many threads.")
      .def(py::init([](std::vector<Partition> inputs, Eigen::VectorXd singletons, std::optional<Eigen::VectorXd> gains,
                       double output_gain) {
             return TSSystem(std::move(inputs), std::move(singletons), gains ? *gains : Eigen::VectorXd(), output_gain);
           }),
           py::kw_only(), py::arg("inputs"), py::arg("singletons"), py::arg("input_gains") = py::none(),
           py::arg("output_gain") = 1.0,
           "A zero-order Takagi-Sugeno system (eq. 7).\n\n"
           "Args:\n"
           "    inputs: one Partition per input (triangular with structural flags, or membership functions).\n"
           "    singletons: theta, one per rule of the complete rule base (the product of the partition sizes),\n"
           "        row-major with the first input's MF index slowest.\n"
           "    input_gains: g, the gain of each input (default all 1): the partitions see g * x.\n"
           "    output_gain: g_u, multiplying the weighted average.\n\n"
           "Raises:\n"
           "    ConfigError: a singleton count that is not the rule count, non-positive gains.")
      .def_property_readonly("input_count", &TSSystem::input_count)
      .def_property_readonly("rule_count", &TSSystem::rule_count)
      .def_property_readonly("active_rule_count", &TSSystem::active_rule_count)
      .def_property_readonly("inputs", &TSSystem::inputs)
      .def_property("singletons", &TSSystem::singletons, &TSSystem::set_singletons)
      .def_property_readonly("input_gains", &TSSystem::input_gains)
      .def_property_readonly("output_gain", &TSSystem::output_gain)
      .def("rule_active", &TSSystem::rule_active, py::arg("rule"))
      .def("rule_antecedents", &TSSystem::rule_antecedents, py::arg("rule"))
      .def("rule_index", &TSSystem::rule_index, py::arg("mf_indices"))
      .def(
          "evaluate", [](const TSSystem& s, const Eigen::Ref<const Eigen::VectorXd>& x) { return s.evaluate(x); },
          py::arg("x"), "u_c at one input vector")
      .def(
          "basis",
          [](const TSSystem& s, const Eigen::Ref<const Eigen::VectorXd>& x) {
            Eigen::VectorXd xi(s.rule_count());
            s.evaluate(x, xi);
            return xi;
          },
          py::arg("x"), "the normalised firing strengths xi (one per rule, eq. 7)")
      .def(
          "evaluate_many",
          [](const TSSystem& s, const Eigen::Ref<const RowMatrix>& X) {
            require(X.cols() == s.input_count(), "x",
                    "needs " + std::to_string(s.input_count()) + " columns, got " + std::to_string(X.cols()));
            Eigen::VectorXd out(X.rows());
            {
              py::gil_scoped_release release;
              Firing f = s.make_firing();
              for (Eigen::Index i = 0; i < X.rows(); ++i) out[i] = s.evaluate(X.row(i).data(), f);
            }
            return out;
          },
          py::arg("x"), "u_c at every row of an (m, inputs) array")
      .def("to_fis", &to_fis, py::kw_only(), py::arg("name") = "harmonav",
           py::arg("input_names") = std::vector<std::string>{}, py::arg("output_name") = "u",
           "MATLAB .fis text (sugeno, prod, wtaver) taking raw inputs")
      .def_static(
          "from_fis",
          [](const py::object& path_or_text) {
            // A path (str or os.PathLike) or the text itself: text has a newline or a [System] header.
            const bool is_path_like = py::isinstance(path_or_text, py::module_::import("os").attr("PathLike"));
            const std::string value =
                is_path_like ? py::str(py::module_::import("os").attr("fspath")(path_or_text)).cast<std::string>()
                             : path_or_text.cast<std::string>();
            if (!is_path_like && (value.find('\n') != std::string::npos || value.find("[System]") != std::string::npos))
              return from_fis(value);
            return load_fis(value);
          },
          py::arg("path_or_text"),
          "The zero-order Sugeno system of a MATLAB .fis file (a path) or of .fis text (MATLAB, fuzzylite's\n"
          "FisExporter or to_fis). Inputs whose MFs form a triangular partition of a range symmetric about 0\n"
          "come back as triangular partitions with gain 1 / (range end); other trimf, gaussmf and sigmf MFs\n"
          "are kept as they are. Raises ConfigError naming the section, line and construct that cannot be\n"
          "represented (mamdani, linear outputs, min t-norm, OR or negated rules, weights, an incomplete\n"
          "rule base, other MF types). from_fis(s.to_fis()) evaluates as s does.\n\n"
          "Args:\n"
          "    path_or_text: a path (str or os.PathLike) of a .fis file, or the .fis text itself (a str\n"
          "        holding a newline or a [System] header).\n\n"
          "Returns:\n"
          "    TSSystem: the system, taking the .fis file's raw inputs.")
      .def("to_c_header", &to_c_header, py::kw_only(), py::arg("symbol"),
           "self-contained C99 header defining double <symbol>(const double *inputs)")
      .def(py::self == py::self)
      .def("__repr__", [](const TSSystem& s) { return repr(s); });
}

}  // namespace harmonav::python
