// Speed of the closed loop (Algorithm 1) and of one design evaluation, in C++.
//
// 1. Closed loop, the paper's configuration (2 inputs x 5 triangular MFs, supervisory
//    control and per-step adaptation on, q' = u, 1 s sampling time, a sine reference):
//    steps per second with the reference evaluated inside simulate(), on a prebuilt
//    ReferenceTable, and into a reused SimulationWorkspace.
// 2. One design evaluation: a candidate harmony through ControllerDesignProblem::evaluate
//    (what the optimisers call) on the 3 training references of the paper's protocol
//    (dt 1 s, PST 150 s in all), for each strategy and structure; and its parts.
//
// Every figure is the best of 7 rounds of the thread's CPU time (on a shared machine the
// time the thread was not running is left out; on a quiet one it is the wall-clock time).
// Usage: bench_loop [steps]
#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "../thread_time.hpp"
#include "harmonav/design/axis.hpp"
#include "harmonav/design/problem.hpp"
#include "harmonav/design/training.hpp"
#include "harmonav/nav/defaults.hpp"
#include "harmonav/rng.hpp"
#include "harmonav/sim/simulation.hpp"

using namespace harmonav;
namespace {

using bench::cpu_seconds;

volatile double g_sink = 0.0;

// Best of 7 rounds of `reps` calls: seconds per call.
template <class F>
double best_of(long reps, F&& fn) {
  fn();
  double best = 1e300;
  for (int round = 0; round < 7; ++round) {
    const double t0 = cpu_seconds();
    for (long i = 0; i < reps; ++i) fn();
    best = std::min(best, (cpu_seconds() - t0) / static_cast<double>(reps));
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  const long steps = argc > 1 ? std::atol(argv[1]) : 2000000;

  // 1. the closed loop
  design::AxisControllerParams ap;  // the paper's: 5 MFs per input, nu 0.01, supervisory on, V-bar 0.5
  const control::AdaptiveFuzzyController c = design::axis_controller(ap);
  sim::SimulationOptions o;
  o.t_final = static_cast<double>(steps);
  const sim::Reference sine = sim::Reference::sine(1.0, 0.05);
  const sim::ReferenceTable table = sim::make_reference_table(c, sine, o);
  sim::SimulationWorkspace ws;
  const double t_ref = best_of(1, [&] { g_sink = sim::simulate(c, sim::Plant::integrator(), sine, o).iae; });
  const double t_tab = best_of(1, [&] { g_sink = sim::simulate(c, sim::Plant::integrator(), table, o).iae; });
  const double t_ws = best_of(1, [&] { g_sink = sim::simulate_into(ws, c, sim::Plant::integrator(), sine, o).iae; });
  std::printf("closed loop, %ld steps (2 inputs x 5 MFs, supervisory and per-step adaptation on, q' = u, dt 1 s)\n",
              steps);
  std::printf("  simulate(), reference evaluated inside   %6.1f M steps/s\n", steps / t_ref * 1e-6);
  std::printf("  simulate(), prebuilt ReferenceTable      %6.1f M steps/s\n", steps / t_tab * 1e-6);
  std::printf("  simulate_into(), reference inside        %6.1f M steps/s\n", steps / t_ws * 1e-6);

  // 2. one design evaluation on the paper's training references
  design::TrainingPathParams tp;  // dt 1 s, 0.15 m/s
  std::vector<design::TrainingCase> cases;
  double pst = 0.0;
  for (int s = 0; s < 3; ++s) {
    const design::TrainingPath path = design::generate_training_path(tp, 1000 + s);
    design::TrainingCase tc{path.x_reference(), {}, 1.0};
    tc.options.t_final = path.duration();
    tc.options.dt = tp.dt;
    tc.options.q0 = Eigen::VectorXd::Constant(1, path.x0);
    pst += path.duration();
    cases.push_back(tc);
  }
  design::AxisControllerParams bp;
  const control::AdaptiveFuzzyController base = design::axis_base_controller(bp);
  std::printf("\none design evaluation: %zu training references, PST %.0f s, dt %.0f s\n", cases.size(), pst, tp.dt);
  for (const auto structure : {design::Structure::fixed, design::Structure::variable}) {
    design::EncodingParams ep;
    ep.structure = structure;
    const design::HarmonyEncoding enc(base.inputs(), ep);
    Rng rng(1);
    const int batch = 10;
    Eigen::MatrixXd Z(enc.dimension(), batch);
    for (int k = 0; k < batch; ++k)
      for (int j = 0; j < enc.dimension(); ++j) Z(j, k) = rng.uniform(enc.bounds().lower[j], enc.bounds().upper[j]);
    Eigen::MatrixXd W = Z;
    Eigen::VectorXd out(batch);
    for (const auto strategy : {design::Strategy::ba, design::Strategy::con, design::Strategy::pref}) {
      const design::ControllerDesignProblem problem(base, sim::Plant::integrator(), cases, enc, strategy);
      const double t = best_of(2000,
                               [&] {
                                 W = Z;
                                 problem.evaluate(W, out);
                                 g_sink = out[0];
                               }) /
                       batch;
      std::printf("  %-8s %-4s evaluate(), per candidate             %6.2f us\n", design::to_string(structure).c_str(),
                  design::to_string(strategy).c_str(), t * 1e6);
    }
    // the parts of a BA evaluation
    fuzzy::TSSystem system = enc.decode(Z.col(0).data());
    const double t_decode = best_of(200000, [&] {
      enc.decode_into(Z.col(0).data(), system);
      g_sink = system.output_gain();
    });
    const control::AdaptiveFuzzyController ctrl = enc.decode_controller(Z.col(0), base.with_adaptation([&] {
      control::AdaptationParams a = base.adaptation();
      a.enabled = false;
      return a;
    }()));
    std::vector<sim::ReferenceTable> tables;
    for (const auto& tc : cases) tables.push_back(sim::make_reference_table(ctrl, tc.reference, tc.options));
    const double t_sims = best_of(20000, [&] {
      double sum = 0.0;
      for (std::size_t k = 0; k < cases.size(); ++k)
        sum += sim::simulate_into(ws, ctrl, sim::Plant::integrator(), tables[k], cases[k].options).iae;
      g_sink = sum;
    });
    std::printf("  %-8s      decode_into                               %6.2f us\n",
                design::to_string(structure).c_str(), t_decode * 1e6);
    std::printf("  %-8s      %zu simulations (simulate_into, tables)      %6.2f us (%.1f ns per step)\n",
                design::to_string(structure).c_str(), cases.size(), t_sims * 1e6, t_sims / pst * 1e9);
  }
  return 0;
}
