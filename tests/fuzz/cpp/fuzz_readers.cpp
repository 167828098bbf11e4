// libFuzzer target (tools/run-sanitizers): every C++ file reader, built with
// AddressSanitizer and UndefinedBehaviorSanitizer. The first byte picks the
// reader; an input may only be refused with ConfigError.
#include <cstddef>
#include <cstdint>
#include <string>

#include "harmonav/control/controller_io.hpp"
#include "harmonav/error.hpp"
#include "harmonav/json.hpp"
#include "harmonav/nav/pair_settings.hpp"
#include "harmonav/nav/robot_platform.hpp"
#include "harmonav/nav/world.hpp"
#include "harmonav/vision/camera.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace harmonav;
  if (size == 0) return 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    switch (data[0] % 7) {
      case 0:
        control::controller_to_json(control::controller_from_json(text, "c.json"));
        break;
      case 1:
        control::controller_pair_to_json(control::controller_pair_from_json(text, "pair.json"));
        break;
      case 2:
        nav::world_to_json(nav::world_from_json(text, "w.json"));
        break;
      case 3:
        vision::camera_from_json(text, "cam.json")->to_json();
        break;
      case 4:
        nav::robot_setup_to_json(nav::robot_setup_from_json(text, "robot.json"));
        break;
      case 5:
        nav::settings_from_metadata(text);
        break;
      default:
        json::parse(text, "x.json").dump();
        break;
    }
  } catch (const ConfigError&) {
    // the expected answer to most inputs
  }
  return 0;
}
