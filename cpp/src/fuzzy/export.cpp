#include "harmonav/fuzzy/export.hpp"

#include <cctype>
#include <cmath>
#include <sstream>

#include "harmonav/error.hpp"

namespace harmonav::fuzzy {
namespace {

std::string num(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

// Shoulder feet far outside the range: the plateau covers any input the
// controller can meet.
constexpr double kShoulder = 1e9;

struct ExportedMF {
  std::string type;            // trimf, trapmf, gaussmf, sigmf
  std::vector<double> params;  // in raw input units
};

// Present MFs of input i in raw units, with their partition indices.
std::vector<std::pair<int, ExportedMF>> exported_mfs(const TSSystem& s, int i) {
  const Partition& p = s.input(i);
  const double g = s.input_gains()[i];
  std::vector<std::pair<int, ExportedMF>> out;
  for (int j = 0; j < p.size(); ++j) {
    if (!p.active(j)) continue;
    ExportedMF mf;
    if (p.is_triangular()) {
      const auto sup = p.support(j);
      if (j == 0) {
        mf.type = "trapmf";
        mf.params = {-kShoulder / g, -kShoulder / g, -1.0 / g, sup[2] / g};
      } else if (j == p.size() - 1) {
        mf.type = "trapmf";
        mf.params = {sup[0] / g, 1.0 / g, kShoulder / g, kShoulder / g};
      } else {
        mf.type = "trimf";
        mf.params = {sup[0] / g, sup[1] / g, sup[2] / g};
      }
    } else {
      const auto& f = p.functions()[j];
      const auto& q = f.parameters();
      switch (f.type()) {
        case MFType::triangle:
          mf.type = "trimf";
          mf.params = {q[0] / g, q[1] / g, q[2] / g};
          break;
        case MFType::gaussian:
          mf.type = "gaussmf";
          mf.params = {q[1] / g, q[0] / g};
          break;
        case MFType::sigmoid:
          mf.type = "sigmf";
          mf.params = {q[0] * g, q[1] / g};
          break;
      }
    }
    out.emplace_back(j, mf);
  }
  return out;
}

bool is_identifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

}  // namespace

std::string to_fis(const TSSystem& s, const std::string& name, const std::vector<std::string>& input_names,
                   const std::string& output_name) {
  const int r = s.input_count();
  require(input_names.empty() || static_cast<int>(input_names.size()) == r, "input_names", "needs one name per input");
  std::vector<std::vector<std::pair<int, ExportedMF>>> mfs(r);
  for (int i = 0; i < r; ++i) mfs[i] = exported_mfs(s, i);

  // Present rules, in the library's row-major order.
  std::vector<int> rules;
  for (int l = 0; l < s.rule_count(); ++l)
    if (s.rule_active(l)) rules.push_back(l);

  std::ostringstream os;
  os << "[System]\nName='" << name << "'\nType='sugeno'\nVersion=2.0\nNumInputs=" << r
     << "\nNumOutputs=1\nNumRules=" << rules.size()
     << "\nAndMethod='prod'\nOrMethod='probor'\nImpMethod='prod'\nAggMethod='sum'\nDefuzzMethod='wtaver'\n";
  for (int i = 0; i < r; ++i) {
    const double g = s.input_gains()[i];
    os << "\n[Input" << (i + 1) << "]\nName='" << (input_names.empty() ? "in" + std::to_string(i + 1) : input_names[i])
       << "'\nRange=[" << num(-1.0 / g) << " " << num(1.0 / g) << "]\nNumMFs=" << mfs[i].size() << "\n";
    int k = 1;
    for (const auto& [j, mf] : mfs[i]) {
      os << "MF" << k++ << "='mf" << j << "':'" << mf.type << "',[";
      for (std::size_t q = 0; q < mf.params.size(); ++q) os << (q ? " " : "") << num(mf.params[q]);
      os << "]\n";
    }
  }
  double lo = 0.0, hi = 0.0;
  for (int l : rules) {
    const double v = s.output_gain() * s.singletons()[l];
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (hi <= lo) hi = lo + 1.0;
  os << "\n[Output1]\nName='" << output_name << "'\nRange=[" << num(lo) << " " << num(hi)
     << "]\nNumMFs=" << rules.size() << "\n";
  for (std::size_t k = 0; k < rules.size(); ++k)
    os << "MF" << (k + 1) << "='rule" << rules[k] << "':'constant',[" << num(s.output_gain() * s.singletons()[rules[k]])
       << "]\n";
  os << "\n[Rules]\n";
  for (std::size_t k = 0; k < rules.size(); ++k) {
    const auto ante = s.rule_antecedents(rules[k]);
    for (int i = 0; i < r; ++i) {
      // position of the antecedent among the present MFs, 1-based
      int pos = 1;
      for (const auto& entry : mfs[i]) {
        if (entry.first == ante[i]) break;
        ++pos;
      }
      os << (i ? " " : "") << pos;
    }
    os << ", " << (k + 1) << " (1) : 1\n";
  }
  return os.str();
}

std::string to_c_header(const TSSystem& s, const std::string& symbol) {
  require(is_identifier(symbol), "symbol", "'" + symbol + "' is not a C identifier");
  const int r = s.input_count();
  bool needs_exp = false;
  for (const auto& p : s.inputs())
    for (const auto& f : p.functions())
      if (f.type() != MFType::triangle) needs_exp = true;

  std::string guard = symbol;
  for (auto& c : guard) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  guard = "HARMONAV_" + guard + "_H";

  // Per input: kind (0 triangular partition with shoulders, 1 function list),
  // present MF count, and a table of parameters in scaled units.
  std::ostringstream os;
  os << "/* u_c of a zero-order Takagi-Sugeno fuzzy controller (harmonav, eq. 7).\n"
     << " * Inputs are raw signals; they are multiplied by the input gains before\n"
     << " * fuzzification. Self-contained C99. */\n"
     << "#ifndef " << guard << "\n#define " << guard << "\n\n";
  if (needs_exp) os << "#include <math.h>\n\n";
  os << "#define " << guard.substr(0, guard.size() - 2) << "_INPUTS " << r << "\n\n";

  int max_present = 1;
  for (const auto& p : s.inputs()) max_present = std::max(max_present, p.active_count());

  for (int i = 0; i < r; ++i) {
    const Partition& p = s.input(i);
    os << "static const double " << symbol << "_mf" << i << "[][3] = {";
    bool first = true;
    for (int j = 0; j < p.size(); ++j) {
      if (!p.active(j)) continue;
      os << (first ? "" : ",") << "\n  {";
      first = false;
      if (p.is_triangular()) {
        os << num(p.peaks()[j]) << ", 0, 0}";
      } else {
        const auto& f = p.functions()[j];
        const auto& q = f.parameters();
        os << num(q[0]) << ", " << num(q[1]) << ", " << num(q[2]) << "}";
      }
    }
    os << "\n};\n";
    if (!p.is_triangular()) {
      os << "static const int " << symbol << "_type" << i << "[] = {";
      first = true;
      for (const auto& f : p.functions()) {
        os << (first ? "" : ", ") << static_cast<int>(f.type());
        first = false;
      }
      os << "};\n";
    }
  }
  // Singletons over the grid of present MFs, row-major, output gain folded in.
  std::vector<int> rules;
  for (int l = 0; l < s.rule_count(); ++l)
    if (s.rule_active(l)) rules.push_back(l);
  os << "static const double " << symbol << "_theta[" << rules.size() << "] = {";
  for (std::size_t k = 0; k < rules.size(); ++k)
    os << (k % 4 == 0 ? "\n  " : " ") << num(s.output_gain() * s.singletons()[rules[k]])
       << (k + 1 < rules.size() ? "," : "");
  os << "\n};\n\n";

  os << "static double " << symbol << "(const double *inputs) {\n"
     << "  int idx[" << r << "][" << max_present << "];\n"
     << "  double mu[" << r << "][" << max_present << "];\n"
     << "  int cnt[" << r << "];\n"
     << "  int i, j, k, pos[" << r << "], rule;\n"
     << "  double x, w, num = 0.0, den = 0.0;\n";
  for (int i = 0; i < r; ++i) {
    const Partition& p = s.input(i);
    const double g = s.input_gains()[i];
    os << "  /* input " << i << " */\n  x = " << num(g) << " * inputs[" << i << "];\n  cnt[" << i << "] = 0;\n";
    if (p.is_triangular()) {
      const int n = p.active_count();
      os << "  if (x <= -1.0) { idx[" << i << "][0] = 0; mu[" << i << "][0] = 1.0; cnt[" << i << "] = 1; }\n"
         << "  else if (x >= 1.0) { idx[" << i << "][0] = " << (n - 1) << "; mu[" << i << "][0] = 1.0; cnt[" << i
         << "] = 1; }\n"
         << "  else {\n"
         << "    j = 0;\n"
         << "    while (j < " << (n - 2) << " && x >= " << symbol << "_mf" << i << "[j + 1][0]) ++j;\n"
         << "    w = (x - " << symbol << "_mf" << i << "[j][0]) / (" << symbol << "_mf" << i << "[j + 1][0] - "
         << symbol << "_mf" << i << "[j][0]);\n"
         << "    idx[" << i << "][0] = j; mu[" << i << "][0] = 1.0 - w;\n"
         << "    idx[" << i << "][1] = j + 1; mu[" << i << "][1] = w;\n"
         << "    cnt[" << i << "] = 2;\n"
         << "  }\n";
    } else {
      os << "  for (j = 0; j < " << p.size() << "; ++j) {\n"
         << "    const double *q = " << symbol << "_mf" << i << "[j];\n"
         << "    double m;\n"
         << "    switch (" << symbol << "_type" << i << "[j]) {\n"
         << "      case 0: m = (x < q[0] || x > q[2]) ? 0.0 : (x < q[1]) ? (x - q[0]) / (q[1] - q[0])\n"
         << "                 : (x > q[1]) ? (q[2] - x) / (q[2] - q[1]) : 1.0; break;\n"
         << "      case 1: { double z = (x - q[0]) / q[1]; m = exp(-0.5 * z * z); } break;\n"
         << "      default: m = 1.0 / (1.0 + exp(-q[0] * (x - q[1]))); break;\n"
         << "    }\n"
         << "    if (m > 0.0) { idx[" << i << "][cnt[" << i << "]] = j; mu[" << i << "][cnt[" << i << "]] = m; ++cnt["
         << i << "]; }\n"
         << "  }\n";
    }
  }
  // Odometer over the fired MFs of every input; rules indexed over present MFs.
  os << "  for (i = 0; i < " << r << "; ++i) { if (cnt[i] == 0) return 0.0; pos[i] = 0; }\n"
     << "  for (;;) {\n"
     << "    w = 1.0; rule = 0;\n";
  for (int i = 0; i < r; ++i)
    os << "    w *= mu[" << i << "][pos[" << i << "]]; rule = rule * " << s.input(i).active_count() << " + idx[" << i
       << "][pos[" << i << "]];\n";
  os << "    num += w * " << symbol << "_theta[rule];\n"
     << "    den += w;\n"
     << "    for (k = " << (r - 1) << "; k >= 0; --k) { if (++pos[k] < cnt[k]) break; pos[k] = 0; }\n"
     << "    if (k < 0) break;\n"
     << "  }\n"
     << "  return den > 0.0 ? num / den : 0.0;\n"
     << "}\n\n#endif /* " << guard << " */\n";
  return os.str();
}

}  // namespace harmonav::fuzzy
