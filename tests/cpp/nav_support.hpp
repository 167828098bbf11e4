// What the navigation test suites build the same way: commanded steps, a view's binary image and a
// platform that never moves.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "harmonav/nav/platform.hpp"
#include "harmonav/nav/render.hpp"
#include "harmonav/nav/track.hpp"
#include "harmonav/nav/world.hpp"
#include "harmonav/vision/pipeline.hpp"

namespace harmonav::nav_test {

//! Algorithm 2's image of the rendered view of `w` from `pose`.
inline cv::Mat binary_view(const nav::World& w, const sim::Pose& pose,
                           const std::shared_ptr<const vision::CameraModel>& cam) {
  nav::Renderer r(cam);
  vision::Pipeline pipe;
  cv::Mat frame, binary;
  EXPECT_TRUE(r.render(w, pose, 0.0, frame));
  EXPECT_EQ(pipe.run(frame, binary), vision::PipelineStatus::ok);
  return binary;
}

//! A straight step at `speed` [m/s] (negative: backwards), both wheels alike, held for the whole
//! sampling step `dt` [s] (no settled turn).
inline nav::StepCommand straight_step(double speed, double dt) {
  nav::StepCommand c;
  c.wheels = {speed, speed, robot::WheelAction::straight};
  c.body = {speed, 0.0};
  c.turn_time = dt;
  return c;
}

//! A platform that only shows one rendered world and never moves: the wheels turn, the robot
//! stays where it stands (its encoders count nothing), as a robot stuck on the spot.
class StillPlatform final : public nav::Platform {
 public:
  StillPlatform(nav::World w, std::shared_ptr<const vision::CameraModel> cam, sim::Pose pose)
      : world_(std::move(w)), renderer_(std::move(cam)), pose_(pose) {}
  bool capture(cv::Mat& frame, std::string& error, nav::Outcome& outcome) override {
    if (!frame_override_.empty()) {
      frame = frame_override_;
      return true;
    }
    if (renderer_.render(world_, pose_, t_, frame)) return true;
    error = "no frame";
    outcome = nav::Outcome::error;
    return false;
  }
  nav::DriveResult drive(const robot::WheelSpeeds&, double dt, nav::StepRecord&) override {
    t_ += dt;
    return {};
  }
  double time() const override { return t_; }
  void wait(double s) override { t_ += s; }
  std::optional<sim::Pose> true_pose() const override { return pose_; }
  cv::Mat frame_override_;

 private:
  nav::World world_;
  nav::Renderer renderer_;
  sim::Pose pose_;
  double t_{0.0};
};

}  // namespace harmonav::nav_test
