// harmonav::fuzzy: membership functions, triangular partitions with
// structural flags (sect. 3.1), the Takagi-Sugeno system (eq. 7) and exports.
#include <fl/Headers.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <string>

#include "golden.hpp"
#include "harmonav/error.hpp"
#include "harmonav/fuzzy/export.hpp"
#include "harmonav/fuzzy/membership.hpp"
#include "harmonav/fuzzy/ts_system.hpp"
#include "harmonav/rng.hpp"

using namespace harmonav;
using namespace harmonav::fuzzy;

namespace {

TSSystem two_input_system(std::vector<double> flags_a = {1, 1, 1}, std::vector<double> flags_b = {1, 1, 1}) {
  std::vector<Partition> inputs{Partition::triangular({-0.6, 0.1, 0.5}, flags_a),
                                Partition::triangular({-0.3, 0.0, 0.7}, flags_b)};
  Eigen::VectorXd theta(25);
  for (int l = 0; l < 25; ++l) theta[l] = std::sin(1.3 * l) + 0.1 * l;
  return TSSystem(std::move(inputs), theta, Eigen::Vector2d(0.8, 2.0), 1.5);
}

}  // namespace

TEST(MembershipFunction, TriangleGaussianSigmoidValues) {
  const auto tri = MembershipFunction::triangle(-1.0, 0.5, 2.0);
  EXPECT_DOUBLE_EQ(tri(0.5), 1.0);
  EXPECT_DOUBLE_EQ(tri(-1.0), 0.0);
  EXPECT_DOUBLE_EQ(tri(-0.25), 0.5);
  EXPECT_DOUBLE_EQ(tri(1.25), 0.5);
  EXPECT_DOUBLE_EQ(tri(3.0), 0.0);
  const auto g = MembershipFunction::gaussian(1.0, 2.0);
  EXPECT_DOUBLE_EQ(g(1.0), 1.0);
  EXPECT_NEAR(g(3.0), std::exp(-0.5), 1e-15);
  const auto s = MembershipFunction::sigmoid(4.0, 0.5);
  EXPECT_DOUBLE_EQ(s(0.5), 0.5);
  EXPECT_NEAR(s(1.0), 1.0 / (1.0 + std::exp(-2.0)), 1e-15);
}

TEST(MembershipFunction, RejectsBadParameters) {
  EXPECT_THROW(MembershipFunction::triangle(1.0, 0.0, 2.0), ConfigError);
  EXPECT_THROW(MembershipFunction::triangle(0.0, 0.0, 0.0), ConfigError);
  EXPECT_THROW(MembershipFunction::gaussian(0.0, 0.0), ConfigError);
  EXPECT_THROW(MembershipFunction::gaussian(NAN, 1.0), ConfigError);
  EXPECT_THROW(MembershipFunction::sigmoid(0.0, 1.0), ConfigError);
}

TEST(Partition, SupportsReachPresentNeighbours) {
  // inner MFs at -0.5, 0, 0.5; the middle one absent
  const auto p = Partition::triangular({-0.5, 0.0, 0.5}, {1.0, 0.2, 0.9});
  EXPECT_EQ(p.size(), 5);
  EXPECT_EQ(p.active_count(), 4);
  EXPECT_FALSE(p.active(2));
  EXPECT_TRUE(p.active(1));
  EXPECT_TRUE(p.active(3));
  // the MF at -0.5 now reaches from -1 to 0.5 (skipping the absent one at 0)
  const auto s1 = p.support(1);
  EXPECT_DOUBLE_EQ(s1[0], -1.0);
  EXPECT_DOUBLE_EQ(s1[1], -0.5);
  EXPECT_DOUBLE_EQ(s1[2], 0.5);
  const auto s3 = p.support(3);
  EXPECT_DOUBLE_EQ(s3[0], -0.5);
  EXPECT_DOUBLE_EQ(s3[2], 1.0);
  // memberships follow: at 0 the neighbours share equally, the absent MF is 0
  EXPECT_DOUBLE_EQ(p.membership(1, 0.0), 0.5);
  EXPECT_DOUBLE_EQ(p.membership(3, 0.0), 0.5);
  EXPECT_DOUBLE_EQ(p.membership(2, 0.0), 0.0);
  // switching the flag on changes the supports back
  const auto q = Partition::triangular({-0.5, 0.0, 0.5}, {1.0, 0.5, 0.9});
  EXPECT_DOUBLE_EQ(q.support(1)[2], 0.0);
  EXPECT_DOUBLE_EQ(q.membership(2, 0.0), 1.0);
}

TEST(Partition, AllInnerAbsentLeavesTwoShoulders) {
  const auto p = Partition::triangular({-0.5, 0.0, 0.5}, {0.0, 0.49, 0.1});
  EXPECT_EQ(p.active_count(), 2);
  EXPECT_DOUBLE_EQ(p.membership(0, 0.0), 0.5);
  EXPECT_DOUBLE_EQ(p.membership(4, 0.0), 0.5);
  EXPECT_DOUBLE_EQ(p.membership(0, -0.5), 0.75);
}

TEST(Partition, SaturatesOutsideTheRange) {
  const auto p = Partition::uniform(5);
  EXPECT_DOUBLE_EQ(p.membership(0, -7.0), 1.0);
  EXPECT_DOUBLE_EQ(p.membership(4, 3.0), 1.0);
  EXPECT_DOUBLE_EQ(p.membership(3, 3.0), 0.0);
  int idx[2];
  double mu[2];
  EXPECT_EQ(p.fire(NAN, idx, mu), -1);
  EXPECT_EQ(p.fire(INFINITY, idx, mu), -1);
}

TEST(Partition, PartitionOfUnityEverywhere) {
  Rng rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<double> peaks, flags;
    const int inner = 1 + static_cast<int>(rng.below(6));
    for (int j = 0; j < inner; ++j) peaks.push_back(rng.uniform(-0.99, 0.99));
    std::sort(peaks.begin(), peaks.end());
    peaks.erase(std::unique(peaks.begin(), peaks.end()), peaks.end());
    for (std::size_t j = 0; j < peaks.size(); ++j) flags.push_back(rng.uniform());
    const auto p = Partition::triangular(peaks, flags);
    for (int k = 0; k < 50; ++k) {
      const double x = rng.uniform(-1.5, 1.5);
      double sum = 0.0;
      for (int j = 0; j < p.size(); ++j) {
        const double mu = p.membership(j, x);
        EXPECT_GE(mu, 0.0);
        EXPECT_LE(mu, 1.0);
        if (!p.active(j)) EXPECT_EQ(mu, 0.0);
        sum += mu;
      }
      EXPECT_NEAR(sum, 1.0, 1e-12);
    }
  }
}

TEST(Partition, RejectsBadPeaksAndFlags) {
  EXPECT_THROW(Partition::triangular({0.5, 0.2}), ConfigError);         // unsorted
  EXPECT_THROW(Partition::triangular({0.2, 0.2}), ConfigError);         // not strictly increasing
  EXPECT_THROW(Partition::triangular({-1.0, 0.2}), ConfigError);        // on the fixed outer peak
  EXPECT_THROW(Partition::triangular({0.2, 1.5}), ConfigError);         // out of range
  EXPECT_THROW(Partition::triangular({0.2, NAN}), ConfigError);         // NaN
  EXPECT_THROW(Partition::triangular({0.2}, {1.0, 0.0}), ConfigError);  // wrong flag count
  EXPECT_THROW(Partition::triangular({0.2}, {INFINITY}), ConfigError);
  EXPECT_THROW(Partition::uniform(1), ConfigError);
  try {
    Partition::triangular({-0.2, 0.5, 0.3});
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "inner_peaks[2]");
    EXPECT_NE(std::string(e.what()).find("strictly increasing"), std::string::npos);
  }
}

TEST(TSSystem, NormalisedFiringStrengthsSumToOne) {
  Rng rng(11);
  const TSSystem s = two_input_system({1, 0, 1}, {0.7, 0.7, 0.2});
  Eigen::VectorXd xi(s.rule_count());
  for (int k = 0; k < 500; ++k) {
    Eigen::Vector2d x(rng.uniform(-2, 2), rng.uniform(-1, 1));
    const double u = s.evaluate(x, xi);
    EXPECT_NEAR(xi.sum(), 1.0, 1e-12);
    EXPECT_GE(xi.minCoeff(), 0.0);
    EXPECT_NEAR(u, s.output_gain() * s.singletons().dot(xi), 1e-12);
    for (int l = 0; l < s.rule_count(); ++l)
      if (!s.rule_active(l)) EXPECT_EQ(xi[l], 0.0);
  }
}

TEST(TSSystem, InactiveSingletonsHaveNoEffect) {
  const TSSystem s = two_input_system({1, 0, 1}, {1, 1, 0});
  Eigen::VectorXd theta = s.singletons();
  int inactive = 0;
  for (int l = 0; l < s.rule_count(); ++l)
    if (!s.rule_active(l)) {
      theta[l] = 1e6;
      ++inactive;
    }
  EXPECT_EQ(inactive, 25 - 4 * 4);
  EXPECT_EQ(s.active_rule_count(), 16);
  TSSystem t = s;
  t.set_singletons(theta);
  Rng rng(3);
  for (int k = 0; k < 300; ++k) {
    Eigen::Vector2d x(rng.uniform(-2, 2), rng.uniform(-1, 1));
    EXPECT_EQ(s.evaluate(x), t.evaluate(x));
  }
}

TEST(TSSystem, MatchesHandComputation) {
  // one input: peaks -1, 0, 1; theta = (1, 2, 4); gain 0.5, output gain 2
  TSSystem s({Partition::uniform(3)}, Eigen::Vector3d(1, 2, 4), Eigen::VectorXd::Constant(1, 0.5), 2.0);
  // raw 1.0 -> scaled 0.5 -> halfway between MFs 1 and 2 -> 2 * (0.5 * 2 + 0.5 * 4) = 6
  EXPECT_DOUBLE_EQ(s.evaluate(Eigen::VectorXd::Constant(1, 1.0)), 6.0);
  EXPECT_DOUBLE_EQ(s.evaluate(Eigen::VectorXd::Constant(1, -10.0)), 2.0);  // saturated
  // the rule numbering is row-major, first input slowest
  TSSystem two({Partition::uniform(3), Partition::uniform(2)}, Eigen::VectorXd::LinSpaced(6, 0, 5));
  EXPECT_EQ(two.rule_index({2, 1}), 5);
  EXPECT_EQ(two.rule_index({1, 0}), 2);
  EXPECT_EQ(two.rule_antecedents(3), (std::vector<int>{1, 1}));
  EXPECT_DOUBLE_EQ(two.evaluate(Eigen::Vector2d(0.0, 1.0)), 3.0);
}

TEST(TSSystem, GaussianSystemLikeWang) {
  std::vector<MembershipFunction> mfs;
  for (int j = 0; j < 5; ++j) mfs.push_back(MembershipFunction::gaussian(-1.0 + 0.5 * j, 0.3));
  TSSystem s({Partition::from_functions(mfs), Partition::from_functions(mfs)}, Eigen::VectorXd::LinSpaced(25, -1, 1));
  Eigen::VectorXd xi(25);
  s.evaluate(Eigen::Vector2d(0.1, -0.4), xi);
  EXPECT_NEAR(xi.sum(), 1.0, 1e-12);
  EXPECT_GT(xi.minCoeff(), 0.0);  // every Gaussian rule fires
}

TEST(TSSystem, RejectsBadConstruction) {
  EXPECT_THROW(TSSystem({}, Eigen::VectorXd()), ConfigError);
  EXPECT_THROW(TSSystem({Partition::uniform(3)}, Eigen::VectorXd::Zero(4)), ConfigError);  // wrong size
  EXPECT_THROW(TSSystem({Partition::uniform(3)}, Eigen::Vector3d(0, NAN, 0)), ConfigError);
  EXPECT_THROW(TSSystem({Partition::uniform(3)}, Eigen::Vector3d::Zero(), Eigen::VectorXd::Constant(1, -1.0)),
               ConfigError);
  EXPECT_THROW(TSSystem({Partition::uniform(3)}, Eigen::Vector3d::Zero(), Eigen::VectorXd::Constant(2, 1.0)),
               ConfigError);
  EXPECT_THROW(TSSystem({Partition::uniform(3)}, Eigen::Vector3d::Zero(), {}, 0.0), ConfigError);
  const TSSystem s({Partition::uniform(3)}, Eigen::Vector3d::Zero());
  Firing f = s.make_firing();
  const double bad = NAN;
  EXPECT_EQ(s.fire(&bad, f), -1);
  EXPECT_TRUE(std::isnan(s.evaluate(&bad, f)));
}

TEST(Golden, UcMatchesIndependentComputation) {
  const auto g = golden::load_uc();
  Firing f = g.system.make_firing();
  for (const auto& row : g.rows) {
    const double u = g.system.evaluate(row.x.data(), f);
    EXPECT_NEAR(u, row.u, 1e-12) << "at x = (" << row.x[0] << ", " << row.x[1] << ")";
  }
  EXPECT_GE(g.rows.size(), 100u);
}

// fuzzylite ignores rules fired below its machine epsilon (1e-6 by default);
// compare exactly by lowering it.
class FuzzyliteExactness : public ::testing::Environment {
 public:
  void SetUp() override { fl::fuzzylite::setMachEps(1e-300); }
};
const auto* const fuzzylite_env = ::testing::AddGlobalTestEnvironment(new FuzzyliteExactness);

TEST(Export, FisReadBackByFuzzylite) {
  const TSSystem s = two_input_system({1, 0, 1}, {0.9, 0.6, 0.1});
  const std::string path = ::testing::TempDir() + "/harmonav_export.fis";
  { std::ofstream(path) << to_fis(s, "golden", {"e", "rdot"}, "u"); }
  std::unique_ptr<fl::Engine> engine(fl::FisImporter().fromFile(path));
  ASSERT_TRUE(engine);
  EXPECT_EQ(engine->numberOfInputVariables(), 2u);
  EXPECT_EQ(engine->getInputVariable(0)->numberOfTerms(), 4u);
  EXPECT_EQ(engine->getInputVariable(1)->numberOfTerms(), 4u);
  EXPECT_EQ(engine->getRuleBlock(0)->numberOfRules(), 16u);
  Rng rng(5);
  for (int k = 0; k < 400; ++k) {
    // inside and outside the scaled range, where the shoulders saturate
    Eigen::Vector2d x(rng.uniform(-2.0, 2.0), rng.uniform(-0.8, 0.8));
    engine->setInputValue("e", x[0]);
    engine->setInputValue("rdot", x[1]);
    engine->process();
    EXPECT_NEAR(engine->getOutputValue("u"), s.evaluate(x), 1e-9) << x.transpose();
  }
}

TEST(Export, GaussianFisReadBack) {
  std::vector<MembershipFunction> mfs{MembershipFunction::gaussian(-0.5, 0.4), MembershipFunction::gaussian(0.4, 0.3),
                                      MembershipFunction::sigmoid(3.0, 0.2)};
  TSSystem s({Partition::from_functions(mfs)}, Eigen::Vector3d(-1.0, 0.5, 2.0), Eigen::VectorXd::Constant(1, 1.7));
  const std::string path = ::testing::TempDir() + "/harmonav_gauss.fis";
  { std::ofstream(path) << to_fis(s); }
  std::unique_ptr<fl::Engine> engine(fl::FisImporter().fromFile(path));
  for (double x = -1.0; x <= 1.0; x += 0.05) {
    engine->setInputValue("in1", x);
    engine->process();
    EXPECT_NEAR(engine->getOutputValue("u"), s.evaluate(Eigen::VectorXd::Constant(1, x)), 1e-9);
  }
}

TEST(Export, CHeaderCompilesAndMatches) {
  const char* cc = std::getenv("CC");
  const std::string compiler = cc && *cc ? cc : "gcc";
  std::vector<MembershipFunction> gauss{MembershipFunction::gaussian(-0.5, 0.4),
                                        MembershipFunction::gaussian(0.5, 0.4)};
  const std::vector<TSSystem> systems{two_input_system(), two_input_system({0, 1, 0}, {1, 0.3, 1}),
                                      TSSystem({Partition::from_functions(gauss), Partition::uniform(3)},
                                               Eigen::VectorXd::LinSpaced(6, -2, 3), Eigen::Vector2d(1.3, 0.7), 0.9)};
  for (std::size_t k = 0; k < systems.size(); ++k) {
    const TSSystem& s = systems[k];
    const std::string dir = ::testing::TempDir();
    const std::string header = dir + "/harmonav_uc_" + std::to_string(k) + ".h";
    const std::string source = dir + "/harmonav_uc_main_" + std::to_string(k) + ".c";
    const std::string exe = dir + "/harmonav_uc_" + std::to_string(k);
    const std::string out = exe + ".txt";
    {
      std::ofstream(header) << to_c_header(s, "uc");
      std::ofstream src(source);
      src << "#include <stdio.h>\n#include \"" << header << "\"\n"
          << "int main(void) { double x[2]; while (scanf(\"%lf %lf\", &x[0], &x[1]) == 2) printf(\"%.17g\\n\", uc(x));"
          << " return 0; }\n";
    }
    const std::string cmd =
        compiler + " -std=c99 -Wall -Wextra -Werror -pedantic -O2 -o " + exe + " " + source + " -lm";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    Rng rng(17 + k);
    std::vector<Eigen::Vector2d> xs;
    const std::string in = exe + ".in";
    {
      std::ofstream f(in);
      f.precision(17);
      for (int i = 0; i < 1000; ++i) {
        xs.emplace_back(rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0));
        f << xs.back()[0] << " " << xs.back()[1] << "\n";
      }
    }
    ASSERT_EQ(std::system((exe + " < " + in + " > " + out).c_str()), 0);
    std::ifstream res(out);
    for (const auto& x : xs) {
      double u = NAN;
      ASSERT_TRUE(res >> u);
      EXPECT_NEAR(u, s.evaluate(x), 1e-12) << "system " << k << " at " << x.transpose();
    }
  }
}

TEST(Export, RejectsBadSymbol) {
  EXPECT_THROW(to_c_header(two_input_system(), "1bad"), ConfigError);
  EXPECT_THROW(to_c_header(two_input_system(), "has space"), ConfigError);
}

// ------------------------------------------------------------------ .fis import

namespace {

//! A Sugeno engine built in fuzzylite itself: triangles with half-triangle
//! shoulders on one input, a Gaussian and a sigmoid on the other, constants.
std::unique_ptr<fl::Engine> fuzzylite_engine() {
  auto e = std::make_unique<fl::Engine>("fl_sugeno");
  auto* a = new fl::InputVariable("e", -2.5, 2.5);
  a->addTerm(new fl::Triangle("N", -2.5, -2.5, -0.4));
  a->addTerm(new fl::Triangle("Z", -2.5, -0.4, 1.3));
  a->addTerm(new fl::Triangle("S", -0.4, 1.3, 2.5));
  a->addTerm(new fl::Triangle("P", 1.3, 2.5, 2.5));
  e->addInputVariable(a);
  auto* b = new fl::InputVariable("de", -1.0, 1.0);
  b->addTerm(new fl::Gaussian("lo", -0.5, 0.4));
  b->addTerm(new fl::Sigmoid("hi", 0.2, 6.0));
  e->addInputVariable(b);
  auto* u = new fl::OutputVariable("u", -3.0, 3.0);
  u->setDefuzzifier(new fl::WeightedAverage("TakagiSugeno"));
  for (int k = 0; k < 8; ++k) u->addTerm(new fl::Constant("c" + std::to_string(k), 0.37 * k * k - 1.1 * k + 0.2));
  e->addOutputVariable(u);
  auto* rules = new fl::RuleBlock("rules");
  rules->setConjunction(new fl::AlgebraicProduct);
  rules->setImplication(new fl::AlgebraicProduct);
  rules->setActivation(new fl::General);
  int k = 0;
  for (const char* x : {"N", "Z", "S", "P"})
    for (const char* y : {"lo", "hi"})
      rules->addRule(fl::Rule::parse(
          std::string("if e is ") + x + " and de is " + y + " then u is c" + std::to_string(k++), e.get()));
  e->addRuleBlock(rules);
  return e;
}

double fuzzylite_output(fl::Engine& engine, const Eigen::VectorXd& x) {
  for (int i = 0; i < x.size(); ++i) engine.getInputVariable(static_cast<std::size_t>(i))->setValue(x[i]);
  engine.process();
  return engine.getOutputVariable(0)->getValue();
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

std::string error_of(const std::string& text) {
  try {
    from_fis(text);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(FisImport, RoundTripEvaluatesTheSame) {
  std::vector<MembershipFunction> mfs{MembershipFunction::gaussian(-0.5, 0.4), MembershipFunction::gaussian(0.4, 0.3),
                                      MembershipFunction::sigmoid(3.0, 0.2)};
  const std::vector<TSSystem> systems{two_input_system(), two_input_system({1, 0, 1}, {0.9, 0.6, 0.1}),
                                      TSSystem({Partition::from_functions(mfs), Partition::uniform(2)},
                                               Eigen::VectorXd::LinSpaced(6, -2, 3), Eigen::Vector2d(1.7, 0.5), 0.8)};
  Rng rng(23);
  for (const TSSystem& s : systems) {
    FisInfo info;
    const TSSystem back = from_fis(to_fis(s, "rt", {"e", "rdot"}, "u"), &info);
    EXPECT_EQ(info.name, "rt");
    EXPECT_EQ(info.input_names, (std::vector<std::string>{"e", "rdot"}));
    EXPECT_EQ(info.output_name, "u");
    ASSERT_EQ(back.input_count(), s.input_count());
    EXPECT_EQ(back.active_rule_count(), s.active_rule_count());
    for (int i = 0; i < s.input_count(); ++i) {
      EXPECT_EQ(back.input(i).is_triangular(), s.input(i).is_triangular());
      EXPECT_EQ(back.input(i).size(), s.input(i).active_count());
    }
    for (int k = 0; k < 500; ++k) {
      // inside and beyond the inputs' ranges, where triangular partitions saturate
      const Eigen::Vector2d x(rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0));
      EXPECT_NEAR(back.evaluate(x), s.evaluate(x), 1e-12) << x.transpose();
    }
    // and once more through the text: a fixed point up to rounding
    const TSSystem again = from_fis(to_fis(back));
    for (int k = 0; k < 50; ++k) {
      const Eigen::Vector2d x(rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0));
      EXPECT_NEAR(again.evaluate(x), s.evaluate(x), 1e-12);
    }
  }
}

TEST(FisImport, FuzzyliteExportReadsBackToTheSameOutputs) {
  // fuzzylite's own FisExporter (3 decimals by default, then 12): harmonav
  // evaluates each exported file as fuzzylite evaluates it.
  for (int decimals : {3, 12}) {
    fl::fuzzylite::setDecimals(decimals);
    const auto original = fuzzylite_engine();
    const std::string text = fl::FisExporter().toString(original.get());
    fl::fuzzylite::setDecimals(3);
    std::unique_ptr<fl::Engine> reread(fl::FisImporter().fromString(text));
    FisInfo info;
    const TSSystem s = from_fis(text, &info);
    EXPECT_EQ(info.input_names, (std::vector<std::string>{"e", "de"}));
    EXPECT_TRUE(s.input(0).is_triangular()) << "half-triangle shoulders make a triangular partition";
    EXPECT_FALSE(s.input(1).is_triangular());
    EXPECT_EQ(s.rule_count(), 8);
    Rng rng(3);
    for (int k = 0; k < 500; ++k) {
      const Eigen::Vector2d x(rng.uniform(-2.5, 2.5), rng.uniform(-1.0, 1.0));  // inside the ranges
      EXPECT_NEAR(s.evaluate(x), fuzzylite_output(*reread, x), 1e-12) << decimals << " decimals at " << x.transpose();
      if (decimals == 12) EXPECT_NEAR(s.evaluate(x), fuzzylite_output(*original, x), 1e-9) << x.transpose();
    }
  }
  // and a harmonav system exported, imported by fuzzylite, exported by fuzzylite, read back
  fl::fuzzylite::setDecimals(17);
  const TSSystem h = two_input_system({1, 0, 1}, {0.9, 0.6, 0.1});
  std::unique_ptr<fl::Engine> via(fl::FisImporter().fromString(to_fis(h, "h", {"e", "rdot"})));
  const std::string text = fl::FisExporter().toString(via.get());
  fl::fuzzylite::setDecimals(3);
  const TSSystem back = from_fis(text);
  Rng rng(4);
  for (int k = 0; k < 300; ++k) {
    const Eigen::Vector2d x(rng.uniform(-2.0, 2.0), rng.uniform(-0.8, 0.8));
    EXPECT_NEAR(back.evaluate(x), h.evaluate(x), 1e-9) << x.transpose();
  }
}

TEST(FisImport, MatlabStyleFileWithDontCareAndComments) {
  const std::string text =
      "% written by hand, MATLAB style\r\n"
      "[System]\nName='tipper'\nType='sugeno'\nVersion=2.0\nNumInputs=2\nNumOutputs=1\nNumRules=4\n"
      "AndMethod='prod'\nOrMethod='probor'\nImpMethod='prod'\nAggMethod='sum'\nDefuzzMethod='wtaver'\n\n"
      "[Input1]\nName='service'\nRange=[-10 10]\nNumMFs=3\n"
      "MF1='good':'trimf',[0 10 20]\nMF2='poor':'trapmf',[-20 -20 -10 0]\nMF3='ok':'trimf',[-10 0 10]\n\n"
      "[Input2]\nName='food'\nRange=[-1 1]\nNumMFs=2\nMF1='bad':'trimf',[-1 -1 1]\nMF2='fine':'trimf',[-1 1 1]\n\n"
      "[Output1]\nName='tip'\nRange=[0 30]\nNumMFs=3\n"
      "MF1='low':'constant',[5]\nMF2='mid':'linear',[0 0 15]\nMF3='high':'constant',[25]\n\n"
      "[Rules]\n2 0, 1 (1) : 1\n3 1, 2 (1) : 1\n3 2, 3 (1) : 1\n1 0, 3 (1) : 1\n";
  FisInfo info;
  const TSSystem s = from_fis(text, &info);
  ASSERT_TRUE(s.input(0).is_triangular());
  EXPECT_DOUBLE_EQ(s.input_gains()[0], 0.1);
  EXPECT_EQ(info.mf_names[0], (std::vector<std::string>{"poor", "ok", "good"}));  // sorted by peak
  auto u = [&](double service, double food) { return s.evaluate(Eigen::Vector2d(service, food)); };
  EXPECT_NEAR(u(-10, 0.3), 5.0, 1e-12);   // poor service, whatever the food
  EXPECT_NEAR(u(0, -1), 15.0, 1e-12);     // ok and bad
  EXPECT_NEAR(u(0, 1), 25.0, 1e-12);      // ok and fine
  EXPECT_NEAR(u(10, -0.7), 25.0, 1e-12);  // good, whatever the food
  EXPECT_NEAR(u(-5, -1), 0.5 * 5 + 0.5 * 15, 1e-12);
  EXPECT_NEAR(u(-30, 0.0), 5.0, 1e-12) << "saturates beyond the range";
}

TEST(FisImport, ErrorsNameWhatCannotBeRepresented) {
  const TSSystem s = two_input_system();
  const std::string ok = to_fis(s);
  ASSERT_NO_THROW(from_fis(ok));
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases{
      {replaced(ok, "Type='sugeno'", "Type='mamdani'"), {"[System].Type", "mamdani", "zero-order Sugeno"}},
      {replaced(ok, "AndMethod='prod'", "AndMethod='min'"), {"[System].AndMethod", "min", "product"}},
      {replaced(ok, "DefuzzMethod='wtaver'", "DefuzzMethod='wtsum'"), {"DefuzzMethod", "wtsum"}},
      {replaced(ok, "NumOutputs=1", "NumOutputs=2"), {"NumOutputs", "2 outputs"}},
      {replaced(ok, "'constant',[", "'linear',[1 0 "), {"[Output1].MF1", "first-order"}},
      {replaced(ok, ", 1 (1) : 1", ", 1 (0.5) : 1"), {"[Rules]", "weight 0.5", "line"}},
      {replaced(ok, ", 1 (1) : 1", ", 1 (1) : 2"), {"[Rules]", "OR rules"}},
      {replaced(ok, "1 1, 1 (1) : 1", "-1 1, 1 (1) : 1"), {"[Rules]", "negated"}},
      {replaced(ok, "1 1, 1 (1) : 1\n", ""), {"[Rules]", "no rule for in1 is 'mf0' and in2 is 'mf0'", "complete"}},
      {replaced(ok, "'trimf',[", "'gbellmf',["), {"[Input1].MF2", "gbellmf", "cannot be represented"}},
      {replaced(ok, "[Output1]", "[Output7]"), {"[Output1]", "missing section"}},
      {replaced(ok, "NumMFs=5", "NumMFs=x"), {"[Input1].NumMFs", "'x' is not a number"}},
      {replaced(ok, "1 2, 2 (1) : 1", "1 1, 2 (1) : 1"), {"[Rules]", "already given a rule on line"}},
      // indices beyond an int's range (their conversion was undefined)
      {replaced(ok, "1 1, 1 (1) : 1", "1 1, 7.8e48 (1) : 1"), {"[Rules]", "consequent 7.8e+48", "not an output MF"}},
      {replaced(ok, "1 1, 1 (1) : 1", "-9e30 1, 1 (1) : 1"), {"[Rules]", "antecedent -9e+30", "not one of its MFs"}},
      {replaced(ok, "1 1, 1 (1) : 1", "1 1, 1.5 (1) : 1"), {"[Rules]", "consequent 1.5"}},
  };
  for (const auto& [text, needles] : cases) {
    const std::string message = error_of(text);
    for (const auto& needle : needles)
      EXPECT_NE(message.find(needle), std::string::npos) << needle << " in: " << message;
  }
  // a plateau that is not a shoulder, on a range that is not symmetric
  const std::string trap =
      "[System]\nType='sugeno'\nNumInputs=1\nNumOutputs=1\n[Input1]\nName='x'\nRange=[0 4]\nNumMFs=2\n"
      "MF1='a':'trapmf',[0 1 2 3]\nMF2='b':'trimf',[2 3 4]\n[Output1]\nNumMFs=2\nMF1='p':'constant',[1]\n"
      "MF2='q':'constant',[2]\n[Rules]\n1, 1 (1) : 1\n2, 2 (1) : 1\n";
  EXPECT_NE(error_of(trap).find("[Input1].MF1: 'a': a trapmf with a plateau"), std::string::npos) << error_of(trap);
  EXPECT_THROW(load_fis(::testing::TempDir() + "/no_such_file.fis"), ConfigError);
}
