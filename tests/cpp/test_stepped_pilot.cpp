// Tests of harmonav::nav::SimulatedPlatform and SteppedPilot: the navigation loop driven from
// outside, call by call, makes exactly the run of Navigator::run. And the run's observers
// (RunObserver): every record seen once, in order, during the run; the MCAP log streamed.
#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "harmonav/error.hpp"
#include "harmonav/nav/defaults.hpp"
#include "harmonav/nav/mcap_log.hpp"
#include "harmonav/nav/navigator.hpp"
#include "harmonav/nav/pilot.hpp"
#include "harmonav/nav/simulated_platform.hpp"
#include "harmonav/nav/stepped_pilot.hpp"
#include "harmonav/nav/world.hpp"

using namespace harmonav;
using namespace harmonav::nav;
using std::chrono::milliseconds;

namespace {

World example(const std::string& name) {
  return load_world(std::string(HARMONAV_SOURCE_DIR) + "/python/harmonav/data/worlds/" + name + ".json");
}

CallAnswer state_of(const SimulatedPlatform& p) {
  CallAnswer a;
  a.time = p.time();
  a.pose = p.true_pose();
  a.path_length = p.path_length();
  a.min_clearance = p.min_clearance();
  a.collided_with = p.collided_with();
  return a;
}

//! Answers every call of `stepped` on `platform`; stops after `max_calls` calls. Returns the calls made.
long drive_from_outside(SteppedPilot& stepped, SimulatedPlatform& platform, long max_calls = -1) {
  long calls = 0;
  while (max_calls < 0 || calls < max_calls) {
    const std::optional<PlatformCall> c = stepped.next_call(milliseconds(10000));
    if (!c) ADD_FAILURE() << "no call within 10 s";
    if (!c || c->kind == PlatformCall::Kind::finished) break;
    ++calls;
    CallAnswer a;
    switch (c->kind) {
      case PlatformCall::Kind::capture:
        a.ok = platform.capture(a.frame, a.message, a.outcome);
        break;
      case PlatformCall::Kind::drive: {
        StepRecord rec;
        const DriveResult d = platform.drive(c->wheels, c->duration, rec);
        a.ok = d.ok;
        a.outcome = d.outcome;
        a.message = d.message;
        a.dp_left = d.dp_left;
        a.dp_right = d.dp_right;
        a.clearance = rec.clearance;
        break;
      }
      case PlatformCall::Kind::wait:
        EXPECT_GT(c->duration, 0.0);
        platform.wait(c->duration);
        break;
      case PlatformCall::Kind::finished:
        break;
    }
    const CallAnswer s = state_of(platform);
    a.time = s.time;
    a.pose = s.pose;
    a.path_length = s.path_length;
    a.min_clearance = s.min_clearance;
    a.collided_with = s.collided_with;
    stepped.answer(std::move(a));
  }
  return calls;
}

void expect_same_run(const NavResult& a, const NavResult& b) {
  EXPECT_EQ(a.outcome, b.outcome);
  EXPECT_EQ(a.message, b.message);
  ASSERT_EQ(a.steps.size(), b.steps.size());
  for (std::size_t i = 0; i < a.steps.size(); ++i) {
    EXPECT_EQ(a.steps[i].t, b.steps[i].t) << i;
    EXPECT_EQ(a.steps[i].pose.x, b.steps[i].pose.x) << i;
    EXPECT_EQ(a.steps[i].pose.y, b.steps[i].pose.y) << i;
    EXPECT_EQ(a.steps[i].pose.phi, b.steps[i].pose.phi) << i;
    EXPECT_EQ(a.steps[i].v_left, b.steps[i].v_left) << i;
    EXPECT_EQ(a.steps[i].v_right, b.steps[i].v_right) << i;
    EXPECT_EQ(a.steps[i].clearance, b.steps[i].clearance) << i;
  }
  EXPECT_EQ(a.looks, b.looks);
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(a.iae, b.iae);
  EXPECT_EQ(a.path_length, b.path_length);
  EXPECT_EQ(a.min_clearance, b.min_clearance);
  EXPECT_EQ(a.collided_with, b.collided_with);
}

}  // namespace

TEST(SteppedPilot, DrivenCallByCallMakesTheNavigatorsRun) {
  const World world = example("environment_1");
  NavConfig cfg = default_config(0.4);
  cfg.look.look_time = 0.3;            // waits are handed out too
  cfg.render.noise_std = 4.0;          // the frames' noise streams follow the captures, one for one
  cfg.track.turns = TurnMode::settle;  // drives shorter than dt
  const auto camera = default_camera();
  const control::ControllerPair pair = default_controller_pair();
  const NavResult direct = Navigator(world, pair, camera, cfg).run();
  ASSERT_EQ(direct.outcome, Outcome::reached_goal);

  SimulatedPlatform platform(world, camera, cfg);
  SteppedPilot stepped(std::make_shared<const Pilot>(pair, camera, cfg), world_mission(world), state_of(platform));
  const long calls = drive_from_outside(stepped, platform);
  ASSERT_TRUE(stepped.finished());
  EXPECT_GT(calls, static_cast<long>(direct.steps.size()));
  expect_same_run(stepped.result(), direct);
  EXPECT_EQ(platform.true_pose()->x, direct.steps.back().pose.x);
  EXPECT_EQ(platform.true_pose()->y, direct.steps.back().pose.y);
}

TEST(SteppedPilot, ACollisionAnsweredEndsTheRunAsTheNavigatorsDoes) {
  World world;  // an obstacle coming head-on
  world.start = {0.0, 0.0, 1.5707963267948966};
  world.goal = {0.0, 4.0};
  Obstacle mover;
  mover.position = {0.0, 3.0};
  mover.radius = 0.2;
  mover.motion.kind = MotionKind::line;
  mover.motion.to = {0.0, -1.0};
  mover.motion.speed = 0.5;
  world.obstacles.push_back(mover);
  const NavConfig cfg = default_config(0.4);
  const auto camera = default_camera();
  const control::ControllerPair pair = default_controller_pair();
  const NavResult direct = Navigator(world, pair, camera, cfg).run();
  ASSERT_EQ(direct.outcome, Outcome::collision);
  SimulatedPlatform platform(world, camera, cfg);
  SteppedPilot stepped(std::make_shared<const Pilot>(pair, camera, cfg), world_mission(world), state_of(platform));
  drive_from_outside(stepped, platform);
  expect_same_run(stepped.result(), direct);
}

TEST(SteppedPilot, CloseEndsARunWaitingForAnAnswerAsStopped) {
  const World world = example("environment_2");
  const NavConfig cfg = default_config(0.4);
  const auto camera = default_camera();
  SimulatedPlatform platform(world, camera, cfg);
  SteppedPilot stepped(std::make_shared<const Pilot>(default_controller_pair(), camera, cfg), world_mission(world),
                       state_of(platform));
  EXPECT_THROW(stepped.result(), std::logic_error);
  EXPECT_EQ(drive_from_outside(stepped, platform, 25), 25);
  const std::optional<PlatformCall> c = stepped.next_call(milliseconds(10000));
  ASSERT_TRUE(c);
  EXPECT_NE(c->kind, PlatformCall::Kind::finished);
  EXPECT_FALSE(stepped.finished());
  stepped.close();
  ASSERT_TRUE(stepped.finished());
  const NavResult r = stepped.result();
  EXPECT_EQ(r.outcome, Outcome::stopped);
  EXPECT_EQ(r.message, "the run was closed");
  EXPECT_GT(r.steps.size(), 0u);
  EXPECT_EQ(r.path_length, platform.path_length());  // the state of the last answer
  EXPECT_EQ(stepped.next_call(milliseconds(0))->kind, PlatformCall::Kind::finished);
  EXPECT_THROW(stepped.answer(CallAnswer{}), std::logic_error);
  stepped.close();  // idempotent
}

TEST(SteppedPilot, RefusesAnAnswerToNoCallAndEndsWhenDestroyedMidRun) {
  const World world = example("environment_1");
  const NavConfig cfg = default_config(0.4);
  const auto camera = default_camera();
  SimulatedPlatform platform(world, camera, cfg);
  auto stepped = std::make_unique<SteppedPilot>(std::make_shared<const Pilot>(default_controller_pair(), camera, cfg),
                                                world_mission(world), state_of(platform));
  EXPECT_THROW(stepped->answer(CallAnswer{}), std::logic_error);  // nothing handed out yet
  ASSERT_TRUE(stepped->next_call(milliseconds(10000)));
  CallAnswer a = state_of(platform);
  a.ok = platform.capture(a.frame, a.message, a.outcome);
  stepped->answer(a);
  EXPECT_THROW(stepped->answer(a), std::logic_error);  // answered already
  const auto t0 = std::chrono::steady_clock::now();
  stepped.reset();  // the run's thread ends and is joined
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(5));
}

TEST(SteppedPilot, ACaptureAnsweredWithoutAFrameEndsTheRunWithAnError) {
  const World world = example("environment_1");
  const NavConfig cfg = default_config(0.4);
  const auto camera = default_camera();
  SimulatedPlatform platform(world, camera, cfg);
  SteppedPilot stepped(std::make_shared<const Pilot>(default_controller_pair(), camera, cfg), world_mission(world),
                       state_of(platform));
  const std::optional<PlatformCall> c = stepped.next_call(milliseconds(10000));
  ASSERT_TRUE(c);
  ASSERT_EQ(c->kind, PlatformCall::Kind::capture);
  stepped.answer(state_of(platform));  // ok, but no frame
  ASSERT_EQ(stepped.next_call(milliseconds(10000))->kind, PlatformCall::Kind::finished);
  EXPECT_EQ(stepped.result().outcome, Outcome::error);
  EXPECT_EQ(stepped.result().message, "capture answered without a frame");
}

namespace {

//! Whether the file is the MCAP magic and whole records only (opcode, length, content):
//! what a streaming reader reads to the end without meeting a cut record.
bool whole_records(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  if (bytes.size() < 8 || bytes.compare(0, 8, "\x89MCAP0\r\n") != 0) return false;
  std::size_t at = 8;
  while (at < bytes.size()) {
    if (bytes.size() - at < 9) return false;
    std::uint64_t length = 0;
    std::memcpy(&length, bytes.data() + at + 1, 8);  // little-endian, as the machine
    if (length > bytes.size() - at - 9) return false;
    at += 9 + length;
  }
  return true;
}

//! Keeps what it sees with the platform's time at that moment.
class Collector : public RunObserver {
 public:
  explicit Collector(const Platform& p, RunObserver* next = nullptr) : platform_(p), next_(next) {}
  void on_look(const LookRecord& look) noexcept override {
    looks.push_back(look);
    order.push_back({look.t, platform_.time()});
    if (next_) next_->on_look(look);
  }
  void on_step(const StepRecord& step) noexcept override {
    steps.push_back(step);
    order.push_back({step.t, platform_.time()});
    if (next_) next_->on_step(step);
  }
  std::vector<LookRecord> looks;
  std::vector<StepRecord> steps;
  std::vector<std::pair<double, double>> order;  // (record's t, platform time when seen)

 private:
  const Platform& platform_;
  RunObserver* next_;
};

}  // namespace

TEST(RunObserver, SeesEveryLookAndStepOnceInOrderAsTheRunGoes) {
  const World world = example("environment_1");
  NavConfig cfg = default_config(0.4);
  cfg.look.look_time = 0.3;
  cfg.look.record_frames_every = 1;
  const auto camera = default_camera();
  const Pilot pilot(default_controller_pair(), camera, cfg);
  SimulatedPlatform plain(world, camera, cfg);
  const NavResult direct = pilot.run(plain, world_mission(world));
  ASSERT_EQ(direct.outcome, Outcome::reached_goal);

  SimulatedPlatform platform(world, camera, cfg);
  Collector seen(platform);
  const NavResult observed = pilot.run(platform, world_mission(world), &seen);
  expect_same_run(observed, direct);  // watching changes nothing
  ASSERT_EQ(seen.steps.size(), observed.steps.size());
  ASSERT_EQ(seen.looks.size(), observed.looks_log.size());
  for (std::size_t i = 0; i < seen.steps.size(); ++i) {
    EXPECT_EQ(seen.steps[i].t, observed.steps[i].t) << i;
    EXPECT_EQ(seen.steps[i].estimate.x, observed.steps[i].estimate.x) << i;
  }
  for (std::size_t i = 0; i < seen.looks.size(); ++i) {
    EXPECT_EQ(seen.looks[i].t, observed.looks_log[i].t) << i;
    EXPECT_EQ(seen.looks[i].path.size(), observed.looks_log[i].path.size()) << i;
    EXPECT_FALSE(seen.looks[i].frame.empty()) << i;
  }
  // in time order, and each record seen by the next call at the latest (a step, a look's wait)
  int at_the_end = 0;
  for (std::size_t i = 0; i < seen.order.size(); ++i) {
    const auto [t, when] = seen.order[i];
    if (i > 0) EXPECT_LE(seen.order[i - 1].first, t) << i;
    if (when >= observed.time - 1e-9)
      ++at_the_end;
    else
      EXPECT_LE(when, t + cfg.loop.dt + cfg.look.look_time + 1e-9) << i;
  }
  EXPECT_LE(at_the_end, 2);  // only the last step (and a last look) wait for the run's end
}

TEST(RunObserver, TheMcapLogIsStreamedChunkByChunkDuringTheRun) {
  const World world = example("environment_1");
  NavConfig cfg = default_config(0.4);
  cfg.look.record_frames_every = 0;  // no images: chunks of a few kB, smaller than stdio's buffer
  const auto camera = default_camera();
  const Pilot pilot(default_controller_pair(), camera, cfg);
  const std::string path = ::testing::TempDir() + "streamed.mcap";
  SimulatedPlatform platform(world, camera, cfg);
  McapRunLog log(path, /*simulated=*/true);

  //! The file's size on the disk at each step.
  class Sizes : public RunObserver {
   public:
    Sizes(McapRunLog& log, const std::string& path) : log_(log), path_(path) {}
    void on_look(const LookRecord& look) noexcept override { log_.on_look(look); }
    void on_step(const StepRecord& step) noexcept override {
      log_.on_step(step);
      sizes.push_back({step.t, std::filesystem::file_size(path_)});
      whole.push_back(whole_records(path_));
    }
    std::vector<std::pair<double, std::uintmax_t>> sizes;
    std::vector<bool> whole;

   private:
    McapRunLog& log_;
    std::string path_;
  } sizes(log, path);

  const NavResult r = pilot.run(platform, world_mission(world), &sizes);
  ASSERT_EQ(r.outcome, Outcome::reached_goal);
  ASSERT_GT(r.time, 5.0);
  EXPECT_TRUE(log.error().empty()) << log.error();
  const std::uintmax_t opened = sizes.sizes.front().second;  // magic, header, schemas, channels
  int grew = 0;
  for (std::size_t i = 1; i < sizes.sizes.size(); ++i) {
    EXPECT_GE(sizes.sizes[i].second, sizes.sizes[i - 1].second);
    if (sizes.sizes[i].second > sizes.sizes[i - 1].second) {
      ++grew;
      EXPECT_TRUE(sizes.whole[i]) << "a chunk cut at t = " << sizes.sizes[i].first;
      EXPECT_LE(sizes.sizes[i].first, sizes.sizes[i - 1].first + 1.0 + cfg.loop.dt + 1e-9);
    }
  }
  EXPECT_GE(grew, static_cast<int>(r.time) - 2);  // about one chunk a second of the run
  EXPECT_GT(sizes.sizes.back().second, opened);
  const std::uintmax_t before_close = std::filesystem::file_size(path);
  log.close();
  EXPECT_GT(std::filesystem::file_size(path), before_close);  // the open chunk, the summary, the footer
  std::filesystem::remove(path);
}

TEST(RunObserver, AnMcapWriteErrorStopsTheLoggingNotTheRun) {
  const World world = example("environment_1");
  const NavConfig cfg = default_config(0.4);
  const auto camera = default_camera();
  const Pilot pilot(default_controller_pair(), camera, cfg);
  SimulatedPlatform platform(world, camera, cfg);
  McapRunLog log("/dev/full", /*simulated=*/true);  // every write fails: no space left
  const NavResult r = pilot.run(platform, world_mission(world), &log);
  EXPECT_EQ(r.outcome, Outcome::reached_goal);
  EXPECT_NE(log.error().find("/dev/full"), std::string::npos) << log.error();
  try {
    log.close();
    FAIL() << "close() reports the error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("logging stopped"), std::string::npos) << e.what();
  }
}
