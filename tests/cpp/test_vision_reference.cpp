// Algorithm 2 and the image planner against straightforward references: the stages as OpenCV
// calls and the arithmetic written out, and the planner as it was written before its steps were
// tabulated, on random and rendered frames, with every version of the row functions this CPU runs
// (the plain ones included).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <opencv2/imgproc.hpp>
#include <string>
#include <utility>
#include <vector>

#include "harmonav/error.hpp"
#include "harmonav/nav/render.hpp"
#include "harmonav/nav/world.hpp"
#include "harmonav/vision/camera.hpp"
#include "harmonav/vision/pipeline.hpp"
#include "harmonav/vision/planner.hpp"
#include "pipeline_rows.hpp"
#include "vision_support.hpp"

using namespace harmonav;
using namespace harmonav::vision;

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();

using test::reflect;

// Algorithm 2 as OpenCV calls and loops: cvtColor, GaussianBlur, LUT, the 3 x 3 geometric mean
// written out (logs, column sums (above + here) + below, row sums (left + centre) + right, times
// 1/9, cv::exp, minus one, convertTo's rounding), threshold with Otsu and its class means.
cv::Mat reference_binary(const cv::Mat& image, const PipelineParams& p) {
  cv::Mat grey, blurred, contrast;
  if (image.channels() == 3)
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  else
    grey = image.clone();
  if (p.blur_kernel > 1)
    cv::GaussianBlur(grey, blurred, cv::Size(p.blur_kernel, p.blur_kernel), p.blur_sigma, p.blur_sigma,
                     cv::BORDER_REFLECT_101);
  else
    blurred = grey;
  if (p.contrast == ContrastMethod::linear)
    cv::LUT(blurred, contrast_table(p.contrast_gain, p.contrast_pivot), contrast);
  else
    contrast = blurred;
  const int rows = contrast.rows, cols = contrast.cols;
  const cv::Mat geo = test::geometric_mean_by_hand(contrast);
  cv::Mat binary;
  bool one_class = false;
  if (p.threshold == ThresholdMethod::otsu) {
    cv::Mat ignored;
    const double t = cv::threshold(geo, ignored, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
    double n_lo = 0, s_lo = 0, n_hi = 0, s_hi = 0;
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < cols; ++c) {
        const int g = geo.at<std::uint8_t>(r, c);
        (g <= t ? n_lo : n_hi) += 1;
        (g <= t ? s_lo : s_hi) += g;
      }
    const double below = n_lo > 0 ? s_lo / n_lo : std::nan(""), above = n_hi > 0 ? s_hi / n_hi : std::nan("");
    one_class = !(above - below >= p.min_class_separation);
    cv::threshold(geo, binary, one_class ? p.fixed_threshold : t, 255, cv::THRESH_BINARY);
  } else {
    cv::threshold(geo, binary, p.fixed_threshold, 255, cv::THRESH_BINARY);
  }
  bool dark = p.free_side == FreeSide::dark;
  if (p.free_side == FreeSide::floor && !one_class) {
    const int band_rows = std::max(1, rows / 8), band_cols = std::max(1, cols / 2);
    const cv::Mat band = binary(cv::Rect((cols - band_cols) / 2, rows - band_rows, band_cols, band_rows));
    dark = 2 * cv::countNonZero(band) < band_rows * band_cols;
  }
  if (dark) cv::bitwise_not(binary, binary);
  return binary;
}

cv::Mat random_frame(cv::RNG& rng, int rows, int cols, int type, bool smooth) {
  cv::Mat img(rows, cols, type);
  rng.fill(img, cv::RNG::UNIFORM, 0, 256);
  if (smooth) cv::GaussianBlur(img, img, cv::Size(7, 7), 3.0);  // like a camera frame
  return img;
}

// Rendered views: BARN scenes and example worlds from their starts and turned.
std::vector<cv::Mat> rendered_frames(int w, int h) {
  const std::string data = std::string(HARMONAV_SOURCE_DIR) + "/python/harmonav/data/";
  auto cam = std::make_shared<PinholeCamera>(PinholeParams::from_fov(w, h, 90.0 * kPi / 180, 0.5, 34.0 * kPi / 180));
  nav::Renderer renderer(cam);
  std::vector<cv::Mat> frames;
  for (const std::string world_file : {"barn/barn_007.json", "barn/barn_200.json", "worlds/environment_1.json"}) {
    const nav::World world = nav::load_world(data + world_file);
    for (const double turn : {0.0, 0.7}) {
      sim::Pose pose = world.start;
      pose.phi += turn;
      cv::Mat frame;
      if (renderer.render(world, pose, 0.0, frame)) frames.push_back(frame);
    }
  }
  return frames;
}

bool same(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::countNonZero(a != b) == 0;
}

// Every version of the row functions in turn (plain first), the chosen one restored at the end.
template <class Check>
void for_each_version(Check&& check) {
  for (const rows::Kernels* k : rows::supported()) {
    rows::choose(k);
    check(k == &rows::plain() ? std::string("plain rows") : std::string("vectorised rows"));
  }
  rows::choose(nullptr);
}

// The image planner as it was written before its steps' lengths were tabulated: every step's
// length computed where it is taken, the steps out of a cell scanned outward from it.
struct ReferencePlanner {
  std::shared_ptr<const CameraModel> camera_;
  PlannerParams params_;
  int cell_{4}, rows_{0}, cols_{0}, offset_{0};
  std::vector<Eigen::Vector2d> floor_;
  std::vector<char> valid_;
  std::vector<int> half_cells_, row_lo_, row_hi_, lateral_limit_;
  std::vector<double> lateral_step_;
  cv::Mat free_, clear_;
  std::vector<double> cost_, clearance_, step_weight_;
  std::vector<std::uint8_t> and_row_;
  std::vector<int> parent_;

  ReferencePlanner(std::shared_ptr<const CameraModel> camera, PlannerParams params)
      : camera_(std::move(camera)), params_(params) {
    if (!camera_) throw ConfigError("camera", "missing");
    params_.validate();
    const int w = camera_->width(), h = camera_->height();
    cell_ = std::max(1, static_cast<int>(std::lround(static_cast<double>(w) / params_.grid_columns)));
    cols_ = w / cell_;
    rows_ = h / cell_;
    offset_ = (w - cols_ * cell_) / 2;
    require(cols_ >= 3 && rows_ >= 2, "grid_columns",
            "too coarse for a " + std::to_string(w) + "x" + std::to_string(h) + " image");
    const int v_offset = h - rows_ * cell_;  // leftover rows at the top: the grid sits on the bottom edge
    floor_.assign(static_cast<std::size_t>(rows_) * cols_, Eigen::Vector2d::Zero());
    valid_.assign(floor_.size(), 0);
    for (int i = 0; i < rows_; ++i)
      for (int j = 0; j < cols_; ++j) {
        const Eigen::Vector2d px(offset_ + j * cell_ + 0.5 * (cell_ - 1), v_offset + i * cell_ + 0.5 * (cell_ - 1));
        Eigen::Vector2d f;
        const std::size_t k = static_cast<std::size_t>(i) * cols_ + j;
        if (camera_->image_to_floor(px, f)) {
          floor_[k] = f;
          valid_[k] = 1;
        }
      }
    const double r = params_.half_width + params_.margin;
    const int jc = cols_ / 2;
    half_cells_.assign(rows_, cols_);
    lateral_step_.assign(rows_, kInf);
    row_lo_.assign(rows_, 0);
    row_hi_.assign(rows_, rows_ - 1);
    lateral_limit_.assign(rows_, 0);
    auto depth = [&](int i) { return floor_[static_cast<std::size_t>(i) * cols_ + jc].y(); };
    auto ok = [&](int i) { return valid_[static_cast<std::size_t>(i) * cols_ + jc] != 0; };
    for (int i = 0; i < rows_; ++i) {
      if (!ok(i) || !valid_[static_cast<std::size_t>(i) * cols_ + jc - 1]) continue;
      const double dx = std::abs(floor_[static_cast<std::size_t>(i) * cols_ + jc].x() -
                                 floor_[static_cast<std::size_t>(i) * cols_ + jc - 1].x());
      lateral_step_[i] = dx;
      half_cells_[i] = std::min(cols_, static_cast<int>(std::ceil(r / std::max(dx, 1e-9) - 1e-9)));
      int lo = i, hi = i;
      while (lo - 1 >= 0 && ok(lo - 1) && depth(lo - 1) - depth(i) <= r) --lo;
      while (hi + 1 < rows_ && ok(hi + 1) && depth(i) - depth(hi + 1) <= r) ++hi;
      row_lo_[i] = lo;
      row_hi_[i] = hi;
    }
    for (int i = 0; i + 1 < rows_; ++i) {
      if (!ok(i) || !ok(i + 1) || !std::isfinite(lateral_step_[i])) continue;
      const double dy = std::max(0.0, depth(i) - depth(i + 1));
      const double reach = std::tan(params_.max_heading) * dy / lateral_step_[i];
      lateral_limit_[i] = std::min(params_.max_lateral_cells, static_cast<int>(std::ceil(reach)) + 1);
    }
    free_ = cv::Mat::zeros(rows_, cols_, CV_8U);
    clear_ = cv::Mat::zeros(rows_, cols_, CV_8U);
  }

  PlanStatus plan(const cv::Mat& binary, const Eigen::Vector2d& goal, ImagePath& path) noexcept {
    path = ImagePath{};
    auto fail = [&](PlanStatus s) {
      path.status = s;
      return s;
    };
    if (binary.empty() || binary.type() != CV_8UC1 || binary.cols != camera_->width() ||
        binary.rows != camera_->height()) {
      path.message = "expected a " + std::to_string(camera_->width()) + " x " + std::to_string(camera_->height()) +
                     " one-channel 8-bit image, got " + std::to_string(binary.cols) + " x " +
                     std::to_string(binary.rows) + " with " + std::to_string(binary.channels()) + " channel(s)" +
                     (binary.depth() == CV_8U ? "" : ", not 8-bit");
      return fail(PlanStatus::bad_image);
    }
    if (!goal.allFinite()) {
      path.message = "must be finite, got (" + detail::to_text(goal.x()) + ", " + detail::to_text(goal.y()) + ")";
      return fail(PlanStatus::bad_goal);
    }
    try {
      const int R = rows_, C = cols_, cs = cell_;
      const int v_offset = binary.rows - R * cs;
      // Cells whose pixels are all free: the AND of the cell row's pixel rows, then of each cell's
      // columns, is 255 only if every pixel is.
      const int span = C * cs;
      and_row_.resize(static_cast<std::size_t>(span));
      for (int i = 0; i < R; ++i) {
        std::uint8_t* acc = and_row_.data();
        const std::uint8_t* first = binary.ptr<std::uint8_t>(v_offset + i * cs) + offset_;
        std::copy(first, first + span, acc);
        for (int dv = 1; dv < cs; ++dv) {
          const std::uint8_t* in = binary.ptr<std::uint8_t>(v_offset + i * cs + dv) + offset_;
          for (int u = 0; u < span; ++u) acc[u] &= in[u];
        }
        std::uint8_t* out = free_.ptr<std::uint8_t>(i);
        for (int j = 0; j < C; ++j) {
          std::uint8_t m = 255;
          for (int du = 0; du < cs; ++du) m &= acc[j * cs + du];
          out[j] = m == 255 && valid_[static_cast<std::size_t>(i) * C + j] ? 255 : 0;
        }
      }
      // Lateral footprint: every cell within half_cells_ of (i, j) in row i free, inside the image.
      cv::Mat lateral(R, C, CV_8U);
      std::vector<int> prefix(C + 1);
      for (int i = 0; i < R; ++i) {
        const std::uint8_t* f = free_.ptr<std::uint8_t>(i);
        prefix[0] = 0;
        for (int j = 0; j < C; ++j) prefix[j + 1] = prefix[j] + (f[j] ? 0 : 1);
        const int w = half_cells_[i];
        std::uint8_t* out = lateral.ptr<std::uint8_t>(i);
        for (int j = 0; j < C; ++j)
          out[j] = (j - w >= 0 && j + w < C && prefix[j + w + 1] - prefix[j - w] == 0) ? 255 : 0;
      }
      // Depth footprint: the rows within the half-width in depth, at the same column.
      std::vector<int> colsum(static_cast<std::size_t>(R + 1) * C, 0);
      for (int i = 0; i < R; ++i) {
        const std::uint8_t* l = lateral.ptr<std::uint8_t>(i);
        for (int j = 0; j < C; ++j)
          colsum[static_cast<std::size_t>(i + 1) * C + j] =
              colsum[static_cast<std::size_t>(i) * C + j] + (l[j] ? 0 : 1);
      }
      for (int i = 0; i < R; ++i) {
        std::uint8_t* out = clear_.ptr<std::uint8_t>(i);
        const int lo = row_lo_[i], hi = row_hi_[i];
        for (int j = 0; j < C; ++j)
          out[j] = colsum[static_cast<std::size_t>(hi + 1) * C + j] - colsum[static_cast<std::size_t>(lo) * C + j] == 0
                       ? 255
                       : 0;
      }
      // Lateral clearance [m] of each clear cell to the nearest cell that is not clear.
      clearance_.assign(static_cast<std::size_t>(R) * C, 0.0);
      for (int i = 0; i < R; ++i) {
        const std::uint8_t* c = clear_.ptr<std::uint8_t>(i);
        double* out = clearance_.data() + static_cast<std::size_t>(i) * C;
        int last = -1;
        for (int j = 0; j < C; ++j) {
          if (!c[j]) last = j;
          out[j] = last < 0 ? C : j - last;
        }
        last = C;
        for (int j = C - 1; j >= 0; --j) {
          if (!c[j]) last = j;
          out[j] = std::min(out[j], static_cast<double>(last - j)) * lateral_step_[i];
          if (!c[j]) out[j] = 0.0;
        }
      }
      // Cost per metre of a step into each cell: the length weight plus the clearance penalty.
      step_weight_.resize(clearance_.size());
      for (std::size_t k = 0; k < clearance_.size(); ++k) {
        const double s = std::max(0.0, 1.0 - clearance_[k] / params_.preferred_clearance);
        step_weight_[k] = params_.length_weight + params_.clearance_weight * s * s;
      }
      // Dynamic programming from the bottom row up.
      cost_.assign(static_cast<std::size_t>(R) * C, kInf);
      parent_.assign(static_cast<std::size_t>(R) * C, -1);
      const double tan_max = std::tan(params_.max_heading);
      {
        const int i = R - 1;
        const std::uint8_t* c = clear_.ptr<std::uint8_t>(i);
        // The first step crosses the blind zone below the image, unseen now: the bottom
        // row must be clear all the way from straight ahead to the start cell.
        int j0 = 0;
        for (int j = 1; j < C; ++j)
          if (std::abs(floor_[static_cast<std::size_t>(i) * C + j].x()) <
              std::abs(floor_[static_cast<std::size_t>(i) * C + j0].x()))
            j0 = j;
        int lo = j0, hi = j0;
        if (c[j0]) {
          while (lo - 1 >= 0 && c[lo - 1]) --lo;
          while (hi + 1 < C && c[hi + 1]) ++hi;
        } else {
          hi = lo - 1;  // blocked straight ahead: no start
        }
        for (int j = lo; j <= hi; ++j) {
          const std::size_t k = static_cast<std::size_t>(i) * C + j;
          if (!c[j]) continue;
          const Eigen::Vector2d& f = floor_[k];
          if (!(f.y() > 0.0) || std::abs(f.x()) > tan_max * f.y()) continue;
          const double len = f.norm();
          cost_[k] = len * step_weight_[k];
        }
      }
      for (int i = R - 2; i >= 0; --i) {
        const std::uint8_t* c = clear_.ptr<std::uint8_t>(i);
        const std::uint8_t* cb = clear_.ptr<std::uint8_t>(i + 1);
        const int L = lateral_limit_[i];
        if (L <= 0) continue;
        for (int jb = 0; jb < C; ++jb) {
          const std::size_t kb = static_cast<std::size_t>(i + 1) * C + jb;
          const double base = cost_[kb];
          if (!std::isfinite(base)) continue;
          const Eigen::Vector2d& fb = floor_[kb];
          // A step from (i + 1, jb) to (i, j): every cell between the two columns clear in both
          // rows, so the steps outward from jb end at the first cell that is not. (Each j is a
          // different cell: the order of the steps from one jb does not matter.)
          const auto step = [&](int j) {
            if (!c[j] || !cb[j]) return false;
            const std::size_t k = static_cast<std::size_t>(i) * C + j;
            const Eigen::Vector2d d = floor_[k] - fb;
            if (!(d.y() > 0.0) || std::abs(d.x()) > tan_max * d.y()) return true;
            const double len = d.norm();
            const double total = base + len * step_weight_[k];
            // Ties go to the step with the smaller lateral move, then to the left.
            if (total < cost_[k] ||
                (total == cost_[k] && parent_[k] >= 0 && std::abs(jb - j) < std::abs(parent_[k] % C - j))) {
              cost_[k] = total;
              parent_[k] = static_cast<int>(kb);
            }
            return true;
          };
          const int j0 = std::max(0, jb - L), j1 = std::min(C - 1, jb + L);
          if (!step(jb)) continue;
          for (int j = jb + 1; j <= j1 && step(j); ++j) {
          }
          for (int j = jb - 1; j >= j0 && step(j); --j) {
          }
        }
      }
      // The end: least path cost plus remaining distance to the goal.
      std::size_t best = floor_.size();
      double best_score = kInf;
      for (std::size_t k = 0; k < floor_.size(); ++k) {
        if (!std::isfinite(cost_[k])) continue;
        const double score = cost_[k] + (floor_[k] - goal).norm();
        const int j = static_cast<int>(k % C), jb = best < floor_.size() ? static_cast<int>(best % C) : 0;
        if (score < best_score || (score == best_score && std::abs(2 * j - (C - 1)) < std::abs(2 * jb - (C - 1)))) {
          best_score = score;
          best = k;
        }
      }
      if (best == floor_.size()) return fail(PlanStatus::no_path);
      std::vector<Eigen::Vector2i> cells;  // (row, column), bottom first
      for (int k = static_cast<int>(best); k >= 0; k = parent_[static_cast<std::size_t>(k)])
        cells.emplace_back(k / C, k % C);
      std::reverse(cells.begin(), cells.end());
      // Smoothing: moving average of the column over the neighbouring rows, kept only where still clear.
      const int n = static_cast<int>(cells.size());
      std::vector<double> col(n);
      for (int t = 0; t < n; ++t) col[t] = cells[t].y();
      std::vector<double> smooth = col;
      if (params_.smoothing > 0 && n > 2) {
        for (int t = 0; t < n; ++t) {
          const int a = std::max(0, t - params_.smoothing), b = std::min(n - 1, t + params_.smoothing);
          const int hw = std::min(t - a, b - t);  // symmetric window, shrinking at the ends
          double s = 0.0;
          for (int q = t - hw; q <= t + hw; ++q) s += col[q];
          smooth[t] = s / (2 * hw + 1);
        }
      }
      auto chain_ok = [&](const std::vector<double>& cs_) {
        auto row_clear = [&](int row, int a, int b) {
          if (a < 0 || b >= C) return false;
          for (int q = a; q <= b; ++q)
            if (!clear_.at<std::uint8_t>(row, q)) return false;
          return true;
        };
        for (int t = 0; t < n; ++t) {
          const int a = static_cast<int>(std::floor(cs_[t])), b = static_cast<int>(std::ceil(cs_[t]));
          if (!row_clear(cells[t].x(), a, b)) return false;
          if (t > 0) {
            const int lo = static_cast<int>(std::floor(std::min(cs_[t], cs_[t - 1])));
            const int hi = static_cast<int>(std::ceil(std::max(cs_[t], cs_[t - 1])));
            if (!row_clear(cells[t].x(), lo, hi) || !row_clear(cells[t - 1].x(), lo, hi)) return false;
            const std::size_t k0 = static_cast<std::size_t>(cells[t - 1].x()) * C + cells[t - 1].y();
            const std::size_t k1 = static_cast<std::size_t>(cells[t].x()) * C + cells[t].y();
            const double dx = (cs_[t] - cs_[t - 1]) * lateral_step_[cells[t].x()];
            const double dy = floor_[k1].y() - floor_[k0].y();
            if (!(dy > 0.0) || std::abs(dx) > tan_max * dy) return false;
          }
        }
        return true;
      };
      if (!chain_ok(smooth)) smooth = col;
      // Waypoints in pixels (cell centres; the smoothed column between them), then the floor path.
      path.waypoints.reserve(n);
      path.floor.reserve(n + 1);
      path.floor.emplace_back(0.0, 0.0);
      for (int t = 0; t < n; ++t) {
        const double u = offset_ + smooth[t] * cs + 0.5 * (cs - 1);
        const double v = v_offset + cells[t].x() * cs + 0.5 * (cs - 1);
        path.waypoints.emplace_back(u, v);
        Eigen::Vector2d f;
        if (!camera_->image_to_floor({u, v}, f)) f = floor_[static_cast<std::size_t>(cells[t].x()) * C + cells[t].y()];
        path.length += (f - path.floor.back()).norm();
        path.floor.push_back(f);
      }
      // The 8-connected pixel chain.
      for (int t = 0; t < n; ++t) {
        const Eigen::Vector2i p(static_cast<int>(std::lround(path.waypoints[t].x())),
                                static_cast<int>(std::lround(path.waypoints[t].y())));
        if (path.pixels.empty()) {
          path.pixels.push_back(p);
          continue;
        }
        const Eigen::Vector2i q = path.pixels.back();
        const int steps = std::max(std::abs(p.x() - q.x()), std::abs(p.y() - q.y()));
        for (int s = 1; s <= steps; ++s) {
          const double a = static_cast<double>(s) / steps;
          path.pixels.emplace_back(static_cast<int>(std::lround(q.x() + a * (p.x() - q.x()))),
                                   static_cast<int>(std::lround(q.y() + a * (p.y() - q.y()))));
        }
      }
      path.cost = best_score;
      if (path.length < params_.min_length) {
        const double length = path.length;
        path = ImagePath{};
        path.length = length;
        return fail(PlanStatus::no_path);
      }
      path.status = PlanStatus::ok;
      return PlanStatus::ok;
    } catch (const std::exception& e) {
      path = ImagePath{};
      path.message = e.what();
      return fail(PlanStatus::failed);
    } catch (...) {
      path = ImagePath{};
      path.message = "unknown error";
      return fail(PlanStatus::failed);
    }
  }
};

}  // namespace

TEST(PipelineReference, RandomAndRenderedFramesGiveTheReferenceImage) {
  const std::vector<PipelineParams> settings = test::varied_pipeline_settings();
  cv::RNG rng(1414);
  std::vector<cv::Mat> frames;
  for (int k = 0; k < 14; ++k) {
    const int rows = 1 + rng.uniform(0, 70), cols = 1 + rng.uniform(0, 150);
    frames.push_back(random_frame(rng, rows, cols, k % 3 ? CV_8UC3 : CV_8UC1, k % 2));
  }
  frames.push_back(random_frame(rng, 480, 640, CV_8UC3, true));
  for (const auto [w, h] : {std::pair{640, 480}, std::pair{320, 240}})
    for (const cv::Mat& f : rendered_frames(w, h)) frames.push_back(f);
  ASSERT_EQ(frames.size(), 15u + 12u);
  std::vector<std::vector<cv::Mat>> expected(settings.size());
  for (std::size_t p = 0; p < settings.size(); ++p)
    for (const cv::Mat& f : frames) expected[p].push_back(reference_binary(f, settings[p]));
  for_each_version([&](const std::string& version) {
    for (std::size_t p = 0; p < settings.size(); ++p) {
      Pipeline pipeline(settings[p]);  // one per setting, reused over frames of every size
      for (std::size_t i = 0; i < frames.size(); ++i) {
        cv::Mat binary;
        ASSERT_EQ(pipeline.run(frames[i], binary), PipelineStatus::ok);
        EXPECT_TRUE(same(binary, expected[p][i]))
            << version << ", settings " << p << ", frame " << i << " (" << frames[i].cols << " x " << frames[i].rows
            << "), " << cv::countNonZero(binary != expected[p][i]) << " pixels differ";
      }
    }
  });
}

TEST(PlannerReference, RandomAndRenderedBinariesGiveTheReferencePlan) {
  int ok = 0, compared = 0;
  for (const auto [w, h] : {std::pair{640, 480}, std::pair{320, 240}}) {
    auto cam = std::make_shared<PinholeCamera>(PinholeParams::from_fov(w, h, 90.0 * kPi / 180, 0.5, 34.0 * kPi / 180));
    std::vector<cv::Mat> binaries;
    Pipeline pipeline;
    for (const cv::Mat& f : rendered_frames(w, h)) {
      cv::Mat b;
      ASSERT_EQ(pipeline.run(f, b), PipelineStatus::ok);
      binaries.push_back(b);
    }
    cv::RNG rng(2029);
    for (int k = 0; k < 12; ++k) {  // free floor with random boxes and discs
      cv::Mat b(h, w, CV_8U, cv::Scalar(255));
      const int n = rng.uniform(0, 12);
      for (int q = 0; q < n; ++q) {
        const cv::Point p(rng.uniform(0, w), rng.uniform(h / 4, h));
        if (q % 2)
          cv::circle(b, p, rng.uniform(4, w / 8), cv::Scalar(0), cv::FILLED);
        else
          cv::rectangle(b, cv::Rect(p.x, p.y, rng.uniform(2, w / 6), rng.uniform(2, h / 6)), cv::Scalar(0), cv::FILLED);
      }
      if (k % 4 == 3) {  // speckle
        cv::Mat noise(h, w, CV_8U);
        rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
        b.setTo(0, noise > 250);
      }
      binaries.push_back(b);
    }
    std::vector<PlannerParams> settings(3);
    settings[0].half_width = 0.215;
    settings[1].max_heading = 0.5;
    settings[1].max_lateral_cells = 5;
    settings[2].grid_columns = 53;
    settings[2].smoothing = 0;
    for (const PlannerParams& pp : settings) {
      ImagePlanner planner(cam, pp);
      ReferencePlanner reference(cam, pp);
      for (std::size_t i = 0; i < binaries.size(); ++i)
        for (const Eigen::Vector2d goal : {Eigen::Vector2d(0.0, 10.0), Eigen::Vector2d(-3.0, 2.5)}) {
          ImagePath a, b;
          const PlanStatus sa = planner.plan(binaries[i], goal, a), sb = reference.plan(binaries[i], goal, b);
          const std::string where = std::to_string(w) + " x " + std::to_string(h) + ", binary " + std::to_string(i);
          ASSERT_EQ(sa, sb) << where;
          EXPECT_EQ(a.status, b.status) << where;
          EXPECT_EQ(a.waypoints, b.waypoints) << where;
          EXPECT_EQ(a.pixels, b.pixels) << where;
          EXPECT_EQ(a.floor, b.floor) << where;
          EXPECT_EQ(a.length, b.length) << where;
          EXPECT_EQ(a.cost, b.cost) << where;
          EXPECT_TRUE(same(planner.clear_cells(), reference.clear_)) << where;
          EXPECT_TRUE(same(planner.free_cells(), reference.free_)) << where;
          ok += sa == PlanStatus::ok;
          ++compared;
        }
    }
  }
  EXPECT_EQ(compared, 2 * 3 * 18 * 2);
  EXPECT_GT(ok, compared / 3);  // most of them find a path: the comparison covers the search
}

TEST(PipelineReference, RootRowsGiveTheLevelsOfTheSumsOfLogs) {
  // The vectorised window mean from the product of ninth roots against the plain rows on the
  // logs (the arithmetic as specified), over 8 M windows of random bytes, uniform and near one
  // level, for the identity and a linear contrast table (without AVX2 there is no such version:
  // then this checks nothing).
  constexpr int kCols = 4096;
  for (const rows::Kernels* k : rows::supported()) {
    if (!k->geometric_mean_row3_roots) continue;
    cv::RNG rng(77);
    long long windows = 0;
    for (const bool linear : {false, true}) {
      const cv::Mat lut = contrast_table(linear ? 1.7 : 1.0, 110.0);
      float logs[256], roots[256];
      for (int v = 0; v < 256; ++v) {
        const int c = linear ? lut.at<std::uint8_t>(v) : v;
        logs[v] = static_cast<float>(std::log1p(static_cast<double>(c)));
        roots[v] = static_cast<float>(std::pow(1.0 + c, 1.0 / 9.0));
      }
      std::vector<std::uint8_t> bytes(3 * kCols), expected(kCols), got(kCols);
      std::vector<float> l(3 * kCols), r(3 * kCols), work(2 * kCols + 2);
      for (int trial = 0; trial < 1100; ++trial) {
        const int centre = rng.uniform(0, 256), spread = trial % 3 == 0 ? 256 : 1 + trial % 7;
        for (auto& b : bytes)
          b = static_cast<std::uint8_t>(spread == 256 ? rng.uniform(0, 256)
                                                      : std::clamp(centre + rng.uniform(-spread, spread + 1), 0, 255));
        for (int i = 0; i < 3 * kCols; ++i) {
          l[i] = logs[bytes[i]];
          r[i] = roots[bytes[i]];
        }
        const int cols = trial % 5 == 0 ? 1 + rng.uniform(0, kCols) : kCols;
        rows::plain().geometric_mean_row3(&l[0], &l[kCols], &l[2 * kCols], cols, work.data(), expected.data(), nullptr);
        const float* rr[3] = {&r[0], &r[kCols], &r[2 * kCols]};
        const std::uint8_t* bb[3] = {&bytes[0], &bytes[kCols], &bytes[2 * kCols]};
        int hist[rows::kHistograms][256] = {{0}};
        k->geometric_mean_row3_roots(rr, bb, logs, cols, work.data(), got.data(), hist);
        for (int c = 0; c < cols; ++c)
          ASSERT_EQ(got[c], expected[c]) << "column " << c << " of " << cols << ", trial " << trial << ", bytes "
                                         << int(bytes[c]) << " " << int(bytes[kCols + c]) << " "
                                         << int(bytes[2 * kCols + c]);
        long long counted = 0;
        for (int h = 0; h < rows::kHistograms; ++h)
          for (int v = 0; v < 256; ++v) counted += hist[h][v];
        ASSERT_EQ(counted, cols);
        windows += cols;
      }
    }
    EXPECT_GT(windows, 8000000);
  }
}
