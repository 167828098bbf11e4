// Reading MATLAB .fis files into a zero-order Takagi-Sugeno system (eq. 7).
#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "harmonav/error.hpp"
#include "harmonav/fuzzy/export.hpp"
#include "harmonav/io.hpp"

namespace harmonav::fuzzy {
namespace {

// ------------------------------------------------------------------ lexing

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return {};
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

//! One `key=value` line of a section, with its line number for messages.
struct Entry {
  std::string key;
  std::string value;
  int line{0};
};

struct Section {
  std::string name;  // as written, e.g. "Input1"
  int line{0};
  std::vector<Entry> entries;  // key=value lines (rules: key empty, value the line)

  const Entry* find(const std::string& key) const {
    for (const auto& e : entries)
      if (lower(e.key) == lower(key)) return &e;
    return nullptr;
  }
};

std::string where(const std::string& section, const std::string& key = {}) {
  return "[" + section + "]" + (key.empty() ? "" : "." + key);
}

std::string at_line(int line) { return " (line " + std::to_string(line) + ")"; }

//! A quoted string 'text' (MATLAB) or a bare word.
std::string unquote(const std::string& v) {
  const std::string t = trim(v);
  if (t.size() >= 2 && (t.front() == '\'' || t.front() == '"') && t.back() == t.front())
    return t.substr(1, t.size() - 2);
  return t;
}

double parse_number(const std::string& token, const std::string& field, int line) {
  double v = 0.0;
  const char* begin = token.data();
  const char* end = token.data() + token.size();
  if (!token.empty() && *begin == '+') ++begin;
  const auto res = std::from_chars(begin, end, v);
  if (res.ec != std::errc() || res.ptr != end)
    throw ConfigError(field, "'" + token + "' is not a number" + at_line(line));
  if (!std::isfinite(v)) throw ConfigError(field, "must be finite, got " + token + at_line(line));
  return v;
}

//! "[a b c]" or "[a, b, c]" -> numbers.
std::vector<double> parse_list(const std::string& v, const std::string& field, int line) {
  std::string t = trim(v);
  if (t.size() < 2 || t.front() != '[' || t.back() != ']')
    throw ConfigError(field, "expected a list [a b ...], got '" + t + "'" + at_line(line));
  t = t.substr(1, t.size() - 2);
  for (char& c : t)
    if (c == ',' || c == ';' || c == '\t') c = ' ';
  std::vector<double> out;
  std::size_t pos = 0;
  while (pos < t.size()) {
    const auto start = t.find_first_not_of(' ', pos);
    if (start == std::string::npos) break;
    const auto stop = t.find(' ', start);
    out.push_back(parse_number(t.substr(start, stop - start), field, line));
    pos = stop == std::string::npos ? t.size() : stop;
  }
  return out;
}

// v as an int when it is a whole number in [lo, hi]: checked before the conversion, which is
// undefined beyond an int's range (a rule's index of 7.8e48).
bool whole_in(double v, int lo, int hi, int& out) noexcept {
  if (!(v >= lo && v <= hi) || v != std::floor(v)) return false;
  out = static_cast<int>(v);
  return true;
}

int parse_count(const Section& s, const std::string& key, long limit) {
  const Entry* e = s.find(key);
  if (!e) throw ConfigError(where(s.name, key), "missing" + at_line(s.line));
  const double v = parse_number(trim(e->value), where(s.name, key), e->line);
  if (v < 0 || v != std::floor(v))
    throw ConfigError(where(s.name, key), "must be a whole number, got " + trim(e->value) + at_line(e->line));
  if (v > static_cast<double>(limit))
    throw ConfigError(where(s.name, key),
                      "is " + trim(e->value) + ", more than the limit of " + std::to_string(limit) + at_line(e->line));
  return static_cast<int>(v);
}

std::vector<Section> split_sections(const std::string& text) {
  std::vector<Section> sections;
  int line_no = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const auto nl = text.find('\n', pos);
    std::string line = trim(text.substr(pos, nl == std::string::npos ? std::string::npos : nl - pos));
    pos = nl == std::string::npos ? text.size() + 1 : nl + 1;
    ++line_no;
    if (line.empty() || line[0] == '%' || line[0] == '#') continue;
    if (line.front() == '[' && line.back() == ']' && line.find('=') == std::string::npos) {
      sections.push_back({trim(line.substr(1, line.size() - 2)), line_no, {}});
      continue;
    }
    if (sections.empty()) throw ConfigError("(file)", "text before the first [System] section" + at_line(line_no));
    Section& s = sections.back();
    if (lower(s.name) == "rules") {
      s.entries.push_back({"", line, line_no});
      continue;
    }
    const auto eq = line.find('=');
    if (eq == std::string::npos)
      throw ConfigError(where(s.name), "expected key=value, got '" + line + "'" + at_line(line_no));
    s.entries.push_back({trim(line.substr(0, eq)), trim(line.substr(eq + 1)), line_no});
  }
  return sections;
}

// ------------------------------------------------------------------ membership functions

struct FisMF {
  std::string name;
  std::string type;  // lower case: trimf, trapmf, gaussmf, sigmf, constant, linear, ...
  std::vector<double> params;
  std::string field;
  int line{0};
};

//! MF<k>='name':'type',[params]
FisMF parse_mf(const Section& s, const Entry& e) {
  FisMF mf;
  mf.field = where(s.name, e.key);
  mf.line = e.line;
  const std::string& v = e.value;
  const auto bracket = v.find('[');
  const auto colon = v.find(':');
  if (colon == std::string::npos || bracket == std::string::npos || colon > bracket)
    throw ConfigError(mf.field, "expected 'name':'type',[parameters], got " + v + at_line(e.line));
  mf.name = unquote(v.substr(0, colon));
  std::string type = trim(v.substr(colon + 1, bracket - colon - 1));
  if (!type.empty() && type.back() == ',') type.pop_back();
  mf.type = lower(unquote(type));
  mf.params = parse_list(v.substr(bracket), mf.field, e.line);
  return mf;
}

void require_params(const FisMF& mf, std::size_t n) {
  if (mf.params.size() != n)
    throw ConfigError(mf.field, mf.type + " needs " + std::to_string(n) + " parameters, got " +
                                    std::to_string(mf.params.size()) + at_line(mf.line));
}

const char* kRepresentable =
    "harmonav represents trimf, gaussmf, sigmf, and trapmf or trimf shoulders of a "
    "triangular partition";

//! An input as read: range, MFs in file order.
struct FisInput {
  std::string name;
  double lo{0}, hi{0};
  std::vector<FisMF> mfs;
  std::string field;
};

//! The input as harmonav holds it, and where each file MF went.
struct BuiltInput {
  Partition partition = Partition::uniform(2);
  double gain{1.0};
  std::vector<int> index_of_file_mf;  // file MF k (0-based) -> partition MF index
  bool partition_of_unity{false};     // a recovered triangular partition
};

bool close(double a, double b, double scale) { return std::abs(a - b) <= 1e-9 * scale; }

//! The triangular partition the MFs form, if they form one (see from_fis).
std::optional<BuiltInput> as_triangular(const FisInput& in) {
  const int n = static_cast<int>(in.mfs.size());
  if (n < 2) return std::nullopt;
  const double width = in.hi - in.lo;
  if (!close(in.lo, -in.hi, width)) return std::nullopt;  // no input offset in eq. 7: symmetric ranges only
  // (peak, left foot, right foot, kind) per MF; kind: 0 inner triangle, -1 left shoulder, 1 right shoulder
  struct Shape {
    double peak, left, right;
    int kind;
    int file_index;
  };
  std::vector<Shape> shapes;
  for (int k = 0; k < n; ++k) {
    const FisMF& mf = in.mfs[k];
    const auto& p = mf.params;
    if (mf.type == "trimf" && p.size() == 3 && p[0] <= p[1] && p[1] <= p[2]) {
      if (close(p[1], in.lo, width) && p[1] < p[2])
        shapes.push_back({in.lo, p[0], p[2], -1, k});
      else if (close(p[1], in.hi, width) && p[0] < p[1])
        shapes.push_back({in.hi, p[0], p[2], 1, k});
      else
        shapes.push_back({p[1], p[0], p[2], 0, k});
    } else if (mf.type == "trapmf" && p.size() == 4 && p[0] <= p[1] && p[1] <= p[2] && p[2] <= p[3]) {
      if (close(p[2], in.lo, width) && p[1] <= in.lo + 1e-9 * width)
        shapes.push_back({in.lo, p[0], p[3], -1, k});
      else if (close(p[1], in.hi, width) && p[2] >= in.hi - 1e-9 * width)
        shapes.push_back({in.hi, p[0], p[3], 1, k});
      else if (p[1] == p[2])
        shapes.push_back({p[1], p[0], p[3], 0, k});
      else
        return std::nullopt;
    } else {
      return std::nullopt;
    }
  }
  std::sort(shapes.begin(), shapes.end(), [](const Shape& a, const Shape& b) { return a.peak < b.peak; });
  if (shapes.front().kind != -1 || shapes.back().kind != 1) return std::nullopt;
  for (int j = 1; j + 1 < n; ++j)
    if (shapes[j].kind != 0) return std::nullopt;
  for (int j = 0; j < n; ++j) {
    if (j > 0 && !(shapes[j].peak > shapes[j - 1].peak && !close(shapes[j].peak, shapes[j - 1].peak, width)))
      return std::nullopt;
    if (j > 0 && !close(shapes[j].left, shapes[j - 1].peak, width)) return std::nullopt;
    if (j + 1 < n && !close(shapes[j].right, shapes[j + 1].peak, width)) return std::nullopt;
  }
  BuiltInput out;
  out.gain = 1.0 / in.hi;
  std::vector<double> inner;
  for (int j = 1; j + 1 < n; ++j) inner.push_back(shapes[j].peak * out.gain);
  out.partition = Partition::triangular(inner);
  out.index_of_file_mf.assign(n, 0);
  for (int j = 0; j < n; ++j) out.index_of_file_mf[shapes[j].file_index] = j;
  out.partition_of_unity = true;
  return out;
}

BuiltInput build_input(const FisInput& in) {
  // A type harmonav never represents is the error to report, whatever the other MFs are.
  for (const FisMF& mf : in.mfs)
    if (mf.type != "trimf" && mf.type != "trapmf" && mf.type != "gaussmf" && mf.type != "sigmf")
      throw ConfigError(mf.field, "'" + mf.name + "': membership function type '" + mf.type +
                                      "' cannot be represented; " + kRepresentable + at_line(mf.line));
  if (auto tri = as_triangular(in)) return *tri;
  BuiltInput out;
  std::vector<MembershipFunction> functions;
  for (const FisMF& mf : in.mfs) {
    const auto& p = mf.params;
    try {
      if (mf.type == "trimf") {
        require_params(mf, 3);
        functions.push_back(MembershipFunction::triangle(p[0], p[1], p[2]));
      } else if (mf.type == "trapmf" && p.size() == 4 && p[1] == p[2]) {
        functions.push_back(MembershipFunction::triangle(p[0], p[1], p[3]));
      } else if (mf.type == "gaussmf") {
        require_params(mf, 2);
        functions.push_back(MembershipFunction::gaussian(p[1], p[0]));  // MATLAB order: [sigma c]
      } else if (mf.type == "sigmf") {
        require_params(mf, 2);
        functions.push_back(MembershipFunction::sigmoid(p[0], p[1]));  // [a c]
      } else if (mf.type == "trapmf") {
        throw ConfigError(mf.field, "'" + mf.name +
                                        "': a trapmf with a plateau is representable only as a shoulder "
                                        "at an end of a triangular partition of a range symmetric about 0; " +
                                        kRepresentable + at_line(mf.line));
      } else {
        throw ConfigError(mf.field, "'" + mf.name + "': membership function type '" + mf.type +
                                        "' cannot be represented; " + kRepresentable + at_line(mf.line));
      }
    } catch (const ConfigError& e) {
      if (e.field() == mf.field) throw;
      throw ConfigError(mf.field,
                        "'" + mf.name + "' " + mf.type + ": " + e.field() + ": " + e.message() + at_line(mf.line));
    }
  }
  out.partition = Partition::from_functions(std::move(functions));
  out.index_of_file_mf.resize(in.mfs.size());
  for (std::size_t k = 0; k < in.mfs.size(); ++k) out.index_of_file_mf[k] = static_cast<int>(k);
  return out;
}

double output_constant(const FisMF& mf, int input_count) {
  if (mf.type == "constant") {
    require_params(mf, 1);
    return mf.params[0];
  }
  if (mf.type == "linear") {
    if (mf.params.size() != static_cast<std::size_t>(input_count) + 1)
      throw ConfigError(mf.field, "linear needs " + std::to_string(input_count + 1) + " coefficients, got " +
                                      std::to_string(mf.params.size()) + at_line(mf.line));
    for (int i = 0; i < input_count; ++i)
      if (mf.params[i] != 0.0)
        throw ConfigError(mf.field, "'" + mf.name +
                                        "' is a first-order (linear) consequent; harmonav represents zero-order "
                                        "Sugeno systems (constant consequents, eq. 7)" +
                                        at_line(mf.line));
    return mf.params.back();
  }
  throw ConfigError(mf.field, "'" + mf.name + "': output MF type '" + mf.type +
                                  "' cannot be represented; a zero-order Sugeno output has constant MFs" +
                                  at_line(mf.line));
}

}  // namespace

TSSystem from_fis(const std::string& text, FisInfo* info) {
  if (text.size() > kMaxFisBytes)
    throw ConfigError("(file)", "is " + std::to_string(text.size()) + " bytes, more than the limit of " +
                                    std::to_string(kMaxFisBytes) + " bytes for a .fis file");
  const std::vector<Section> sections = split_sections(text);
  std::map<std::string, const Section*> by_name;
  for (const auto& s : sections) {
    const std::string key = lower(s.name);
    if (by_name.count(key)) throw ConfigError(where(s.name), "appears twice" + at_line(s.line));
    by_name[key] = &s;
  }
  auto section = [&](const std::string& name) -> const Section& {
    const auto it = by_name.find(lower(name));
    if (it == by_name.end()) throw ConfigError(where(name), "missing section");
    return *it->second;
  };

  // [System]
  const Section& sys = section("System");
  auto sys_text = [&](const std::string& key, const std::string& fallback) {
    const Entry* e = sys.find(key);
    return e ? unquote(e->value) : fallback;
  };
  auto sys_line = [&](const std::string& key) {
    const Entry* e = sys.find(key);
    return e ? e->line : sys.line;
  };
  const std::string type = lower(sys_text("Type", ""));
  if (type != "sugeno")
    throw ConfigError(where("System", "Type"), "'" + sys_text("Type", "") +
                                                   "' cannot be represented; harmonav reads zero-order Sugeno "
                                                   "systems (Type='sugeno')" +
                                                   at_line(sys_line("Type")));
  const int inputs = parse_count(sys, "NumInputs", kMaxInputs);
  const int outputs = parse_count(sys, "NumOutputs", kMaxInputs);
  if (inputs < 1)
    throw ConfigError(where("System", "NumInputs"), "needs at least one input" + at_line(sys_line("NumInputs")));
  if (outputs != 1)
    throw ConfigError(where("System", "NumOutputs"), std::to_string(outputs) +
                                                         " outputs cannot be represented; a harmonav fuzzy system has "
                                                         "one output" +
                                                         at_line(sys_line("NumOutputs")));
  const std::string defuzz = lower(sys_text("DefuzzMethod", "wtaver"));
  if (defuzz != "wtaver")
    throw ConfigError(where("System", "DefuzzMethod"),
                      "'" + defuzz +
                          "' cannot be represented; eq. 7 is the weighted average of the rules' outputs ('wtaver')" +
                          at_line(sys_line("DefuzzMethod")));
  const std::string and_method = lower(sys_text("AndMethod", "prod"));
  if (inputs > 1 && and_method != "prod")
    throw ConfigError(where("System", "AndMethod"), "'" + and_method +
                                                        "' cannot be represented; harmonav's rules combine their "
                                                        "antecedents by the product t-norm ('prod')" +
                                                        at_line(sys_line("AndMethod")));

  // [Input<i>]
  std::vector<FisInput> fis_inputs(inputs);
  for (int i = 0; i < inputs; ++i) {
    const std::string name = "Input" + std::to_string(i + 1);
    const Section& s = section(name);
    FisInput& in = fis_inputs[i];
    in.field = where(name);
    const Entry* n = s.find("Name");
    in.name = n ? unquote(n->value) : "in" + std::to_string(i + 1);
    const Entry* r = s.find("Range");
    if (!r) throw ConfigError(where(name, "Range"), "missing" + at_line(s.line));
    const auto range = parse_list(r->value, where(name, "Range"), r->line);
    if (range.size() != 2 || !(range[0] < range[1]))
      throw ConfigError(where(name, "Range"), "must be [lo hi] with lo < hi, got " + r->value + at_line(r->line));
    in.lo = range[0];
    in.hi = range[1];
    const int count = parse_count(s, "NumMFs", kMaxMfsPerInput);
    for (int k = 1; k <= count; ++k) {
      const Entry* e = s.find("MF" + std::to_string(k));
      if (!e)
        throw ConfigError(where(name, "MF" + std::to_string(k)), "missing (NumMFs=" + std::to_string(count) + ")");
      in.mfs.push_back(parse_mf(s, *e));
    }
    if (in.mfs.empty()) throw ConfigError(where(name, "NumMFs"), "an input needs at least one membership function");
  }

  // [Output1]
  const Section& out_s = section("Output1");
  const Entry* out_name = out_s.find("Name");
  std::vector<double> constants;
  const int out_count = parse_count(out_s, "NumMFs", kMaxRules);
  for (int k = 1; k <= out_count; ++k) {
    const Entry* e = out_s.find("MF" + std::to_string(k));
    if (!e)
      throw ConfigError(where("Output1", "MF" + std::to_string(k)),
                        "missing (NumMFs=" + std::to_string(out_count) + ")");
    constants.push_back(output_constant(parse_mf(out_s, *e), inputs));
  }

  // The inputs as harmonav holds them.
  std::vector<BuiltInput> built;
  for (const auto& in : fis_inputs) built.push_back(build_input(in));
  std::vector<Partition> partitions;
  Eigen::VectorXd gains(inputs);
  for (int i = 0; i < inputs; ++i) {
    partitions.push_back(built[i].partition);
    gains[i] = built[i].gain;
  }
  std::vector<int> stride(inputs, 1);
  long rule_count = 1;
  for (int i = inputs - 1; i >= 0; --i) {
    stride[i] = static_cast<int>(rule_count);
    rule_count *= partitions[i].size();
    if (rule_count > kMaxRules)
      throw ConfigError(where("System", "NumInputs"), "the complete rule base would have more than the limit of " +
                                                          std::to_string(kMaxRules) + " rules");
  }

  // [Rules]: "a1 a2 ... , c (w) : connection"
  const Section& rules = section("Rules");
  std::vector<double> theta(static_cast<std::size_t>(rule_count), 0.0);
  std::vector<int> defined_on_line(static_cast<std::size_t>(rule_count), 0);
  for (const Entry& e : rules.entries) {
    const std::string& line = e.value;
    const auto comma = line.find(',');
    const auto paren = line.find('(');
    const auto close_paren = line.find(')');
    const auto colon = line.find(':', close_paren == std::string::npos ? 0 : close_paren);
    if (comma == std::string::npos || paren == std::string::npos || close_paren == std::string::npos ||
        colon == std::string::npos || !(comma < paren && paren < close_paren && close_paren < colon))
      throw ConfigError(where("Rules"),
                        "expected 'a1 a2 ..., c (weight) : connection', got '" + line + "'" + at_line(e.line));
    const auto ante = parse_list("[" + line.substr(0, comma) + "]", where("Rules"), e.line);
    const auto cons = parse_list("[" + line.substr(comma + 1, paren - comma - 1) + "]", where("Rules"), e.line);
    const double weight = parse_number(trim(line.substr(paren + 1, close_paren - paren - 1)), where("Rules"), e.line);
    const double connection = parse_number(trim(line.substr(colon + 1)), where("Rules"), e.line);
    if (static_cast<int>(ante.size()) != inputs)
      throw ConfigError(where("Rules"), "'" + line + "' has " + std::to_string(ante.size()) + " antecedents for " +
                                            std::to_string(inputs) + " inputs" + at_line(e.line));
    if (cons.size() != 1)
      throw ConfigError(where("Rules"), "'" + line + "' has " + std::to_string(cons.size()) +
                                            " consequents; one output expected" + at_line(e.line));
    if (weight != 1.0)
      throw ConfigError(where("Rules"), "'" + line + "': weight " + detail::to_text(weight) +
                                            " cannot be represented; every rule of eq. 7 weighs 1" + at_line(e.line));
    int c = 0;
    if (!whole_in(cons[0], 1, static_cast<int>(constants.size()), c))
      throw ConfigError(where("Rules"), "'" + line + "': consequent " + detail::to_text(cons[0]) +
                                            " is not an output MF (1.." + std::to_string(constants.size()) + ")" +
                                            at_line(e.line));
    int fired_inputs = 0;
    for (double a : ante) fired_inputs += a != 0.0;
    if (connection != 1.0 && !(connection == 2.0 && fired_inputs <= 1))
      throw ConfigError(where("Rules"), "'" + line +
                                            "': OR rules cannot be represented; harmonav's rules are AND "
                                            "(product) rules (connection 1)" +
                                            at_line(e.line));
    // Expand into the rules of the complete rule base it covers.
    std::vector<std::vector<int>> choices(inputs);
    for (int i = 0; i < inputs; ++i) {
      const int count = static_cast<int>(fis_inputs[i].mfs.size());
      int a = 0;
      const bool whole = whole_in(ante[i], -count, count, a);
      if (!whole || a < 0) {
        if (whole)
          throw ConfigError(where("Rules"), "'" + line + "': the negated antecedent " + std::to_string(a) +
                                                " of input " + std::to_string(i + 1) + " cannot be represented" +
                                                at_line(e.line));
        throw ConfigError(where("Rules"), "'" + line + "': antecedent " + detail::to_text(ante[i]) + " of input " +
                                              std::to_string(i + 1) + " is not one of its MFs (1.." +
                                              std::to_string(count) + ")" + at_line(e.line));
      }
      if (a == 0) {
        if (!built[i].partition_of_unity)
          throw ConfigError(where("Rules"), "'" + line + "': a 0 (don't care) antecedent of input " +
                                                std::to_string(i + 1) + " '" + fis_inputs[i].name +
                                                "' is representable only where its MFs form a triangular "
                                                "partition (summing to 1)" +
                                                at_line(e.line));
        for (int j = 0; j < partitions[i].size(); ++j) choices[i].push_back(j);
      } else {
        choices[i].push_back(built[i].index_of_file_mf[a - 1]);
      }
    }
    std::vector<std::size_t> pos(inputs, 0);
    for (;;) {
      long l = 0;
      for (int i = 0; i < inputs; ++i) l += static_cast<long>(stride[i]) * choices[i][pos[i]];
      if (defined_on_line[l] != 0)
        throw ConfigError(where("Rules"), "'" + line + "' covers a combination of MFs already given a rule on line " +
                                              std::to_string(defined_on_line[l]) +
                                              "; harmonav's rule base has one rule per combination" + at_line(e.line));
      defined_on_line[l] = e.line;
      theta[l] = constants[c - 1];
      int i = inputs - 1;
      for (; i >= 0; --i) {
        if (++pos[i] < choices[i].size()) break;
        pos[i] = 0;
      }
      if (i < 0) break;
    }
  }
  for (long l = 0; l < rule_count; ++l) {
    if (defined_on_line[l] != 0) continue;
    std::string combination;
    long rest = l;
    for (int i = 0; i < inputs; ++i) {
      const int j = static_cast<int>(rest / stride[i]);
      rest %= stride[i];
      int file_k = 0;
      for (std::size_t k = 0; k < built[i].index_of_file_mf.size(); ++k)
        if (built[i].index_of_file_mf[k] == j) file_k = static_cast<int>(k);
      combination += (i ? " and " : "") + fis_inputs[i].name + " is '" + fis_inputs[i].mfs[file_k].name + "'";
    }
    throw ConfigError(where("Rules"), "no rule for " + combination +
                                          ": harmonav's rule base is complete (one rule for every combination of "
                                          "input MFs, eq. 7)");
  }

  if (info) {
    info->name = sys_text("Name", "");
    info->input_names.clear();
    info->mf_names.clear();
    for (int i = 0; i < inputs; ++i) {
      info->input_names.push_back(fis_inputs[i].name);
      std::vector<std::string> names(fis_inputs[i].mfs.size());
      for (std::size_t k = 0; k < names.size(); ++k) names[built[i].index_of_file_mf[k]] = fis_inputs[i].mfs[k].name;
      info->mf_names.push_back(std::move(names));
    }
    info->output_name = out_name ? unquote(out_name->value) : "out1";
  }
  Eigen::VectorXd singletons = Eigen::Map<const Eigen::VectorXd>(theta.data(), rule_count);
  return TSSystem(std::move(partitions), std::move(singletons), std::move(gains), 1.0);
}

TSSystem load_fis(const std::string& path, FisInfo* info) {
  const std::string text = read_text_file(path, kMaxFisBytes, "a .fis file");
  try {
    return from_fis(text, info);
  } catch (const ConfigError& e) {
    throw ConfigError(e.field(), e.message(), path);
  }
}

}  // namespace harmonav::fuzzy
