#include "harmonav/control/controller_io.hpp"

#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>

#include "harmonav/error.hpp"
#include "harmonav/fuzzy/export.hpp"
#include "harmonav/io.hpp"
#include "harmonav/json.hpp"

namespace harmonav::control {
namespace {

namespace json = harmonav::json;
using Json = json::Value;
using fuzzy::MembershipFunction;
using fuzzy::MFType;
using fuzzy::Partition;

// ------------------------------------------------------------------ reading

using harmonav::json::Array;
using harmonav::json::Object;
using harmonav::json::within;

Partition read_partition(const Object& o) {
  const std::string type = o.text("type", "");
  if (type == "triangular") {
    o.only({"type", "inner_peaks", "inner_flags"});
    std::vector<double> peaks = o.numbers("inner_peaks");
    std::vector<double> flags;
    if (o.has("inner_flags")) {
      const Array f = o.array("inner_flags");
      for (std::size_t i = 0; i < f.size(); ++i)
        flags.push_back(f[i].is_boolean() ? (f[i].get<bool>() ? 1.0 : 0.0) : f.number(i));
    }
    return within(o.path(), [&] { return Partition::triangular(std::move(peaks), std::move(flags)); });
  }
  if (type == "functions") {
    o.only({"type", "functions"});
    const Array list = o.array("functions");
    std::vector<MembershipFunction> mfs;
    for (std::size_t i = 0; i < list.size(); ++i) {
      const Object f = list.object(i);
      const std::string t = f.text("type", "");
      mfs.push_back(within(f.path(), [&] {
        switch (fuzzy::mf_type_from_string(t)) {
          case MFType::triangle:
            f.only({"type", "a", "b", "c"});
            return MembershipFunction::triangle(f.number("a"), f.number("b"), f.number("c"));
          case MFType::gaussian:
            f.only({"type", "center", "sigma"});
            return MembershipFunction::gaussian(f.number("center"), f.number("sigma"));
          case MFType::sigmoid:
            f.only({"type", "slope", "center"});
            return MembershipFunction::sigmoid(f.number("slope"), f.number("center"));
        }
        throw ConfigError("type", "unknown");
      }));
    }
    return within(o.path(), [&] { return Partition::from_functions(std::move(mfs)); });
  }
  o.fail("type", "unknown partition type " + json::preview(json::Value(type)) + " (expected triangular or functions)");
}

Eigen::MatrixXd read_matrix(const Array& rows) {
  if (rows.size() == 0) throw ConfigError(rows.path(), "must be a non-empty array of rows", rows.source());
  Eigen::MatrixXd M;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto row = rows.array(i).numbers();
    if (i == 0) M.resize(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(row.size()));
    if (row.size() != static_cast<std::size_t>(M.cols()))
      throw ConfigError(rows.field(i), "rows must all have the same length", rows.source());
    for (std::size_t c = 0; c < row.size(); ++c) M(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(c)) = row[c];
  }
  return M;
}

Eigen::VectorXd to_vector(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

//! The fuzzy system of a controller that names a .fis file; a relative path is taken
//! from the folder of the controller file (o.source()), else from the working directory.
fuzzy::TSSystem read_fis_system(const Object& o) {
  const std::string file = o.text("fis", "");
  if (file.empty()) o.fail("fis", "must name a .fis file");
  for (const char* key : {"singletons", "output_gain"})
    if (o.has(key)) o.fail(key, "comes from the .fis file named by 'fis'; leave it out");
  std::filesystem::path path(file);
  if (path.is_relative() && !o.source().empty()) path = std::filesystem::path(o.source()).parent_path() / path;
  try {
    return fuzzy::load_fis(path.string());
  } catch (const ConfigError& e) {
    throw ConfigError(o.field("fis") + " '" + path.string() + "'" + (e.field().empty() ? "" : " " + e.field()),
                      e.message(), o.source());
  }
}

AdaptiveFuzzyController read_controller(const Object& o, bool check_format) {
  if (check_format) o.header("harmonav.controller", kControllerFormatVersion);
  o.only({"format", "version", "name", "order", "inputs", "output_gain", "singletons", "theta", "error_dynamics",
          "adaptation", "supervisory", "fuzzy_control", "metadata", "fis"});
  // The fuzzy system may come from a MATLAB/fuzzylite .fis file (inputs then say only what feeds each input).
  std::optional<fuzzy::TSSystem> fis;
  if (o.has("fis")) fis = read_fis_system(o);

  // error dynamics: k with Q or P
  const Object ed = o.object("error_dynamics");
  ed.only({"k", "Q", "P"});
  const Eigen::VectorXd k = to_vector(ed.numbers("k"));
  if (o.has("order")) {
    const int n = o.int_value("order", 1, 1000);
    if (n != k.size())
      o.fail("order", "is " + std::to_string(n) + " but error_dynamics.k has " + std::to_string(k.size()) + " gains");
  }
  ErrorDynamics dynamics = within(ed.path(), [&] {
    if (ed.has("Q")) {
      ErrorDynamics d(k, read_matrix(ed.array("Q")));
      if (ed.has("P")) {
        const Eigen::MatrixXd P = read_matrix(ed.array("P"));
        if (P.rows() != d.P().rows() || P.cols() != d.P().cols() ||
            (P - d.P()).norm() > 1e-9 * std::max(1.0, d.P().norm()))
          ed.fail("P", "does not solve the Lyapunov equation for the given k and Q");
      }
      return d;
    }
    if (ed.has("P")) return ErrorDynamics::from_P(k, read_matrix(ed.array("P")));
    ed.fail("Q", "missing (give Q or P)");
  });

  // inputs
  const Array in = o.array("inputs", 1);
  std::vector<Partition> partitions;
  std::vector<InputSource> sources;
  Eigen::VectorXd gains(static_cast<Eigen::Index>(in.size()));
  if (fis && static_cast<int>(in.size()) != fis->input_count())
    o.fail("inputs", "has " + std::to_string(in.size()) + " entries but the .fis file has " +
                         std::to_string(fis->input_count()) + " inputs");
  for (std::size_t i = 0; i < in.size(); ++i) {
    const Object io = in.object(i);
    if (fis)
      io.only({"signal", "derivative"});
    else
      io.only({"signal", "derivative", "gain", "partition"});
    InputSource src;
    src.signal = within(io.path(), [&] { return signal_from_string(io.text("signal", "")); });
    src.derivative = io.int_value("derivative", 0, 0, 1000);
    sources.push_back(src);
    if (fis) continue;
    gains[static_cast<Eigen::Index>(i)] = io.number("gain", 1.0);
    require_positive(gains[static_cast<Eigen::Index>(i)], io.field("gain"));
    partitions.push_back(read_partition(io.object("partition")));
  }

  fuzzy::TSSystem ts = fis ? std::move(*fis) : within(o.path(), [&] {
    const Eigen::VectorXd singletons = to_vector(o.numbers("singletons"));
    const double output_gain = o.number("output_gain", 1.0);
    return fuzzy::TSSystem(std::move(partitions), singletons, gains, output_gain);
  });

  AdaptationParams ad;
  if (o.has("adaptation")) {
    const Object a = o.object("adaptation");
    a.only({"enabled", "gain", "mode", "theta_bound"});
    ad.enabled = a.boolean("enabled", ad.enabled);
    ad.gain = a.number("gain", ad.gain);
    ad.mode = within(a.path(), [&] { return adaptation_mode_from_string(a.text("mode", to_string(ad.mode))); });
    ad.theta_bound = a.has("theta_bound") ? a.number("theta_bound") : std::numeric_limits<double>::infinity();
  }
  SupervisoryParams sp;
  if (o.has("supervisory")) {
    const Object s = o.object("supervisory");
    s.only({"enabled", "v_bar", "f_upper", "b_lower"});
    sp.enabled = s.boolean("enabled", sp.enabled);
    sp.v_bar = s.number("v_bar", sp.v_bar);
    sp.f_upper = s.number("f_upper", sp.f_upper);
    sp.b_lower = s.number("b_lower", sp.b_lower);
  }
  bool fuzzy_enabled = true;
  if (o.has("fuzzy_control")) {
    const Object f = o.object("fuzzy_control");
    f.only({"enabled"});
    fuzzy_enabled = f.boolean("enabled", true);
  }
  const std::string name = o.text("name", "");
  AdaptiveFuzzyController c = within(o.path(), [&] {
    return AdaptiveFuzzyController(std::move(ts), std::move(dynamics), std::move(sources), ad, sp, fuzzy_enabled, name);
  });
  // the working theta, when the file was saved after adaptation (absent: the singletons)
  if (o.has("theta")) within(o.path(), [&] { c.set_theta(to_vector(o.numbers("theta"))); });
  c.set_metadata(o.metadata());
  return c;
}

// ------------------------------------------------------------------ writing

Json matrix_json(const Eigen::MatrixXd& M) {
  Json rows = Json::array();
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    Json row = Json::array();
    for (Eigen::Index j = 0; j < M.cols(); ++j) row.push_back(M(i, j));
    rows.push_back(row);
  }
  return rows;
}

Json partition_json(const Partition& p) {
  if (p.is_triangular())
    return {{"type", "triangular"}, {"inner_peaks", p.inner_peaks()}, {"inner_flags", p.inner_flags()}};
  Json list = Json::array();
  for (const auto& f : p.functions()) {
    const auto& q = f.parameters();
    switch (f.type()) {
      case MFType::triangle:
        list.push_back({{"type", "triangle"}, {"a", q[0]}, {"b", q[1]}, {"c", q[2]}});
        break;
      case MFType::gaussian:
        list.push_back({{"type", "gaussian"}, {"center", q[0]}, {"sigma", q[1]}});
        break;
      case MFType::sigmoid:
        list.push_back({{"type", "sigmoid"}, {"slope", q[0]}, {"center", q[1]}});
        break;
    }
  }
  return {{"type", "functions"}, {"functions", list}};
}

Json controller_json(const AdaptiveFuzzyController& c, bool with_header) {
  Json j;
  if (with_header) {
    j["format"] = "harmonav.controller";
    j["version"] = kControllerFormatVersion;
  }
  j["name"] = c.name();
  j["order"] = c.order();
  Json inputs = Json::array();
  const auto& ts = c.fuzzy();
  for (int i = 0; i < ts.input_count(); ++i) {
    inputs.push_back({{"signal", to_string(c.inputs()[i].signal)},
                      {"derivative", c.inputs()[i].derivative},
                      {"gain", ts.input_gains()[i]},
                      {"partition", partition_json(ts.input(i))}});
  }
  j["inputs"] = inputs;
  j["output_gain"] = ts.output_gain();
  j["singletons"] = std::vector<double>(ts.singletons().data(), ts.singletons().data() + ts.singletons().size());
  // the adapted theta, only when it differs from the singletons (a freshly designed or reset controller has none)
  if (c.theta() != ts.singletons())
    j["theta"] = std::vector<double>(c.theta().data(), c.theta().data() + c.theta().size());
  const auto& ed = c.error_dynamics();
  j["error_dynamics"] = {{"k", std::vector<double>(ed.k().data(), ed.k().data() + ed.k().size())},
                         {"Q", matrix_json(ed.Q())},
                         {"P", matrix_json(ed.P())}};
  const auto& ad = c.adaptation();
  j["adaptation"] = {{"enabled", ad.enabled}, {"gain", ad.gain}, {"mode", to_string(ad.mode)}};
  j["adaptation"]["theta_bound"] = std::isinf(ad.theta_bound) ? Json(nullptr) : Json(ad.theta_bound);
  const auto& sp = c.supervisory();
  j["supervisory"] = {{"enabled", sp.enabled}, {"v_bar", sp.v_bar}, {"f_upper", sp.f_upper}, {"b_lower", sp.b_lower}};
  j["fuzzy_control"] = {{"enabled", c.fuzzy_enabled()}};
  j["metadata"] = json::parse(c.metadata());  // checked by set_metadata
  return j;
}

}  // namespace

std::string controller_to_json(const AdaptiveFuzzyController& c, int indent) {
  return controller_json(c, true).dump(indent) + "\n";
}

AdaptiveFuzzyController controller_from_json(const std::string& text, const std::string& source) {
  return json::with_source(source,
                           [&] { return read_controller(Object(json::parse(text, source), "", source), true); });
}

AdaptiveFuzzyController load_controller(const std::string& path) {
  return json::with_source(path, [&] { return read_controller(Object(json::parse_file(path), "", path), true); });
}

void save_controller(const AdaptiveFuzzyController& c, const std::string& path) {
  write_text_file_atomic(path, controller_to_json(c));
}

std::string controller_pair_to_json(const ControllerPair& pair, int indent) {
  Json j;
  j["format"] = "harmonav.controller_pair";
  j["version"] = kControllerFormatVersion;
  j["x"] = controller_json(pair.x, false);
  j["y"] = controller_json(pair.y, false);
  j["metadata"] = json::parse(json::canonical_object(pair.metadata, "metadata"));
  return j.dump(indent) + "\n";
}

namespace {
ControllerPair read_pair(const json::Value& j, const std::string& source) {
  return json::with_source(source, [&] {
    const Object o(j, "", source);
    o.header("harmonav.controller_pair", kControllerFormatVersion);
    o.only({"format", "version", "x", "y", "metadata"});
    return ControllerPair{read_controller(o.object("x"), false), read_controller(o.object("y"), false), o.metadata()};
  });
}
}  // namespace

ControllerPair controller_pair_from_json(const std::string& text, const std::string& source) {
  return read_pair(json::parse(text, source), source);
}

ControllerPair load_controller_pair(const std::string& path) { return read_pair(json::parse_file(path), path); }

void save_controller_pair(const ControllerPair& pair, const std::string& path) {
  write_text_file_atomic(path, controller_pair_to_json(pair));
}

}  // namespace harmonav::control
