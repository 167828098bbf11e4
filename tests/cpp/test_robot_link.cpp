// harmonav::robot::SerialLink and harmonav::protocol: the host end of the wire
// protocol, against scripted peers on a pseudo-terminal and against the
// firmware-in-the-loop bench (the firmware's own request handling).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <pty.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <functional>
#include <thread>

#include <opencv2/imgcodecs.hpp>

#include "harmonav/error.hpp"
#include "harmonav/io.hpp"
#include "harmonav/nav/defaults.hpp"
#include "harmonav/nav/robot_platform.hpp"
#include "harmonav/protocol/protocol.hpp"
#include "harmonav/robot/serial_link.hpp"

using namespace harmonav;
using namespace harmonav::robot;
namespace nav = harmonav::nav;
using protocol::Frame;

namespace {

//! A scripted base on the master side of a pty: for each request frame,
//! `respond` returns the bytes to send back.
class FakeBase {
 public:
  using Respond = std::function<std::string(const Frame& request, int index)>;

  explicit FakeBase(Respond respond) : respond_(std::move(respond)) {
    int slave = -1;
    if (::openpty(&master_, &slave, nullptr, nullptr, nullptr) != 0) throw std::runtime_error("openpty failed");
    path_ = ::ttyname(slave);
    ::close(slave);
    ::fcntl(master_, F_SETFL, ::fcntl(master_, F_GETFL) | O_NONBLOCK);
    thread_ = std::thread([this] { serve(); });
  }
  ~FakeBase() {
    running_ = false;
    thread_.join();
    if (master_ >= 0) ::close(master_);
  }
  const std::string& path() const { return path_; }
  int requests() const { return count_; }
  //! Closes the master side: the port "vanishes" for the link.
  void vanish() {
    running_ = false;
    thread_.join();
    ::close(master_);
    master_ = -1;
    thread_ = std::thread([] {});
  }

 private:
  void serve() {
    protocol::Parser parser;
    Frame f{};
    while (running_) {
      std::uint8_t buf[64];
      pollfd p{master_, POLLIN, 0};
      if (::poll(&p, 1, 5) <= 0) continue;
      const ssize_t n = ::read(master_, buf, sizeof buf);
      if (n <= 0) {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
        continue;
      }
      for (ssize_t i = 0; i < n; ++i) {
        parser.push(buf[i]);
        while (parser.next(f)) {
          const std::string reply = respond_(f, count_++);
          if (!reply.empty()) (void)!::write(master_, reply.data(), reply.size());
        }
      }
    }
  }

  Respond respond_;
  int master_{-1};
  std::string path_;
  std::atomic<bool> running_{true};
  std::atomic<int> count_{0};
  std::thread thread_;
};

std::string bytes(const protocol::Bytes& b) { return std::string(b.begin(), b.end()); }

std::string reply(std::uint8_t type, std::uint8_t seq, std::initializer_list<std::uint8_t> payload = {}) {
  std::vector<std::uint8_t> p(payload);
  return bytes(protocol::encode(static_cast<protocol::Type>(type), seq, p.data(), static_cast<std::uint8_t>(p.size())));
}

std::string version_reply(std::uint8_t seq, std::uint16_t boot = 0x0102) {
  return reply(HMV_MSG_VERSION, seq,
               {HMV_PROTOCOL_VERSION, 2, 3, HMV_TRANSPORT_UART, static_cast<std::uint8_t>(boot & 0xFF),
                static_cast<std::uint8_t>(boot >> 8)});
}

std::string encoders_reply(std::uint8_t seq, std::int32_t left, std::uint16_t boot) {
  hmv_encoders_t e{left, left, 1000u, boot};
  protocol::Bytes b;
  b.size = hmv_encode_encoders(b.data.data(), static_cast<std::uint8_t>(b.data.size()), seq, &e);
  return bytes(b);
}

// The next request fails as a vanished port, not as a timeout.
void expect_vanished(SerialLink& link) {
  try {
    link.ping();
    FAIL() << "the request went through";
  } catch (const LinkTimeout&) {
    FAIL() << "a vanished port must not look like a timeout";
  } catch (const LinkError& e) {
    EXPECT_NE(std::string(e.what()).find("vanished"), std::string::npos) << e.what();
  }
}

SerialLinkParams fast() {
  SerialLinkParams p;
  p.reply_timeout = 0.05;
  p.retries = 2;
  return p;
}

}  // namespace

TEST(Protocol, EncodesAndParsesTheFirmwaresFrames) {
  const auto f = protocol::encode_set_speed(7, -120, 250);
  ASSERT_EQ(f.size, HMV_FRAME_SIZE(4));
  EXPECT_EQ(f.data[0], HMV_SOF);
  protocol::Parser p;
  Frame out{};
  for (std::uint8_t b : {0x00, 0xA5, 0x30})  // noise, a false start (LEN 48 > HMV_MAX_PAYLOAD)
    p.push(b);
  for (const std::uint8_t* b = f.begin(); b != f.end(); ++b) p.push(*b);
  ASSERT_TRUE(p.next(out));
  hmv_speed_t s{};
  ASSERT_EQ(hmv_decode_set_speed(&out, &s), HMV_ERR_NONE);
  EXPECT_EQ(out.seq, 7);
  EXPECT_EQ(s.left, -120);
  EXPECT_EQ(s.right, 250);
  EXPECT_GT(p.stats().bytes_skipped, 0u);
  EXPECT_EQ(protocol::type_name(HMV_MSG_GET_ENCODERS), "GET_ENCODERS");
  EXPECT_EQ(protocol::error_name(HMV_ERR_RANGE), "RANGE");
}

TEST(SerialLink, RequestAndReplyThroughNoise) {
  FakeBase base([](const Frame& req, int) {
    // garbage, a corrupted copy of the reply, then the reply itself
    std::string good = req.type == HMV_MSG_PING ? version_reply(req.seq) : reply(HMV_MSG_ACK, req.seq, {req.type});
    std::string bad = good;
    bad[bad.size() - 1] ^= 0x5A;
    return std::string("\x01\xA5\x03\xFF", 4) + bad + good;
  });
  SerialLink link(base.path(), fast());
  const auto v = link.ping();
  EXPECT_EQ(v.protocol, HMV_PROTOCOL_VERSION);
  EXPECT_EQ(v.boot_id, 0x0102);
  EXPECT_EQ(v.fw_major, 2);
  link.set_speed(100, -100);
  link.stop();
  EXPECT_EQ(link.stats().requests, 3u);
  EXPECT_EQ(link.stats().retries, 0u);
  EXPECT_GE(link.stats().parser.crc_errors, 3u);
}

TEST(SerialLink, RetriesAfterALostReplyThenTimesOut) {
  // the first reply is lost; then the base answers once, then never again
  FakeBase base([](const Frame& req, int index) {
    if (index == 1) return version_reply(req.seq);
    return std::string();
  });
  SerialLink link(base.path(), fast());
  EXPECT_EQ(link.ping().protocol, HMV_PROTOCOL_VERSION);
  EXPECT_EQ(link.stats().retries, 1u);
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_THROW(link.ping(), LinkTimeout);
  const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_GT(waited, 3 * 0.05 * 0.9);  // three tries of 50 ms
  EXPECT_LT(waited, 1.0);
  EXPECT_EQ(base.requests(), 5);
}

TEST(SerialLink, IgnoresStaleRepliesAndReportsBaseErrors) {
  FakeBase base([](const Frame& req, int) {
    if (req.type == HMV_MSG_SET_SPEED) return reply(HMV_MSG_ERROR, req.seq, {HMV_ERR_POWER_OFF, HMV_MSG_SET_SPEED});
    // a late reply to an older request comes first
    return version_reply(static_cast<std::uint8_t>(req.seq - 1)) + version_reply(req.seq);
  });
  SerialLink link(base.path(), fast());
  link.ping();
  EXPECT_EQ(link.stats().stale, 1u);
  try {
    link.set_speed(10, 10);
    FAIL();
  } catch (const BaseError& e) {
    EXPECT_EQ(e.code(), HMV_ERR_POWER_OFF);
    EXPECT_NE(std::string(e.what()).find("POWER_OFF"), std::string::npos);
  }
  EXPECT_THROW(link.set_speed(600, 0), ConfigError);
  EXPECT_THROW(link.set_timeout(5), ConfigError);
}

TEST(SerialLink, ABaseResetIsNamedOnceAndTheLinkGoesOn) {
  // boot 7 until the third request, then boot 8 (the base reset in between)
  FakeBase base([](const Frame& req, int index) {
    const std::uint16_t boot = index < 2 ? 7 : 8;
    if (req.type == HMV_MSG_PING) return version_reply(req.seq, boot);
    return encoders_reply(req.seq, index < 2 ? 1020 : 3, boot);
  });
  SerialLink link(base.path(), fast());
  link.ping();
  EXPECT_EQ(link.encoders().left, 1020);
  try {
    link.encoders();
    FAIL() << "the reset went unnoticed";
  } catch (const BaseReset& e) {
    EXPECT_EQ(e.previous_boot(), 7);
    EXPECT_EQ(e.current_boot(), 8);
    EXPECT_NE(std::string(e.what()).find("reset"), std::string::npos);
  }
  EXPECT_EQ(link.encoders().left, 3);  // the new boot is the current one now
  EXPECT_EQ(link.stats().resets, 1u);
  EXPECT_EQ(*link.boot_id(), 8);
}

TEST(SerialLink, FramesAfterTheReplyAreKeptForTheNextRequest) {
  // each reply comes with the reply to the next request in the same write
  FakeBase base([](const Frame& req, int index) {
    if (index == 0) return version_reply(req.seq) + version_reply(static_cast<std::uint8_t>(req.seq + 1));
    return std::string();  // silent afterwards
  });
  SerialLink link(base.path(), fast());
  link.ping();
  EXPECT_EQ(link.ping().protocol, HMV_PROTOCOL_VERSION);  // answered from the kept bytes
  EXPECT_EQ(link.stats().retries, 0u);
}

TEST(SerialLink, ThePortIsOpenedExclusively) {
  FakeBase base([](const Frame& req, int) { return version_reply(req.seq); });
  SerialLink link(base.path(), fast());
  try {
    SerialLink second(base.path(), fast());
    FAIL() << "a second link opened the port";
  } catch (const LinkError& e) {
    EXPECT_NE(std::string(e.what()).find("in use"), std::string::npos) << e.what();
  }
  link.ping();
}

TEST(SerialLink, AVanishedPortIsAClearError) {
  FakeBase base([](const Frame& req, int) { return version_reply(req.seq); });
  SerialLink link(base.path(), fast());
  link.ping();
  base.vanish();
  expect_vanished(link);
  EXPECT_THROW(SerialLink("/dev/does-not-exist", fast()), LinkError);
  EXPECT_THROW(SerialLink("/etc/hostname", fast()), LinkError);  // not a serial port
}

#ifdef HARMONAV_FIL
// The firmware's own request handling, wheel model and encoder counting on a pty.
class FirmwareInTheLoop : public ::testing::Test {
 protected:
  void SetUp() override {
    int out[2];
    ASSERT_EQ(::pipe(out), 0);
    pid_ = ::fork();
    if (pid_ == 0) {
      ::dup2(out[1], 1);
      ::close(out[0]);
      ::execl(HARMONAV_FIL, HARMONAV_FIL, "--speedup", "4", nullptr);
      ::_exit(127);
    }
    ::close(out[1]);
    char line[256] = {0};
    std::size_t n = 0;
    while (n + 1 < sizeof line && ::read(out[0], line + n, 1) == 1 && line[n] != '\n') ++n;
    line[n] = 0;
    ::close(out[0]);
    path_ = line;
    ASSERT_FALSE(path_.empty());
  }
  void TearDown() override {
    if (pid_ > 0) {
      ::kill(pid_, SIGTERM);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  pid_t pid_{-1};
  std::string path_;
};

TEST_F(FirmwareInTheLoop, DrivesTheWheelsAndCountsTheEncoders) {
  SerialLink link(path_);
  EXPECT_EQ(link.ping().protocol, HMV_PROTOCOL_VERSION);
  link.reset_encoders();
  link.set_timeout(2000);
  link.servo_power(true);
  link.set_speed(200, 200);                                     // full speed ahead: 50 rev/min, 4 pulses a turn
  std::this_thread::sleep_for(std::chrono::milliseconds(800));  // 3.2 s of bench time
  const auto e1 = link.encoders();
  EXPECT_GT(e1.left, 4);
  EXPECT_GT(e1.right, 4);
  link.set_speed(-200, 200);  // turn on the spot: the left count goes down
  std::this_thread::sleep_for(std::chrono::milliseconds(800));
  const auto e2 = link.encoders();
  EXPECT_LT(e2.left, e1.left);
  EXPECT_GT(e2.right, e1.right);
  EXPECT_GT(e2.timestamp_us, e1.timestamp_us);
  link.stop();
  const auto s = link.status();
  EXPECT_EQ(s.speed_left, 0);
  EXPECT_TRUE(s.flags & HMV_STATUS_SERVO_POWER);
}

TEST_F(FirmwareInTheLoop, TheCommandTimeoutStopsTheWheels) {
  SerialLink link(path_);
  link.servo_power(true);
  link.set_timeout(100);
  link.set_speed(150, 150);
  std::this_thread::sleep_for(std::chrono::milliseconds(150));  // 0.6 s of bench time, no command
  const auto s = link.status();
  EXPECT_TRUE(s.flags & HMV_STATUS_TIMED_OUT);
  EXPECT_EQ(s.speed_left, 0);
  EXPECT_EQ(s.speed_right, 0);
  EXPECT_GE(s.timeouts, 1);
}

TEST_F(FirmwareInTheLoop, AKilledBenchIsAVanishedPort) {
  SerialLink link(path_);
  link.ping();
  ::kill(pid_, SIGKILL);
  ::waitpid(pid_, nullptr, 0);
  pid_ = -1;
  expect_vanished(link);
}
#endif

// ------------------------------------------------------------------ servos, robot file, frame sources

TEST(Servo, WheelSpeedToPulseOffsetAndBack) {
  const ServoCalibration s;  // 0.18326 m/s at 200 us, dead band 20 us
  EXPECT_EQ(s.offset_for(0.0), 0);
  EXPECT_EQ(s.offset_for(s.max_speed), 200);
  EXPECT_EQ(s.offset_for(-s.max_speed), -200);
  EXPECT_EQ(s.offset_for(10.0), 200);  // clamped
  EXPECT_EQ(s.offset_for(0.5 * s.max_speed), 110);
  EXPECT_EQ(s.offset_for(NAN), 0);
  for (int us : {25, 60, 110, 199, -150}) EXPECT_EQ(s.offset_for(s.speed_for(us)), us);
  EXPECT_EQ(s.speed_for(15), 0.0);
  ServoCalibration bad;
  bad.deadband_us = 300;
  EXPECT_THROW(bad.validate(), ConfigError);
}

TEST(RobotFile, RoundTripAndBadValues) {
  nav::RobotSetup s;
  s.wheel_base = 0.25;
  s.pulses_per_turn = 8;
  s.servo.max_speed = 0.3;
  const nav::RobotSetup back = nav::robot_setup_from_json(nav::robot_setup_to_json(s));
  EXPECT_EQ(back.wheel_base, 0.25);
  EXPECT_EQ(back.pulses_per_turn, 8);
  EXPECT_EQ(back.servo.max_speed, 0.3);
  nav::NavConfig c = nav::default_config();
  back.apply(c);
  EXPECT_EQ(c.odometry.pulses_per_turn, 8);
  EXPECT_LE(c.loop.speed, 0.3);
  auto rejected = [](const std::string& text, const std::string& field) {
    try {
      nav::robot_setup_from_json(text, "robot.json");
      ADD_FAILURE() << text;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.field(), field) << e.what();
      EXPECT_EQ(e.source(), "robot.json");
    }
  };
  rejected(R"({"format": "harmonav.robot", "version": 2})", "version");
  rejected(R"({"format": "harmonav.robot", "version": 1, "wheel_base": -1})", "wheel_base");
  rejected(R"({"format": "harmonav.robot", "version": 1, "servo": {"max_speed": "fast"}})", "servo.max_speed");
  rejected(R"({"format": "harmonav.robot", "version": 1, "servo": {"deadband_us": 250}})", "servo.deadband_us");
  rejected(R"({"format": "harmonav.robot", "version": 1, "link": {"retries": -3}})", "link.retries");
  rejected(R"({"format": "harmonav.robot", "version": 1, "wheelbase": 0.3})", "wheelbase");
  rejected(R"({"format": "harmonav.robot", "version": 1, )", "(file)");
}

TEST(FrameSource, ReplaysAFolderInNameOrder) {
  const std::string dir = ::testing::TempDir() + "/harmonav_frames";
  std::system(("rm -rf " + dir + " && mkdir -p " + dir).c_str());
  for (int i : {2, 0, 1}) {
    cv::Mat img(24, 32, CV_8UC3, cv::Scalar(10 * i, 0, 0));
    cv::imwrite(dir + "/f" + std::to_string(i) + ".png", img);
  }
  write_text_file_atomic(dir + "/notes.txt", "not an image");
  nav::FrameSource src(dir);
  EXPECT_FALSE(src.live());
  cv::Mat f;
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(src.read(f));
    EXPECT_EQ(f.at<cv::Vec3b>(0, 0)[0], 10 * i);
  }
  EXPECT_FALSE(src.read(f));
  EXPECT_EQ(src.frames_read(), 3u);
  EXPECT_THROW(nav::FrameSource("/nonexistent/video.avi"), ConfigError);
  std::system(("mkdir -p " + dir + "/empty").c_str());
  EXPECT_THROW(nav::FrameSource(dir + "/empty"), ConfigError);
  EXPECT_THROW(nav::FrameSource(""), ConfigError);
}
