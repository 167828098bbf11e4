// Time of the pieces of one controller design: a simulation, a candidate
// evaluation (decode + simulations), a whole DyHS design.
// Usage: bench_design [repeats]
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "harmonav/design/axis.hpp"
#include "harmonav/design/problem.hpp"
#include "harmonav/design/training.hpp"
#include "harmonav/optim/harmony_search.hpp"
#include "harmonav/rng.hpp"
#include "harmonav/sim/simulation.hpp"

using namespace harmonav;
using Clock = std::chrono::steady_clock;

static double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

int main(int argc, char** argv) {
  const int repeats = argc > 1 ? std::atoi(argv[1]) : 3;
  design::TrainingPathParams tp;
  std::vector<design::TrainingCase> cases;
  for (int s = 0; s < 3; ++s) {
    const auto path = design::generate_training_path(tp, 1000 + s);
    design::TrainingCase c{path.x_reference(), {}, 1.0};
    c.options.t_final = path.duration();
    c.options.dt = tp.dt;
    c.options.q0 = Eigen::VectorXd::Constant(1, path.x0);
    cases.push_back(c);
  }
  design::AxisControllerParams ap;
  const auto base = design::axis_base_controller(ap);
  for (auto structure : {design::Structure::fixed, design::Structure::variable}) {
    design::EncodingParams ep;
    ep.structure = structure;
    design::HarmonyEncoding enc(base.inputs(), ep);
    design::ControllerDesignProblem problem(base, sim::Plant::integrator(), cases, enc, design::Strategy::pref);
    const long steps = static_cast<long>(cases.size()) * cases[0].options.steps();
    Rng rng(1);
    Eigen::VectorXd z(enc.dimension());
    const auto& b = enc.bounds();
    for (int j = 0; j < z.size(); ++j) z[j] = rng.uniform(b.lower[j], b.upper[j]);
    const auto ctrl = enc.decode_controller(z, problem.adaptive_base());
    const auto table = sim::make_reference_table(ctrl, cases[0].reference, cases[0].options);
    const int n = 20000;
    auto t0 = Clock::now();
    double acc = 0;
    for (int i = 0; i < n; ++i) acc += sim::simulate(ctrl, sim::Plant::integrator(), table, cases[0].options).iae;
    const double t_sim = seconds_since(t0) / n;
    t0 = Clock::now();
    for (int i = 0; i < n; ++i) acc += enc.decode(z.data()).rule_count();
    const double t_decode = seconds_since(t0) / n;
    t0 = Clock::now();
    for (int i = 0; i < n / 10; ++i) acc += problem.evaluate_candidate(z, design::Strategy::ba).cost;
    const double t_eval = seconds_since(t0) / (n / 10);
    std::printf(
        "%s structure (d = %d, %d rules): simulation of %ld steps %.2f us (%.1f ns/step), decode %.2f us, "
        "BA evaluation over %zu references %.2f us  [%g]\n",
        design::to_string(structure).c_str(), enc.dimension(), enc.rule_count(), cases[0].options.steps(), t_sim * 1e6,
        t_sim * 1e9 / cases[0].options.steps(), t_decode * 1e6, cases.size(), t_eval * 1e6, acc);
    (void)steps;
    for (auto strategy : {design::Strategy::ba, design::Strategy::con, design::Strategy::pref}) {
      design::ControllerDesignProblem p(base, sim::Plant::integrator(), cases, enc, strategy);
      optim::DyHSParams dp;
      optim::DyHS dyhs(dp);
      double best = 1e300, total = 0;
      for (int r = 0; r < repeats; ++r) {
        t0 = Clock::now();
        const auto res = design::design_controller(p, dyhs, optim::RunOptions{static_cast<std::uint64_t>(r), 1});
        total += seconds_since(t0);
        best = std::min(best, res.cost);
      }
      std::printf("  DyHS-%s design (HMS 10, 200 iterations): %.3f s per design, best cost %.4f\n",
                  design::to_string(strategy).c_str(), total / repeats, best);
    }
  }
  return 0;
}
