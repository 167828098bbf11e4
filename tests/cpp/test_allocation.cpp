// Loops that must not allocate: a simulation into a workspace, a design's candidate
// evaluations, a controller step. This binary replaces the global operator new to count
// the allocations made while a check runs.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <thread>

#include "harmonav/design/axis.hpp"
#include "harmonav/design/problem.hpp"
#include "harmonav/design/training.hpp"
#include "harmonav/rng.hpp"
#include "harmonav/sim/simulation.hpp"

namespace {
std::atomic<long> g_allocations{0};

void* counted(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t n) { return counted(n); }
void* operator new[](std::size_t n) { return counted(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(n ? n : 1);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(n ? n : 1);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

using namespace harmonav;

namespace {

// Allocations made by fn().
template <class F>
long allocations_in(F&& fn) {
  const long before = g_allocations.load();
  fn();
  return g_allocations.load() - before;
}

std::vector<design::TrainingCase> training_cases(double dt) {
  design::TrainingPathParams tp;
  tp.dt = dt;
  std::vector<design::TrainingCase> cases;
  for (int s = 0; s < 3; ++s) {
    const auto path = design::generate_training_path(tp, 1000 + s);
    design::TrainingCase c{path.x_reference(), {}, 1.0};
    c.options.t_final = path.duration();
    c.options.dt = tp.dt;
    c.options.q0 = Eigen::VectorXd::Constant(1, path.x0);
    cases.push_back(c);
  }
  return cases;
}

Eigen::MatrixXd random_harmonies(const design::HarmonyEncoding& enc, int count, std::uint64_t seed) {
  Rng rng(seed);
  Eigen::MatrixXd Z(enc.dimension(), count);
  for (int c = 0; c < count; ++c)
    for (int j = 0; j < enc.dimension(); ++j) Z(j, c) = rng.uniform(enc.bounds().lower[j], enc.bounds().upper[j]);
  return Z;
}

}  // namespace

TEST(Allocation, TheCounterSeesAllocations) {
  // the check of the checks: a vector that grows is counted
  EXPECT_GE(allocations_in([] {
              std::vector<double> v(100);
              v.push_back(1.0);
              ASSERT_EQ(v.size(), 101u);
            }),
            1);
}

TEST(Allocation, SimulationIntoAWorkspaceAllocatesNothing) {
  design::AxisControllerParams ap;
  const control::AdaptiveFuzzyController axis = design::axis_base_controller(ap);
  sim::SimulationOptions o;
  o.t_final = 150.0;
  o.q0 = Eigen::VectorXd::Constant(1, 0.2);
  const sim::Reference sine = sim::Reference::sine(1.0, 0.1);
  const sim::ReferenceTable table = sim::make_reference_table(axis, sine, o);
  // a second-order plant takes the general loop
  const control::AdaptiveFuzzyController second(
      fuzzy::TSSystem({fuzzy::Partition::uniform(5), fuzzy::Partition::uniform(5)}, Eigen::VectorXd::Zero(25)),
      control::ErrorDynamics(Eigen::Vector2d(1.0, 2.0), Eigen::MatrixXd::Identity(2, 2)),
      {{control::Signal::error, 0}, {control::Signal::error, 1}});
  sim::SimulationOptions o2 = o;
  o2.q0 = Eigen::VectorXd();
  sim::SimulationWorkspace ws;
  const std::vector<double> theta0(25, 0.1);
  auto all = [&] {
    double sum = 0.0;
    sum += sim::simulate_into(ws, axis, sim::Plant::integrator(), table, o).iae;
    sum += sim::simulate_into(ws, axis, sim::Plant::integrator(), sine, o, theta0.data()).iae;
    sum += sim::simulate_into(ws, second, sim::Plant::double_integrator(), sine, o2).iae;
    ASSERT_TRUE(std::isfinite(sum));
  };
  all();  // the workspace grows to the sizes needed
  EXPECT_EQ(allocations_in([&] {
              for (int i = 0; i < 20; ++i) all();
            }),
            0);
}

TEST(Allocation, ADesignsCandidateEvaluationsAllocateNothing) {
  design::AxisControllerParams ap;
  const control::AdaptiveFuzzyController base = design::axis_base_controller(ap);
  for (const double dt : {1.0, 0.1})
    for (const auto structure : {design::Structure::fixed, design::Structure::variable})
      for (const auto strategy : {design::Strategy::ba, design::Strategy::con, design::Strategy::pref}) {
        design::EncodingParams ep;
        ep.structure = structure;
        const design::HarmonyEncoding enc(base.inputs(), ep);
        const design::ControllerDesignProblem problem(base, sim::Plant::integrator(), training_cases(dt), enc,
                                                      strategy);
        Eigen::MatrixXd Z = random_harmonies(enc, 8, 5);
        Eigen::VectorXd out(8);
        problem.evaluate(Z, out);  // the first batch makes the thread's workspace
        const Eigen::MatrixXd Z2 = random_harmonies(enc, 8, 6);
        Eigen::MatrixXd Z3 = Z2;
        const long n = allocations_in([&] {
          for (int i = 0; i < 5; ++i) {
            Z3 = Z2;  // same size: no allocation
            problem.evaluate(Z3, out);
            problem.cost(Z2, out);
          }
        });
        EXPECT_EQ(n, 0) << "dt " << dt << ", " << design::to_string(structure) << ", " << design::to_string(strategy);
      }
}

TEST(Allocation, EvaluationsFromTwoThreadsAllocateNothingOnceEachHasAWorkspace) {
  design::AxisControllerParams ap;
  const control::AdaptiveFuzzyController base = design::axis_base_controller(ap);
  const design::HarmonyEncoding enc(base.inputs(), {});
  const design::ControllerDesignProblem problem(base, sim::Plant::integrator(), training_cases(1.0), enc,
                                                design::Strategy::pref);
  const Eigen::MatrixXd Z = random_harmonies(enc, 16, 9);
  Eigen::VectorXd serial(16);
  problem.cost(Z, serial);
  Eigen::VectorXd a(8), b(8);
  // two workspaces now (two evaluations started together may or may not overlap: made here, not by chance)
  problem.reserve_workspaces(2);
  // thread start-up allocates on its own: count only inside the evaluations
  long inside = 0;
  for (int i = 0; i < 5; ++i) {
    std::atomic<long> n{0};
    std::thread t([&] { n += allocations_in([&] { problem.cost(Z.leftCols(8), a); }); });
    const long here = allocations_in([&] { problem.cost(Z.rightCols(8), b); });
    t.join();
    inside += here + n.load();
  }
  // the counter is global: an allocation by either thread during the other's evaluation counts too
  EXPECT_EQ(inside, 0);
  for (int c = 0; c < 8; ++c) {
    EXPECT_EQ(a[c], serial[c]);
    EXPECT_EQ(b[c], serial[8 + c]);
  }
}

TEST(Allocation, AControllerStepAllocatesNothing) {
  design::AxisControllerParams ap;
  control::AdaptiveFuzzyController c = design::axis_base_controller(ap);
  double q = 0.1;
  const double r[2] = {0.5, 0.2};
  c.step(&q, r, 0.1);
  EXPECT_EQ(allocations_in([&] {
              for (int i = 0; i < 100; ++i) q += 0.1 * c.step(&q, r, 0.1).u;
            }),
            0);
}
