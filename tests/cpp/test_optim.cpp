// Tests of harmonav::optim: HS, IHS, DyHS, GA, PSO and the test functions.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <set>
#include <vector>

#include "harmonav/error.hpp"
#include "harmonav/optim/genetic.hpp"
#include "harmonav/optim/harmony_search.hpp"
#include "harmonav/optim/operators.hpp"
#include "harmonav/optim/pso.hpp"
#include "harmonav/optim/test_functions.hpp"
#include "harmonav/optim/thread_pool.hpp"

using namespace harmonav;
using namespace harmonav::optim;

namespace {

std::string field_of(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const ConfigError& e) {
    return e.field();
  }
  return "(no error)";
}

std::vector<std::unique_ptr<Optimizer>> all_optimizers(long iterations) {
  std::vector<std::unique_ptr<Optimizer>> v;
  HSParams hs;
  hs.iterations = iterations;
  v.push_back(std::make_unique<HS>(hs));
  IHSParams ihs;
  ihs.iterations = iterations;
  v.push_back(std::make_unique<IHS>(ihs));
  DyHSParams dy;
  dy.iterations = iterations;
  v.push_back(std::make_unique<DyHS>(dy));
  dy.merge = MergeRule::pairwise;
  v.push_back(std::make_unique<DyHS>(dy));
  GAParams ga;
  ga.iterations = iterations;
  v.push_back(std::make_unique<GA>(ga));
  PSOParams pso;
  pso.iterations = iterations;
  v.push_back(std::make_unique<PSO>(pso));
  return v;
}

//! Keeps every candidate it was asked to evaluate (single-threaded).
class RecordingProblem : public Problem {
 public:
  explicit RecordingProblem(int d) : bounds_(Bounds::uniform(d, -3.0, 3.0)) {}
  Bounds bounds() const override { return bounds_; }
  void cost(const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::Ref<Eigen::VectorXd> out) const override {
    for (Eigen::Index c = 0; c < X.cols(); ++c) {
      seen.push_back(X.col(c));
      out[c] = X.col(c).squaredNorm();
    }
  }
  bool thread_safe() const override { return false; }
  mutable std::vector<Eigen::VectorXd> seen;

 private:
  Bounds bounds_;
};

}  // namespace

// ------------------------------------------------------------------ settings and bounds

TEST(Settings, BadValuesNameTheField) {
  EXPECT_EQ(field_of([] {
              HSParams p;
              p.hmcr = 1.5;
              HS{p};
            }),
            "hmcr");
  EXPECT_EQ(field_of([] {
              HSParams p;
              p.par = -0.1;
              HS{p};
            }),
            "par");
  EXPECT_EQ(field_of([] {
              DyHSParams p;
              p.hmcr_min = 0.95;
              p.hmcr_max = 0.9;
              DyHS{p};
            }),
            "hmcr_min");
  EXPECT_EQ(field_of([] {
              DyHSParams p;
              p.hmcr_max = std::nan("");
              DyHS{p};
            }),
            "hmcr_max");
  EXPECT_EQ(field_of([] {
              IHSParams p;
              p.bandwidth_min = 2.0;
              IHS{p};
            }),
            "bandwidth_min");
  EXPECT_EQ(field_of([] {
              IHSParams p;
              p.par_min = 0.9;
              p.par_max = 0.2;
              IHS{p};
            }),
            "par_min");
  EXPECT_EQ(field_of([] {
              DyHSParams p;
              p.memory_size = 0;
              DyHS{p};
            }),
            "memory_size");
  EXPECT_EQ(field_of([] {
              DyHSParams p;
              p.iterations = 0;
              DyHS{p};
            }),
            "iterations");
  EXPECT_EQ(field_of([] {
              GAParams p;
              p.crossover_rate = 2.0;
              GA{p};
            }),
            "crossover_rate");
  EXPECT_EQ(field_of([] {
              GAParams p;
              p.elite_count = 10;
              GA{p};
            }),
            "elite_count");
  EXPECT_EQ(field_of([] {
              PSOParams p;
              p.inertia_min = 1.0;
              p.inertia_max = 0.5;
              PSO{p};
            }),
            "inertia_min");
  EXPECT_EQ(field_of([] {
              PSOParams p;
              p.velocity_clamp = 0.0;
              PSO{p};
            }),
            "velocity_clamp");
  EXPECT_EQ(field_of([] {
              RunOptions r;
              r.threads = -1;
              r.validate();
            }),
            "threads");
}

TEST(Settings, BadBoundsAreRejected) {
  DyHS dyhs;
  auto f = [](const Eigen::Ref<const Eigen::VectorXd>& x) { return x.sum(); };
  EXPECT_EQ(field_of([&] { FunctionProblem(Bounds(Eigen::VectorXd(), Eigen::VectorXd()), f); }), "bounds");
  EXPECT_EQ(field_of([&] { FunctionProblem(Bounds(Eigen::Vector2d(0, 0), Eigen::Vector3d(1, 1, 1)), f); }), "bounds");
  EXPECT_EQ(field_of([&] { FunctionProblem(Bounds(Eigen::Vector2d(0, 2), Eigen::Vector2d(1, 1)), f); }), "bounds[1]");
  EXPECT_EQ(field_of([&] { FunctionProblem(Bounds(Eigen::Vector2d(0, std::nan("")), Eigen::Vector2d(1, 1)), f); }),
            "bounds.lower[1]");
  // a Problem subclass with bad bounds fails when minimised
  class Bad : public Problem {
   public:
    Bounds bounds() const override { return Bounds(Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1)); }
    void cost(const Eigen::Ref<const Eigen::MatrixXd>&, Eigen::Ref<Eigen::VectorXd> out) const override {
      out.setZero();
    }
  } bad;
  EXPECT_EQ(field_of([&] { dyhs.minimize(bad); }), "bounds[0]");
}

TEST(Settings, EqualBoundsFixAVariable) {
  FunctionProblem p(Bounds(Eigen::Vector2d(0.5, -1), Eigen::Vector2d(0.5, 1)),
                    [](const Eigen::Ref<const Eigen::VectorXd>& x) { return x.squaredNorm(); });
  for (const auto& opt : all_optimizers(30)) {
    const Result r = opt->minimize(p);
    EXPECT_EQ(r.best_x[0], 0.5) << opt->name();
  }
}

// ------------------------------------------------------------------ test functions

TEST(TestFunctions, MinimaAndKnownValues) {
  for (int d : {1, 2, 7, 30}) {
    Eigen::VectorXd zero = Eigen::VectorXd::Zero(d), one = Eigen::VectorXd::Ones(d);
    EXPECT_DOUBLE_EQ(evaluate_test_function(TestFunction::sphere, zero.data(), d), 0.0);
    if (d >= 2) EXPECT_DOUBLE_EQ(evaluate_test_function(TestFunction::rosenbrock, one.data(), d), 0.0);
    EXPECT_NEAR(evaluate_test_function(TestFunction::rastrigin, zero.data(), d), 0.0, 1e-12);
    EXPECT_NEAR(evaluate_test_function(TestFunction::griewank, zero.data(), d), 0.0, 1e-12);
    EXPECT_NEAR(evaluate_test_function(TestFunction::ackley, zero.data(), d), 0.0, 1e-12);
    // hand-worked values at x = 1
    EXPECT_DOUBLE_EQ(evaluate_test_function(TestFunction::sphere, one.data(), d), d);
    EXPECT_NEAR(evaluate_test_function(TestFunction::rastrigin, one.data(), d), d * 1.0, 1e-9);  // 1 - 10 cos 2pi + 10
  }
  const Eigen::Vector2d x(0.0, 0.0);
  EXPECT_DOUBLE_EQ(evaluate_test_function(TestFunction::rosenbrock, x.data(), 2), 1.0);  // (1 - 0)^2
  const double e = std::exp(1.0);
  const Eigen::VectorXd one = Eigen::VectorXd::Ones(3);
  EXPECT_NEAR(evaluate_test_function(TestFunction::ackley, one.data(), 3), -20 * std::exp(-0.2) - e + 20 + e, 1e-12);
  EXPECT_EQ(to_string(test_function_from_string("griewank")), "griewank");
  EXPECT_EQ(field_of([] { test_function_from_string("nope"); }), "function");
  EXPECT_EQ(field_of([] { TestProblem(TestFunction::rosenbrock, 1); }), "dimension");
  TestProblem p(TestFunction::griewank, 4);
  EXPECT_EQ(p.bounds().lower[3], -600.0);
  EXPECT_EQ(p.bounds().upper[0], 600.0);
}

// ------------------------------------------------------------------ determinism and threads

TEST(Determinism, SameSeedSameResultWhateverTheThreads) {
  TestProblem p(TestFunction::rastrigin, 12);
  for (const auto& opt : all_optimizers(60)) {
    const Result a = opt->minimize(p, RunOptions{7, 1, true, {}});
    const Result b = opt->minimize(p, RunOptions{7, 2, true, {}});
    const Result c = opt->minimize(p, RunOptions{7, 3, true, {}});
    const Result d = opt->minimize(p, RunOptions{8, 1, true, {}});
    EXPECT_EQ(a.best_x, b.best_x) << opt->name();
    EXPECT_EQ(a.best_x, c.best_x) << opt->name();
    EXPECT_EQ(a.population, c.population) << opt->name();
    ASSERT_EQ(a.history.size(), c.history.size());
    for (std::size_t i = 0; i < a.history.size(); ++i) {
      EXPECT_EQ(a.history[i].best, c.history[i].best);
      EXPECT_EQ(a.history[i].mean, c.history[i].mean);
    }
    EXPECT_NE(a.best_x, d.best_x) << opt->name();
  }
}

TEST(Determinism, ThreadsReallyEvaluateInParallel) {
  std::mutex m;
  std::condition_variable seen;
  std::set<std::thread::id> ids;
  // Each chunk waits (up to 2 s) until a second thread has been seen: on a loaded machine one
  // thread could otherwise take every chunk before the other wakes; a serial pool times out.
  auto f = FunctionProblem::batch(Bounds::uniform(3, -1, 1),
                                  [&](const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::Ref<Eigen::VectorXd> out) {
                                    {
                                      std::unique_lock<std::mutex> lock(m);
                                      ids.insert(std::this_thread::get_id());
                                      seen.notify_all();
                                      seen.wait_for(lock, std::chrono::seconds(2), [&] { return ids.size() >= 2; });
                                    }
                                    for (Eigen::Index c = 0; c < X.cols(); ++c) out[c] = X.col(c).squaredNorm();
                                  });
  DyHSParams dp;
  dp.iterations = 5;
  DyHS(dp).minimize(f, RunOptions{1, 2, true, {}});
  EXPECT_EQ(ids.size(), 2u);
  ids.clear();
  auto serial = FunctionProblem::batch(
      Bounds::uniform(3, -1, 1),
      [&](const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::Ref<Eigen::VectorXd> out) {
        ids.insert(std::this_thread::get_id());
        for (Eigen::Index c = 0; c < X.cols(); ++c) out[c] = X.col(c).squaredNorm();
      },
      /*thread_safe=*/false);
  DyHS(dp).minimize(serial, RunOptions{1, 4, true, {}});
  EXPECT_EQ(ids.size(), 1u);  // a problem that is not thread-safe runs on one thread
}

TEST(ThreadPool, RunsEveryTaskAndRethrows) {
  ThreadPool pool(3);
  std::vector<int> hits(100, 0);
  pool.parallel_for(100, [&](int i) { hits[i] += 1; });
  for (int h : hits) EXPECT_EQ(h, 1);
  EXPECT_THROW(pool.parallel_for(10,
                                 [&](int i) {
                                   if (i == 5) throw std::runtime_error("boom");
                                 }),
               std::runtime_error);
  pool.parallel_for(4, [&](int i) { hits[i] += 1; });  // still usable
  EXPECT_EQ(hits[3], 2);
}

// ------------------------------------------------------------------ the definitions

TEST(HarmonySearch, SchedulesFollowEquations15To17) {
  TestProblem p(TestFunction::sphere, 5);
  IHSParams ip;
  ip.iterations = 150;
  ip.par_min = 0.2;
  ip.par_max = 0.8;
  ip.bandwidth_min = 1e-4;
  ip.bandwidth_max = 0.5;
  ip.hmcr = 0.93;
  const Result ri = IHS(ip).minimize(p);
  ASSERT_EQ(ri.history.size(), 151u);
  for (const auto& h : ri.history) {
    if (h.iteration == 0) continue;
    const double g = static_cast<double>(h.iteration);
    EXPECT_NEAR(h.par, 0.2 + (0.8 - 0.2) / 150.0 * g, 1e-12);                           // eq. (15)
    EXPECT_NEAR(h.bandwidth, 0.5 * std::exp(std::log(1e-4 / 0.5) / 150.0 * g), 1e-15);  // eq. (16)
    EXPECT_EQ(h.hmcr, 0.93);
  }
  EXPECT_NEAR(ri.history.back().bandwidth, 1e-4, 1e-15);
  EXPECT_NEAR(ri.history.back().par, 0.8, 1e-12);

  DyHSParams dp;
  dp.iterations = 80;
  dp.hmcr_min = 0.6;
  dp.hmcr_max = 0.95;
  dp.par_min = 0.05;
  dp.par_max = 0.7;
  dp.bandwidth = 0.03;
  const Result rd = DyHS(dp).minimize(p);
  ASSERT_EQ(rd.history.size(), 81u);
  for (const auto& h : rd.history) {
    if (h.iteration == 0) continue;
    const double g = static_cast<double>(h.iteration);
    EXPECT_NEAR(h.hmcr, 0.6 + (0.95 - 0.6) / 80.0 * g, 1e-12);  // eq. (17)
    EXPECT_NEAR(h.par, 0.05 + (0.7 - 0.05) / 80.0 * g, 1e-12);  // eq. (17)
    EXPECT_EQ(h.bandwidth, 0.03);                               // bw fixed
  }
  HSParams hp;
  hp.iterations = 20;
  for (const auto& h : HS(hp).minimize(p).history)
    if (h.iteration > 0) {
      EXPECT_EQ(h.hmcr, hp.hmcr);
      EXPECT_EQ(h.par, hp.par);
      EXPECT_EQ(h.bandwidth, hp.bandwidth);
    }
}

TEST(HarmonySearch, BatchSizesAndEvaluationCounts) {
  TestProblem p(TestFunction::sphere, 4);
  DyHSParams dp;
  dp.memory_size = 7;
  dp.iterations = 30;
  const Result rd = DyHS(dp).minimize(p);
  EXPECT_EQ(rd.evaluations, 7 * 31);  // HMS new harmonies per iteration
  EXPECT_EQ(rd.iterations, 30);
  HSParams hp;
  hp.memory_size = 7;
  hp.iterations = 30;
  EXPECT_EQ(HS(hp).minimize(p).evaluations, 7 + 30);  // one new harmony per iteration
  for (const auto& opt : all_optimizers(25)) {
    const Result r = opt->minimize(p);
    EXPECT_EQ(r.evaluations, opt->initial_size() + 25L * opt->batch_size()) << opt->name();
    EXPECT_EQ(r.history.back().evaluations, r.evaluations);
    EXPECT_EQ(r.stop_reason, StopReason::iterations);
  }
}

TEST(HarmonySearch, MemoryBestNeverWorsens) {
  TestProblem p(TestFunction::ackley, 10);
  for (const auto& opt : all_optimizers(300)) {
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      const Result r = opt->minimize(p, RunOptions{seed, 1, true, {}});
      for (std::size_t i = 1; i < r.history.size(); ++i)
        EXPECT_LE(r.history[i].best, r.history[i - 1].best) << opt->name() << " iteration " << i;
      EXPECT_EQ(r.history.back().best, r.best_cost);
      EXPECT_DOUBLE_EQ(p.cost_of(r.best_x), r.best_cost);
      EXPECT_TRUE(p.bounds().contains(r.best_x));
    }
  }
  // the memory's worst never worsens either for HS-type updates
  HSParams hp;
  hp.iterations = 300;
  const Result r = HS(hp).minimize(p);
  for (std::size_t i = 1; i < r.history.size(); ++i) EXPECT_LE(r.history[i].worst, r.history[i - 1].worst);
}

TEST(HarmonySearch, WithHmcrOneAndParZeroNoNewValueAppears) {
  for (int variant = 0; variant < 2; ++variant) {
    RecordingProblem p(6);
    const int hms = 8;
    if (variant == 0) {
      HSParams hp;
      hp.memory_size = hms;
      hp.hmcr = 1.0;
      hp.par = 0.0;
      hp.iterations = 200;
      HS(hp).minimize(p);
    } else {
      DyHSParams dp;
      dp.memory_size = hms;
      dp.hmcr_min = dp.hmcr_max = 1.0;
      dp.par_min = dp.par_max = 0.0;
      dp.iterations = 50;
      DyHS(dp).minimize(p);
    }
    ASSERT_GT(p.seen.size(), static_cast<std::size_t>(hms));
    for (int j = 0; j < 6; ++j) {
      std::set<double> initial;
      for (int c = 0; c < hms; ++c) initial.insert(p.seen[c][j]);
      for (std::size_t c = hms; c < p.seen.size(); ++c) EXPECT_TRUE(initial.count(p.seen[c][j])) << "variable " << j;
    }
  }
}

TEST(HarmonySearch, WithHmcrZeroEveryValueIsFresh) {
  RecordingProblem p(3);
  DyHSParams dp;
  dp.hmcr_min = dp.hmcr_max = 0.0;
  dp.iterations = 20;
  DyHS(dp).minimize(p);
  std::set<double> values;
  for (const auto& x : p.seen)
    for (int j = 0; j < 3; ++j) values.insert(x[j]);
  EXPECT_EQ(values.size(), p.seen.size() * 3);  // uniform draws: all distinct
}

TEST(HarmonySearch, PitchAdjustmentStaysWithinBandwidth) {
  RecordingProblem p(4);
  HSParams hp;
  hp.hmcr = 1.0;
  hp.par = 1.0;
  hp.bandwidth = 0.01;  // of the range 6: |step| <= 0.06
  hp.memory_size = 5;
  hp.iterations = 100;
  HS(hp).minimize(p);
  for (std::size_t c = 5; c < p.seen.size(); ++c)
    for (int j = 0; j < 4; ++j) {
      double nearest = 1e9;
      for (std::size_t k = 0; k < c; ++k) nearest = std::min(nearest, std::abs(p.seen[c][j] - p.seen[k][j]));
      EXPECT_LE(nearest, 0.06 + 1e-12);
    }
}

// ------------------------------------------------------------------ termination

TEST(Termination, TargetEvaluationsTimeAndCallback) {
  TestProblem p(TestFunction::sphere, 3);
  DyHSParams dp;
  dp.iterations = 100000;
  dp.target_cost = 1e-2;
  const Result a = DyHS(dp).minimize(p);
  EXPECT_EQ(a.stop_reason, StopReason::target_cost);
  EXPECT_LE(a.best_cost, 1e-2);
  EXPECT_LT(a.iterations, 100000);

  dp.target_cost = -1;
  dp.max_evaluations = 555;
  const Result b = DyHS(dp).minimize(p);
  EXPECT_EQ(b.stop_reason, StopReason::evaluations);
  EXPECT_GE(b.evaluations, 555);
  EXPECT_LT(b.evaluations, 555 + dp.memory_size);

  dp.max_evaluations = 0;
  dp.max_seconds = 0.05;
  const Result c = DyHS(dp).minimize(p);
  EXPECT_EQ(c.stop_reason, StopReason::time);
  EXPECT_LT(c.seconds, 2.0);

  dp.max_seconds = std::numeric_limits<double>::infinity();
  RunOptions run;
  int calls = 0;
  run.callback = [&](const IterationRecord& r) { return ++calls, r.iteration < 12; };
  const Result d = DyHS(dp).minimize(p, run);
  EXPECT_EQ(d.stop_reason, StopReason::callback);
  EXPECT_EQ(d.iterations, 12);
  EXPECT_EQ(calls, 13);  // initialisation + 12 iterations
}

// ------------------------------------------------------------------ problems that rewrite candidates

namespace {
//! Lamarckian: every candidate is moved onto x_0 = 0.25 before it is scored, and costs 3 evaluations.
class Rewriting : public Problem {
 public:
  Bounds bounds() const override { return Bounds::uniform(3, -1, 1); }
  void cost(const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::Ref<Eigen::VectorXd> out) const override {
    for (Eigen::Index c = 0; c < X.cols(); ++c) out[c] = X.col(c).squaredNorm();
  }
  long evaluate(Eigen::Ref<Eigen::MatrixXd> X, Eigen::Ref<Eigen::VectorXd> out) const override {
    X.row(0).setConstant(0.25);
    cost(X, out);
    return 3 * static_cast<long>(X.cols());
  }
};
}  // namespace

TEST(Problems, RewrittenCandidatesAreCarriedOn) {
  Rewriting p;
  for (const auto& opt : all_optimizers(20)) {
    const Result r = opt->minimize(p, RunOptions{3, 2, true, {}});
    EXPECT_EQ(r.best_x[0], 0.25) << opt->name();
    for (Eigen::Index c = 0; c < r.population.cols(); ++c) EXPECT_EQ(r.population(0, c), 0.25) << opt->name();
    EXPECT_EQ(r.evaluations, 3 * r.candidates) << opt->name();
  }
}

TEST(Problems, NaNCostsCountAsInfinity) {
  FunctionProblem p(Bounds::uniform(2, -1, 1), [](const Eigen::Ref<const Eigen::VectorXd>& x) {
    return x[0] > 0 ? std::nan("") : x.squaredNorm();
  });
  for (const auto& opt : all_optimizers(50)) {
    const Result r = opt->minimize(p);
    EXPECT_TRUE(std::isfinite(r.best_cost)) << opt->name();
    EXPECT_LE(r.best_x[0], 0.0);
  }
}

// ------------------------------------------------------------------ quality at a fixed budget
// (documented in docs/design.md: dimension 10, 20,000 evaluations, seeds 1-5; median final error)

namespace {
double median_error(const Optimizer& opt, TestFunction f) {
  TestProblem p(f, 10);
  std::vector<double> errors;
  for (std::uint64_t seed = 1; seed <= 5; ++seed)
    errors.push_back(opt.minimize(p, RunOptions{seed, 1, false, {}}).best_cost);
  std::sort(errors.begin(), errors.end());
  return errors[2];
}
}  // namespace

TEST(Quality, EachOptimiserReachesItsDocumentedLevel) {
  const long budget = 20000;
  HSParams hs;
  hs.iterations = budget - hs.memory_size;
  hs.bandwidth = 0.001;
  IHSParams ihs;
  ihs.iterations = budget - ihs.memory_size;
  DyHSParams dy;
  dy.iterations = budget / dy.memory_size - 1;
  dy.bandwidth = 0.001;
  GAParams ga;
  ga.population_size = 20;
  ga.iterations = budget / ga.population_size - 1;
  PSOParams pso;
  pso.swarm_size = 20;
  pso.iterations = budget / pso.swarm_size - 1;
  pso.cognitive = pso.social = 1.49445;
  struct Case {
    const Optimizer* opt;
    TestFunction f;
    double level;
  };
  const HS o_hs(hs);
  const IHS o_ihs(ihs);
  const DyHS o_dy(dy);
  const GA o_ga(ga);
  const PSO o_pso(pso);
  // Each level is about 3-10x the median measured at these settings (in the comment): the runs are
  // deterministic, so a level is crossed only when an optimiser gets worse. docs/design.md lists them.
  const std::vector<Case> cases = {
      {&o_hs, TestFunction::sphere, 3e-6},      // 2.96e-7
      {&o_hs, TestFunction::rastrigin, 1e-3},   // 8.15e-5
      {&o_hs, TestFunction::griewank, 0.6},     // 0.272 (Griewank's local minima come in steps)
      {&o_hs, TestFunction::ackley, 0.05},      // 7.68e-3
      {&o_ihs, TestFunction::sphere, 1e-7},     // 1.2e-8
      {&o_ihs, TestFunction::rastrigin, 1e-4},  // 3.82e-6
      {&o_ihs, TestFunction::griewank, 0.3},    // 0.0616
      {&o_ihs, TestFunction::ackley, 0.01},     // 1.18e-3
      {&o_dy, TestFunction::sphere, 2e-4},      // 1.94e-5
      {&o_dy, TestFunction::rastrigin, 0.07},   // 6.81e-3
      {&o_dy, TestFunction::griewank, 0.5},     // 0.189
      {&o_dy, TestFunction::ackley, 0.3},       // 0.0435
      {&o_dy, TestFunction::rosenbrock, 3.0},   // 0.313
      {&o_ga, TestFunction::sphere, 3e-6},      // 3e-7
      {&o_ga, TestFunction::rastrigin, 0.05},   // 4.35e-3
      {&o_ga, TestFunction::rosenbrock, 10.0},  // 1.1
      {&o_pso, TestFunction::sphere, 1e-30},    // 1.62e-39
      {&o_pso, TestFunction::rastrigin, 10.0},  // 2.98 (Rastrigin's local minima come in steps of about 1)
  };

  for (const auto& c : cases) {
    const double e = median_error(*c.opt, c.f);
    std::printf("  %-5s %-10s median error %.3g (level %.3g)\n", c.opt->name().c_str(), to_string(c.f).c_str(), e,
                c.level);
    EXPECT_LE(e, c.level) << c.opt->name() << " on " << to_string(c.f);
  }
}

TEST(Quality, DyHSDefaultsHoldUpAtDimension30) {
  // docs/design.md, "DyHS defaults": measured means over seeds 0-29 at this budget are sphere 2.9e-6,
  // Rastrigin 6.2e-4, Ackley 9.2e-3; DyHSParams::paper() (HMCR from 0.7, bw 0.01) gives 0.059, 27.5 and
  // 2.5 there, so each level below fails with those settings.
  DyHSParams dy;
  EXPECT_EQ(dy.memory_size, 10);
  dy.iterations = 50000 / dy.memory_size - 1;
  const DyHS opt(dy);
  const struct {
    TestFunction f;
    double level;
  } cases[] = {{TestFunction::sphere, 1e-4}, {TestFunction::rastrigin, 0.05}, {TestFunction::ackley, 0.05}};
  for (const auto& c : cases) {
    const TestProblem p(c.f, 30);
    RunOptions run;
    run.seed = 7;
    run.record_history = false;
    const double e = opt.minimize(p, run).best_cost;
    EXPECT_LE(e, c.level) << to_string(c.f);
  }
  // the paper's design protocol keeps its own settings one call away
  const DyHSParams paper = DyHSParams::paper();
  EXPECT_EQ(paper.memory_size, 10);
  EXPECT_EQ(paper.iterations, 200);
  EXPECT_EQ(paper.hmcr_min, 0.7);
  EXPECT_EQ(paper.bandwidth, 0.01);
}

// ------------------------------------------------------------------ GA and PSO operators, one by one

TEST(Operators, TournamentPicksRankRWithTheTheoreticalProbability) {
  // k draws with replacement among N distinct costs: the winner has rank r (0: best) with
  // probability ((N - r)^k - (N - r - 1)^k) / N^k
  const int N = 6;
  Eigen::VectorXd cost(N);
  cost << 5.0, 0.5, 3.0, 4.0, 1.0, 2.0;  // ranks: index 1, 4, 5, 2, 3, 0
  const int by_rank[N] = {1, 4, 5, 2, 3, 0};
  for (int k : {1, 2, 3}) {
    Rng rng(42 + k);
    std::vector<int> wins(N, 0);
    const int draws = 200000;
    for (int i = 0; i < draws; ++i) ++wins[static_cast<std::size_t>(ops::tournament(cost, k, rng))];
    for (int r = 0; r < N; ++r) {
      const double p = (std::pow(N - r, k) - std::pow(N - r - 1, k)) / std::pow(N, k);
      EXPECT_NEAR(wins[static_cast<std::size_t>(by_rank[r])] / double(draws), p, 0.005) << "k " << k << " rank " << r;
    }
  }
  // ties: the first member drawn wins
  Eigen::VectorXd flat = Eigen::VectorXd::Constant(4, 1.0);
  Rng a(7), b(7);
  for (int i = 0; i < 50; ++i) {
    const int first = static_cast<int>(b.below(4));
    b.below(4);
    EXPECT_EQ(ops::tournament(flat, 2, a), first);
  }
}

TEST(Operators, SbxKeepsTheParentsMeanAndSpreadsThemByBeta) {
  const double eta = 15.0;
  EXPECT_DOUBLE_EQ(ops::sbx_beta(0.5, eta), 1.0);   // u = 1/2: the children are the parents
  EXPECT_LT(ops::sbx_beta(0.2, eta), 1.0);          // contracting below 1/2
  EXPECT_GT(ops::sbx_beta(0.8, eta), 1.0);          // expanding above
  EXPECT_NEAR(ops::sbx_beta(0.2, 1e6), 1.0, 1e-5);  // a large eta_c: children next to the parents
  for (double u : {0.01, 0.3, 0.5, 0.7, 0.99}) {
    const double beta = ops::sbx_beta(u, eta);
    const auto [y1, y2] = ops::sbx(1.0, 3.0, beta, -100.0, 100.0);
    EXPECT_NEAR(y1 + y2, 4.0, 1e-12) << u;
    EXPECT_NEAR(std::abs(y2 - y1), beta * 2.0, 1e-12) << u;
  }
  // beta's distribution: P(beta <= b) = b^(eta+1) / 2 for b <= 1 (Deb and Agrawal); u on a fine grid
  int below = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) below += ops::sbx_beta((i + 0.5) / n, 2.0) <= 0.8;
  EXPECT_NEAR(below / double(n), 0.5 * std::pow(0.8, 3.0), 1e-4);
  // children are clipped into the box
  const auto [c1, c2] = ops::sbx(0.9, 1.0, 3.0, 0.0, 1.0);
  EXPECT_GE(c1, 0.0);
  EXPECT_EQ(c2, 1.0);
}

TEST(Operators, PolynomialMutationHasDebsDistributionAndStaysInTheBox) {
  const double eta = 20.0;
  EXPECT_EQ(ops::polynomial_mutation(0.3, 0.5, eta, 1.0, -5.0, 5.0), 0.3);  // u = 1/2: no change
  EXPECT_LT(ops::polynomial_mutation(0.3, 0.1, eta, 1.0, -5.0, 5.0), 0.3);
  EXPECT_GT(ops::polynomial_mutation(0.3, 0.9, eta, 1.0, -5.0, 5.0), 0.3);
  // delta's density 0.5 (eta+1) (1 - |delta|)^eta has mean |delta| = 1 / (eta + 2), and |delta| < 1
  double sum = 0.0, largest = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double delta = ops::polynomial_mutation(0.0, (i + 0.5) / n, eta, 1.0, -10.0, 10.0);
    sum += std::abs(delta);
    largest = std::max(largest, std::abs(delta));
  }
  EXPECT_NEAR(sum / n, 1.0 / (eta + 2.0), 1e-4);
  EXPECT_LT(largest, 1.0);
  // the step scales with the range, and the result is clipped
  EXPECT_NEAR(ops::polynomial_mutation(0.0, 0.9, eta, 10.0, -100, 100),
              10.0 * ops::polynomial_mutation(0.0, 0.9, eta, 1.0, -100, 100), 1e-12);
  EXPECT_EQ(ops::polynomial_mutation(0.99, 0.999999, 0.0, 1.0, 0.0, 1.0), 1.0);
}

TEST(Operators, ParticleMoveClampsTheVelocityAndStopsOnTheBounds) {
  // v' = w v + c1 r1 (p - x) + c2 r2 (g - x), by hand
  auto m = ops::pso_move(1.0, 0.5, 2.0, 3.0, 0.7, 2.0, 0.25, 1.5, 0.5, 10.0, -10.0, 10.0);
  EXPECT_DOUBLE_EQ(m.v, 0.7 * 0.5 + 2.0 * 0.25 * 1.0 + 1.5 * 0.5 * 2.0);
  EXPECT_DOUBLE_EQ(m.x, 1.0 + m.v);
  // a pull beyond vmax is clamped to +-vmax
  m = ops::pso_move(0.0, 0.0, 8.0, 8.0, 0.9, 2.0, 1.0, 2.0, 1.0, 0.4, -10.0, 10.0);
  EXPECT_DOUBLE_EQ(m.v, 0.4);
  m = ops::pso_move(0.0, 0.0, -8.0, -8.0, 0.9, 2.0, 1.0, 2.0, 1.0, 0.4, -10.0, 10.0);
  EXPECT_DOUBLE_EQ(m.v, -0.4);
  // a move out of the box stops on the bound, its velocity zeroed
  m = ops::pso_move(9.9, 0.0, 20.0, 20.0, 0.9, 2.0, 1.0, 2.0, 1.0, 5.0, -10.0, 10.0);
  EXPECT_EQ(m.x, 10.0);
  EXPECT_EQ(m.v, 0.0);
  m = ops::pso_move(-9.9, 0.0, -20.0, -20.0, 0.9, 2.0, 1.0, 2.0, 1.0, 5.0, -10.0, 10.0);
  EXPECT_EQ(m.x, -10.0);
  EXPECT_EQ(m.v, 0.0);
}
