// harmonav::vision: camera models between the image and the floor (sect. 4.3).
//
// Frames. Pixels follow OpenCV: (u, v) = (column, row), origin at the centre of
// the top-left pixel, v growing downwards. The robot frame has x to the right,
// y forward and z up [m], origin on the floor below the camera's reference point
// (for FloorAngleCamera the camera's foot point; for PinholeCamera the robot
// frame origin, the camera being at `position`). The floor is z = 0.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>

namespace harmonav::vision {

class CameraModel {
 public:
  virtual ~CameraModel() = default;
  virtual int width() const noexcept = 0;   //!< [px]
  virtual int height() const noexcept = 0;  //!< [px]
  //! The floor point (x right, y forward) [m] seen at pixel (u, v); false when
  //! the pixel's ray does not meet the floor ahead.
  virtual bool image_to_floor(const Eigen::Vector2d& pixel, Eigen::Vector2d& floor) const noexcept = 0;
  //! The pixel at which a floor point is seen (it may lie outside the image);
  //! false when the point cannot be seen (behind the camera).
  virtual bool floor_to_image(const Eigen::Vector2d& floor, Eigen::Vector2d& pixel) const noexcept = 0;
  //! The pixel of a point (x, y, z) [m] of the robot frame; false when it cannot be seen.
  virtual bool project(const Eigen::Vector3d& point, Eigen::Vector3d& pixel_depth) const noexcept = 0;
  //! The unit direction of the viewing ray of a pixel, in the robot frame.
  virtual Eigen::Vector3d ray(const Eigen::Vector2d& pixel) const noexcept = 0;
  //! The centre of projection in the robot frame [m].
  virtual Eigen::Vector3d centre() const noexcept = 0;
  //! The model as JSON text (format "harmonav.camera", version 1).
  virtual std::string to_json(int indent = 2) const = 0;
  virtual std::string describe() const = 0;
  virtual std::shared_ptr<CameraModel> clone() const = 0;
};

//! The paper's camera of eq. 20-22: measured by the camera height h, the blind
//! distance y_b, the view depth y_l and the lateral reach x_l; every pixel
//! subtends an equal angle. The image row counted from the bottom plays the
//! part of u in eq. 21 and the column counted from the centre that of v in eq. 22.
struct FloorAngleParams {
  double height{0.5};          //!< h, camera height above the floor [m]
  double blind_distance{0.4};  //!< y_b, nearest floor distance seen [m]
  double view_depth{2.6};      //!< y_l, the farthest seen is y_b + y_l [m]
  double lateral_reach{0.45};  //!< x_l, half the width seen at the distance y_b [m]
  int width{320};              //!< S_x [px]
  int height_px{240};          //!< S_y [px]
  void validate() const;       //!< throws ConfigError
};

class FloorAngleCamera final : public CameraModel {
 public:
  explicit FloorAngleCamera(FloorAngleParams params);
  const FloorAngleParams& params() const noexcept { return p_; }
  double alpha() const noexcept { return alpha_; }  //!< eq. (20) [rad]
  double beta() const noexcept { return beta_; }    //!< eq. (20) [rad]
  double gamma() const noexcept { return gamma_; }  //!< eq. (20) [rad]
  int width() const noexcept override { return p_.width; }
  int height() const noexcept override { return p_.height_px; }
  bool image_to_floor(const Eigen::Vector2d& pixel, Eigen::Vector2d& floor) const noexcept override;
  bool floor_to_image(const Eigen::Vector2d& floor, Eigen::Vector2d& pixel) const noexcept override;
  bool project(const Eigen::Vector3d& point, Eigen::Vector3d& pixel_depth) const noexcept override;
  Eigen::Vector3d ray(const Eigen::Vector2d& pixel) const noexcept override;
  Eigen::Vector3d centre() const noexcept override { return {0.0, 0.0, p_.height}; }
  std::string to_json(int indent = 2) const override;
  std::string describe() const override;
  std::shared_ptr<CameraModel> clone() const override { return std::make_shared<FloorAngleCamera>(*this); }

 private:
  FloorAngleParams p_;
  double alpha_, beta_, gamma_;
};

//! A pinhole camera with OpenCV's intrinsics and distortion (k1, k2, p1, p2, k3),
//! mounted at `position` in the robot frame, looking forward and tilted down by `tilt`.
struct PinholeParams {
  int width{320};                                      //!< [px]
  int height{240};                                     //!< [px]
  double fx{160.0};                                    //!< [px]
  double fy{160.0};                                    //!< [px]
  double cx{159.5};                                    //!< [px]
  double cy{119.5};                                    //!< [px]
  double k1{0.0}, k2{0.0}, p1{0.0}, p2{0.0}, k3{0.0};  //!< OpenCV's distortion coefficients
  Eigen::Vector3d position{0.0, 0.0, 0.5};             //!< camera centre in the robot frame [m]
  double tilt{0.5};                                    //!< downward pitch of the optical axis [rad]
  void validate() const;                               //!< throws ConfigError
  //! Square pixels, principal point at the image centre, from the horizontal field of view [rad].
  static PinholeParams from_fov(int width, int height, double horizontal_fov, double camera_height, double tilt);
};

class PinholeCamera final : public CameraModel {
 public:
  explicit PinholeCamera(PinholeParams params);
  const PinholeParams& params() const noexcept { return p_; }
  int width() const noexcept override { return p_.width; }
  int height() const noexcept override { return p_.height; }
  bool image_to_floor(const Eigen::Vector2d& pixel, Eigen::Vector2d& floor) const noexcept override;
  bool floor_to_image(const Eigen::Vector2d& floor, Eigen::Vector2d& pixel) const noexcept override;
  bool project(const Eigen::Vector3d& point, Eigen::Vector3d& pixel_depth) const noexcept override;
  Eigen::Vector3d ray(const Eigen::Vector2d& pixel) const noexcept override;
  Eigen::Vector3d centre() const noexcept override { return p_.position; }
  std::string to_json(int indent = 2) const override;
  std::string describe() const override;
  std::shared_ptr<CameraModel> clone() const override { return std::make_shared<PinholeCamera>(*this); }
  //! Normalised image coordinates (x/z, y/z) of a pixel, distortion removed iteratively.
  Eigen::Vector2d undistort(const Eigen::Vector2d& pixel) const noexcept;
  //! The pixel of normalised image coordinates, distortion applied (cv::projectPoints).
  Eigen::Vector2d distort(const Eigen::Vector2d& normalised) const noexcept;

 private:
  PinholeParams p_;
  Eigen::Matrix3d rotation_;  //!< robot frame -> camera frame (x right, y down, z optical axis)
};

//! Reads a camera file (format "harmonav.camera", model "floor_angles" or
//! "pinhole"); throws ConfigError naming the field.
std::shared_ptr<CameraModel> camera_from_json(const std::string& text, const std::string& source = {});
std::shared_ptr<CameraModel> load_camera(const std::string& path);
//! Written atomically.
void save_camera(const CameraModel& camera, const std::string& path);

}  // namespace harmonav::vision
