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
// 3 link or camera failure, 4 time limit, 5 stopped (Ctrl-C, end of recorded frames),
// 6 the base reset during the run (--on-base-reset stop: the wheels stopped).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "harmonav/control/controller_io.hpp"
#include "harmonav/error.hpp"
#include "harmonav/io.hpp"
#include "harmonav/nav/defaults.hpp"
#include "harmonav/nav/mcap_log.hpp"
#include "harmonav/nav/pair_settings.hpp"
#include "harmonav/nav/robot_platform.hpp"
#include "harmonav/vision/camera.hpp"

using namespace harmonav;

namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) { g_stop = true; }

const char* kExitStatus =
    "exit status: 0 goal reached, 1 no path (safe stop), 2 bad arguments or files,\n"
    "             3 link or camera failure, 4 time limit, 5 stopped (Ctrl-C, end of recorded frames),\n"
    "             6 the base reset during the run (wheels stopped; --on-base-reset stop)\n";

//! Every option of the command line, as parsed (CLI11). An option not given keeps its
//! default here; `given()` tells whether it was on the command line.
struct Options {
  std::string port, source, controllers, goal;
  std::string camera, robot, planner, turns, first_step_rate, look_around, summary, mcap;
  std::string log{"navigate_cycles.csv"};
  std::string on_base_reset{nav::to_string(nav::BaseResetPolicy::stop)};
  double dt{0.0}, speed{0.0}, fraction{0.0}, time_limit{0.0}, goal_tolerance{0.2};
  int width{0}, height{0};
  bool quiet{false};
  CLI::App* app{nullptr};
  bool given(const char* name) const { return app->count(name) > 0; }
};

//! Reads `text` as a finite number into `value`; returns why it is not one ("" when it is).
std::string read_finite(const std::string& text, double& value) {
  std::size_t used = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (text.empty() || used != text.size()) return "expected a number, got '" + text + "'";
  if (!std::isfinite(value)) return "must be finite, got " + text;
  return std::string();
}

//! A floating-point value that is a finite number.
const CLI::Validator kFinite(
    [](std::string& text) {
      double v = 0.0;
      return read_finite(text, v);
    },
    "NUMBER", "finite");

//! The option table. Add an option here and it is parsed, validated and listed by --help.
void define_options(CLI::App& app, Options& o) {
  o.app = &app;
  app.description(
      "Vision-based navigation on the real robot (sect. 4.5): camera frames -> image pipeline\n"
      "(Algorithm 2) and planner -> the pair's two adaptive fuzzy controllers -> wheel commands to\n"
      "the PIC18F4550 base over its serial port; encoder counts back for the odometry (eq. 25).");
  app.footer(kExitStatus);
  app.get_formatter()->column_width(26);
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);  // the last one given wins
  app.add_option("--port", o.port,
                 "the base's serial port: /dev/ttyACM0 (USB CDC), /dev/ttyUSB0 (EUSART adapter), or the pty "
                 "printed by harmonav-fil (firmware-in-the-loop bench)")
      ->required();
  app.add_option("--source", o.source,
                 "camera index (0), device (/dev/video0), video file, or folder of images (replayed in name order)")
      ->required();
  app.add_option("--controllers", o.controllers, "controller pair file (format harmonav.controller_pair)")->required();
  app.add_option("--goal", o.goal, "goal in the start frame [m]: FORWARD,LEFT (3,0 is 3 m straight ahead)")->required();
  app.add_option("--goal-tolerance", o.goal_tolerance, "distance to the goal that counts as reached [m]")
      ->check(kFinite)
      ->capture_default_str();
  app.add_option("--camera", o.camera, "camera file (format harmonav.camera); default: the simulator's pinhole camera");
  app.add_option("--robot", o.robot,
                 "robot file (format harmonav.robot: geometry, servos, encoders, link); default: the "
                 "values of docs/robot.md");
  app.add_option("--dt", o.dt, "sampling time [s]; default: the pair's design (metadata sampling_time), else 0.1")
      ->check(kFinite);
  app.add_option("--speed", o.speed,
                 "reference speed v_ref [m/s]; default: the pair's design (metadata reference_speed), else "
                 "0.4; never above the servos' max_speed (capped with a warning)")
      ->check(kFinite);
  app.add_option("--fraction", o.fraction, "fraction of each planned path tracked before the next look (0.25)")
      ->check(kFinite);
  app.add_option("--time-limit", o.time_limit, "time limit of the run [s]")->check(kFinite);
  app.add_option("--planner", o.planner, "floor_map (default) or image (the paper's: plan in the current image)");
  app.add_option("--turns", o.turns,
                 "Algorithm 3's turns: settle (turn until the heading is reached, then straight; default) or "
                 "held (the wheel speeds held for the whole sampling step)");
  app.add_option("--first-step-rate", o.first_step_rate,
                 "on: the first step of each look feeds forward the rate of the path's first segment; off: 0; "
                 "default: as the pair's training references (its metadata), else off");
  app.add_option("--look-around", o.look_around,
                 "on (default): at the start, turn once around on the spot, looking, before planning (the guard "
                 "drives only onto floor the camera has seen); off: plan at once");
  app.add_option("--on-base-reset", o.on_base_reset,
                 "when the base resets during the run (brown-out, watchdog): stop (wheels stopped, exit 6) or "
                 "reinit (set the base up again and go on from the odometry pose, without the reset's step)")
      ->capture_default_str();
  app.add_option("--log", o.log, "CSV of every control cycle ('' for none)")->capture_default_str();
  app.add_option("--summary", o.summary, "JSON summary of the run (outcome, settings, latency), written atomically");
  app.add_option("--mcap", o.mcap,
                 "MCAP file of the run with ROS 2 messages (camera and binary images, planned and tracked paths, "
                 "odometry pose, wheel commands, encoder counts; docs/mcap.md), written during the run chunk by chunk "
                 "(a chunk a second), finished when the run ends");
  app.add_option("--width", o.width, "frame width a live camera is asked for [px]")->check(CLI::Range(1, 100000));
  app.add_option("--height", o.height, "frame height a live camera is asked for [px]")->check(CLI::Range(1, 100000));
  app.add_flag("--quiet", o.quiet, "print nothing but errors and warnings");
}

double parse_number(const std::string& flag, const std::string& text) {
  double v = 0.0;
  const std::string why = read_finite(text, v);
  if (!why.empty()) throw ConfigError(flag, why);
  return v;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))];
}

int exit_status(nav::Outcome o, bool base_reset) {
  if (base_reset) return 6;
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
  CLI::App app("harmonav-navigate", "harmonav-navigate");
  Options o;
  define_options(app, o);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::fputs(app.help().c_str(), stdout);
    return 0;
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "harmonav-navigate: %s\nRun with --help for the options.\n", e.what());
    return 2;
  }

  // ---------------------------------------------------------------- set-up (errors: status 2)
  std::unique_ptr<control::ControllerPair> pair;
  std::shared_ptr<const vision::CameraModel> camera;
  nav::RobotSetup setup;
  nav::NavConfig config;
  nav::Mission mission;
  nav::BaseResetPolicy on_base_reset = nav::BaseResetPolicy::stop;
  try {
    pair = std::make_unique<control::ControllerPair>(control::load_controller_pair(o.controllers));
    camera = o.given("--camera") ? std::shared_ptr<const vision::CameraModel>(vision::load_camera(o.camera))
                                 : nav::default_camera();
    if (o.given("--robot")) setup = nav::load_robot_setup(o.robot);
    config = nav::config_for(setup);
    // dt and v_ref of the design (the pair's metadata), unless given on the command line
    const nav::PairSettings designed = nav::apply_pair_settings(*pair, config);
    if (const std::string w = nav::robot_mismatch(designed, config); !w.empty())
      std::fprintf(stderr, "harmonav-navigate: warning: %s\n", w.c_str());
    if (o.given("--dt")) config.loop.dt = o.dt;
    if (o.given("--speed")) config.loop.speed = o.speed;
    if (o.given("--fraction")) config.track.fraction = o.fraction;
    if (o.given("--time-limit")) config.loop.time_limit = o.time_limit;
    if (o.given("--planner")) config.plan.kind = nav::planner_kind_from_string(o.planner);
    if (o.given("--turns")) config.track.turns = nav::turn_mode_from_string(o.turns);
    if (o.given("--first-step-rate")) {
      if (o.first_step_rate != "on" && o.first_step_rate != "off")
        throw ConfigError("--first-step-rate", "expected on or off, got '" + o.first_step_rate + "'");
      config.track.first_step_rate = o.first_step_rate == "on";
    }
    if (o.given("--look-around")) {
      if (o.look_around != "on" && o.look_around != "off")
        throw ConfigError("--look-around", "expected on or off, got '" + o.look_around + "'");
      config.plan.look_around = o.look_around == "on";
    }
    on_base_reset = nav::base_reset_policy_from_string(o.on_base_reset, "--on-base-reset");
    // the wheels' limits win over the pair's metadata and the command line
    for (const std::string& w : setup.cap_speeds(config)) std::fprintf(stderr, "harmonav-navigate: %s\n", w.c_str());
    config.loop.feedback = nav::Feedback::odometry;            // the real robot knows its pose from its encoders only
    if (!o.mcap.empty()) config.look.record_frames_every = 1;  // the MCAP log holds every look's images
    config.validate();
    const auto comma = o.goal.find(',');
    if (comma == std::string::npos)
      throw ConfigError("--goal", "expected FORWARD,LEFT in metres, got '" + o.goal + "'");
    mission.start = sim::Pose{0.0, 0.0, 0.0};
    mission.goal = {parse_number("--goal", o.goal.substr(0, comma)), parse_number("--goal", o.goal.substr(comma + 1))};
    mission.goal_tolerance = o.goal_tolerance;
    require_positive(mission.goal_tolerance, "--goal-tolerance");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "harmonav-navigate: %s\n", e.what());
    return 2;
  }

  std::FILE* log = nullptr;
  if (!o.log.empty() && !(log = std::fopen(o.log.c_str(), "w"))) {
    std::fprintf(stderr, "harmonav-navigate: cannot write %s\n", o.log.c_str());
    return 2;
  }

  // The MCAP log is streamed during the run: a run killed midway leaves it readable up to its last chunk.
  std::unique_ptr<nav::McapRunLog> mcap;
  if (!o.mcap.empty()) {
    try {
      mcap = std::make_unique<nav::McapRunLog>(o.mcap, /*simulated=*/false);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "harmonav-navigate: --mcap: %s\n", e.what());
      if (log) std::fclose(log);
      return 2;
    }
  }
  const auto finish_mcap = [&] {
    if (!mcap) return;
    try {
      mcap->close();
      if (!o.quiet)
        std::printf("harmonav-navigate: %llu messages to %s\n", (unsigned long long)mcap->message_count(),
                    o.mcap.c_str());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "harmonav-navigate: --mcap: %s\n", e.what());
    }
    mcap.reset();
  };

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);

  // ---------------------------------------------------------------- the run
  nav::NavResult result;
  std::vector<double> latencies;
  double v_ref = config.loop.speed;
  int base_resets = 0;
  try {
    nav::FrameSource frames(o.source, o.width, o.height);
    robot::SerialLink link(o.port, setup.link);
    nav::RobotPlatform platform(link, frames, setup, &g_stop, log, on_base_reset);
    platform.start();
    const nav::Pilot pilot(*pair, camera, config);
    v_ref = pilot.reference_speed();
    if (!o.quiet)
      std::printf("harmonav-navigate: %s -> base on %s, goal (%.2f, %.2f) m, dt %.3g s, v_ref %.3g m/s\n",
                  o.source.c_str(), o.port.c_str(), mission.goal.x(), mission.goal.y(), config.loop.dt, v_ref);
    result = pilot.run(platform, mission, mcap.get());
    latencies = platform.latencies();
    base_resets = platform.base_resets();
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "harmonav-navigate: %s\n", e.what());
    if (log) std::fclose(log);
    finish_mcap();
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "harmonav-navigate: %s\n", e.what());
    if (log) std::fclose(log);
    finish_mcap();
    return 3;
  }
  if (log) std::fclose(log);
  finish_mcap();

  const double med = percentile(latencies, 0.5), p99 = percentile(latencies, 0.99);
  if (!o.quiet)
    std::printf(
        "harmonav-navigate: %s (%s) after %.1f s, %d looks, %zu cycles, path %.2f m (odometry), "
        "frame to wheel command %.2f ms median, %.2f ms p99\n",
        nav::to_string(result.outcome).c_str(), result.message.c_str(), result.time, result.looks, result.steps.size(),
        result.path_length, 1e3 * med, 1e3 * p99);
  if (!o.summary.empty()) {
    const nlohmann::json settings{{"dt", config.loop.dt},
                                  {"speed", config.loop.speed},
                                  {"reference_speed", v_ref},
                                  {"fraction", config.track.fraction},
                                  {"time_limit", config.loop.time_limit},
                                  {"planner", nav::to_string(config.plan.kind)},
                                  {"turns", nav::to_string(config.track.turns)},
                                  {"first_step_rate", config.track.first_step_rate},
                                  {"look_around", config.plan.look_around},
                                  {"goal", {mission.goal.x(), mission.goal.y()}},
                                  {"goal_tolerance", mission.goal_tolerance},
                                  {"on_base_reset", nav::to_string(on_base_reset)},
                                  {"camera", o.camera},
                                  {"camera_size", {o.width, o.height}},
                                  {"robot", o.robot},
                                  {"wheel_base", setup.wheel_base},
                                  {"max_wheel_speed", setup.servo.max_speed},
                                  {"log", o.log},
                                  {"mcap", o.mcap}};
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
                                 {"latency_samples", latencies.size()},
                                 {"base_resets", base_resets},
                                 {"settings", settings}};
    try {
      write_text_file_atomic(o.summary, summary.dump(2) + "\n");
    } catch (const std::exception& e) {
      std::fprintf(stderr, "harmonav-navigate: %s\n", e.what());
    }
  }
  return exit_status(result.outcome, base_resets > 0 && on_base_reset == nav::BaseResetPolicy::stop);
}
