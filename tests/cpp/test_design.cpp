// Tests of harmonav::design: the harmony encoding, the strategies BA, HASBA-Con,
// HASBA-Pref, training paths and a whole design.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "harmonav/design/axis.hpp"
#include "harmonav/design/problem.hpp"
#include "harmonav/design/training.hpp"
#include "harmonav/error.hpp"
#include "harmonav/optim/genetic.hpp"
#include "harmonav/optim/harmony_search.hpp"
#include "harmonav/optim/pso.hpp"
#include "harmonav/rng.hpp"

using namespace harmonav;
using namespace harmonav::design;

namespace {

std::string field_of(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const ConfigError& e) {
    return e.field();
  }
  return "(no error)";
}

Eigen::VectorXd random_harmony(const HarmonyEncoding& enc, std::uint64_t seed) {
  Rng rng(seed);
  Eigen::VectorXd z(enc.dimension());
  for (int j = 0; j < z.size(); ++j) z[j] = rng.uniform(enc.bounds().lower[j], enc.bounds().upper[j]);
  return z;
}

std::vector<TrainingCase> x_cases(int count, std::uint64_t seed0 = 100) {
  TrainingPathParams tp;
  tp.segments = 6;
  std::vector<TrainingCase> cases;
  for (int s = 0; s < count; ++s) {
    const TrainingPath path = generate_training_path(tp, seed0 + s);
    TrainingCase c{path.x_reference(), {}, 1.0};
    c.options.t_final = path.duration();
    c.options.dt = tp.dt;
    c.options.q0 = Eigen::VectorXd::Constant(1, path.x0);
    cases.push_back(c);
  }
  return cases;
}

}  // namespace

// ------------------------------------------------------------------ encoding

TEST(Encoding, LayoutOfFixedAndVariableStructures) {
  const auto base = axis_base_controller();
  HarmonyEncoding fixed(base.inputs(), EncodingParams{});
  EXPECT_EQ(fixed.input_count(), 2);
  EXPECT_EQ(fixed.mf_per_input(), 5);
  EXPECT_EQ(fixed.rule_count(), 25);
  EXPECT_EQ(fixed.dimension(), 6 + 3 + 25);  // centres, gains, singletons
  EXPECT_EQ(fixed.flag_offset(), -1);
  EXPECT_EQ(fixed.theta_offset(), 9);
  EncodingParams vp;
  vp.structure = Structure::variable;
  HarmonyEncoding var(base.inputs(), vp);
  EXPECT_EQ(var.rule_count(), 36);
  EXPECT_EQ(var.dimension(), 8 + 8 + 3 + 36);  // flags, centres, gains, singletons
  EXPECT_EQ(var.centre_offset(), 8);
  EXPECT_EQ(var.variable_names()[0], "flag[0][0]");
  EXPECT_EQ(var.variable_names()[var.gain_offset() + 2], "output_gain");
  // bounds of each part
  const auto& b = var.bounds();
  EXPECT_EQ(b.lower[0], 0.0);
  EXPECT_EQ(b.upper[7], 1.0);
  EXPECT_DOUBLE_EQ(b.lower[8], -1.0 + vp.min_gap);
  EXPECT_DOUBLE_EQ(b.upper[var.gain_offset()], std::log10(20.0));  // error gain up to 20 1/m
  EXPECT_DOUBLE_EQ(b.lower[var.gain_offset() + 1], 0.0);           // r_m' gain from 1 s/m
  EXPECT_EQ(b.lower[var.theta_offset()], -1.0);
  EXPECT_EQ(b.upper[var.dimension() - 1], 1.0);
}

TEST(Encoding, FlagsGiveTheExpectedMFsAndRules) {
  const auto base = axis_base_controller();
  EncodingParams vp;
  vp.structure = Structure::variable;
  HarmonyEncoding enc(base.inputs(), vp);
  Eigen::VectorXd z = random_harmony(enc, 3);
  const double flags0[4] = {0.9, 0.2, 0.5, 0.49};  // >= 0.5: present
  const double flags1[4] = {0.0, 0.1, 0.3, 0.4};
  for (int k = 0; k < 4; ++k) {
    z[k] = flags0[k];
    z[4 + k] = flags1[k];
  }
  const fuzzy::TSSystem s = enc.decode(z);
  EXPECT_EQ(s.input(0).active_count(), 4);  // 2 outer + 2 inner
  EXPECT_EQ(s.input(1).active_count(), 2);  // outer MFs only
  EXPECT_EQ(s.rule_count(), 36);
  EXPECT_EQ(s.active_rule_count(), 8);
  EXPECT_EQ(enc.mf_counts(z), (std::vector<int>{4, 2}));
  HarmonyEncoding fixed(base.inputs(), EncodingParams{});
  const fuzzy::TSSystem f = fixed.decode(random_harmony(fixed, 4));
  EXPECT_EQ(f.input(0).active_count(), 5);
  EXPECT_EQ(f.active_rule_count(), 25);
}

TEST(Encoding, InactiveSingletonsHaveNoEffect) {
  const auto base = axis_base_controller();
  EncodingParams vp;
  vp.structure = Structure::variable;
  HarmonyEncoding enc(base.inputs(), vp);
  Eigen::VectorXd z = random_harmony(enc, 5);
  z.head(8) << 1, 0, 1, 0, 0, 1, 1, 0;
  const fuzzy::TSSystem s = enc.decode(z);
  Eigen::VectorXd z2 = z;
  int changed = 0;
  for (int l = 0; l < enc.rule_count(); ++l)
    if (!s.rule_active(l)) {
      z2[enc.theta_offset() + l] = -z2[enc.theta_offset() + l] + 0.3;
      ++changed;
    }
  EXPECT_EQ(changed, 36 - 16);
  const fuzzy::TSSystem s2 = enc.decode(z2);
  Rng rng(9);
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector2d x(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3));
    EXPECT_EQ(s.evaluate(x), s2.evaluate(x));
  }
  // and the simulated IAE is the same
  const auto cases = x_cases(1);
  ControllerDesignProblem p(base, sim::Plant::integrator(), cases, enc, Strategy::con);
  EXPECT_EQ(p.evaluate_candidate(z, Strategy::con).cost, p.evaluate_candidate(z2, Strategy::con).cost);
}

TEST(Encoding, CentresAreSortedFlagsFollowTheRankAndGapsAreKept) {
  const auto base = axis_base_controller(AxisControllerParams{AxisInputs::error, 1.0, 0.01});
  EncodingParams vp;
  vp.structure = Structure::variable;
  vp.max_inner_mfs = 4;
  vp.min_gap = 0.05;
  HarmonyEncoding enc(base.inputs(), vp);
  ASSERT_EQ(enc.input_count(), 1);
  Eigen::VectorXd z = random_harmony(enc, 1);
  z.head(4) << 1.0, 0.0, 1.0, 0.0;            // flags by rank
  z.segment(4, 4) << 0.5, -0.3, 0.52, -0.94;  // unsorted; 0.5 and 0.52 too close; -0.94 too close to -1
  const fuzzy::Partition part = enc.decode(z).input(0);
  const std::vector<double> peaks = part.inner_peaks();
  ASSERT_EQ(peaks.size(), 4u);
  EXPECT_NEAR(peaks[0], -0.94, 1e-12);  // -1 + 0.05 = -0.95 <= -0.94: kept
  EXPECT_NEAR(peaks[1], -0.3, 1e-12);
  EXPECT_NEAR(peaks[2], 0.5, 1e-12);
  EXPECT_NEAR(peaks[3], 0.55, 1e-12);  // pushed to 0.5 + gap
  // flag k goes with the k-th smallest centre
  EXPECT_TRUE(part.active(1));
  EXPECT_FALSE(part.active(2));
  EXPECT_TRUE(part.active(3));
  EXPECT_FALSE(part.active(4));
  // crowded centres near 1 are pushed down from the right
  z.segment(4, 4) << 0.97, 0.96, 0.95, 0.94;
  const std::vector<double> crowded = enc.decode(z).input(0).inner_peaks();
  EXPECT_NEAR(crowded[3], 0.95, 1e-12);
  for (int k = 1; k < 4; ++k) EXPECT_NEAR(crowded[k] - crowded[k - 1], 0.05, 1e-12);
}

TEST(Encoding, EncodeDecodeRoundTrip) {
  const auto base = axis_base_controller();
  for (auto structure : {Structure::fixed, Structure::variable}) {
    EncodingParams ep;
    ep.structure = structure;
    HarmonyEncoding enc(base.inputs(), ep);
    const fuzzy::TSSystem s = enc.decode(random_harmony(enc, 11));
    const Eigen::VectorXd z = enc.encode(s);
    const fuzzy::TSSystem back = enc.decode(z);
    for (int i = 0; i < 2; ++i) {
      EXPECT_EQ(back.input(i).inner_peaks(), s.input(i).inner_peaks());  // peaks exactly
      for (int j = 0; j < s.input(i).size(); ++j) EXPECT_EQ(back.input(i).active(j), s.input(i).active(j));
      EXPECT_NEAR(back.input_gains()[i], s.input_gains()[i], 1e-12 * s.input_gains()[i]);
    }
    EXPECT_EQ(back.singletons(), s.singletons());
    EXPECT_NEAR(back.output_gain(), s.output_gain(), 1e-12 * s.output_gain());
    EXPECT_NEAR(s.output_gain(), std::pow(10.0, z[enc.gain_offset() + 2]), 1e-12);
    EXPECT_GE(s.input_gains()[0], 0.5);
    EXPECT_LE(s.input_gains()[1], 50.0);
  }
  HarmonyEncoding enc(base.inputs(), EncodingParams{});
  EXPECT_EQ(field_of([&] { enc.decode(Eigen::VectorXd::Zero(3)); }), "harmony");
  const fuzzy::TSSystem wrong({fuzzy::Partition::uniform(3), fuzzy::Partition::uniform(3)}, Eigen::VectorXd::Zero(9));
  EXPECT_EQ(field_of([&] { enc.encode(wrong); }), "system.inputs[0]");
}

TEST(Encoding, BadParametersNameTheField) {
  const auto base = axis_base_controller();
  EncodingParams p;
  p.min_gap = 0.6;  // 4 gaps of 0.6 do not fit in [-1, 1]
  EXPECT_EQ(field_of([&] { HarmonyEncoding(base.inputs(), p); }), "min_gap");
  p = EncodingParams{};
  p.output_gain_min = 3.0;
  EXPECT_EQ(field_of([&] { HarmonyEncoding(base.inputs(), p); }), "output_gain_min");
  p = EncodingParams{};
  p.input_gain_min = {1.0};
  p.input_gain_max = {2.0};
  EXPECT_EQ(field_of([&] { HarmonyEncoding(base.inputs(), p); }), "input_gain_min");
  p.input_gain_min = {1.0, 5.0};
  p.input_gain_max = {2.0, 4.0};
  EXPECT_EQ(field_of([&] { HarmonyEncoding(base.inputs(), p); }), "input_gain_min[1]");
  p = EncodingParams{};
  p.theta_limit = 0.0;
  EXPECT_EQ(field_of([&] { HarmonyEncoding(base.inputs(), p); }), "theta_limit");
  EXPECT_EQ(field_of([] { structure_from_string("flexible"); }), "structure");
  EXPECT_EQ(field_of([] { strategy_from_string("greedy"); }), "strategy");
}

TEST(Encoding, OutOfBoundsAndNaNValuesDecodeSafely) {
  const auto base = axis_base_controller();
  EncodingParams vp;
  vp.structure = Structure::variable;
  HarmonyEncoding enc(base.inputs(), vp);
  Eigen::VectorXd z = Eigen::VectorXd::Constant(enc.dimension(), 1e6);
  z[3] = std::nan("");
  z[enc.centre_offset() + 1] = std::nan("");
  const fuzzy::TSSystem s = enc.decode(z);
  EXPECT_NEAR(s.input_gains()[0], 20.0, 1e-9);
  EXPECT_TRUE(std::isfinite(s.evaluate(Eigen::Vector2d(0.1, 0.1))));
}

// ------------------------------------------------------------------ strategies

TEST(Strategies, BaNeverAdapts) {
  const auto base = axis_base_controller();
  HarmonyEncoding enc(base.inputs(), EncodingParams{});
  const auto cases = x_cases(2);
  ControllerDesignProblem p(base, sim::Plant::integrator(), cases, enc, Strategy::ba);
  Eigen::MatrixXd X(enc.dimension(), 4);
  for (int c = 0; c < 4; ++c) X.col(c) = random_harmony(enc, 20 + c);
  const Eigen::MatrixXd before = X;
  Eigen::VectorXd cost(4);
  EXPECT_EQ(p.evaluate(X, cost), 4);
  EXPECT_EQ(X, before);  // nothing written back
  for (int c = 0; c < 4; ++c) {
    // the cost is the IAE with theta fixed: recompute it by hand
    const auto ctrl = enc.decode_controller(X.col(c), base).with_adaptation([&] {
      auto a = base.adaptation();
      a.enabled = false;
      return a;
    }());
    double iae = 0;
    for (const auto& tc : cases) iae += sim::simulate(ctrl, sim::Plant::integrator(), tc.reference, tc.options).iae;
    EXPECT_NEAR(cost[c], iae, 1e-12 * (1 + iae));
    // and a simulation without adaptation leaves theta where it was
    const auto res = sim::simulate(p.fixed_base().with_singletons(X.col(c).tail(25)), sim::Plant::integrator(),
                                   cases[0].reference, cases[0].options);
    EXPECT_EQ(res.theta, X.col(c).tail(25));
  }
  EXPECT_FALSE(p.fixed_base().adaptation().enabled);
  EXPECT_TRUE(p.adaptive_base().adaptation().enabled);
}

TEST(Strategies, ConWritesTheAdaptedThetaBack) {
  const auto base = axis_base_controller(AxisControllerParams{AxisInputs::error_reference, 1.0, 0.5});
  HarmonyEncoding enc(base.inputs(), EncodingParams{});
  const auto cases = x_cases(2);
  ControllerDesignProblem p(base, sim::Plant::integrator(), cases, enc, Strategy::con);
  Eigen::MatrixXd X(enc.dimension(), 3);
  for (int c = 0; c < 3; ++c) X.col(c) = random_harmony(enc, 40 + c);
  const Eigen::MatrixXd before = X;
  Eigen::VectorXd cost(3);
  EXPECT_EQ(p.evaluate(X, cost), 3);
  for (int c = 0; c < 3; ++c) {
    // by hand: adapt through the training references one after the other
    auto ctrl = enc.decode_controller(before.col(c), p.adaptive_base());
    double iae = 0;
    Eigen::VectorXd theta = ctrl.fuzzy().singletons();
    for (const auto& tc : cases) {
      const auto res = sim::simulate(ctrl.with_singletons(theta), sim::Plant::integrator(), tc.reference, tc.options);
      iae += res.iae;
      theta = res.theta;
    }
    EXPECT_NEAR(cost[c], iae, 1e-12 * (1 + iae));
    EXPECT_TRUE(X.col(c).tail(25).isApprox(theta.cwiseMax(-1.0).cwiseMin(1.0)));
    EXPECT_GT((X.col(c).tail(25) - before.col(c).tail(25)).norm(), 1e-6);                  // it did adapt
    EXPECT_EQ(X.col(c).head(enc.theta_offset()), before.col(c).head(enc.theta_offset()));  // psi untouched
  }
}

TEST(Strategies, PrefPicksTheBetterOfTheTwoEvaluations) {
  const auto base = axis_base_controller(AxisControllerParams{AxisInputs::error_reference, 1.0, 0.3});
  HarmonyEncoding enc(base.inputs(), EncodingParams{});
  const auto cases = x_cases(2);
  ControllerDesignProblem pref(base, sim::Plant::integrator(), cases, enc, Strategy::pref);
  ControllerDesignProblem ba(base, sim::Plant::integrator(), cases, enc, Strategy::ba);
  ControllerDesignProblem con(base, sim::Plant::integrator(), cases, enc, Strategy::con);
  const int m = 16;
  Eigen::MatrixXd X(enc.dimension(), m);
  for (int c = 0; c < m; ++c) X.col(c) = random_harmony(enc, 60 + c);
  Eigen::MatrixXd Xb = X, Xc = X, Xp = X;
  Eigen::VectorXd cb(m), cc(m), cp(m);
  ba.evaluate(Xb, cb);
  con.evaluate(Xc, cc);
  EXPECT_EQ(pref.evaluate(Xp, cp), 2 * m);  // two evaluations per candidate
  int adapted = 0, kept = 0;
  for (int c = 0; c < m; ++c) {
    EXPECT_EQ(cp[c], std::min(cb[c], cc[c]));
    if (cc[c] < cb[c]) {
      EXPECT_EQ(Xp.col(c), Xc.col(c));  // carried on as HASBA-Con
      ++adapted;
    } else {
      EXPECT_EQ(Xp.col(c), X.col(c));  // carried on as BA
      ++kept;
    }
  }
  EXPECT_GT(adapted, 0);
  EXPECT_GT(kept, 0);
  EXPECT_EQ(pref.simulations(), 2L * m * 2);  // 2 evaluations x 2 training references
}

TEST(Strategies, DivergenceCostsInfinity) {
  // a divergence bound (1e-3) that any candidate crosses at once on the integrator: the run stops there
  const auto base = axis_base_controller();
  HarmonyEncoding enc(base.inputs(), EncodingParams{});
  auto cases = x_cases(1);
  cases[0].options.divergence_bound = 1e-3;
  ControllerDesignProblem p(base, sim::Plant::integrator(), cases, enc, Strategy::pref);
  const auto ev = p.evaluate_candidate(random_harmony(enc, 1), Strategy::pref);
  EXPECT_TRUE(std::isinf(ev.cost));
  EXPECT_FALSE(ev.adapted);
}

TEST(Strategies, ProblemChecksItsInputs) {
  const auto base = axis_base_controller();
  HarmonyEncoding enc(base.inputs(), EncodingParams{});
  EXPECT_EQ(field_of([&] { ControllerDesignProblem(base, sim::Plant::integrator(), {}, enc, Strategy::ba); }), "cases");
  EXPECT_EQ(
      field_of([&] { ControllerDesignProblem(base, sim::Plant::double_integrator(), x_cases(1), enc, Strategy::ba); }),
      "plant");
  auto cases = x_cases(1);
  cases[0].options.dt = -1;
  EXPECT_EQ(field_of([&] { ControllerDesignProblem(base, sim::Plant::integrator(), cases, enc, Strategy::ba); }),
            "cases[0].dt");
  const auto state_base = axis_base_controller(AxisControllerParams{AxisInputs::state, 1.0, 0.01});
  EXPECT_EQ(
      field_of([&] { ControllerDesignProblem(state_base, sim::Plant::integrator(), x_cases(1), enc, Strategy::ba); }),
      "encoding");
}

// ------------------------------------------------------------------ training paths

TEST(Training, PathsAreDeterministicSmoothAndAtTheSetSpeed) {
  TrainingPathParams tp;
  tp.replan_jump = 0.0;
  const TrainingPath a = generate_training_path(tp, 5), b = generate_training_path(tp, 5),
                     c = generate_training_path(tp, 6);
  EXPECT_EQ(a.x, b.x);
  EXPECT_NE(a.x, c.x);
  const double expected = tp.segments * tp.fraction * tp.planned_length / tp.speed;
  EXPECT_NEAR(a.duration(), std::floor(expected), 1e-9);
  for (Eigen::Index k = 0; k < a.t.size(); ++k) {
    EXPECT_DOUBLE_EQ(a.t[k], k * tp.dt);
    EXPECT_NEAR(std::hypot(a.vx[k], a.vy[k]), tp.speed, 1e-12);
    if (k > 0) {
      const double step = std::hypot(a.x[k] - a.x[k - 1], a.y[k] - a.y[k - 1]);
      EXPECT_LE(step, tp.speed * tp.dt + 0.006);  // a chord of an arc of speed * dt
      EXPECT_GE(step, 0.9 * tp.speed * tp.dt);
    }
  }
  // the robot starts start_offset behind the first point
  EXPECT_NEAR(std::hypot(a.x[0] - a.x0, a.y[0] - a.y0), tp.start_offset, 1e-12);
  // the path heads for the goal (+y) on the whole
  EXPECT_GT(a.y[a.y.size() - 1] - a.y[0], 0.5 * tp.speed * a.duration());
  const sim::Reference rx = a.x_reference();
  EXPECT_NEAR(rx.evaluate(3.0, 1)[1], a.vx[3], 1e-12);
  EXPECT_NEAR(rx.evaluate(3.0, 1)[0], a.x[3], 1e-12);
  TrainingPathParams bad;
  bad.speed = 0;
  EXPECT_EQ(field_of([&] { generate_training_path(bad, 1); }), "speed");
  bad = TrainingPathParams{};
  bad.fraction = 1.5;
  EXPECT_EQ(field_of([&] { generate_training_path(bad, 1); }), "fraction");
}

// ------------------------------------------------------------------ a whole design

TEST(Design, EveryOptimiserAndStrategyDesignsAWorkingController) {
  const auto base = axis_base_controller();
  const auto cases = x_cases(2);
  optim::DyHSParams dp;
  dp.iterations = 30;
  optim::PSOParams pp;
  pp.iterations = 30;
  optim::GAParams gp;
  gp.iterations = 30;
  const optim::DyHS dyhs(dp);
  const optim::PSO pso(pp);
  const optim::GA ga(gp);
  for (auto structure : {Structure::fixed, Structure::variable}) {
    EncodingParams ep;
    ep.structure = structure;
    HarmonyEncoding enc(base.inputs(), ep);
    for (const optim::Optimizer* opt :
         {static_cast<const optim::Optimizer*>(&dyhs), static_cast<const optim::Optimizer*>(&pso),
          static_cast<const optim::Optimizer*>(&ga)}) {
      for (auto strategy : {Strategy::ba, Strategy::con, Strategy::pref}) {
        ControllerDesignProblem p(base, sim::Plant::integrator(), cases, enc, strategy);
        const DesignResult r = design_controller(p, *opt, optim::RunOptions{3, 2, true, {}});
        const std::string label = opt->name() + "-" + to_string(strategy) + "-" + to_string(structure);
        ASSERT_TRUE(std::isfinite(r.cost)) << label;
        // strictly better than the best of the initial memory / population (a design that learns nothing fails)
        EXPECT_LT(r.cost, r.optimization.history.front().best) << label;
        EXPECT_LT(r.optimization.history.back().best, r.optimization.history.front().best) << label;
        EXPECT_TRUE(std::isfinite(r.training_iae)) << label;
        EXPECT_EQ(r.adaptation_enabled, r.controller.adaptation().enabled);
        if (strategy == Strategy::ba) EXPECT_FALSE(r.adaptation_enabled);
        if (strategy == Strategy::con) EXPECT_TRUE(r.adaptation_enabled);
        if (strategy == Strategy::ba) EXPECT_NEAR(r.training_iae, r.cost, 1e-12 * r.cost) << label;
        EXPECT_EQ(r.controller.fuzzy().input(0).active_count(), r.mf_counts[0]);
        EXPECT_EQ(r.active_rules, r.mf_counts[0] * r.mf_counts[1]);
        if (structure == Structure::fixed) EXPECT_EQ(r.mf_counts, (std::vector<int>{5, 5}));
        const auto meta = nlohmann::json::parse(r.controller.metadata());
        EXPECT_EQ(meta["design"]["optimizer"], opt->name());
        EXPECT_EQ(meta["design"]["strategy"], to_string(strategy));
        EXPECT_EQ(meta["design"]["seed"], 3);
        EXPECT_EQ(r.simulations, p.simulations());
        // same seed, same design, whatever the threads
        const DesignResult again = design_controller(p, *opt, optim::RunOptions{3, 1, false, {}});
        EXPECT_EQ(again.harmony, r.harmony) << label;
      }
    }
  }
}

TEST(Design, TheDesignBeatsTheUntrainedBase) {
  const auto base = axis_base_controller();
  const auto cases = x_cases(3);
  HarmonyEncoding enc(base.inputs(), EncodingParams{});
  ControllerDesignProblem p(base, sim::Plant::integrator(), cases, enc, Strategy::pref);
  const DesignResult r = design_controller(p, optim::DyHS(optim::DyHSParams{}), optim::RunOptions{1, 2, false, {}});
  // the zero-singleton base only acts through u_s: far worse than any sensible design
  const double untrained = p.training_iae(p.fixed_base());
  EXPECT_LT(r.training_iae, 0.5 * untrained);
  // and close to the ideal control u* = r' + k_1 e of eq. 5 on the same references
  double ideal = 0;
  for (const auto& tc : cases)
    ideal +=
        sim::simulate_ideal(sim::Plant::integrator(), Eigen::VectorXd::Constant(1, 1.0), tc.reference, tc.options).iae;
  EXPECT_LT(r.training_iae, 1.5 * ideal);
}
