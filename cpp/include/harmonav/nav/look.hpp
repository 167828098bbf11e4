// harmonav::nav: the look stage of the navigation loop (sect. 4.2): the robot
// stands, takes a frame and runs Algorithm 2 on it.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "harmonav/nav/platform.hpp"
#include "harmonav/vision/camera.hpp"
#include "harmonav/vision/floor_appearance.hpp"
#include "harmonav/vision/pipeline.hpp"

namespace harmonav::nav {

//! What reads a frame as free floor.
enum class FloorModel {
  algorithm2,  //!< the paper's: Algorithm 2 (brightness against one threshold)
  appearance,  //!< the floor appearance model learned in front of the robot (colour and brightness)
  both,        //!< free only where both read floor
  //! both, unless Algorithm 2 splits the floor in front of the robot at the start (a patterned floor:
  //! it reads one kind of tile as obstacle); then the appearance model alone. The default.
  automatic,
};
std::string to_string(FloorModel m);
FloorModel floor_model_from_string(const std::string& name);  //!< throws ConfigError

struct LookParams {
  FloorModel floor_model{FloorModel::automatic};
  vision::FloorAppearanceParams appearance;  //!< the appearance model (floor_model appearance, both or auto)
  //! auto: the floor is patterned when Algorithm 2 reads less than this share of the appearance
  //! model's reference region as floor in a look where that floor is clear (the start) [-].
  double patterned_below{0.95};
  double look_time{0.0};       //!< time spent standing to take and process a frame [s]
  double spin_speed{0.25};     //!< wheel speed of turns in place to look [m/s]
  int record_frames_every{0};  //!< keep the camera and binary images of every n-th look (0: none)
  //! After the start, the appearance model learns only those pixels of its reference region whose
  //! floor the map holds as seen free, with no obstacle cell next to it (the loop's `trusted`): an
  //! obstacle the robot has come up to fills the region, and its pixels the model reads as floor by
  //! their neighbouring colours would be learned, look after look, until the obstacle reads as floor.
  //! Off: every reference pixel that reads as floor is learned.
  bool learn_seen_floor{true};
  void validate() const;  //!< throws ConfigError
};

//! What one look saw.
struct View {
  cv::Mat frame;   //!< the camera frame, at the camera model's size
  cv::Mat binary;  //!< the floor model's image (Algorithm 2's by default): free floor 255, everything else 0
};

class LookStage {
 public:
  //! Throws ConfigError for a missing camera or bad parameters.
  LookStage(std::shared_ptr<const vision::CameraModel> camera, const vision::PipelineParams& pipeline,
            LookParams params);
  const LookParams& params() const noexcept { return params_; }
  //! Takes a frame where the robot stands, scales it to the camera model's size when only the
  //! resolution differs, and runs the pipeline. With FreeSide::floor the first frame decides
  //! which side is free, for the rest of the run. With the appearance model, the floor is learned
  //! in front of the robot: from every pixel of the reference region when `floor_ahead_clear` (the
  //! first look, the looks around the start) and before anything is learned, else from the region's
  //! pixels that already read as floor. False: the run ends, for `outcome` and `message`.
  //! `trusted(points, accepted)`, when given and the floor ahead is not clear, sets accepted[i]
  //! (sized like points) to whether the floor point points[i] (robot frame [m]) may be learned:
  //! only the reference pixels it accepts are learned (LookParams::learn_seen_floor). Asked once a
  //! look for every reference pixel at once.
  using Trusted = std::function<void(const std::vector<Eigen::Vector2d>&, std::vector<std::uint8_t>&)>;
  bool look(Platform& platform, View& view, Outcome& outcome, std::string& message, bool floor_ahead_clear = false,
            const Trusted& trusted = {});
  //! Whether the floor was found patterned (FloorModel::automatic: the appearance model alone reads it).
  bool patterned() const noexcept { return patterned_; }
  //! The side taken as free floor (after the first look: the one decided then).
  vision::FreeSide free_side() const noexcept { return pipeline_.params().free_side; }
  //! The share of free pixels just in front of the robot (the bottom eighth of the image, its middle
  //! half: where FreeSide::floor looks): about 1 on open floor, 0 when the floor reads as obstacle.
  static double floor_ahead(const cv::Mat& binary) noexcept;
  //! Whether look number `look` (counted from 1) keeps its images.
  bool records(int look) const noexcept {
    return params_.record_frames_every > 0 && (look - 1) % params_.record_frames_every == 0;
  }

 private:
  std::shared_ptr<const vision::CameraModel> camera_;
  vision::Pipeline pipeline_;
  LookParams params_;
  vision::FloorAppearance appearance_;
  bool patterned_{false};
  // The reference region's pixels that see the floor and their floor points (robot frame), once.
  std::vector<cv::Point> region_pixels_;        // the reference pixels on the floor
  std::vector<Eigen::Vector2d> region_points_;  // and their floor points (robot frame)
  std::vector<std::uint8_t> region_trusted_;
  cv::Size region_size_;
  cv::Mat learn_mask_;
};

}  // namespace harmonav::nav
