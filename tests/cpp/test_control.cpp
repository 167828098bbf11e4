// harmonav::control: error dynamics and Lyapunov equation, the adaptive fuzzy
// controller (eq. 5-9) and the controller file format.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "golden.hpp"
#include "harmonav/control/adaptive_controller.hpp"
#include "harmonav/control/controller_io.hpp"
#include "harmonav/error.hpp"
#include "harmonav/io.hpp"
#include "harmonav/rng.hpp"

using namespace harmonav;
using namespace harmonav::control;

namespace {

AdaptiveFuzzyController axis_controller(double nu = 0.01) {
  std::vector<fuzzy::Partition> parts{fuzzy::Partition::uniform(5), fuzzy::Partition::uniform(5)};
  Eigen::VectorXd theta(25);
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) theta[i * 5 + j] = (-1.0 + 0.5 * j) + 1.0 * (-1.0 + 0.5 * i);
  fuzzy::TSSystem ts(parts, theta);
  AdaptationParams ad;
  ad.gain = nu;
  return AdaptiveFuzzyController(ts, ErrorDynamics(Eigen::VectorXd::Constant(1, 1.0), Eigen::MatrixXd::Identity(1, 1)),
                                 {{Signal::error, 0}, {Signal::reference, 1}}, ad, SupervisoryParams{}, true, "axis");
}

}  // namespace

TEST(ErrorDynamics, LyapunovResidualIsTiny) {
  Rng rng(1);
  for (int n = 1; n <= 6; ++n) {
    for (int trial = 0; trial < 10; ++trial) {
      // random stable poles -> k
      Eigen::VectorXd coeffs = Eigen::VectorXd::Zero(n + 1);  // polynomial prod (s + p_i), low order first
      coeffs[0] = 1.0;
      for (int i = 0; i < n; ++i) {
        const double p = rng.uniform(0.3, 3.0);
        Eigen::VectorXd next = Eigen::VectorXd::Zero(n + 1);
        for (int j = 0; j <= i; ++j) {
          next[j] += p * coeffs[j];
          next[j + 1] += coeffs[j];
        }
        coeffs = next;
      }
      const Eigen::VectorXd k = coeffs.head(n);
      Eigen::MatrixXd A = Eigen::MatrixXd::Random(n, n);
      const Eigen::MatrixXd Q = A * A.transpose() + Eigen::MatrixXd::Identity(n, n);
      const ErrorDynamics d(k, Q);
      EXPECT_LT(d.residual(), 1e-9);
      const Eigen::MatrixXd R = d.companion().transpose() * d.P() + d.P() * d.companion() + Q;
      EXPECT_LT(R.norm() / Q.norm(), 1e-9);
      EXPECT_TRUE(d.P().isApprox(d.P().transpose()));
      EXPECT_EQ(d.p_n(), d.P().col(n - 1));
    }
  }
}

TEST(ErrorDynamics, FirstOrderClosedForm) {
  const ErrorDynamics d(Eigen::VectorXd::Constant(1, 0.8), Eigen::MatrixXd::Constant(1, 1, 2.0));
  EXPECT_NEAR(d.P()(0, 0), 2.0 / (2.0 * 0.8), 1e-15);
  const double e = 0.3;
  EXPECT_NEAR(d.lyapunov_value(&e), 0.5 * 1.25 * 0.09, 1e-15);
}

TEST(ErrorDynamics, RepeatedPoleGains) {
  EXPECT_EQ(ErrorDynamics::gains_for_repeated_pole(2, 3.0), Eigen::Vector2d(9.0, 6.0));        // s^2 + 6 s + 9
  EXPECT_EQ(ErrorDynamics::gains_for_repeated_pole(3, 2.0), Eigen::Vector3d(8.0, 12.0, 6.0));  // (s + 2)^3
  const ErrorDynamics d(ErrorDynamics::gains_for_repeated_pole(3, 2.0), Eigen::MatrixXd::Identity(3, 3));
  const Eigen::MatrixXd poles = d.poles();
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(poles(i, 0), -2.0, 1e-4);
}

TEST(ErrorDynamics, RejectsUnstableGainsAndBadQ) {
  const Eigen::MatrixXd I2 = Eigen::MatrixXd::Identity(2, 2);
  EXPECT_THROW(ErrorDynamics(Eigen::Vector2d(1.0, -0.5), I2), ConfigError);  // s^2 - 0.5 s + 1
  EXPECT_THROW(ErrorDynamics(Eigen::Vector2d(0.0, 1.0), I2), ConfigError);   // root at 0
  EXPECT_THROW(ErrorDynamics(Eigen::Vector2d(1.0, 0.0), I2), ConfigError);   // roots on the imaginary axis
  EXPECT_THROW(ErrorDynamics(Eigen::VectorXd::Constant(1, -1.0), Eigen::MatrixXd::Identity(1, 1)), ConfigError);
  Eigen::MatrixXd notpd(2, 2);
  notpd << 1, 2, 2, 1;
  EXPECT_THROW(ErrorDynamics(Eigen::Vector2d(2.0, 3.0), notpd), ConfigError);
  Eigen::MatrixXd asym(2, 2);
  asym << 2, 1, 0, 2;
  EXPECT_THROW(ErrorDynamics(Eigen::Vector2d(2.0, 3.0), asym), ConfigError);
  EXPECT_THROW(ErrorDynamics(Eigen::Vector2d(2.0, 3.0), Eigen::MatrixXd::Identity(3, 3)), ConfigError);
  EXPECT_THROW(ErrorDynamics(Eigen::Vector2d(2.0, NAN), I2), ConfigError);
  try {
    ErrorDynamics(Eigen::Vector2d(1.0, -0.5), I2);
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "k");
    EXPECT_NE(std::string(e.what()).find("Hurwitz"), std::string::npos);
  }
  // P given: must be positive definite and make Q positive definite
  EXPECT_THROW(ErrorDynamics::from_P(Eigen::Vector2d(2.0, 3.0), -I2), ConfigError);
  const ErrorDynamics d(Eigen::Vector2d(2.0, 3.0), I2);
  const ErrorDynamics e = ErrorDynamics::from_P(Eigen::Vector2d(2.0, 3.0), d.P());
  EXPECT_TRUE(e.Q().isApprox(I2, 1e-12));
}

TEST(Controller, SignalsAndSupervisoryLaw) {
  AdaptiveFuzzyController c = axis_controller();
  auto ws = c.make_workspace();
  // e = 0.5 - 0.2 = 0.3, r' = 0.4; ideal singletons give u_c = r' + e
  const double q = 0.2, r[2] = {0.5, 0.4};
  ControlSignal s = c.evaluate(&q, r, c.theta().data(), ws);
  ASSERT_TRUE(s.ok);
  EXPECT_NEAR(s.e, 0.3, 1e-15);
  EXPECT_NEAR(s.u_c, 0.7, 1e-12);
  EXPECT_NEAR(s.v_e, 0.5 * 0.5 * 0.09, 1e-15);  // P = Q / (2 k) = 0.5
  EXPECT_EQ(s.u_s, 0.0);                        // V_e below V-bar = 1
  // large error: V_e > V-bar, u_s = sgn(e p_n) (|u_c| + (f^U + |r'| + |k e|) / b_L)
  const double qfar = -3.0;
  s = c.evaluate(&qfar, r, c.theta().data(), ws);
  EXPECT_GT(s.v_e, 1.0);
  EXPECT_NEAR(s.u_s, std::abs(s.u_c) + 0.4 + 3.5, 1e-12);
  // switched off: no u_s
  SupervisoryParams off;
  off.enabled = false;
  const auto c2 = c.with_supervisory(off);
  s = c2.evaluate(&qfar, r, c2.theta().data(), ws);
  EXPECT_EQ(s.u_s, 0.0);
  // fuzzy part off: only u_s
  const auto c3 = c.with_fuzzy_enabled(false);
  s = c3.evaluate(&qfar, r, c3.theta().data(), ws);
  EXPECT_EQ(s.u_c, 0.0);
  EXPECT_NEAR(s.u_s, 0.4 + 3.5, 1e-12);
}

TEST(Controller, AdaptationLawEq9) {
  AdaptiveFuzzyController c = axis_controller(0.2);
  const Eigen::VectorXd before = c.theta();
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(1, 0.1);
  const Eigen::Vector2d r(0.35, 0.15);
  const ControlSignal s = c.step(q, r, 0.5);
  // theta_l += dt * nu * e * p_n * xi_l
  Eigen::VectorXd xi(25);
  c.fuzzy().evaluate(Eigen::Vector2d(0.25, 0.15), xi);
  const Eigen::VectorXd expected = before + 0.5 * 0.2 * 0.25 * 0.5 * xi;
  EXPECT_NEAR((c.theta() - expected).cwiseAbs().maxCoeff(), 0.0, 1e-15);
  EXPECT_NEAR(s.ep, 0.25 * 0.5, 1e-15);
  c.reset();
  EXPECT_EQ(c.theta(), before);
  // adaptation off: theta stays
  AdaptationParams off = c.adaptation();
  off.enabled = false;
  auto d = c.with_adaptation(off);
  d.step(q, r, 0.5);
  EXPECT_EQ(d.theta(), before);
  // projection keeps |theta| within the bound
  AdaptationParams bounded = c.adaptation();
  bounded.theta_bound = 1.0;
  bounded.gain = 100.0;
  auto b = c.with_adaptation(bounded);
  for (int i = 0; i < 20; ++i) b.step(q, r, 1.0);
  int changed = 0;
  for (int l = 0; l < 25; ++l)
    if (xi[l] > 0.0) {
      EXPECT_LE(std::abs(b.theta()[l]), 1.0) << l;
      changed += b.theta()[l] != before[l];
    }
  EXPECT_GT(changed, 0);
}

TEST(Controller, NonFiniteInputsGiveAStatusNotACrash) {
  AdaptiveFuzzyController c = axis_controller();
  const double q = NAN, r[2] = {0.0, 0.0};
  const Eigen::VectorXd before = c.theta();
  const ControlSignal s = c.step(&q, r, 1.0);
  EXPECT_FALSE(s.ok);
  EXPECT_EQ(s.u, 0.0);
  EXPECT_EQ(c.theta(), before);
  const double q2 = 0.0, rbad[2] = {INFINITY, 0.0};
  EXPECT_FALSE(c.step(&q2, rbad, 1.0).ok);
  EXPECT_THROW(c.step(Eigen::VectorXd::Zero(2), Eigen::Vector2d::Zero(), 1.0), ConfigError);
  EXPECT_THROW(c.step(Eigen::VectorXd::Zero(1), Eigen::Vector3d::Zero(), 1.0), ConfigError);
}

TEST(Controller, RejectsBadConstruction) {
  const auto base = axis_controller();
  // an input signal derivative beyond the plant order
  EXPECT_THROW(
      AdaptiveFuzzyController(base.fuzzy(), base.error_dynamics(), {{Signal::error, 1}, {Signal::reference, 1}}),
      ConfigError);
  EXPECT_THROW(AdaptiveFuzzyController(base.fuzzy(), base.error_dynamics(), {{Signal::error, 0}}), ConfigError);
  AdaptationParams a;
  a.gain = -1.0;
  EXPECT_THROW(base.with_adaptation(a), ConfigError);
  a.gain = NAN;
  EXPECT_THROW(base.with_adaptation(a), ConfigError);
  SupervisoryParams s;
  s.b_lower = 0.0;
  EXPECT_THROW(base.with_supervisory(s), ConfigError);
  s = SupervisoryParams{};
  s.v_bar = NAN;
  EXPECT_THROW(base.with_supervisory(s), ConfigError);
}

TEST(Controller, IdealControlEq5) {
  const double r[3] = {1.0, 0.5, -0.2}, e[2] = {0.1, -0.3};
  EXPECT_NEAR(ideal_control(0.7, 2.0, r, e, Eigen::Vector2d(4.0, 3.0)), (-0.7 - 0.2 + 0.4 - 0.9) / 2.0, 1e-15);
}

TEST(ControllerFile, RoundTripIsExact) {
  AdaptiveFuzzyController c = axis_controller(0.037);
  c.set_metadata(R"({"seed": 12, "note": "round trip"})");
  const std::string text = controller_to_json(c);
  const AdaptiveFuzzyController back = controller_from_json(text);
  EXPECT_TRUE(back == c);
  EXPECT_EQ(controller_to_json(back), text);
  // through a file, atomically written
  const std::string path = ::testing::TempDir() + "/harmonav_round_trip.json";
  save_controller(c, path);
  EXPECT_TRUE(load_controller(path) == c);
  // a pair
  ControllerPair pair{c, axis_controller(0.1), R"({"config": "test"})"};
  const std::string pair_path = ::testing::TempDir() + "/harmonav_pair.json";
  save_controller_pair(pair, pair_path);
  const ControllerPair p2 = load_controller_pair(pair_path);
  EXPECT_TRUE(p2.x == pair.x);
  EXPECT_TRUE(p2.y == pair.y);
  EXPECT_EQ(controller_pair_to_json(p2), controller_pair_to_json(pair));
}

TEST(ControllerFile, GoldenFileLoads) {
  const auto c = load_controller(golden::path("golden_controller.json"));
  EXPECT_EQ(c.name(), "golden");
  EXPECT_EQ(c.fuzzy().rule_count(), 25);
  EXPECT_EQ(c.fuzzy().active_rule_count(), 4 * 5);
  EXPECT_NEAR(c.error_dynamics().P()(0, 0), 1.25, 1e-15);
}

namespace {

std::string golden_text() { return read_text_file(golden::path("golden_controller.json")); }

// Replaces the first occurrence of `from` in the golden file and expects loading to fail naming `field`.
void expect_rejected(const std::string& from, const std::string& to, const std::string& field) {
  std::string text = golden_text();
  const auto pos = text.find(from);
  ASSERT_NE(pos, std::string::npos) << from;
  text.replace(pos, from.size(), to);
  try {
    controller_from_json(text);
    ADD_FAILURE() << "accepted: " << to;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), field) << e.what();
  }
}

}  // namespace

TEST(ControllerFile, RejectsBadFilesNamingTheField) {
  expect_rejected("\"version\": 1", "\"version\": 7", "version");
  expect_rejected("\"format\": \"harmonav.controller\"", "\"format\": \"other\"", "format");
  expect_rejected("\"gain\": 0.8", "\"gain\": -0.8", "inputs[0].gain");
  expect_rejected("\"inner_peaks\": [\n          -0.6,", "\"inner_peaks\": [\n          0.3,",
                  "inputs[0].partition.inner_peaks[1]");
  expect_rejected("\"signal\": \"error\"", "\"signal\": \"speed\"", "inputs[0].signal");
  expect_rejected("\"k\": [\n      0.8\n    ]", "\"k\": [\n      -0.8\n    ]", "error_dynamics.k");
  expect_rejected("\"Q\": [\n      [\n        2.0\n      ]\n    ]", "\"Q\": [\n      [\n        -2.0\n      ]\n    ]",
                  "error_dynamics.Q");
  expect_rejected("\"mode\": \"per_step\"", "\"mode\": \"sometimes\"", "adaptation.mode");
  expect_rejected("\"v_bar\": 0.02", "\"v_bar\": \"high\"", "supervisory.v_bar");
  expect_rejected("\"b_lower\": 1.0", "\"b_lower\": 0.0", "supervisory.b_lower");
  expect_rejected("\"name\": \"golden\"", "\"nmae\": \"golden\"", "nmae");
  expect_rejected("\"order\": 1", "\"order\": 2", "order");
  expect_rejected("\"singletons\": [\n    -0.6,", "\"singletons\": [\n", "singletons");
  // NaN cannot be written in JSON; a number that overflows a double is rejected by the parser
  expect_rejected("\"output_gain\": 1.3", "\"output_gain\": 1e999", "(file)");
  expect_rejected("\"output_gain\": 1.3", "\"output_gain\": NaN", "(file)");
}

TEST(ControllerFile, RejectsMalformedAndTruncatedJson) {
  const std::string text = golden_text();
  for (std::size_t cut : {std::size_t{0}, std::size_t{1}, text.size() / 3, text.size() / 2, text.size() - 3}) {
    EXPECT_THROW(controller_from_json(text.substr(0, cut)), ConfigError) << "cut at " << cut;
  }
  EXPECT_THROW(controller_from_json("[1, 2, 3]"), ConfigError);
  EXPECT_THROW(controller_from_json("{\"format\": \"harmonav.controller\"}"), ConfigError);
  EXPECT_THROW(load_controller("/nonexistent/controller.json"), ConfigError);
  try {
    load_controller("/nonexistent/controller.json");
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.source(), "/nonexistent/controller.json");
  }
}

TEST(ControllerFile, FailedSaveLeavesNothingHalfWritten) {
  const std::string dir = ::testing::TempDir() + "/harmonav_keep";
  ::mkdir(dir.c_str(), 0755);
  const AdaptiveFuzzyController a = axis_controller(0.01), b = axis_controller(0.02);
  const std::string file = dir + "/c.json";
  save_controller(a, file);
  save_controller(b, file);  // replaced as a whole
  EXPECT_TRUE(load_controller(file) == b);
  // the target is a non-empty folder: the rename fails, the folder and its content stay, no temporary remains
  const std::string blocked = dir + "/blocked.json";
  ::mkdir(blocked.c_str(), 0755);
  save_controller(a, blocked + "/inside.json");
  EXPECT_THROW(save_controller(b, blocked), ConfigError);
  EXPECT_TRUE(load_controller(blocked + "/inside.json") == a);
  struct stat st {};
  EXPECT_NE(::stat((blocked + ".tmp." + std::to_string(::getpid())).c_str(), &st), 0);
  // a folder that does not exist
  EXPECT_THROW(save_controller(a, dir + "/missing/c.json"), ConfigError);
}
