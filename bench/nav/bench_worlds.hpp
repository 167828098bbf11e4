// The navigation benchmarks' worlds: BARN scenes from the data folder, and a corridor whose goal
// lies 20 m ahead behind 15 posts (mostly unseen from the start).
#pragma once

#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "harmonav/nav/world.hpp"

namespace harmonav::bench {

//! BARN scene `index` of the data folder `data` (python/harmonav/data).
inline nav::World barn_world(const std::string& data, int index) {
  char name[64];
  std::snprintf(name, sizeof name, "/barn/barn_%03d.json", index);
  return nav::load_world(data + name);
}

inline nav::World corridor() {
  std::string obstacles;
  for (int k = 0; k < 15; ++k) {
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "%s{\"shape\": \"cylinder\", \"position\": [%.17g, %.17g], \"radius\": 0.12, \"height\": 0.5}",
                  k ? ", " : "", 1.5 + 1.1 * k, 0.5 * (k % 2 ? -1.0 : 1.0));
    obstacles += buf;
  }
  return nav::world_from_json(
      "{\"format\": \"harmonav.world\", \"version\": 1, \"name\": \"corridor\", \"start\": [0.0, 0.0, 0.0], "
      "\"goal\": [20.0, 0.0], \"walls\": [[-0.5, -1.0, 25.0, -1.0], [-0.5, 1.0, 25.0, 1.0]], \"obstacles\": [" +
          obstacles + "]}",
      "corridor");
}

//! The BARN scenes `barn` (empty: 0, 60, 120, 180, 240, 299) and the corridor, with their names.
inline std::vector<std::pair<std::string, nav::World>> named_worlds(const std::string& data, std::vector<int> barn) {
  if (barn.empty()) barn = {0, 60, 120, 180, 240, 299};
  std::vector<std::pair<std::string, nav::World>> worlds;
  for (int i : barn) worlds.emplace_back("BARN " + std::to_string(i), barn_world(data, i));
  worlds.emplace_back("corridor (goal 20 m ahead)", corridor());
  return worlds;
}

}  // namespace harmonav::bench
