// harmonav::nav: the simulated camera.
#include "harmonav/nav/render.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "harmonav/error.hpp"
#include "harmonav/nav/frames.hpp"
#include "harmonav/rng.hpp"

namespace harmonav::nav {

namespace {

constexpr double kPi = 3.14159265358979323846;

inline std::uint32_t hash2(std::int64_t a, std::int64_t b) noexcept {
  std::uint64_t h =
      static_cast<std::uint64_t>(a) * 0x9E3779B97F4A7C15ULL ^ static_cast<std::uint64_t>(b) * 0xC2B2AE3D27D4EB4FULL;
  h ^= h >> 31;
  h *= 0xBF58476D1CE4E5B9ULL;
  h ^= h >> 29;
  return static_cast<std::uint32_t>(h >> 32);
}

inline std::uint8_t clamp8(double v) noexcept {
  return static_cast<std::uint8_t>(v <= 0.0 ? 0.0 : (v >= 255.0 ? 255.0 : v + 0.5));
}

// The floor's texture (tiles of two colours, a hashed grain per grain cell), lit by `light`:
// Renderer::floor_colour (light 1) and every floor pixel of a frame.
class FloorTexture {
 public:
  explicit FloorTexture(const FloorStyle& s) noexcept : s_(s), inv_tile_(1.0 / s.tile), inv_grain_(1.0 / s.grain) {}
  Colour at(double x, double y, double light) const noexcept {
    const auto tx = static_cast<std::int64_t>(std::floor(x * inv_tile_));
    const auto ty = static_cast<std::int64_t>(std::floor(y * inv_tile_));
    const Colour& base = ((tx + ty) & 1) ? s_.colour2 : s_.colour;
    const auto gx = static_cast<std::int64_t>(std::floor(x * inv_grain_));
    const auto gy = static_cast<std::int64_t>(std::floor(y * inv_grain_));
    const double grain = (static_cast<double>(hash2(gx, gy) & 0xFFFF) * (2.0 / 65535.0) - 1.0) * s_.noise;
    return {clamp8((base[0] + grain) * light), clamp8((base[1] + grain) * light), clamp8((base[2] + grain) * light)};
  }

 private:
  const FloorStyle& s_;
  double inv_tile_, inv_grain_;
};

}  // namespace

void RenderParams::validate() const {
  require_non_negative(noise_std, "noise_std");
  require_positive(light_gain, "light_gain");
  require_in_range(light_variation, 0.0, 1.0, "light_variation");
  require_positive(light_period, "light_period");
  require_positive(max_range, "max_range");
  require_in_range(ambient, 0.0, 1.0, "ambient");
}

Renderer::Renderer(std::shared_ptr<const vision::CameraModel> camera, RenderParams params)
    : camera_(std::move(camera)), params_(params) {
  if (!camera_) throw ConfigError("camera", "missing");
  params_.validate();
  const int w = camera_->width(), h = camera_->height();
  ray_.resize(static_cast<std::size_t>(w) * h * 3);
  floor_.assign(static_cast<std::size_t>(w) * h * 3, std::numeric_limits<float>::quiet_NaN());
  depth_.resize(static_cast<std::size_t>(w) * h);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const Eigen::Vector3d d = camera_->ray({static_cast<double>(u), static_cast<double>(v)});
      float* r = ray_.data() + (static_cast<std::size_t>(v) * w + u) * 3;
      r[0] = static_cast<float>(d.x());
      r[1] = static_cast<float>(d.y());
      r[2] = static_cast<float>(d.z());
      if (d.z() < 0.0) {
        const Eigen::Vector3d c = camera_->centre();
        const double s = -c.z() / d.z();
        const double fx = c.x() + s * d.x(), fy = c.y() + s * d.y();
        if (fx * fx + fy * fy <= params_.max_range * params_.max_range) {
          float* f = floor_.data() + (static_cast<std::size_t>(v) * w + u) * 3;
          f[0] = static_cast<float>(fx);
          f[1] = static_cast<float>(fy);
          f[2] = static_cast<float>(s);
        }
      }
    }
  // The horizontal field of view, for culling: the largest azimuth on the image border.
  double az = 0.0;
  bool forward = true;
  auto border = [&](int u, int v) {
    const Eigen::Vector3d d = camera_->ray({static_cast<double>(u), static_cast<double>(v)});
    if (!(d.y() > 1e-6)) forward = false;
    az = std::max(az, std::atan2(std::abs(d.x()), d.y()));
  };
  for (int u = 0; u < w; ++u) {
    border(u, 0);
    border(u, h - 1);
  }
  for (int v = 0; v < h; ++v) {
    border(0, v);
    border(w - 1, v);
  }
  max_azimuth_ = forward ? az + 0.02 : 4.0;
}

Colour Renderer::floor_colour(const FloorStyle& s, double x, double y) noexcept {
  return FloorTexture(s).at(x, y, 1.0);
}

bool Renderer::render(const World& world, const sim::Pose& pose, double t, cv::Mat& frame) noexcept {
  const int w = camera_->width(), h = camera_->height();
  std::unique_lock<std::mutex> lock;
  try {
    lock = lock_.hold();
    frame.create(h, w, CV_8UC3);
  } catch (...) {
    return false;
  }
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.phi) || !std::isfinite(t)) {
    frame.setTo(cv::Scalar::all(0));
    return false;
  }
  const Eigen::Vector3d c = camera_->centre();
  const RobotFrame robot(pose);
  // The camera's lighting (RenderParams) and the world's (World::light), one on top of the other.
  const double light = params_.light_gain *
                       (1.0 + params_.light_variation * std::sin(2.0 * kPi * t / params_.light_period)) *
                       world.light.gain * (1.0 + world.light.variation * std::sin(2.0 * kPi * t / world.light.period));
  const Colour sky = world.sky;
  // Floor and sky.
  const FloorTexture floor(world.floor);
  const std::uint8_t sky0 = clamp8(sky[0] * light), sky1 = clamp8(sky[1] * light), sky2 = clamp8(sky[2] * light);
  for (int v = 0; v < h; ++v) {
    std::uint8_t* out = frame.ptr<std::uint8_t>(v);
    const float* f = floor_.data() + static_cast<std::size_t>(v) * w * 3;
    float* z = depth_.data() + static_cast<std::size_t>(v) * w;
    for (int u = 0; u < w; ++u, f += 3, out += 3) {
      if (!(f[2] == f[2])) {
        z[u] = std::numeric_limits<float>::infinity();
        out[0] = sky0;
        out[1] = sky1;
        out[2] = sky2;
        continue;
      }
      const Eigen::Vector2d wp = robot.to_world(f[0], f[1]);
      const Colour col = floor.at(wp.x(), wp.y(), light);
      z[u] = f[2];
      out[0] = col[0];
      out[1] = col[1];
      out[2] = col[2];
    }
  }
  // Obstacles, each inside its projected bounding rectangle.
  const Eigen::Vector3d light_dir = Eigen::Vector3d(0.4, 0.5, 0.75).normalized();
  const Eigen::Vector2d light_h = robot.direction_to_robot(light_dir.x(), light_dir.y());
  const Eigen::Vector3d lr(light_h.x(), light_h.y(), light_dir.z());
  for (const auto& o : world.obstacles) {
    const Eigen::Vector2d centre_w = o.position_at(t);
    const Eigen::Vector2d centre = robot.to_robot(centre_w);
    const double br = o.bounding_radius();
    const double horiz = (centre - c.head<2>()).norm();
    if (horiz - br > params_.max_range) continue;
    if (centre.y() + br < c.y() - 1e-9) continue;  // wholly behind the camera
    const bool inside = horiz <= br;
    if (!inside) {  // outside the horizontal field of view
      const double azimuth = std::atan2(std::abs(centre.x() - c.x()), centre.y() - c.y());
      if (azimuth - std::asin(std::min(1.0, br / horiz)) > max_azimuth_) continue;
    }
    // Bounding rectangle from points on the top and bottom outlines.
    int u0 = w, u1 = -1, v0 = h, v1 = -1;
    bool whole = inside;
    const double brp = br * 1.036;  // the 12-gon around the bounding circle
    for (int k = 0; k < 12 && !whole; ++k) {
      const double a = 2.0 * kPi * k / 12;
      const Eigen::Vector2d off(brp * std::cos(a), brp * std::sin(a));
      for (double z : {0.0, o.height}) {
        Eigen::Vector3d px;
        if (!camera_->project({centre.x() + off.x(), centre.y() + off.y(), z}, px)) {
          if (z == 0.0) whole = true;  // a base point cannot be seen: take the whole image
          if (z > 0.0) v0 = 0;         // above the camera: up to the top edge
          continue;
        }
        u0 = std::min(u0, static_cast<int>(std::floor(px.x())) - 2);
        u1 = std::max(u1, static_cast<int>(std::ceil(px.x())) + 2);
        v0 = std::min(v0, static_cast<int>(std::floor(px.y())) - 2);
        v1 = std::max(v1, static_cast<int>(std::ceil(px.y())) + 2);
      }
    }
    if (whole) {
      u0 = 0;
      u1 = w - 1;
      v0 = 0;
      v1 = h - 1;
    }
    u0 = std::max(u0, 0);
    v0 = std::max(v0, 0);
    u1 = std::min(u1, w - 1);
    v1 = std::min(v1, h - 1);
    if (u0 > u1 || v0 > v1) continue;
    // Obstacle frame: the box's own axes (cylinders: the robot frame's), origin at its centre.
    const double yaw_r = o.yaw - (pose.phi - kPi / 2);  // box yaw seen in the robot frame
    const double cyw = std::cos(yaw_r), syw = std::sin(yaw_r);
    const double ox = c.x() - centre.x(), oy = c.y() - centre.y(), oz = c.z();
    const double lx = o.shape == Shape::box ? cyw * ox + syw * oy : ox;
    const double ly = o.shape == Shape::box ? -syw * ox + cyw * oy : oy;
    const double hx = 0.5 * o.size.x(), hy = 0.5 * o.size.y();
    if (o.shape == Shape::cylinder && ox * ox + oy * oy <= o.radius * o.radius && oz <= o.height) continue;
    for (int v = v0; v <= v1; ++v) {
      std::uint8_t* out = frame.ptr<std::uint8_t>(v);
      for (int u = u0; u <= u1; ++u) {
        const std::size_t idx = static_cast<std::size_t>(v) * w + u;
        const float* r = ray_.data() + idx * 3;
        double tx = r[0], ty = r[1];
        const double tz = r[2];
        double hit = std::numeric_limits<double>::infinity();
        Eigen::Vector3d normal = Eigen::Vector3d::Zero();
        double shade_coord = 0.0;
        if (o.shape == Shape::cylinder) {
          const double a = tx * tx + ty * ty;
          if (a < 1e-12) continue;
          const double b = ox * tx + oy * ty;
          const double cc = ox * ox + oy * oy - o.radius * o.radius;
          const double disc = b * b - a * cc;
          if (disc < 0.0) continue;
          const double s = (-b - std::sqrt(disc)) / a;
          if (s > 0.0) {
            const double z = oz + s * tz;
            if (z >= 0.0 && z <= o.height) {
              hit = s;
              normal = {(ox + s * tx) / o.radius, (oy + s * ty) / o.radius, 0.0};
              shade_coord = std::atan2(normal.y(), normal.x()) + (pose.phi - kPi / 2);
            } else if (z > o.height && tz < 0.0) {
              const double st = (o.height - oz) / tz;
              const double px = ox + st * tx, py = oy + st * ty;
              if (st > 0.0 && px * px + py * py <= o.radius * o.radius) {
                hit = st;
                normal = {0.0, 0.0, 1.0};
              }
            }
          }
        } else {
          const double dx = cyw * tx + syw * ty, dy = -syw * tx + cyw * ty;
          double tmin = 0.0, tmax = std::numeric_limits<double>::infinity();
          int axis = -1;
          double sign = 0.0;
          const double o3[3] = {lx, ly, oz}, d3[3] = {dx, dy, tz}, lo3[3] = {-hx, -hy, 0.0},
                       hi3[3] = {hx, hy, o.height};
          bool miss = false;
          for (int k = 0; k < 3 && !miss; ++k) {
            if (std::abs(d3[k]) < 1e-12) {
              if (o3[k] < lo3[k] || o3[k] > hi3[k]) miss = true;
              continue;
            }
            double t0 = (lo3[k] - o3[k]) / d3[k], t1 = (hi3[k] - o3[k]) / d3[k];
            double sgn = -1.0;
            if (t0 > t1) {
              std::swap(t0, t1);
              sgn = 1.0;
            }
            if (t0 > tmin) {
              tmin = t0;
              axis = k;
              sign = sgn;
            }
            tmax = std::min(tmax, t1);
            if (tmin > tmax) miss = true;
          }
          if (miss || axis < 0) continue;
          hit = tmin;
          Eigen::Vector3d nl = Eigen::Vector3d::Zero();
          nl[axis] = sign;
          normal = {cyw * nl.x() - syw * nl.y(), syw * nl.x() + cyw * nl.y(), nl.z()};
          const double px = lx + hit * dx, py = ly + hit * dy;
          shade_coord = (axis == 0 ? py : px) * 8.0;
        }
        if (!(hit < depth_[idx])) continue;
        depth_[idx] = static_cast<float>(hit);
        // Lambert shading with the light fixed in the world (lr: rotated into the robot frame).
        const double diffuse = std::max(0.0, normal.dot(lr));
        const double stripe = (std::sin(6.0 * shade_coord) > 0.0 ? 1.0 : 1.0 - o.stripes);
        const double k = light * (params_.ambient + (1.0 - params_.ambient) * diffuse) * stripe;
        std::uint8_t* p = out + 3 * u;
        p[0] = clamp8(o.colour[0] * k);
        p[1] = clamp8(o.colour[1] * k);
        p[2] = clamp8(o.colour[2] * k);
      }
    }
  }
  // Sensor noise (triangular distribution with the requested standard deviation).
  const double noise_std = std::hypot(params_.noise_std, world.light.noise);
  if (noise_std > 0.0) {
    Rng rng = Rng::stream(params_.seed, frame_count_);
    const double scale = noise_std * std::sqrt(6.0);
    for (int v = 0; v < h; ++v) {
      std::uint8_t* out = frame.ptr<std::uint8_t>(v);
      for (int k = 0; k < 3 * w; k += 2) {
        const std::uint64_t bits = rng();
        for (int q = 0; q < 2 && k + q < 3 * w; ++q) {
          const auto a = static_cast<double>((bits >> (32 * q)) & 0xFFFF) / 65535.0;
          const auto b = static_cast<double>((bits >> (32 * q + 16)) & 0xFFFF) / 65535.0;
          out[k + q] = clamp8(out[k + q] + (a + b - 1.0) * scale);
        }
      }
    }
  }
  ++frame_count_;
  return true;
}

}  // namespace harmonav::nav
