#include "harmonav/control/controller_io.hpp"

#include <cmath>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>

#include "harmonav/error.hpp"
#include "harmonav/fuzzy/export.hpp"
#include "harmonav/io.hpp"

namespace harmonav::control {
namespace {

using json = nlohmann::json;
using fuzzy::MembershipFunction;
using fuzzy::MFType;
using fuzzy::Partition;

// ------------------------------------------------------------------ reading

//! A JSON object being read at `path`, with checks that name the field.
class Obj {
 public:
  Obj(const json& j, std::string path) : j_(j), path_(std::move(path)) {
    if (!j_.is_object()) throw ConfigError(path_.empty() ? "(top level)" : path_, "must be a JSON object");
  }

  std::string field(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  bool has(const std::string& key) const { return j_.contains(key) && !j_.at(key).is_null(); }

  const json& at(const std::string& key) const {
    if (!j_.contains(key)) throw ConfigError(field(key), "missing");
    return j_.at(key);
  }

  void only(std::initializer_list<const char*> keys) const {
    std::set<std::string> allowed(keys.begin(), keys.end());
    for (auto it = j_.begin(); it != j_.end(); ++it)
      if (!allowed.count(it.key())) throw ConfigError(field(it.key()), "unknown key");
  }

  double number(const std::string& key) const { return as_number(at(key), field(key)); }
  double number(const std::string& key, double fallback) const { return has(key) ? number(key) : fallback; }
  bool boolean(const std::string& key, bool fallback) const {
    if (!has(key)) return fallback;
    if (!at(key).is_boolean()) throw ConfigError(field(key), "must be true or false");
    return at(key).get<bool>();
  }
  std::string text(const std::string& key, const std::string& fallback) const {
    if (!has(key)) return fallback;
    if (!at(key).is_string()) throw ConfigError(field(key), "must be a string");
    return at(key).get<std::string>();
  }
  int integer(const std::string& key) const {
    const json& v = at(key);
    if (!v.is_number_integer()) throw ConfigError(field(key), "must be an integer");
    return v.get<int>();
  }
  std::vector<double> numbers(const std::string& key) const { return as_numbers(at(key), field(key)); }
  Obj object(const std::string& key) const { return Obj(at(key), field(key)); }

  static double as_number(const json& v, const std::string& where) {
    if (!v.is_number()) throw ConfigError(where, "must be a number, got " + std::string(v.type_name()));
    const double x = v.get<double>();
    require_finite(x, where);
    return x;
  }
  static std::vector<double> as_numbers(const json& v, const std::string& where) {
    if (!v.is_array()) throw ConfigError(where, "must be an array of numbers");
    std::vector<double> out;
    out.reserve(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) out.push_back(as_number(v[i], indexed(where, static_cast<long>(i))));
    return out;
  }
  static Eigen::MatrixXd as_matrix(const json& v, const std::string& where) {
    if (!v.is_array() || v.empty()) throw ConfigError(where, "must be a non-empty array of rows");
    const std::size_t rows = v.size();
    Eigen::MatrixXd M;
    for (std::size_t i = 0; i < rows; ++i) {
      const auto row = as_numbers(v[i], indexed(where, static_cast<long>(i)));
      if (i == 0) M.resize(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(row.size()));
      if (row.size() != static_cast<std::size_t>(M.cols()))
        throw ConfigError(indexed(where, static_cast<long>(i)), "rows must all have the same length");
      for (std::size_t c = 0; c < row.size(); ++c)
        M(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(c)) = row[c];
    }
    return M;
  }

  const json& raw() const { return j_; }
  const std::string& path() const { return path_; }

 private:
  const json& j_;
  std::string path_;
};

//! Runs fn, naming `path` as the source of any ConfigError.
template <class Fn>
auto from_file(const std::string& path, Fn&& fn) -> decltype(fn()) {
  try {
    return fn();
  } catch (const ConfigError& e) {
    throw ConfigError(e.field(), e.message(), path);
  }
}

//! Runs fn, prefixing the field of any ConfigError with `prefix`.
template <class Fn>
auto within(const std::string& prefix, Fn&& fn) -> decltype(fn()) {
  try {
    return fn();
  } catch (const ConfigError& e) {
    const std::string& f = e.field();
    if (prefix.empty() || f.rfind(prefix, 0) == 0) throw;  // nothing to add, or already qualified
    throw ConfigError(f.empty() ? prefix : prefix + "." + f, e.message(), e.source());
  }
}

Partition read_partition(const Obj& o) {
  const std::string type = o.text("type", "");
  if (type == "triangular") {
    o.only({"type", "inner_peaks", "inner_flags"});
    std::vector<double> peaks = o.numbers("inner_peaks");
    std::vector<double> flags;
    if (o.has("inner_flags")) {
      const json& f = o.at("inner_flags");
      if (!f.is_array()) throw ConfigError(o.field("inner_flags"), "must be an array");
      for (std::size_t i = 0; i < f.size(); ++i) {
        if (f[i].is_boolean())
          flags.push_back(f[i].get<bool>() ? 1.0 : 0.0);
        else
          flags.push_back(Obj::as_number(f[i], indexed(o.field("inner_flags"), static_cast<long>(i))));
      }
    }
    return within(o.path(), [&] { return Partition::triangular(std::move(peaks), std::move(flags)); });
  }
  if (type == "functions") {
    o.only({"type", "functions"});
    const json& list = o.at("functions");
    if (!list.is_array()) throw ConfigError(o.field("functions"), "must be an array");
    std::vector<MembershipFunction> mfs;
    for (std::size_t i = 0; i < list.size(); ++i) {
      const Obj f(list[i], indexed(o.field("functions"), static_cast<long>(i)));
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
  throw ConfigError(o.field("type"), "unknown partition type '" + type + "' (expected triangular or functions)");
}

void check_header(const Obj& o, const std::string& expected_format) {
  const std::string format = o.text("format", "");
  if (format != expected_format)
    throw ConfigError(o.field("format"), "expected \"" + expected_format + "\", got \"" + format + "\"");
  const int version = o.integer("version");
  if (version != kControllerFormatVersion)
    throw ConfigError(o.field("version"), "unsupported version " + std::to_string(version) + " (this build reads " +
                                              std::to_string(kControllerFormatVersion) + ")");
}

std::string read_metadata(const Obj& o) {
  if (!o.has("metadata")) return "{}";
  const json& m = o.at("metadata");
  if (!m.is_object()) throw ConfigError(o.field("metadata"), "must be a JSON object");
  return m.dump();
}

//! The fuzzy system of a controller that names a .fis file (relative paths
//! from `base_dir`, the controller file's folder).
fuzzy::TSSystem read_fis_system(const Obj& o, const std::string& base_dir) {
  const std::string file = o.text("fis", "");
  if (file.empty()) throw ConfigError(o.field("fis"), "must name a .fis file");
  for (const char* key : {"singletons", "output_gain"})
    if (o.has(key)) throw ConfigError(o.field(key), "comes from the .fis file named by 'fis'; leave it out");
  std::filesystem::path path(file);
  if (path.is_relative() && !base_dir.empty()) path = std::filesystem::path(base_dir) / path;
  try {
    return fuzzy::load_fis(path.string());
  } catch (const ConfigError& e) {
    throw ConfigError(o.field("fis") + " '" + path.string() + "'" + (e.field().empty() ? "" : " " + e.field()),
                      e.message());
  }
}

AdaptiveFuzzyController read_controller(const Obj& o, bool check_format, const std::string& base_dir) {
  if (check_format) check_header(o, "harmonav.controller");
  o.only({"format", "version", "name", "order", "inputs", "output_gain", "singletons", "error_dynamics", "adaptation",
          "supervisory", "fuzzy_control", "metadata", "fis"});
  // The fuzzy system may come from a MATLAB/fuzzylite .fis file (inputs then say only what feeds each input).
  std::optional<fuzzy::TSSystem> fis;
  if (o.has("fis")) fis = read_fis_system(o, base_dir);

  // error dynamics: k with Q or P
  const Obj ed = o.object("error_dynamics");
  ed.only({"k", "Q", "P"});
  const std::vector<double> kv = ed.numbers("k");
  Eigen::VectorXd k = Eigen::Map<const Eigen::VectorXd>(kv.data(), static_cast<Eigen::Index>(kv.size()));
  if (o.has("order")) {
    const int n = o.integer("order");
    if (n != static_cast<int>(kv.size()))
      throw ConfigError(o.field("order"), "is " + std::to_string(n) + " but error_dynamics.k has " +
                                              std::to_string(kv.size()) + " gains");
  }
  ErrorDynamics dynamics = within(ed.path(), [&] {
    if (ed.has("Q")) {
      ErrorDynamics d(k, Obj::as_matrix(ed.at("Q"), "Q"));
      if (ed.has("P")) {
        const Eigen::MatrixXd P = Obj::as_matrix(ed.at("P"), "P");
        if (P.rows() != d.P().rows() || P.cols() != d.P().cols() ||
            (P - d.P()).norm() > 1e-9 * std::max(1.0, d.P().norm()))
          throw ConfigError("P", "does not solve the Lyapunov equation for the given k and Q");
      }
      return d;
    }
    if (ed.has("P")) return ErrorDynamics::from_P(k, Obj::as_matrix(ed.at("P"), "P"));
    throw ConfigError("Q", "missing (give Q or P)");
  });

  // inputs
  const json& in = o.at("inputs");
  if (!in.is_array() || in.empty()) throw ConfigError(o.field("inputs"), "must be a non-empty array");
  std::vector<Partition> partitions;
  std::vector<InputSource> sources;
  Eigen::VectorXd gains(static_cast<Eigen::Index>(in.size()));
  if (fis && static_cast<int>(in.size()) != fis->input_count())
    throw ConfigError(o.field("inputs"), "has " + std::to_string(in.size()) + " entries but the .fis file has " +
                                             std::to_string(fis->input_count()) + " inputs");
  for (std::size_t i = 0; i < in.size(); ++i) {
    const Obj io(in[i], indexed(o.field("inputs"), static_cast<long>(i)));
    if (fis) {
      io.only({"signal", "derivative"});
    } else {
      io.only({"signal", "derivative", "gain", "partition"});
    }
    InputSource src;
    src.signal = within(io.path(), [&] { return signal_from_string(io.text("signal", "")); });
    src.derivative = io.has("derivative") ? io.integer("derivative") : 0;
    sources.push_back(src);
    if (fis) continue;
    gains[static_cast<Eigen::Index>(i)] = io.number("gain", 1.0);
    require_positive(gains[static_cast<Eigen::Index>(i)], io.field("gain"));
    partitions.push_back(read_partition(io.object("partition")));
  }

  fuzzy::TSSystem ts = fis ? std::move(*fis) : within(o.path(), [&] {
    const std::vector<double> th = o.numbers("singletons");
    Eigen::VectorXd theta = Eigen::Map<const Eigen::VectorXd>(th.data(), static_cast<Eigen::Index>(th.size()));
    const double output_gain = o.number("output_gain", 1.0);
    return fuzzy::TSSystem(std::move(partitions), theta, gains, output_gain);
  });

  AdaptationParams ad;
  if (o.has("adaptation")) {
    const Obj a = o.object("adaptation");
    a.only({"enabled", "gain", "mode", "theta_bound"});
    ad.enabled = a.boolean("enabled", ad.enabled);
    ad.gain = a.number("gain", ad.gain);
    ad.mode = within(a.path(), [&] { return adaptation_mode_from_string(a.text("mode", to_string(ad.mode))); });
    ad.theta_bound = a.has("theta_bound") ? a.number("theta_bound") : std::numeric_limits<double>::infinity();
  }
  SupervisoryParams sp;
  if (o.has("supervisory")) {
    const Obj s = o.object("supervisory");
    s.only({"enabled", "v_bar", "f_upper", "b_lower"});
    sp.enabled = s.boolean("enabled", sp.enabled);
    sp.v_bar = s.number("v_bar", sp.v_bar);
    sp.f_upper = s.number("f_upper", sp.f_upper);
    sp.b_lower = s.number("b_lower", sp.b_lower);
  }
  bool fuzzy_enabled = true;
  if (o.has("fuzzy_control")) {
    const Obj f = o.object("fuzzy_control");
    f.only({"enabled"});
    fuzzy_enabled = f.boolean("enabled", true);
  }
  const std::string name = o.text("name", "");
  AdaptiveFuzzyController c = within(o.path(), [&] {
    return AdaptiveFuzzyController(std::move(ts), std::move(dynamics), std::move(sources), ad, sp, fuzzy_enabled, name);
  });
  c.set_metadata(read_metadata(o));
  return c;
}

json parse(const std::string& text) {
  try {
    return json::parse(text);
  } catch (const json::exception& e) {
    throw ConfigError("(file)", std::string("malformed JSON: ") + e.what());
  }
}

// ------------------------------------------------------------------ writing

json matrix_json(const Eigen::MatrixXd& M) {
  json rows = json::array();
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    json row = json::array();
    for (Eigen::Index j = 0; j < M.cols(); ++j) row.push_back(M(i, j));
    rows.push_back(row);
  }
  return rows;
}

json partition_json(const Partition& p) {
  if (p.is_triangular())
    return {{"type", "triangular"}, {"inner_peaks", p.inner_peaks()}, {"inner_flags", p.inner_flags()}};
  json list = json::array();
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

json controller_json(const AdaptiveFuzzyController& c, bool with_header) {
  json j;
  if (with_header) {
    j["format"] = "harmonav.controller";
    j["version"] = kControllerFormatVersion;
  }
  j["name"] = c.name();
  j["order"] = c.order();
  json inputs = json::array();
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
  const auto& ed = c.error_dynamics();
  j["error_dynamics"] = {{"k", std::vector<double>(ed.k().data(), ed.k().data() + ed.k().size())},
                         {"Q", matrix_json(ed.Q())},
                         {"P", matrix_json(ed.P())}};
  const auto& ad = c.adaptation();
  j["adaptation"] = {{"enabled", ad.enabled}, {"gain", ad.gain}, {"mode", to_string(ad.mode)}};
  j["adaptation"]["theta_bound"] = std::isinf(ad.theta_bound) ? json(nullptr) : json(ad.theta_bound);
  const auto& sp = c.supervisory();
  j["supervisory"] = {{"enabled", sp.enabled}, {"v_bar", sp.v_bar}, {"f_upper", sp.f_upper}, {"b_lower", sp.b_lower}};
  j["fuzzy_control"] = {{"enabled", c.fuzzy_enabled()}};
  j["metadata"] = json::parse(c.metadata());
  return j;
}

}  // namespace

std::string controller_to_json(const AdaptiveFuzzyController& c, int indent) {
  return controller_json(c, true).dump(indent) + "\n";
}

namespace {

std::string folder_of(const std::string& path) { return std::filesystem::path(path).parent_path().string(); }

AdaptiveFuzzyController controller_from_json_in(const std::string& text, const std::string& base_dir) {
  const json j = parse(text);
  return read_controller(Obj(j, ""), true, base_dir);
}

ControllerPair controller_pair_from_json_in(const std::string& text, const std::string& base_dir) {
  const json j = parse(text);
  const Obj o(j, "");
  check_header(o, "harmonav.controller_pair");
  o.only({"format", "version", "x", "y", "metadata"});
  ControllerPair pair{read_controller(o.object("x"), false, base_dir), read_controller(o.object("y"), false, base_dir),
                      read_metadata(o)};
  return pair;
}

}  // namespace

AdaptiveFuzzyController controller_from_json(const std::string& text) { return controller_from_json_in(text, ""); }

AdaptiveFuzzyController load_controller(const std::string& path) {
  return from_file(path, [&] { return controller_from_json_in(read_text_file(path), folder_of(path)); });
}

void save_controller(const AdaptiveFuzzyController& c, const std::string& path) {
  write_text_file_atomic(path, controller_to_json(c));
}

std::string controller_pair_to_json(const ControllerPair& pair, int indent) {
  json j;
  j["format"] = "harmonav.controller_pair";
  j["version"] = kControllerFormatVersion;
  j["x"] = controller_json(pair.x, false);
  j["y"] = controller_json(pair.y, false);
  j["metadata"] = json::parse(pair.metadata);
  return j.dump(indent) + "\n";
}

ControllerPair controller_pair_from_json(const std::string& text) { return controller_pair_from_json_in(text, ""); }

ControllerPair load_controller_pair(const std::string& path) {
  return from_file(path, [&] { return controller_pair_from_json_in(read_text_file(path), folder_of(path)); });
}

void save_controller_pair(const ControllerPair& pair, const std::string& path) {
  write_text_file_atomic(path, controller_pair_to_json(pair));
}

}  // namespace harmonav::control
