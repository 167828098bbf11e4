// Vision-based navigation in the paper's environment I from C++: a world file,
// a designed controller pair, the simulated camera, and the navigation loop
// (Algorithm 2, the planner, the two adaptive fuzzy controllers, Algorithm 3).
//
//   02_navigation [WORLD.json [PAIR.json]]
#include <cstdio>
#include <exception>

#include "harmonav/control/controller_io.hpp"
#include "harmonav/nav/defaults.hpp"
#include "harmonav/nav/world.hpp"

int main(int argc, char** argv) {
  using namespace harmonav;
  const char* world_path = argc > 1 ? argv[1] : HARMONAV_EXAMPLES_DIR "/worlds/environment_1.json";
  const char* pair_path =
      argc > 2 ? argv[2] : HARMONAV_EXAMPLES_DIR "/../python/harmonav/data/controllers/navigation/dyhs-pref-fixed.json";
  try {
    nav::Navigator navigator(nav::load_world(world_path), control::load_controller_pair(pair_path),
                             nav::default_camera(), nav::default_config());
    const nav::NavResult r = navigator.run();
    std::printf("%s: %s after %.1f s, IAE %.3f, path %.2f m, %d looks, min clearance %.3f m\n", world_path,
                nav::to_string(r.outcome).c_str(), r.time, r.iae, r.path_length, r.looks, r.min_clearance);
    return r.outcome == nav::Outcome::collision || r.outcome == nav::Outcome::error ? 1 : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "02_navigation: %s\n", e.what());
    return 2;
  }
}
