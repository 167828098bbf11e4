// harmonav::sim: plants, references, RK4, Algorithm 1 and the IAE (eq. 11).
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <limits>

#include "golden.hpp"
#include "harmonav/control/controller_io.hpp"
#include "harmonav/error.hpp"
#include "harmonav/rng.hpp"
#include "harmonav/sim/plant.hpp"
#include "harmonav/sim/reference.hpp"
#include "harmonav/sim/rk4.hpp"
#include "harmonav/sim/simulation.hpp"
#include "harmonav/sim/unicycle.hpp"

using namespace harmonav;
using namespace harmonav::sim;
using control::AdaptationParams;
using control::AdaptiveFuzzyController;
using control::ErrorDynamics;
using control::Signal;
using control::SupervisoryParams;

namespace {

AdaptiveFuzzyController axis_controller(double nu, bool adapt, bool supervise, Eigen::VectorXd theta = {}) {
  std::vector<fuzzy::Partition> parts{fuzzy::Partition::uniform(5), fuzzy::Partition::uniform(5)};
  if (theta.size() == 0) theta = Eigen::VectorXd::Zero(25);
  AdaptationParams ad;
  ad.enabled = adapt;
  ad.gain = nu;
  SupervisoryParams sp;
  sp.enabled = supervise;
  return AdaptiveFuzzyController(fuzzy::TSSystem(parts, theta),
                                 ErrorDynamics(Eigen::VectorXd::Constant(1, 1.0), Eigen::MatrixXd::Identity(1, 1)),
                                 {{Signal::error, 0}, {Signal::reference, 1}}, ad, sp);
}

double rk4_error(double h) {
  // y' = y cos t, y(0) = 1: y = exp(sin t)
  Rk4Scratch s(1);
  double y = 1.0;
  const int steps = static_cast<int>(std::lround(4.0 / h));
  for (int i = 0; i < steps; ++i)
    rk4_step([](double t, const double* yy, double* dy) { dy[0] = yy[0] * std::cos(t); }, i * h, h, &y, 1, s);
  return std::abs(y - std::exp(std::sin(4.0)));
}

}  // namespace

TEST(Rk4, FourthOrderConvergence) {
  const double e1 = rk4_error(0.2), e2 = rk4_error(0.1), e3 = rk4_error(0.05);
  EXPECT_NEAR(e1 / e2, 16.0, 2.0);
  EXPECT_NEAR(e2 / e3, 16.0, 1.5);
}

TEST(Rk4, PlantDerivativeConvergesOnTheHarmonicOscillator) {
  // q'' = -q (linear plant a = (-1, 0)), u = 0: q = cos t
  const Plant p = Plant::linear(Eigen::Vector2d(-1.0, 0.0));
  auto err = [&](double h) {
    Rk4Scratch s(2);
    double q[2] = {1.0, 0.0};
    const int steps = static_cast<int>(std::lround(6.0 / h));
    for (int i = 0; i < steps; ++i)
      rk4_step([&](double t, const double* y, double* dy) { p.derivative(y, t, 0.0, dy); }, i * h, h, q, 2, s);
    return std::hypot(q[0] - std::cos(6.0), q[1] + std::sin(6.0));
  };
  EXPECT_NEAR(err(0.2) / err(0.1), 16.0, 2.0);
}

TEST(Unicycle, StraightLineAndCircle) {
  Pose p = unicycle_step({0.0, 0.0, M_PI / 4}, 2.0, 0.0, 1.5);
  EXPECT_NEAR(p.x, 3.0 / std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(p.y, 3.0 / std::sqrt(2.0), 1e-15);
  // quarter circle of radius v / omega = 2
  auto err = [](int substeps) {
    const Pose q = unicycle_step({0.0, 0.0, 0.0}, 1.0, 0.5, M_PI, substeps);
    return std::hypot(q.x - 2.0, q.y - 2.0);
  };
  EXPECT_LT(err(8), 1e-5);
  EXPECT_NEAR(err(4) / err(8), 16.0, 1.0);
  EXPECT_NEAR(unicycle_step({0, 0, 0}, 1.0, 0.5, M_PI, 8).phi, M_PI / 2, 1e-15);
}

TEST(Plants, BuiltInsMatchTheirFormulas) {
  const double q[2] = {0.3, -0.2};
  EXPECT_EQ(Plant::integrator().order(), 1);
  EXPECT_EQ(Plant::integrator().f(q, 0.0), 0.0);
  EXPECT_EQ(Plant::integrator().b(q, 0.0), 1.0);
  const Plant d = Plant::duffing();
  EXPECT_NEAR(d.f(q, 1.0), -0.1 * -0.2 - 0.027 + 12.0 * std::cos(1.0), 1e-12);
  const Plant c = Plant::cart_pole();
  const double mt = 1.1, l = 0.5, m = 0.1, cs = std::cos(0.3), sn = std::sin(0.3);
  const double den = l * (4.0 / 3.0 - m * cs * cs / mt);
  EXPECT_NEAR(c.f(q, 0.0), (9.8 * sn - m * l * 0.04 * cs * sn / mt) / den, 1e-12);
  EXPECT_NEAR(c.b(q, 0.0), (cs / mt) / den, 1e-12);
  const Plant lin = Plant::linear(Eigen::Vector2d(-2.0, -3.0), 0.5);
  double dq[2];
  lin.derivative(q, 0.0, 4.0, dq);
  EXPECT_NEAR(dq[0], -0.2, 1e-15);
  EXPECT_NEAR(dq[1], -0.6 + 0.6 + 2.0, 1e-15);
  const Plant custom = Plant::custom(
      2, [](const double* x, double) { return -2.0 * x[0] - 3.0 * x[1]; }, [](const double*, double) { return 0.5; });
  custom.derivative(q, 0.0, 4.0, dq);
  EXPECT_NEAR(dq[1], -0.6 + 0.6 + 2.0, 1e-15);
  EXPECT_THROW(Plant::linear(Eigen::VectorXd()), ConfigError);
  EXPECT_THROW(Plant::linear(Eigen::Vector2d(1.0, NAN)), ConfigError);
  EXPECT_THROW(Plant::linear(Eigen::Vector2d(1.0, 0.0), 0.0), ConfigError);
}

TEST(References, AnalyticDerivativesAgreeWithFiniteDifferences) {
  const std::vector<Reference> refs{Reference::sine(1.3, 0.7, 0.2, 0.5),
                                    Reference::multisine({1.0, 0.3}, {0.2, 1.1}, {0.0, 1.0}, -0.4),
                                    Reference::polynomial({0.5, -1.0, 0.3, 0.02})};
  for (const auto& r : refs) {
    for (double t : {0.0, 1.7, 4.2}) {
      const Eigen::VectorXd v = r.evaluate(t, 3);
      const double h = 1e-5;
      for (int d = 0; d < 3; ++d) {
        const double fd = (r.evaluate(t + h, 3)[d] - r.evaluate(t - h, 3)[d]) / (2 * h);
        EXPECT_NEAR(v[d + 1], fd, 1e-6) << r.describe() << " d=" << d << " t=" << t;
      }
    }
  }
}

TEST(References, SamplesInterpolate) {
  Eigen::VectorXd t(5), v(5);
  t << 0, 1, 2.5, 3, 5;
  v << 0, 2, 1, 1.5, -1;
  const Reference lin = Reference::samples(t, v, Interpolation::linear);
  const Reference cub = Reference::samples(t, v, Interpolation::cubic);
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(lin.evaluate(t[i], 1)[0], v[i], 1e-14);
    EXPECT_NEAR(cub.evaluate(t[i], 1)[0], v[i], 1e-14);
  }
  EXPECT_NEAR(lin.evaluate(0.5, 1)[0], 1.0, 1e-14);
  EXPECT_NEAR(lin.evaluate(0.5, 1)[1], 2.0, 1e-14);
  // the spline's r' and r'' are continuous at the knots
  for (int i = 1; i < 4; ++i) {
    const Eigen::VectorXd a = cub.evaluate(t[i] - 1e-9, 2), b = cub.evaluate(t[i] + 1e-9, 2);
    EXPECT_NEAR(a[1], b[1], 1e-6);
    EXPECT_NEAR(a[2], b[2], 1e-6);
  }
  // natural: r'' = 0 at the ends; held beyond them
  EXPECT_NEAR(cub.evaluate(1e-12, 2)[2], 0.0, 1e-9);
  EXPECT_EQ(cub.evaluate(9.0, 2), Eigen::Vector3d(-1.0, 0.0, 0.0));
  // a straight line is reproduced exactly by both
  Eigen::VectorXd line = 0.5 * t.array() - 1.0;
  const Reference cl = Reference::samples(t, line, Interpolation::cubic);
  EXPECT_NEAR(cl.evaluate(1.8, 2)[0], -0.1, 1e-14);
  EXPECT_NEAR(cl.evaluate(1.8, 2)[1], 0.5, 1e-14);
  EXPECT_THROW(Reference::samples(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 2)), ConfigError);
  EXPECT_THROW(Reference::samples(Eigen::Vector2d(0, 1), Eigen::Vector3d(1, 2, 3)), ConfigError);
  EXPECT_THROW(Reference::samples(Eigen::Vector2d(0, 1), Eigen::Vector2d(1, NAN)), ConfigError);
}

TEST(Simulation, MatchesTheGoldenRunPerStep) {
  const auto c = control::load_controller(golden::path("golden_controller.json"));
  const auto g = golden::load_sim("per_step");
  SimulationOptions o;
  o.t_final = 20.0;
  o.dt = 0.5;
  o.record = true;
  o.q0 = Eigen::VectorXd::Constant(1, 0.3);
  const auto res = simulate(c, Plant::integrator(), Reference::sine(0.8, 0.3, 0.0, 0.2), o);
  ASSERT_FALSE(res.diverged);
  ASSERT_EQ(res.traces->t.size(), static_cast<Eigen::Index>(g.rows.size()));
  for (std::size_t k = 0; k < g.rows.size(); ++k) {
    const auto& row = g.rows[k];
    EXPECT_NEAR(res.traces->q(k, 0), row[3], 1e-10) << k;
    EXPECT_NEAR(res.traces->u_c[k], row[6], 1e-10) << k;
    EXPECT_NEAR(res.traces->u_s[k], row[7], 1e-10) << k;
    EXPECT_NEAR(res.traces->v_e[k], row[8], 1e-10) << k;
  }
  EXPECT_NEAR(res.iae, g.iae, 1e-10);
  for (std::size_t l = 0; l < g.theta.size(); ++l) EXPECT_NEAR(res.theta[l], g.theta[l], 1e-10);
  // some supervisory action happened in this run, so the golden file exercises eq. 8
  EXPECT_GT(res.traces->u_s.cwiseAbs().maxCoeff(), 0.0);
}

TEST(Simulation, MatchesTheGoldenRunContinuous) {
  const auto c = control::load_controller(golden::path("golden_controller_continuous.json"));
  const auto g = golden::load_sim("continuous");
  SimulationOptions o;
  o.t_final = 20.0;
  o.dt = 0.5;
  o.substeps = 2;
  o.record = true;
  o.q0 = Eigen::VectorXd::Constant(1, 0.3);
  const auto res = simulate(c, Plant::integrator(), Reference::sine(0.8, 0.3, 0.0, 0.2), o);
  for (std::size_t k = 0; k < g.rows.size(); ++k) EXPECT_NEAR(res.traces->q(k, 0), g.rows[k][3], 1e-10) << k;
  EXPECT_NEAR(res.iae, g.iae, 1e-10);
  for (std::size_t l = 0; l < g.theta.size(); ++l) EXPECT_NEAR(res.theta[l], g.theta[l], 1e-10);
}

TEST(Simulation, IaeIsTheSumOfAbsoluteErrors) {
  const auto c = axis_controller(0.05, true, true);
  SimulationOptions o;
  o.t_final = 30.0;
  o.dt = 0.25;
  o.record = true;
  const auto res = simulate(c, Plant::integrator(), Reference::sine(1.0, 0.2), o);
  EXPECT_EQ(res.steps, 120);
  EXPECT_EQ(res.traces->t.size(), 121);
  EXPECT_NEAR(res.iae, res.traces->e.cwiseAbs().sum() * 0.25, 1e-12);
  EXPECT_TRUE((res.traces->u.array() == (res.traces->u_c + res.traces->u_s).array()).all());
  EXPECT_EQ(res.theta, res.traces->theta.row(120).transpose());
}

TEST(Simulation, AdaptationLowersTheIaeOnASine) {
  // no prior knowledge (theta = 0): eq. 9 must learn the tracking control
  SimulationOptions o;
  o.t_final = 300.0;
  o.dt = 0.1;
  const Reference ref = Reference::sine(1.0, 0.2);
  const double fixed = simulate(axis_controller(1.0, false, false), Plant::integrator(), ref, o).iae;
  const double adapted = simulate(axis_controller(1.0, true, false), Plant::integrator(), ref, o).iae;
  EXPECT_LT(adapted, 0.5 * fixed) << "fixed " << fixed << ", adapted " << adapted;
  // and the error at the end is small
  o.record = true;
  const auto res = simulate(axis_controller(1.0, true, false), Plant::integrator(), ref, o);
  EXPECT_LT(res.traces->e.tail(100).cwiseAbs().maxCoeff(), 0.1);
}

TEST(Simulation, SupervisoryControlKeepsVeBelowVbar) {
  // q' = 2 + sin t + u: drifts away under a zero fuzzy controller; |f| <= 3 = f^U
  const Plant p = Plant::custom(
      1, [](const double*, double t) { return 2.0 + std::sin(t); }, [](const double*, double) { return 1.0; });
  SupervisoryParams sp;
  sp.v_bar = 0.05;
  sp.f_upper = 3.0;
  sp.b_lower = 1.0;
  auto c = axis_controller(0.1, false, true).with_supervisory(sp);
  SimulationOptions o;
  o.t_final = 30.0;
  o.dt = 0.01;
  o.record = true;
  const Reference ref = Reference::sine(0.5, 0.5);
  sp.enabled = false;
  const auto without = simulate(c.with_supervisory(sp), p, ref, o);
  EXPECT_GT(without.traces->v_e.maxCoeff(), 100.0 * 0.05);
  const auto with = simulate(c, p, ref, o);
  // V_e never stays above V-bar for long: one held step of drift (<= dt (|r'| + |f|) = 0.0325 in e) is
  // undone at a rate >= |e| ~ 0.45, so a visit above V-bar lasts at most ~ 0.0325 / (0.45 dt) = 7 samples
  int run = 0, longest = 0, above = 0;
  for (Eigen::Index k = 0; k < with.traces->v_e.size(); ++k) {
    run = with.traces->v_e[k] > 0.05 ? run + 1 : 0;
    above += with.traces->v_e[k] > 0.05;
    longest = std::max(longest, run);
  }
  EXPECT_LE(longest, 8);
  EXPECT_GT(above, 0);  // the drift holds V_e at the bound: u_s is what keeps it there
  EXPECT_LT(with.traces->v_e.tail(with.traces->v_e.size() - 100).maxCoeff(), 2.0 * 0.05);
}

TEST(Simulation, WangsInvertedPendulumTracks) {
  // Wang's direct adaptive fuzzy controller on the inverted pendulum: track (pi/30) sin t
  std::vector<fuzzy::MembershipFunction> mfs;
  for (int j = 0; j < 5; ++j) mfs.push_back(fuzzy::MembershipFunction::gaussian(-M_PI / 6 + j * M_PI / 12, M_PI / 24));
  const fuzzy::TSSystem ts({fuzzy::Partition::from_functions(mfs), fuzzy::Partition::from_functions(mfs)},
                           Eigen::VectorXd::Zero(25));
  AdaptationParams ad;
  ad.gain = 50.0;
  ad.mode = control::AdaptationMode::continuous;
  SupervisoryParams sp;
  sp.enabled = false;
  const ErrorDynamics dyn(Eigen::Vector2d(2.0, 1.0), Eigen::MatrixXd::Identity(2, 2) * 10.0);
  const AdaptiveFuzzyController c(ts, dyn, {{Signal::state, 0}, {Signal::state, 1}}, ad, sp);
  SimulationOptions o;
  o.t_final = 20.0;
  o.dt = 0.01;
  o.record = true;
  o.q0 = Eigen::Vector2d(-M_PI / 60, 0.0);
  const Reference ref = Reference::sine(M_PI / 30, 1.0);
  const auto res = simulate(c, Plant::cart_pole(), ref, o);
  ASSERT_FALSE(res.diverged);
  EXPECT_LT(res.traces->e.tail(500).cwiseAbs().maxCoeff(), 0.02);
  AdaptationParams off = ad;
  off.enabled = false;
  const auto fixed = simulate(c.with_adaptation(off), Plant::cart_pole(), ref, o);
  EXPECT_TRUE(fixed.diverged || fixed.iae > 3.0 * res.iae);
}

TEST(Simulation, DivergenceStopsWithInfiniteIae) {
  // q' = 3 q + u with no control: leaves any bound
  const auto c = axis_controller(0.01, false, false);
  SimulationOptions o;
  o.t_final = 1000.0;
  o.dt = 1.0;
  o.record = true;
  o.q0 = Eigen::VectorXd::Constant(1, 1.0);
  const auto res = simulate(c, Plant::linear(Eigen::VectorXd::Constant(1, 3.0)), Reference::constant(0.0), o);
  EXPECT_TRUE(res.diverged);
  EXPECT_TRUE(std::isinf(res.iae));
  // RK4 multiplies q by 1 + 3 + 9/2 + 9/2 + 27/8 = 16.375 a step: 1e9 is passed at step 8
  EXPECT_EQ(res.diverged_step, 8);
  EXPECT_EQ(res.traces->t.size(), res.diverged_step);
  // a NaN from a custom plant is caught as well
  const Plant nan_plant = Plant::custom(
      1, [](const double*, double t) { return t > 5.0 ? NAN : 0.0; }, [](const double*, double) { return 1.0; });
  const auto r2 = simulate(c, nan_plant, Reference::constant(0.0), o);
  EXPECT_TRUE(r2.diverged);
  EXPECT_EQ(r2.diverged_step, 6);  // the step from t = 5 meets the NaN in its RK4 stages
}

TEST(Simulation, TableReuseGivesTheSameResult) {
  const auto c = axis_controller(0.05, true, true);
  SimulationOptions o;
  o.t_final = 50.0;
  o.dt = 0.5;
  const Reference ref = Reference::multisine({1.0, 0.4}, {0.1, 0.37});
  const ReferenceTable table = make_reference_table(c, ref, o);
  EXPECT_EQ(simulate(c, Plant::integrator(), ref, o).iae, simulate(c, Plant::integrator(), table, o).iae);
  // a table for another grid is refused
  SimulationOptions other = o;
  other.dt = 0.25;
  EXPECT_THROW(simulate(c, Plant::integrator(), table, other), ConfigError);
}

TEST(Simulation, IdealControlTracksExactlyWithZeroOrderHoldOnTheIntegrator) {
  SimulationOptions o;
  o.t_final = 40.0;
  o.dt = 1.0;
  o.record = true;
  o.q0 = Eigen::VectorXd::Constant(1, 0.5);
  // u* = r' + k e with k = 1/dt: deadbeat on q' = u for a ramp
  const auto res =
      simulate_ideal(Plant::integrator(), Eigen::VectorXd::Constant(1, 1.0), Reference::polynomial({0.0, 0.3}), o);
  EXPECT_NEAR(res.iae, 0.5, 1e-12);  // only the initial error counts
  EXPECT_NEAR(res.traces->e.tail(39).cwiseAbs().maxCoeff(), 0.0, 1e-12);
}

TEST(Simulation, RejectsBadOptions) {
  const auto c = axis_controller(0.01, true, true);
  const Reference ref = Reference::constant(0.0);
  SimulationOptions o;
  o.dt = 0.0;
  EXPECT_THROW(simulate(c, Plant::integrator(), ref, o), ConfigError);
  o = SimulationOptions{};
  o.t_final = NAN;
  EXPECT_THROW(simulate(c, Plant::integrator(), ref, o), ConfigError);
  o = SimulationOptions{};
  o.substeps = 0;
  EXPECT_THROW(simulate(c, Plant::integrator(), ref, o), ConfigError);
  o = SimulationOptions{};
  o.q0 = Eigen::Vector2d(0, 0);
  EXPECT_THROW(simulate(c, Plant::integrator(), ref, o), ConfigError);
  o = SimulationOptions{};
  EXPECT_THROW(simulate(c, Plant::double_integrator(), ref, o), ConfigError);  // order mismatch
}

// ------------------------------------------------------------------ the axis loop and the workspace

namespace {

// A first-order controller with random MFs (some absent), gains, singletons and settings.
AdaptiveFuzzyController random_axis_controller(Rng& rng, int inputs, bool adapt, bool supervise, double theta_bound) {
  std::vector<fuzzy::Partition> parts;
  std::vector<control::InputSource> sources;
  const control::InputSource choices[] = {
      {Signal::error, 0}, {Signal::reference, 1}, {Signal::state, 0}, {Signal::reference, 0}};
  long rules = 1;
  for (int i = 0; i < inputs; ++i) {
    const int inner = 1 + static_cast<int>(rng.uniform(0.0, 4.0));
    std::vector<double> peaks, flags;
    for (int k = 0; k < inner; ++k) peaks.push_back(-0.9 + 1.8 * (k + rng.uniform(0.1, 0.9)) / inner);
    for (int k = 0; k < inner; ++k) flags.push_back(rng.uniform(0.0, 1.0));
    parts.push_back(fuzzy::Partition::triangular(peaks, flags));
    sources.push_back(choices[(i == 0 ? 0 : 1 + static_cast<int>(rng.uniform(0.0, 3.0))) % 4]);
    rules *= inner + 2;
  }
  Eigen::VectorXd theta(rules), gains(inputs);
  for (long l = 0; l < rules; ++l) theta[l] = rng.uniform(-1.0, 1.0);
  for (int i = 0; i < inputs; ++i) gains[i] = rng.uniform(0.3, 6.0);
  AdaptationParams ad;
  ad.enabled = adapt;
  ad.gain = rng.uniform(0.005, 0.5);
  ad.theta_bound = theta_bound;
  SupervisoryParams sp;
  sp.enabled = supervise;
  sp.v_bar = rng.uniform(0.001, 0.05);
  sp.f_upper = rng.uniform(0.0, 0.2);
  sp.b_lower = rng.uniform(0.5, 1.0);
  return AdaptiveFuzzyController(fuzzy::TSSystem(parts, theta, gains, rng.uniform(0.2, 2.0)),
                                 ErrorDynamics(Eigen::VectorXd::Constant(1, rng.uniform(0.2, 2.0)),
                                               Eigen::MatrixXd::Constant(1, 1, rng.uniform(0.5, 3.0))),
                                 sources, ad, sp);
}

void expect_same_run(const SimulationResult& a, const SimulationResult& b, const std::string& what) {
  EXPECT_EQ(a.iae, b.iae) << what;  // to the bit (infinity for both when diverged)
  EXPECT_EQ(a.steps, b.steps) << what;
  EXPECT_EQ(a.diverged, b.diverged) << what;
  EXPECT_EQ(a.diverged_step, b.diverged_step) << what;
  ASSERT_EQ(a.theta.size(), b.theta.size()) << what;
  for (Eigen::Index l = 0; l < a.theta.size(); ++l) EXPECT_EQ(a.theta[l], b.theta[l]) << what << " theta " << l;
}

}  // namespace

TEST(Simulation, TheAxisLoopGivesTheGeneralLoopsResultsToTheBit) {
  // First-order controllers with one or two triangular inputs run in a loop of their own; a
  // traced run takes the general loop. Both must give the same IAE, steps and theta, bit for
  // bit, over random controllers, plants, references and settings.
  Rng rng(2024);
  const Reference refs[] = {
      Reference::multisine({0.8, 0.3}, {0.07, 0.41}, {0.2, 1.0}, 0.1),
      Reference::samples((Eigen::VectorXd(5) << 0, 10, 20, 35, 60).finished(),
                         (Eigen::VectorXd(5) << 0.0, 0.5, -0.4, 1.5, 1.2).finished(), Interpolation::linear),
      Reference::polynomial({0.2, 0.03, -0.0004})};
  int runs = 0, diverged = 0, supervised = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const int inputs = 1 + trial % 2;
    const bool adapt = trial % 3 != 0, supervise = trial % 4 != 1;
    const double bound = trial % 5 == 0 ? std::numeric_limits<double>::infinity() : rng.uniform(0.3, 2.0);
    const AdaptiveFuzzyController c = random_axis_controller(rng, inputs, adapt, supervise, bound);
    const Plant plants[] = {Plant::integrator(),
                            Plant::linear(Eigen::VectorXd::Constant(1, rng.uniform(-0.5, 0.3)), rng.uniform(0.5, 2.0))};
    for (const Plant& plant : plants)
      for (const Reference& ref : refs) {
        SimulationOptions o;
        o.t_final = 60.0;
        o.dt = trial % 2 ? 1.0 : 0.25;
        o.substeps = 1 + trial % 3;
        o.q0 = Eigen::VectorXd::Constant(1, rng.uniform(-1.0, 1.0));
        o.divergence_bound = trial % 7 == 0 ? 1.5 : 1e9;
        const SimulationResult fast = simulate(c, plant, ref, o);
        o.record = true;
        const SimulationResult general = simulate(c, plant, ref, o);
        expect_same_run(fast, general, "trial " + std::to_string(trial) + " " + plant.name() + " " + ref.describe());
        ++runs;
        diverged += fast.diverged ? 1 : 0;
        supervised += general.traces && (general.traces->u_s.array() != 0.0).any() ? 1 : 0;
      }
  }
  // the comparison covered the branches that matter
  EXPECT_GT(diverged, 5);
  EXPECT_GT(supervised, 50);
  EXPECT_EQ(runs, 720);
}

TEST(Simulation, TheAxisLoopIsTheControllerSteppedByHand) {
  // simulate() on q' = u against AdaptiveFuzzyController::step and q += dt u, written out here.
  Rng rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    AdaptiveFuzzyController c = random_axis_controller(rng, 2, true, true, 1.0);
    SimulationOptions o;
    o.t_final = 80.0;
    o.dt = 0.5;
    o.q0 = Eigen::VectorXd::Constant(1, 0.3);
    const Reference ref = Reference::sine(1.0, 0.1);
    const SimulationResult res = simulate(c, Plant::integrator(), ref, o);
    const ReferenceTable table = make_reference_table(c, ref, o);
    double q = 0.3, iae = 0.0;
    for (long k = 0; k <= o.steps(); ++k) {
      const control::ControlSignal s = c.step(&q, table.row(k), k < o.steps() ? o.dt : 0.0);
      ASSERT_TRUE(s.ok);
      iae += std::abs(s.e) * o.dt;
      q += o.dt * s.u;
    }
    EXPECT_EQ(res.iae, iae) << trial;
    for (Eigen::Index l = 0; l < res.theta.size(); ++l) EXPECT_EQ(res.theta[l], c.theta()[l]) << trial;
  }
}

TEST(Simulation, SineRowsAgreeWithTheReferenceAtEveryRow) {
  // Rows of a sine sum come in blocks: the first of each block from sin and cos, the others
  // rotated; all within 1e-14 of the pointwise evaluation, the first of each block exact.
  // The pointwise value itself carries the rounding of its argument omega t + phase (one unit
  // in the last place of the argument): the bound allows a few of those.
  const double amp[2] = {1.3, 0.4}, omega[2] = {0.05, 2.1}, phase[2] = {0.3, -1.0};
  const Reference ref = Reference::multisine({amp[0], amp[1]}, {omega[0], omega[1]}, {phase[0], phase[1]}, 0.2);
  const ReferenceTable table(ref, 3, 0.37, 5000, 1);
  double worst = 0.0;
  for (long i = 0; i <= 5000; ++i) {
    const double t = 0.37 * static_cast<double>(i);
    const Eigen::VectorXd v = ref.evaluate(t, 3);
    for (int d = 0; d <= 3; ++d) {
      double bound = 0.0;
      for (int c = 0; c < 2; ++c)
        bound += amp[c] * std::pow(omega[c], d) * (4.0 * DBL_EPSILON * (std::abs(omega[c] * t + phase[c]) + 8.0));
      const double diff = std::abs(table.row(i)[d] - v[d]);
      EXPECT_LE(diff, bound) << i << " " << d;
      worst = std::max(worst, diff / bound);
      if (i % 8 == 0) EXPECT_EQ(table.row(i)[d], v[d]) << i << " " << d;
    }
  }
  EXPECT_GT(worst, 0.0);  // the other rows are rotated, not evaluated
}

TEST(Simulation, WorkspaceRunsAgreeWithSimulateAndStartFromGivenSingletons) {
  Rng rng(3);
  SimulationWorkspace ws;
  for (int trial = 0; trial < 10; ++trial) {
    const AdaptiveFuzzyController c = trial % 2 ? random_axis_controller(rng, 2, true, true, 1.0)
                                                : axis_controller(0.05, true, true, Eigen::VectorXd::Constant(25, 0.1));
    SimulationOptions o;
    o.t_final = 40.0;
    const Reference ref = Reference::sine(0.7, 0.2);
    const SimulationSummary s = simulate_into(ws, c, Plant::integrator(), ref, o);
    const SimulationResult r = simulate(c, Plant::integrator(), ref, o);
    EXPECT_EQ(s.iae, r.iae);
    ASSERT_EQ(ws.rule_count(), r.theta.size());
    for (int l = 0; l < ws.rule_count(); ++l) EXPECT_EQ(ws.theta()[l], r.theta[l]);
    // starting from other singletons is the controller with those singletons
    const Eigen::VectorXd theta0 = Eigen::VectorXd::Constant(c.fuzzy().rule_count(), -0.2);
    const SimulationSummary s0 =
        simulate_into(ws, c, Plant::integrator(), make_reference_table(c, ref, o), o, theta0.data());
    EXPECT_EQ(s0.iae, simulate(c.with_singletons(theta0), Plant::integrator(), ref, o).iae);
  }
}
