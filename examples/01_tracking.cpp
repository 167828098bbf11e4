// Track a sine with the adaptive fuzzy controller on one robot axis (eq. 23),
// from C++: load a controller file, simulate (Algorithm 1), print the IAE (eq. 11).
//
//   01_tracking [examples/controllers/axis.json]
#include <cstdio>
#include <exception>

#include "harmonav/control/controller_io.hpp"
#include "harmonav/sim/simulation.hpp"

int main(int argc, char** argv) {
  using namespace harmonav;
  const char* path = argc > 1 ? argv[1] : HARMONAV_EXAMPLES_DIR "/controllers/axis.json";
  try {
    const control::AdaptiveFuzzyController c = control::load_controller(path);
    // start from a poor controller (all singletons halved) and let eq. 9 learn, with nu = 1
    control::AdaptationParams learn = c.adaptation();
    learn.gain = 1.0;
    const auto poor = c.with_singletons(0.5 * c.fuzzy().singletons()).with_adaptation(learn);
    const sim::Reference reference = sim::Reference::multisine({1.0, 0.4}, {0.05, 0.21});
    sim::SimulationOptions options;
    options.t_final = 200.0;
    options.dt = 1.0;
    control::AdaptationParams off = poor.adaptation();
    off.enabled = false;
    const auto fixed = sim::simulate(poor.with_adaptation(off), sim::Plant::integrator(), reference, options);
    const auto adapted = sim::simulate(poor, sim::Plant::integrator(), reference, options);
    std::printf("IAE without adaptation: %.4f\n", fixed.iae);
    std::printf("IAE with adaptation:    %.4f\n", adapted.iae);
    return adapted.iae < fixed.iae ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "01_tracking: %s\n", e.what());
    return 2;
  }
}
