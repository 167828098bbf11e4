// harmonav::nav (private): the Platform a Pilot runs on when a RunObserver watches the run.
#pragma once

#include <cstddef>

#include "harmonav/nav/platform.hpp"
#include "harmonav/nav/run_observer.hpp"

namespace harmonav::nav::internal {

//! Forwards every call to `inner`; before each call that moves the run on (capture, drive,
//! wait, halt) hands the records added to `result` since the last one to `observer`, looks
//! and steps merged in time order (a look first on a tie, as write_mcap orders them).
class ObservedPlatform final : public Platform {
 public:
  ObservedPlatform(Platform& inner, const NavResult& result, RunObserver& observer)
      : inner_(inner), result_(result), observer_(observer) {}

  bool capture(cv::Mat& frame, std::string& error, Outcome& outcome) override {
    report();
    return inner_.capture(frame, error, outcome);
  }
  DriveResult drive(const robot::WheelSpeeds& wheels, double dt, StepRecord& rec) override {
    report();
    return inner_.drive(wheels, dt, rec);
  }
  double time() const override { return inner_.time(); }
  void wait(double seconds) override {
    report();
    inner_.wait(seconds);
  }
  std::optional<sim::Pose> true_pose() const override { return inner_.true_pose(); }
  void halt() noexcept override {
    report();
    inner_.halt();
  }
  void annotate(NavResult& res) const override { inner_.annotate(res); }

  //! Hands out the records not yet seen.
  void report() noexcept {
    const auto& looks = result_.looks_log;
    const auto& steps = result_.steps;
    while (looks_ < looks.size() || steps_ < steps.size()) {
      if (looks_ < looks.size() && (steps_ >= steps.size() || looks[looks_].t <= steps[steps_].t))
        observer_.on_look(looks[looks_++]);
      else
        observer_.on_step(steps[steps_++]);
    }
  }

 private:
  Platform& inner_;
  const NavResult& result_;
  RunObserver& observer_;
  std::size_t looks_{0}, steps_{0};
};

}  // namespace harmonav::nav::internal
