// harmonav::nav: the simulated camera.
#include "harmonav/nav/render.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "harmonav/error.hpp"
#include "harmonav/nav/frames.hpp"
#include "harmonav/rng.hpp"

#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
#define HARMONAV_RENDER_AVX2 1
#include <immintrin.h>
#define HARMONAV_AVX2 __attribute__((target("avx2")))  // no "fma": no contraction of a * b + c
#endif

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

// floor(v) as an integer, without a library call: truncation, one down for negative fractions.
// The same value as static_cast<int64_t>(std::floor(v)) wherever that is defined (|v| < 2^63).
inline std::int64_t floor_i64(double v) noexcept {
  if (!(std::abs(v) < 4.0e18)) return static_cast<std::int64_t>(std::floor(v));
  const auto t = static_cast<std::int64_t>(v);
  return t - (static_cast<double>(t) > v ? 1 : 0);
}

// The floor's texture (tiles of two colours, a hashed grain per grain cell), lit by `light`:
// Renderer::floor_colour (light 1) and every floor pixel of a frame. A point's colour depends on
// its cell only (the grain cell and the tile's parity): a frame's neighbouring pixels mostly share
// cells, and the colour is computed once per run of them.
class FloorTexture {
 public:
  struct Cell {
    std::int64_t gx{0}, gy{0};
    bool odd{false};
    bool operator==(const Cell& o) const noexcept { return gx == o.gx && gy == o.gy && odd == o.odd; }
  };
  explicit FloorTexture(const FloorStyle& s) noexcept : s_(s), inv_tile_(1.0 / s.tile), inv_grain_(1.0 / s.grain) {}
  template <bool kFast = true>
  Cell cell(double x, double y) const noexcept {
    auto fl = [](double v) { return kFast ? floor_i64(v) : static_cast<std::int64_t>(std::floor(v)); };
    const std::int64_t tx = fl(x * inv_tile_), ty = fl(y * inv_tile_);
    return {fl(x * inv_grain_), fl(y * inv_grain_), ((tx + ty) & 1) != 0};
  }
  Colour colour(const Cell& c, double light) const noexcept {
    const Colour& base = c.odd ? s_.colour2 : s_.colour;
    const double grain = (static_cast<double>(hash2(c.gx, c.gy) & 0xFFFF) * (2.0 / 65535.0) - 1.0) * s_.noise;
    return {clamp8((base[0] + grain) * light), clamp8((base[1] + grain) * light), clamp8((base[2] + grain) * light)};
  }
  Colour at(double x, double y, double light) const noexcept { return colour(cell(x, y), light); }
  double inv_tile() const noexcept { return inv_tile_; }
  double inv_grain() const noexcept { return inv_grain_; }

 private:
  const FloorStyle& s_;
  double inv_tile_, inv_grain_;
};

// Whether sin(x) > 0, from x / pi: false at and next to multiples of pi (the caller then asks
// std::sin), else the parity of the half-turn. `known` says whether the answer is certain.
inline bool sine_positive(double x, bool& known) noexcept {
  const double k = x * (1.0 / kPi);
  known = false;
  if (!(std::abs(k) < 1e15)) return false;
  const std::int64_t m = floor_i64(k);
  const double frac = k - static_cast<double>(m);
  const double margin = 1e-9 * (1.0 + std::abs(k));
  if (!(frac > margin && frac < 1.0 - margin)) return false;
  known = true;
  return (m & 1) == 0;
}

// ------------------------------------------------------------------ the floor, row by row

// What a frame's floor rows need: the pose, the texture, the lighting and the sky's colour.
struct FloorFrame {
  const RobotFrame& robot;
  double x, y;  // the pose's position (RobotFrame's translation)
  const FloorTexture& texture;
  double light;
  std::uint8_t sky[3];
};

// Per row: fx, fy, fs the floor point (robot frame) and ray length of each pixel (NaN off the
// floor); z the depth written, out the BGR pixels.
using FloorRowFn = void (*)(const FloorFrame&, const float*, const float*, const float*, float*, std::uint8_t*, int);

inline void put(std::uint8_t* p, const Colour& c) noexcept {
  p[0] = c[0];
  p[1] = c[1];
  p[2] = c[2];
}

void floor_row_reference(const FloorFrame& F, const float* fx, const float* fy, const float* fs, float* z,
                         std::uint8_t* out, int n) {
  for (int u = 0; u < n; ++u, out += 3) {
    if (!(fs[u] == fs[u])) {
      z[u] = std::numeric_limits<float>::infinity();
      put(out, {F.sky[0], F.sky[1], F.sky[2]});
      continue;
    }
    const Eigen::Vector2d wp = F.robot.to_world(fx[u], fy[u]);
    z[u] = fs[u];
    put(out, F.texture.colour(F.texture.cell<false>(wp.x(), wp.y()), F.light));
  }
}

// The texture colour of the last cell met in a row: pixels in a row of one cell take it.
struct CellCache {
  FloorTexture::Cell cell;
  Colour colour{0, 0, 0};
  bool valid{false};
  const Colour& get(const FloorFrame& F, const FloorTexture::Cell& c) noexcept {
    if (!valid || !(c == cell)) {
      cell = c;
      colour = F.texture.colour(c, F.light);
      valid = true;
    }
    return colour;
  }
};

inline void floor_pixel(const FloorFrame& F, float x, float y, float s, float& z, std::uint8_t* out,
                        CellCache& cache) noexcept {
  if (!(s == s)) {
    z = std::numeric_limits<float>::infinity();
    put(out, {F.sky[0], F.sky[1], F.sky[2]});
    return;
  }
  const Eigen::Vector2d wp = F.robot.to_world(x, y);
  z = s;
  put(out, cache.get(F, F.texture.cell(wp.x(), wp.y())));
}

void floor_row_plain(const FloorFrame& F, const float* fx, const float* fy, const float* fs, float* z,
                     std::uint8_t* out, int n) {
  CellCache cache;
  for (int u = 0; u < n; ++u) floor_pixel(F, fx[u], fy[u], fs[u], z[u], out + 3 * u, cache);
}

#if HARMONAV_RENDER_AVX2
// Four pixels at a time: the world point by the same operations as RobotFrame::to_world, the
// cells by vroundpd (std::floor's value), the tile's parity from the sum of the tile indices;
// four pixels in one cell take the cached colour. Groups with a pixel off the floor, or with an
// index beyond 2^50, go pixel by pixel.
HARMONAV_AVX2 void floor_row_avx2(const FloorFrame& F, const float* fx, const float* fy, const float* fs, float* z,
                                  std::uint8_t* out, int n) {
  const RobotFrame& R = F.robot;
  const __m256d X = _mm256_set1_pd(F.x), Y = _mm256_set1_pd(F.y);
  const __m256d C = _mm256_set1_pd(R.cos_phi()), S = _mm256_set1_pd(R.sin_phi());
  const __m256d it = _mm256_set1_pd(F.texture.inv_tile()), ig = _mm256_set1_pd(F.texture.inv_grain());
  const __m256d half = _mm256_set1_pd(0.5), two = _mm256_set1_pd(2.0), limit = _mm256_set1_pd(0x1.0p50);
  const __m256d sign = _mm256_set1_pd(-0.0);
  CellCache cache;
  int u = 0;
  for (; u + 4 <= n; u += 4) {
    const __m128 s4 = _mm_loadu_ps(fs + u);
    if (_mm_movemask_ps(_mm_cmpunord_ps(s4, s4))) {
      for (int j = 0; j < 4; ++j) floor_pixel(F, fx[u + j], fy[u + j], fs[u + j], z[u + j], out + 3 * (u + j), cache);
      continue;
    }
    const __m256d r = _mm256_cvtps_pd(_mm_loadu_ps(fx + u)), f = _mm256_cvtps_pd(_mm_loadu_ps(fy + u));
    const __m256d x = _mm256_add_pd(_mm256_add_pd(X, _mm256_mul_pd(r, S)), _mm256_mul_pd(f, C));
    const __m256d y = _mm256_add_pd(_mm256_sub_pd(Y, _mm256_mul_pd(r, C)), _mm256_mul_pd(f, S));
    const __m256d tx = _mm256_floor_pd(_mm256_mul_pd(x, it)), ty = _mm256_floor_pd(_mm256_mul_pd(y, it));
    const __m256d gx = _mm256_floor_pd(_mm256_mul_pd(x, ig)), gy = _mm256_floor_pd(_mm256_mul_pd(y, ig));
    const __m256d big = _mm256_max_pd(_mm256_max_pd(_mm256_andnot_pd(sign, tx), _mm256_andnot_pd(sign, ty)),
                                      _mm256_max_pd(_mm256_andnot_pd(sign, gx), _mm256_andnot_pd(sign, gy)));
    if (_mm256_movemask_pd(_mm256_cmp_pd(big, limit, _CMP_NLT_UQ))) {
      for (int j = 0; j < 4; ++j) floor_pixel(F, fx[u + j], fy[u + j], fs[u + j], z[u + j], out + 3 * (u + j), cache);
      continue;
    }
    _mm_storeu_ps(z + u, s4);
    const __m256d sum = _mm256_add_pd(tx, ty);  // exact below 2^51
    const __m256d odd = _mm256_sub_pd(sum, _mm256_mul_pd(two, _mm256_floor_pd(_mm256_mul_pd(sum, half))));
    alignas(32) double gxa[4], gya[4], odda[4];
    _mm256_store_pd(gxa, gx);
    _mm256_store_pd(gya, gy);
    _mm256_store_pd(odda, odd);
    for (int j = 0; j < 4; ++j) {
      const FloorTexture::Cell cell{static_cast<std::int64_t>(gxa[j]), static_cast<std::int64_t>(gya[j]),
                                    odda[j] != 0.0};
      put(out + 3 * (u + j), cache.get(F, cell));
    }
  }
  for (; u < n; ++u) floor_pixel(F, fx[u], fy[u], fs[u], z[u], out + 3 * u, cache);
}
#endif

FloorRowFn floor_row_fast() {
  static const FloorRowFn fn = [] {
#if HARMONAV_RENDER_AVX2
    if (__builtin_cpu_supports("avx2")) return &floor_row_avx2;
#endif
    return &floor_row_plain;
  }();
  return fn;
}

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
  const std::size_t plane = static_cast<std::size_t>(w) * h;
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
          const std::size_t i = static_cast<std::size_t>(v) * w + u;
          floor_[i] = static_cast<float>(fx);
          floor_[plane + i] = static_cast<float>(fy);
          floor_[2 * plane + i] = static_cast<float>(s);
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
  return draw<true>(world, pose, t, frame);
}

bool Renderer::render_reference(const World& world, const sim::Pose& pose, double t, cv::Mat& frame) noexcept {
  return draw<false>(world, pose, t, frame);
}

// kFast: floors without library calls, one texture colour per run of pixels in one cell, and the
// stripes' sign of a sine decided without std::sin and std::atan2 wherever it is certain (next to
// a stripe's edge the reference's own expression decides): the same bytes as kFast = false, the
// first implementation, kept for the tests and bench/nav/bench_render.
template <bool kFast>
bool Renderer::draw(const World& world, const sim::Pose& pose, double t, cv::Mat& frame) noexcept {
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
  const FloorFrame ff{robot, pose.x, pose.y, floor, light, {sky0, sky1, sky2}};
  const std::size_t plane = static_cast<std::size_t>(w) * h;
  const FloorRowFn row_fn = kFast ? floor_row_fast() : floor_row_reference;
  for (int v = 0; v < h; ++v) {
    const std::size_t i = static_cast<std::size_t>(v) * w;
    row_fn(ff, floor_.data() + i, floor_.data() + plane + i, floor_.data() + 2 * plane + i, depth_.data() + i,
           frame.ptr<std::uint8_t>(v), w);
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
    const double beta = pose.phi - kPi / 2;  // the robot frame's x axis in the world, for the stripes
    const double c6b = std::cos(6.0 * beta), s6b = std::sin(6.0 * beta);
    const double cyl_margin = 1e-9 * (4.0 + std::abs(beta));
    // A box is missed by every ray whose floor point lies, with the camera, beyond one of the box's
    // faces (the segment from the camera to that point stays in the face's outer half-space): a hit,
    // if any, would lie behind the floor. 1 mm covers the float tables' rounding many times over.
    constexpr double kCull = 1e-3;
    const bool out_px = lx > hx, out_nx = lx<-hx, out_py = ly> hy, out_ny = ly < -hy;
    const bool box_cull = kFast && o.shape == Shape::box && (out_px || out_nx || out_py || out_ny);
    const float* floor_x = floor_.data();
    const float* floor_y = floor_x + static_cast<std::size_t>(w) * h;
    const float* floor_s = floor_y + static_cast<std::size_t>(w) * h;
    for (int v = v0; v <= v1; ++v) {
      std::uint8_t* out = frame.ptr<std::uint8_t>(v);
      for (int u = u0; u <= u1; ++u) {
        const std::size_t idx = static_cast<std::size_t>(v) * w + u;
        if (box_cull && floor_s[idx] == floor_s[idx]) {
          const double qx = floor_x[idx] - centre.x(), qy = floor_y[idx] - centre.y();
          const double px = cyw * qx + syw * qy, py = -syw * qx + cyw * qy;
          if ((out_px && px > hx + kCull) || (out_nx && px < -hx - kCull) || (out_py && py > hy + kCull) ||
              (out_ny && py < -hy - kCull))
            continue;
        }
        const float* r = ray_.data() + idx * 3;
        double tx = r[0], ty = r[1];
        const double tz = r[2];
        double hit = std::numeric_limits<double>::infinity();
        Eigen::Vector3d normal = Eigen::Vector3d::Zero();
        double shade_coord = 0.0;
        bool side = false;  // a cylinder's side: its stripes follow the normal's angle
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
              side = true;
              if constexpr (!kFast) shade_coord = std::atan2(normal.y(), normal.x()) + (pose.phi - kPi / 2);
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
        bool bright;  // sin(6 * shade_coord) > 0
        if constexpr (kFast) {
          bool known = false;
          if (side) {
            // the sign of sin(6 (phi_n + beta)), phi_n the normal's angle: Im(n^6 e^(6 i beta)), n = nx + i ny
            const double nx = normal.x(), ny = normal.y();
            const double x2 = nx * nx - ny * ny, y2 = 2.0 * nx * ny;
            const double x3 = x2 * nx - y2 * ny, y3 = x2 * ny + y2 * nx;
            const double x6 = x3 * x3 - y3 * y3, y6 = 2.0 * x3 * y3;
            const double im = x6 * s6b + y6 * c6b;
            const double r2 = nx * nx + ny * ny;
            known = std::abs(im) > cyl_margin * (r2 * r2 * r2);
            bright = im > 0.0;
            if (!known) bright = std::sin(6.0 * (std::atan2(ny, nx) + (pose.phi - kPi / 2))) > 0.0;
          } else if (o.shape == Shape::box) {
            bright = sine_positive(6.0 * shade_coord, known);
            if (!known) bright = std::sin(6.0 * shade_coord) > 0.0;
          } else {
            bright = false;  // the top: sin(0)
          }
        } else {
          bright = std::sin(6.0 * shade_coord) > 0.0;
        }
        const double stripe = (bright ? 1.0 : 1.0 - o.stripes);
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
