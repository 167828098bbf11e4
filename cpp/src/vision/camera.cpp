// harmonav::vision: camera models (eq. 20-22 and the pinhole model).
#include "harmonav/vision/camera.hpp"

#include <Eigen/Dense>
#include <cmath>

#include "harmonav/error.hpp"
#include "harmonav/io.hpp"
#include "harmonav/json.hpp"
#include "harmonav/vision/image_limits.hpp"

namespace harmonav::vision {

using Json = json::Value;

namespace {
constexpr double kPi = 3.14159265358979323846;
}

// ------------------------------------------------------------------ eq. 20-22

void FloorAngleParams::validate() const {
  require_positive(height, "height");
  require_positive(blind_distance, "blind_distance");
  require_positive(view_depth, "view_depth");
  require_positive(lateral_reach, "lateral_reach");
  check_image_size(width, height_px, "width", "height_px", 2);
}

FloorAngleCamera::FloorAngleCamera(FloorAngleParams params) : p_(params) {
  p_.validate();
  alpha_ = std::atan(p_.height / p_.blind_distance);                   // eq. (20)
  beta_ = std::atan(p_.height / (p_.blind_distance + p_.view_depth));  // eq. (20)
  gamma_ = std::atan(p_.lateral_reach / p_.blind_distance);            // eq. (20)
}

bool FloorAngleCamera::image_to_floor(const Eigen::Vector2d& pixel, Eigen::Vector2d& floor) const noexcept {
  const double u = p_.height_px - 0.5 - pixel.y();    // rows from the bottom edge
  const double v = pixel.x() - 0.5 * (p_.width - 1);  // columns from the centre
  const double depression = (kPi / 2 - alpha_) + (u / p_.height_px) * (alpha_ - beta_);
  const double azimuth = 2.0 * v / p_.width * gamma_;
  if (!(depression > 0.0 && depression < kPi / 2) || !(std::abs(azimuth) < kPi / 2)) return false;
  const double y = p_.height * std::tan(depression);  // eq. (21)
  const double x = y * std::tan(azimuth);             // eq. (22)
  floor = {x, y};
  return true;
}

bool FloorAngleCamera::floor_to_image(const Eigen::Vector2d& floor, Eigen::Vector2d& pixel) const noexcept {
  if (!(floor.y() > 0.0) || !std::isfinite(floor.x())) return false;
  const double depression = std::atan(floor.y() / p_.height);  // eq. (21) inverted
  const double azimuth = std::atan(floor.x() / floor.y());     // eq. (22) inverted
  const double u = (depression - (kPi / 2 - alpha_)) * p_.height_px / (alpha_ - beta_);
  const double v = azimuth * p_.width / (2.0 * gamma_);
  pixel = {v + 0.5 * (p_.width - 1), p_.height_px - 0.5 - u};
  return true;
}

bool FloorAngleCamera::project(const Eigen::Vector3d& point, Eigen::Vector3d& pixel_depth) const noexcept {
  // The ray from the camera through the point meets the floor at f; the model
  // maps floor points, so the point is seen where f is.
  const double drop = p_.height - point.z();
  if (!(drop > 1e-9)) return false;
  const Eigen::Vector2d f = point.head<2>() * (p_.height / drop);
  Eigen::Vector2d px;
  if (!floor_to_image(f, px)) return false;
  pixel_depth = {px.x(), px.y(), (point - centre()).norm()};
  return true;
}

Eigen::Vector3d FloorAngleCamera::ray(const Eigen::Vector2d& pixel) const noexcept {
  const double u = p_.height_px - 0.5 - pixel.y();
  const double v = pixel.x() - 0.5 * (p_.width - 1);
  const double depression = (kPi / 2 - alpha_) + (u / p_.height_px) * (alpha_ - beta_);
  const double azimuth = 2.0 * v / p_.width * gamma_;
  // Floor point (y tan a, y) with y = h tan(depression), continued above the horizon.
  Eigen::Vector3d d(std::sin(depression) * std::tan(azimuth), std::sin(depression), -std::cos(depression));
  return d.normalized();
}

std::string FloorAngleCamera::to_json(int indent) const {
  Json j = {{"format", "harmonav.camera"},
            {"version", 1},
            {"model", "floor_angles"},
            {"height", p_.height},
            {"blind_distance", p_.blind_distance},
            {"view_depth", p_.view_depth},
            {"lateral_reach", p_.lateral_reach},
            {"width", p_.width},
            {"height_px", p_.height_px}};
  return j.dump(indent);
}

std::string FloorAngleCamera::describe() const {
  return "FloorAngleCamera(h=" + detail::to_text(p_.height) + " m, y_b=" + detail::to_text(p_.blind_distance) +
         " m, y_l=" + detail::to_text(p_.view_depth) + " m, x_l=" + detail::to_text(p_.lateral_reach) + " m, " +
         std::to_string(p_.width) + "x" + std::to_string(p_.height_px) + ")";
}

// ------------------------------------------------------------------ pinhole

void PinholeParams::validate() const {
  check_image_size(width, height, "width", "height", 2);
  require_positive(fx, "fx");
  require_positive(fy, "fy");
  require_finite(cx, "cx");
  require_finite(cy, "cy");
  require_finite(k1, "k1");
  require_finite(k2, "k2");
  require_finite(p1, "p1");
  require_finite(p2, "p2");
  require_finite(k3, "k3");
  for (int i = 0; i < 3; ++i) require_finite(position[i], indexed("position", i));
  require_positive(position.z(), "position[2]");
  require_in_range(tilt, -kPi / 2, kPi / 2, "tilt");
}

PinholeParams PinholeParams::from_fov(int width, int height, double horizontal_fov, double camera_height, double tilt) {
  require_in_range(horizontal_fov, 1e-3, kPi - 1e-3, "horizontal_fov");
  PinholeParams p;
  p.width = width;
  p.height = height;
  p.fx = p.fy = 0.5 * width / std::tan(0.5 * horizontal_fov);
  p.cx = 0.5 * (width - 1);
  p.cy = 0.5 * (height - 1);
  p.position = {0.0, 0.0, camera_height};
  p.tilt = tilt;
  p.validate();
  return p;
}

PinholeCamera::PinholeCamera(PinholeParams params) : p_(params) {
  p_.validate();
  const double c = std::cos(p_.tilt), s = std::sin(p_.tilt);
  // Rows: the camera axes in robot coordinates (x right; y down in the image; z along the optical axis).
  rotation_ << 1.0, 0.0, 0.0,  //
      0.0, -s, -c,             //
      0.0, c, -s;
}

Eigen::Vector2d PinholeCamera::distort(const Eigen::Vector2d& n) const noexcept {
  const double x = n.x(), y = n.y();
  const double r2 = x * x + y * y;
  const double radial = 1.0 + r2 * (p_.k1 + r2 * (p_.k2 + r2 * p_.k3));
  const double xd = x * radial + 2.0 * p_.p1 * x * y + p_.p2 * (r2 + 2.0 * x * x);
  const double yd = y * radial + p_.p1 * (r2 + 2.0 * y * y) + 2.0 * p_.p2 * x * y;
  return {p_.fx * xd + p_.cx, p_.fy * yd + p_.cy};
}

Eigen::Vector2d PinholeCamera::undistort(const Eigen::Vector2d& pixel) const noexcept {
  const double xd = (pixel.x() - p_.cx) / p_.fx, yd = (pixel.y() - p_.cy) / p_.fy;
  if (p_.k1 == 0.0 && p_.k2 == 0.0 && p_.k3 == 0.0 && p_.p1 == 0.0 && p_.p2 == 0.0) return {xd, yd};
  double x = xd, y = yd;
  for (int it = 0; it < 100; ++it) {  // fixed point as cv::undistortPoints, to full precision
    const double r2 = x * x + y * y;
    const double radial = 1.0 + r2 * (p_.k1 + r2 * (p_.k2 + r2 * p_.k3));
    const double dx = 2.0 * p_.p1 * x * y + p_.p2 * (r2 + 2.0 * x * x);
    const double dy = p_.p1 * (r2 + 2.0 * y * y) + 2.0 * p_.p2 * x * y;
    const double nx = (xd - dx) / radial, ny = (yd - dy) / radial;
    const bool done = std::abs(nx - x) < 1e-16 && std::abs(ny - y) < 1e-16;
    x = nx;
    y = ny;
    if (done) break;
  }
  return {x, y};
}

bool PinholeCamera::project(const Eigen::Vector3d& point, Eigen::Vector3d& pixel_depth) const noexcept {
  const Eigen::Vector3d pc = rotation_ * (point - p_.position);
  if (!(pc.z() > 1e-6)) return false;
  const Eigen::Vector2d px = distort({pc.x() / pc.z(), pc.y() / pc.z()});
  pixel_depth = {px.x(), px.y(), pc.z()};
  return std::isfinite(px.x()) && std::isfinite(px.y());
}

Eigen::Vector3d PinholeCamera::ray(const Eigen::Vector2d& pixel) const noexcept {
  const Eigen::Vector2d n = undistort(pixel);
  return (rotation_.transpose() * Eigen::Vector3d(n.x(), n.y(), 1.0)).normalized();
}

bool PinholeCamera::image_to_floor(const Eigen::Vector2d& pixel, Eigen::Vector2d& floor) const noexcept {
  const Eigen::Vector2d n = undistort(pixel);
  const Eigen::Vector3d d = rotation_.transpose() * Eigen::Vector3d(n.x(), n.y(), 1.0);
  if (!(d.z() < -1e-12)) return false;
  const double t = -p_.position.z() / d.z();
  floor = {p_.position.x() + t * d.x(), p_.position.y() + t * d.y()};
  return std::isfinite(floor.x()) && std::isfinite(floor.y());
}

bool PinholeCamera::floor_to_image(const Eigen::Vector2d& floor, Eigen::Vector2d& pixel) const noexcept {
  Eigen::Vector3d pd;
  if (!project({floor.x(), floor.y(), 0.0}, pd)) return false;
  pixel = pd.head<2>();
  return true;
}

std::string PinholeCamera::to_json(int indent) const {
  Json j = {{"format", "harmonav.camera"},
            {"version", 1},
            {"model", "pinhole"},
            {"width", p_.width},
            {"height", p_.height},
            {"fx", p_.fx},
            {"fy", p_.fy},
            {"cx", p_.cx},
            {"cy", p_.cy},
            {"distortion", {p_.k1, p_.k2, p_.p1, p_.p2, p_.k3}},
            {"position", {p_.position.x(), p_.position.y(), p_.position.z()}},
            {"tilt", p_.tilt}};
  return j.dump(indent);
}

std::string PinholeCamera::describe() const {
  return "PinholeCamera(" + std::to_string(p_.width) + "x" + std::to_string(p_.height) +
         ", fx=" + detail::to_text(p_.fx) + ", fy=" + detail::to_text(p_.fy) + ", height " +
         detail::to_text(p_.position.z()) + " m, tilt " + detail::to_text(p_.tilt) + " rad)";
}

// ------------------------------------------------------------------ files

namespace {

std::shared_ptr<CameraModel> read_camera(const json::Object& j) {
  j.header("harmonav.camera", 1);
  const std::string model = j.text("model");
  if (model == "floor_angles") {
    j.only({"format", "version", "model", "height", "blind_distance", "view_depth", "lateral_reach", "width",
            "height_px", "metadata"});
    j.metadata();
    FloorAngleParams p;
    p.height = j.number("height");
    p.blind_distance = j.number("blind_distance");
    p.view_depth = j.number("view_depth");
    p.lateral_reach = j.number("lateral_reach");
    p.width = j.int_value("width");
    p.height_px = j.int_value("height_px");
    return std::make_shared<FloorAngleCamera>(p);
  }
  if (model == "pinhole") {
    j.only({"format", "version", "model", "width", "height", "fx", "fy", "cx", "cy", "distortion", "position", "tilt",
            "metadata"});
    j.metadata();
    PinholeParams p;
    p.width = j.int_value("width");
    p.height = j.int_value("height");
    p.fx = j.number("fx");
    p.fy = j.number("fy");
    p.cx = j.number("cx");
    p.cy = j.number("cy");
    p.tilt = j.number("tilt");
    if (j.has("distortion")) {
      const auto d = j.numbers("distortion", 4, 5);  // k1, k2, p1, p2[, k3]
      p.k1 = d[0];
      p.k2 = d[1];
      p.p1 = d[2];
      p.p2 = d[3];
      p.k3 = d.size() == 5 ? d[4] : 0.0;
    }
    const auto pos = j.numbers("position", 3, 3);  // [x, y, z] [m]
    p.position = {pos[0], pos[1], pos[2]};
    return std::make_shared<PinholeCamera>(p);
  }
  j.fail("model", "expected \"floor_angles\" or \"pinhole\", got " + json::preview(json::Value(model)));
}

}  // namespace

std::shared_ptr<CameraModel> camera_from_json(const std::string& text, const std::string& src) {
  return json::with_source(src, [&] { return read_camera(json::Object(json::parse(text, src), "", src)); });
}

std::shared_ptr<CameraModel> load_camera(const std::string& path) {
  return json::with_source(path, [&] { return read_camera(json::Object(json::parse_file(path), "", path)); });
}

void save_camera(const CameraModel& camera, const std::string& path) {
  write_text_file_atomic(path, camera.to_json(2) + "\n");
}

}  // namespace harmonav::vision
