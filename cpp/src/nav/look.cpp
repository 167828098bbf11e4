// harmonav::nav: the look stage.
#include "harmonav/nav/look.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "harmonav/error.hpp"
#include "harmonav/names.hpp"

namespace harmonav::nav {

namespace {
constexpr NameTable<FloorModel, 4> kFloorModelNames{{{{FloorModel::algorithm2, "algorithm2"},
                                                      {FloorModel::appearance, "appearance"},
                                                      {FloorModel::both, "both"},
                                                      {FloorModel::automatic, "auto"}}}};
}  // namespace

std::string to_string(FloorModel m) { return kFloorModelNames.name(m); }
FloorModel floor_model_from_string(const std::string& name) {
  return kFloorModelNames.parse(name, "floor_model", "floor model");
}

void LookParams::validate() const {
  appearance.validate();
  require_non_negative(look_time, "look_time");
  require_in_range(patterned_below, 0.0, 1.0, "patterned_below");
  require_positive(spin_speed, "spin_speed");
  require(record_frames_every >= 0, "record_frames_every", "must be >= 0");
}

LookStage::LookStage(std::shared_ptr<const vision::CameraModel> camera, const vision::PipelineParams& pipeline,
                     LookParams params)
    : camera_(std::move(camera)), pipeline_(pipeline), params_(params), appearance_(params.appearance) {
  if (!camera_) throw ConfigError("camera", "missing");
  params_.validate();
}

double LookStage::floor_ahead(const cv::Mat& binary) noexcept {
  if (binary.empty() || binary.type() != CV_8UC1) return 0.0;
  const int h = binary.rows, w = binary.cols;
  const cv::Rect band(w / 4, h - std::max(1, h / 8), std::max(1, w / 2), std::max(1, h / 8));
  return cv::countNonZero(binary(band)) / static_cast<double>(band.area());
}

bool LookStage::look(Platform& platform, View& view, Outcome& outcome, std::string& message, bool floor_ahead_clear,
                     const Trusted& trusted) {
  cv::Mat& frame = view.frame;
  outcome = Outcome::error;
  if (!platform.capture(frame, message, outcome)) return false;
  // Frames of another size than the camera model's: scaled when the aspect ratio agrees
  // (the same camera at another resolution), refused otherwise.
  if (frame.cols != camera_->width() || frame.rows != camera_->height()) {
    const double a = static_cast<double>(frame.cols) * camera_->height();
    const double b = static_cast<double>(frame.rows) * camera_->width();
    if (frame.empty() || std::abs(a - b) > 0.01 * b) {
      outcome = Outcome::error;
      message = "the frame is " + std::to_string(frame.cols) + " x " + std::to_string(frame.rows) +
                " but the camera model is " + std::to_string(camera_->width()) + " x " +
                std::to_string(camera_->height()) + ": give the camera file of this camera";
      return false;
    }
    cv::Mat scaled;
    cv::resize(frame, scaled, cv::Size(camera_->width(), camera_->height()), 0, 0, cv::INTER_AREA);
    frame = scaled;
  }
  std::string why;
  const vision::PipelineStatus ps = pipeline_.run(frame, view.binary, &why);
  if (ps != vision::PipelineStatus::ok) {
    outcome = Outcome::error;
    message = "pipeline: " + vision::to_string(ps) + (why.empty() ? "" : ": " + why);
    return false;
  }
  // FreeSide::floor: the floor the robot starts on decides, once (a later view filled by an
  // obstacle must not turn it into free floor).
  if (pipeline_.params().free_side == vision::FreeSide::floor) {
    vision::PipelineParams fixed = pipeline_.params();
    fixed.free_side = pipeline_.last_free_side();
    pipeline_ = vision::Pipeline(fixed);
  }
  if (params_.floor_model != FloorModel::algorithm2) {
    try {
      cv::Mat floor;
      if (!floor_ahead_clear && trusted && params_.learn_seen_floor && appearance_.learned()) {
        // Learn only where the map holds the floor seen free (the mask), then read the frame.
        if (region_size_ != frame.size()) {
          region_size_ = frame.size();
          region_pixels_.clear();
          region_points_.clear();
          const cv::Rect r = appearance_.region(frame.size());
          for (int y = r.y; y < r.y + r.height; ++y)
            for (int x = r.x; x < r.x + r.width; ++x) {
              Eigen::Vector2d f;
              if (camera_->image_to_floor(Eigen::Vector2d(x, y), f)) {
                region_pixels_.emplace_back(x, y);
                region_points_.push_back(f);
              }
            }
          learn_mask_ = cv::Mat::zeros(frame.size(), CV_8UC1);
        }
        learn_mask_.setTo(0);
        region_trusted_.assign(region_points_.size(), 0);
        trusted(region_points_, region_trusted_);
        for (std::size_t i = 0; i < region_pixels_.size(); ++i)
          if (region_trusted_[i]) learn_mask_.at<std::uint8_t>(region_pixels_[i]) = 255;
        appearance_.learn_and_classify(frame, true, floor, learn_mask_);
      } else {
        appearance_.learn_and_classify(frame, !floor_ahead_clear, floor);
      }
      if (params_.floor_model == FloorModel::automatic && floor_ahead_clear && !patterned_) {
        // Clear floor in front that Algorithm 2 reads partly as obstacle: tiles of two kinds (read
        // as obstacle almost all, it is Algorithm 2's free side that does not fit this floor).
        const cv::Rect region = appearance_.region(view.binary.size());
        const double share = cv::countNonZero(view.binary(region)) / static_cast<double>(region.area());
        patterned_ = share < params_.patterned_below && share >= 1.0 - params_.patterned_below;
      }
      if (params_.floor_model == FloorModel::appearance || patterned_)
        view.binary = floor;
      else
        cv::bitwise_and(view.binary, floor, view.binary);
    } catch (const std::exception& e) {
      outcome = Outcome::error;
      message = std::string("floor appearance: ") + e.what();
      return false;
    }
  }
  platform.wait(params_.look_time);
  return true;
}

}  // namespace harmonav::nav
