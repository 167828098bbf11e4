// harmonav-navigate: vision-based navigation on the real robot (sect. 4.5).
//
// Camera frames (a device, a video file or a folder of images replayed) go
// through the image pipeline (Algorithm 2) and the planner; the two adaptive
// fuzzy controllers of the controller file track a fraction of each planned
// path; wheel commands go to the PIC18F4550 base over its serial port and the
// encoder counts come back for the odometry (eq. 25). A CSV line is written for
// every control cycle. Ctrl-C, a lost link or "no path" end the run with the
// wheels stopped.
//
// Exit status: 0 goal reached, 1 no path (safe stop), 2 bad arguments or files,
// 3 link or camera failure, 4 time limit, 5 stopped (Ctrl-C, end of recorded frames).
#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "harmonav/control/controller_io.hpp"
#include "harmonav/error.hpp"
#include "harmonav/io.hpp"
#include "harmonav/nav/defaults.hpp"
#include "harmonav/nav/pair_settings.hpp"
#include "harmonav/nav/robot_platform.hpp"
#include "harmonav/vision/camera.hpp"

using namespace harmonav;

namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) { g_stop = true; }

const char* kUsage =
    "usage: harmonav-navigate --port PORT --source SOURCE --controllers PAIR.json --goal FORWARD,LEFT\n"
    "                         [--camera CAMERA.json] [--robot ROBOT.json] [--dt S] [--speed M/S]\n"
    "                         [--fraction F] [--time-limit S] [--planner floor_map|image]\n"
    "                         [--turns settle|held] [--first-step-rate on|off]\n"
    "                         [--goal-tolerance M] [--log CYCLES.csv] [--summary SUMMARY.json]\n"
    "                         [--width PX --height PX] [--quiet]\n"
    "\n"
    "  --port         the base's serial port: /dev/ttyACM0 (USB CDC), /dev/ttyUSB0 (EUSART adapter),\n"
    "                 or the pty printed by harmonav-fil (firmware-in-the-loop bench)\n"
    "  --source       camera index (0), device (/dev/video0), video file, or folder of images (replay)\n"
    "  --controllers  controller pair file (format harmonav.controller_pair)\n"
    "  --goal         goal in the start frame [m]: FORWARD,LEFT (e.g. 3,0 is 3 m straight ahead)\n"
    "  --goal-tolerance  distance to the goal that counts as reached [m] (default 0.2)\n"
    "  --camera       camera file (format harmonav.camera); default: the simulator's pinhole camera\n"
    "  --robot        robot file (format harmonav.robot: geometry, servos, encoders, link)\n"
    "  --log          CSV of every control cycle (default: navigate_cycles.csv; '' for none)\n"
    "  --turns        Algorithm 3's turns: settle (turn until the heading is reached, then straight;\n"
    "                 default) or held (the wheel speeds held for the whole sampling step)\n"
    "  --first-step-rate  on: the first step of each look feeds forward the rate of the path's first\n"
    "                 segment; off: 0 (the hold before the path starts); default: as the pair's\n"
    "                 training references (its metadata), else off\n"
    "  --dt, --speed  sampling time [s] and reference speed [m/s]; default: what the pair was designed\n"
    "                 for (its metadata sampling_time, reference_speed), else the simulator's defaults\n"
    "\n"
    "exit status: 0 goal reached, 1 no path (safe stop), 2 bad arguments or files,\n"
    "             3 link or camera failure, 4 time limit, 5 stopped (Ctrl-C, end of recorded frames)\n";

double parse_number(const std::string& flag, const std::string& text) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || text.empty()) throw ConfigError(flag, "expected a number, got '" + text + "'");
  require_finite(v, flag);
  return v;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))];
}

int exit_status(nav::Outcome o) {
  switch (o) {
    case nav::Outcome::reached_goal:
      return 0;
    case nav::Outcome::no_path:
      return 1;
    case nav::Outcome::timeout:
      return 4;
    case nav::Outcome::stopped:
      return 5;
    default:
      return 3;
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::map<std::string, std::string> opt;
  bool quiet = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help") {
      std::fputs(kUsage, stdout);
      return 0;
    }
    if (a == "--quiet") {
      quiet = true;
      continue;
    }
    static const char* known[] = {"--port",    "--source", "--controllers",     "--goal",     "--camera",
                                  "--robot",   "--dt",     "--speed",           "--fraction", "--time-limit",
                                  "--planner", "--turns",  "--first-step-rate", "--log",      "--summary",
                                  "--width",   "--height"};
    if (std::find(std::begin(known), std::end(known), a) == std::end(known) || i + 1 >= argc) {
      std::fprintf(stderr, "harmonav-navigate: %s '%s'\n%s", i + 1 >= argc ? "missing value for" : "unknown option",
                   a.c_str(), kUsage);
      return 2;
    }
    opt[a] = argv[++i];
  }
  for (const char* required : {"--port", "--source", "--controllers", "--goal"})
    if (!opt.count(required)) {
      std::fprintf(stderr, "harmonav-navigate: %s is required\n%s", required, kUsage);
      return 2;
    }

  // ---------------------------------------------------------------- set-up (errors: status 2)
  std::unique_ptr<control::ControllerPair> pair;
  std::shared_ptr<const vision::CameraModel> camera;
  nav::RobotSetup setup;
  nav::NavConfig config;
  nav::Mission mission;
  try {
    pair = std::make_unique<control::ControllerPair>(control::load_controller_pair(opt["--controllers"]));
    camera = opt.count("--camera") ? std::shared_ptr<const vision::CameraModel>(vision::load_camera(opt["--camera"]))
                                   : nav::default_camera();
    if (opt.count("--robot")) setup = nav::load_robot_setup(opt["--robot"]);
    config = nav::config_for(setup);
    // dt and v_ref of the design (the pair's metadata), unless given on the command line
    const nav::PairSettings designed = nav::apply_pair_settings(*pair, config.loop);
    if (const std::string w = nav::robot_mismatch(designed, config); !w.empty() && !quiet)
      std::fprintf(stderr, "harmonav-navigate: warning: %s\n", w.c_str());
    if (opt.count("--dt")) config.loop.dt = parse_number("--dt", opt["--dt"]);
    if (opt.count("--speed")) config.loop.speed = parse_number("--speed", opt["--speed"]);
    if (opt.count("--fraction")) config.loop.track_fraction = parse_number("--fraction", opt["--fraction"]);
    if (opt.count("--time-limit")) config.loop.time_limit = parse_number("--time-limit", opt["--time-limit"]);
    if (opt.count("--planner")) config.loop.planner = nav::planner_kind_from_string(opt["--planner"]);
    if (opt.count("--turns")) config.loop.turns = nav::turn_mode_from_string(opt["--turns"]);
    if (opt.count("--first-step-rate")) {
      const std::string v = opt["--first-step-rate"];
      if (v != "on" && v != "off") throw ConfigError("--first-step-rate", "expected on or off, got '" + v + "'");
      config.loop.first_step_rate = v == "on";
    }
    config.loop.feedback = nav::Feedback::odometry;  // the real robot knows its pose from its encoders only
    config.validate();
    const std::string goal = opt["--goal"];
    const auto comma = goal.find(',');
    if (comma == std::string::npos) throw ConfigError("--goal", "expected FORWARD,LEFT in metres, got '" + goal + "'");
    mission.start = sim::Pose{0.0, 0.0, 0.0};
    mission.goal = {parse_number("--goal", goal.substr(0, comma)), parse_number("--goal", goal.substr(comma + 1))};
    mission.goal_tolerance = 0.2;
    if (opt.count("--goal-tolerance")) {
      mission.goal_tolerance = parse_number("--goal-tolerance", opt["--goal-tolerance"]);
      require_positive(mission.goal_tolerance, "--goal-tolerance");
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "harmonav-navigate: %s\n", e.what());
    return 2;
  }

  std::FILE* log = nullptr;
  const std::string log_path = opt.count("--log") ? opt["--log"] : "navigate_cycles.csv";
  if (!log_path.empty() && !(log = std::fopen(log_path.c_str(), "w"))) {
    std::fprintf(stderr, "harmonav-navigate: cannot write %s\n", log_path.c_str());
    return 2;
  }

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);

  // ---------------------------------------------------------------- the run
  nav::NavResult result;
  std::vector<double> latencies;
  try {
    nav::FrameSource frames(opt["--source"], opt.count("--width") ? std::atoi(opt["--width"].c_str()) : 0,
                            opt.count("--height") ? std::atoi(opt["--height"].c_str()) : 0);
    robot::SerialLink link(opt["--port"], setup.link);
    nav::RobotPlatform platform(link, frames, setup, &g_stop, log);
    platform.start();
    const nav::Pilot pilot(*pair, camera, config);
    if (!quiet)
      std::printf("harmonav-navigate: %s -> base on %s, goal (%.2f, %.2f) m, dt %.3g s, v_ref %.3g m/s\n",
                  opt["--source"].c_str(), opt["--port"].c_str(), mission.goal.x(), mission.goal.y(), config.loop.dt,
                  pilot.reference_speed());
    result = pilot.run(platform, mission);
    latencies = platform.latencies();
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "harmonav-navigate: %s\n", e.what());
    if (log) std::fclose(log);
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "harmonav-navigate: %s\n", e.what());
    if (log) std::fclose(log);
    return 3;
  }
  if (log) std::fclose(log);

  const double med = percentile(latencies, 0.5), p99 = percentile(latencies, 0.99);
  if (!quiet)
    std::printf(
        "harmonav-navigate: %s (%s) after %.1f s, %d looks, %zu cycles, path %.2f m (odometry), "
        "frame to wheel command %.2f ms median, %.2f ms p99\n",
        nav::to_string(result.outcome).c_str(), result.message.c_str(), result.time, result.looks, result.steps.size(),
        result.path_length, 1e3 * med, 1e3 * p99);
  if (opt.count("--summary")) {
    const nlohmann::json summary{{"outcome", nav::to_string(result.outcome)},
                                 {"message", result.message},
                                 {"time", result.time},
                                 {"looks", result.looks},
                                 {"cycles", result.steps.size()},
                                 {"path_length", result.path_length},
                                 {"iae", result.iae},
                                 {"reference_speed", result.reference_speed},
                                 {"latency_median", med},
                                 {"latency_p99", p99},
                                 {"latency_samples", latencies.size()}};
    try {
      write_text_file_atomic(opt["--summary"], summary.dump(2) + "\n");
    } catch (const std::exception& e) {
      std::fprintf(stderr, "harmonav-navigate: %s\n", e.what());
    }
  }
  return exit_status(result.outcome);
}
