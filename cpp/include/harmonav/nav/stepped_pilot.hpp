// harmonav::nav: the navigation loop driven from outside, one platform call at a time.
//
// A SteppedPilot runs the unchanged Pilot::run on a thread of its own against a
// Platform whose every call (capture, drive, wait) is handed out to the owner
// and waits for its answer. The owner makes the call on a platform of its own
// (for instance one step of a Gymnasium environment over a SimulatedPlatform)
// and answers with what came of it, so that the run is exactly the one the
// Pilot makes on that platform directly.
#pragma once

#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "harmonav/nav/pilot.hpp"
#include "harmonav/nav/platform.hpp"

namespace harmonav::nav {

//! A call of the loop on its platform.
struct PlatformCall {
  enum class Kind {
    capture,   //!< take a frame where the robot stands
    drive,     //!< hold `wheels` for `duration`
    wait,      //!< let `duration` pass standing (never 0: a wait of 0 s is not handed out)
    finished,  //!< no call: the run has ended (SteppedPilot::result)
  };
  Kind kind{Kind::finished};
  robot::WheelSpeeds wheels;  //!< drive [m/s]
  double duration{0.0};       //!< drive, wait [s]
};
std::string to_string(PlatformCall::Kind k);

//! What came of a call, and the platform's state after it.
struct CallAnswer {
  bool ok{true};                       //!< capture, drive: false ends the run with `outcome` and `message`
  Outcome outcome{Outcome::error};     //!< when not ok
  std::string message;                 //!< when not ok
  cv::Mat frame;                       //!< capture: the frame (BGR, 8-bit)
  double dp_left{0.0}, dp_right{0.0};  //!< drive: encoder increments [pulses]
  double clearance{0.0};               //!< drive: footprint clearance at its end [m]
  double time{0.0};                    //!< the platform's time after the call [s]
  std::optional<sim::Pose> pose;       //!< the true pose after the call, where the platform knows it
  double path_length{0.0};             //!< travelled so far [m] (NavResult.path_length)
  double min_clearance{0.0};           //!< smallest clearance so far [m] (NavResult.min_clearance)
  int collided_with{-1};               //!< obstacle index, -1: none (NavResult.collided_with)
};

//! Not for sharing between threads: one owner calls next_call and answer in turn (the
//! calls lock, so misuse is refused or harmless, never a data race).
class SteppedPilot {
 public:
  //! Starts pilot->run on its own thread from `initial` (the platform's state before the
  //! first call: time, true pose, clearance). Throws ConfigError for a missing pilot.
  SteppedPilot(std::shared_ptr<const Pilot> pilot, Mission mission, CallAnswer initial);
  //! close(): ends the run and joins its thread.
  ~SteppedPilot();
  SteppedPilot(const SteppedPilot&) = delete;
  SteppedPilot& operator=(const SteppedPilot&) = delete;

  //! The call the loop is waiting on, as soon as it makes one, or Kind::finished once the run
  //! has ended; none when neither happens within `timeout`. Until answered, the same call.
  std::optional<PlatformCall> next_call(std::chrono::milliseconds timeout);
  //! Answers the call handed out by next_call. Throws std::logic_error when there is none.
  void answer(CallAnswer answer);
  //! Ends the run: the call waiting and every later one fail (Outcome::stopped, "closed");
  //! returns when the run has ended. Idempotent; never throws.
  void close() noexcept;
  bool finished() const;
  //! The run's result once finished (Outcome::stopped when closed); throws std::logic_error before.
  NavResult result() const;

 private:
  class Proxy;
  // The run's thread: hands out `c` and waits for its answer; none when the run was closed.
  std::optional<CallAnswer> call(const PlatformCall& c);

  std::shared_ptr<const Pilot> pilot_;
  Mission mission_;
  std::unique_ptr<Proxy> proxy_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::optional<PlatformCall> pending_;
  bool handed_out_{false};
  std::optional<CallAnswer> answer_;
  bool closing_{false}, finished_{false};
  NavResult result_;
  std::thread thread_;
};

}  // namespace harmonav::nav
