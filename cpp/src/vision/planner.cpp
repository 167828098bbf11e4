// harmonav::vision: the image-plane path planner.
#include "harmonav/vision/planner.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "harmonav/error.hpp"
#include "harmonav/names.hpp"

namespace harmonav::vision {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

namespace {
constexpr NameTable<PlanStatus, 5> plan_status_names{{{{PlanStatus::ok, "ok"},
                                                       {PlanStatus::no_path, "no_path"},
                                                       {PlanStatus::bad_image, "bad_image"},
                                                       {PlanStatus::bad_goal, "bad_goal"},
                                                       {PlanStatus::failed, "failed"}}}};
}  // namespace

std::string to_string(PlanStatus v) { return plan_status_names.name(v); }

void PlannerParams::validate() const {
  require_positive(half_width, "half_width");
  require_non_negative(margin, "margin");
  require(grid_columns >= 4 && grid_columns <= 4096, "grid_columns",
          "must lie in [4, 4096], got " + std::to_string(grid_columns));
  require_in_range(max_heading, 0.05, 1.5, "max_heading");
  require(max_lateral_cells >= 1, "max_lateral_cells", "must be >= 1, got " + std::to_string(max_lateral_cells));
  require_positive(preferred_clearance, "preferred_clearance");
  require_non_negative(clearance_weight, "clearance_weight");
  require_non_negative(length_weight, "length_weight");
  require_non_negative(min_length, "min_length");
  require(smoothing >= 0, "smoothing", "must be >= 0, got " + std::to_string(smoothing));
}

ImagePlanner::ImagePlanner(std::shared_ptr<const CameraModel> camera, PlannerParams params)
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
  // The steps' floor lengths (the same expressions as the steps once computed in plan()).
  const double tan_max = std::tan(params_.max_heading);
  step_start_.assign(rows_, 0);
  std::size_t total = 0;
  for (int i = 0; i + 1 < rows_; ++i) {
    step_start_[i] = total;
    if (lateral_limit_[i] > 0) total += static_cast<std::size_t>(cols_) * (2 * lateral_limit_[i] + 1);
  }
  step_len_.assign(total, -1.0);
  for (int i = 0; i + 1 < rows_; ++i) {
    const int L = lateral_limit_[i];
    if (L <= 0) continue;
    for (int jb = 0; jb < cols_; ++jb) {
      const Eigen::Vector2d& fb = floor_[static_cast<std::size_t>(i + 1) * cols_ + jb];
      double* len = step_len_.data() + step_start_[i] + static_cast<std::size_t>(jb) * (2 * L + 1) + L - jb;
      for (int j = std::max(0, jb - L); j <= std::min(cols_ - 1, jb + L); ++j) {
        const Eigen::Vector2d d = floor_[static_cast<std::size_t>(i) * cols_ + j] - fb;
        if (!(d.y() > 0.0) || std::abs(d.x()) > tan_max * d.y()) continue;
        len[j] = d.norm();
      }
    }
  }
  free_ = cv::Mat::zeros(rows_, cols_, CV_8U);
  clear_ = cv::Mat::zeros(rows_, cols_, CV_8U);
  lateral_ = cv::Mat::zeros(rows_, cols_, CV_8U);
  prefix_.assign(static_cast<std::size_t>(cols_) + 1, 0);
  colsum_.assign(static_cast<std::size_t>(rows_ + 1) * cols_, 0);
  run_lo_.assign(cols_, 0);
  run_hi_.assign(cols_, 0);
}

PlanStatus ImagePlanner::plan(const cv::Mat& binary, const Eigen::Vector2d& goal, ImagePath& path) noexcept {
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
    const auto lock = lock_.hold();
    const int R = rows_, C = cols_, cs = cell_;
    const int v_offset = binary.rows - R * cs;
    // Cells whose pixels are all free: the AND of the cell row's pixel rows, then of each cell's
    // columns, is 255 only if every pixel is.
    const int span = C * cs;
    and_row_.resize(static_cast<std::size_t>(span));
    for (int i = 0; i < R; ++i) {
      std::uint8_t* acc = and_row_.data();
      if (cs == 8) {  // the eight pixel rows in one pass
        const std::uint8_t* r[8];
        for (int dv = 0; dv < 8; ++dv) r[dv] = binary.ptr<std::uint8_t>(v_offset + i * cs + dv) + offset_;
        for (int u = 0; u < span; ++u)
          acc[u] = static_cast<std::uint8_t>((r[0][u] & r[1][u]) & (r[2][u] & r[3][u]) & (r[4][u] & r[5][u]) &
                                             (r[6][u] & r[7][u]));
      } else {
        const std::uint8_t* first = binary.ptr<std::uint8_t>(v_offset + i * cs) + offset_;
        std::copy(first, first + span, acc);
        for (int dv = 1; dv < cs; ++dv) {
          const std::uint8_t* in = binary.ptr<std::uint8_t>(v_offset + i * cs + dv) + offset_;
          for (int u = 0; u < span; ++u) acc[u] &= in[u];
        }
      }
      std::uint8_t* out = free_.ptr<std::uint8_t>(i);
      const char* valid = valid_.data() + static_cast<std::size_t>(i) * C;
      if (cs == 8) {  // a cell's bytes at once
        for (int j = 0; j < C; ++j) {
          std::uint64_t m;
          std::memcpy(&m, acc + 8 * j, sizeof m);
          out[j] = m == ~std::uint64_t{0} && valid[j] ? 255 : 0;
        }
      } else if (cs == 4) {
        for (int j = 0; j < C; ++j) {
          std::uint32_t m;
          std::memcpy(&m, acc + 4 * j, sizeof m);
          out[j] = m == ~std::uint32_t{0} && valid[j] ? 255 : 0;
        }
      } else {
        for (int j = 0; j < C; ++j) {
          std::uint8_t m = 255;
          for (int du = 0; du < cs; ++du) m &= acc[j * cs + du];
          out[j] = m == 255 && valid[j] ? 255 : 0;
        }
      }
    }
    // Lateral footprint: every cell within half_cells_ of (i, j) in row i free, inside the image.
    cv::Mat& lateral = lateral_;
    std::vector<int>& prefix = prefix_;
    for (int i = 0; i < R; ++i) {
      const std::uint8_t* f = free_.ptr<std::uint8_t>(i);
      prefix[0] = 0;
      for (int j = 0; j < C; ++j) prefix[j + 1] = prefix[j] + (f[j] ? 0 : 1);
      const int w = half_cells_[i];
      std::uint8_t* out = lateral.ptr<std::uint8_t>(i);
      // the footprint inside the image: j - w >= 0 and j + w < C
      const int lo = std::min(w, C), hi = std::max(lo, C - w);
      std::fill(out, out + lo, std::uint8_t{0});
      for (int j = lo; j < hi; ++j) out[j] = prefix[j + w + 1] == prefix[j - w] ? 255 : 0;
      std::fill(out + hi, out + C, std::uint8_t{0});
    }
    // Depth footprint: the rows within the half-width in depth, at the same column.
    std::vector<int>& colsum = colsum_;  // row 0 stays zero
    for (int i = 0; i < R; ++i) {
      const std::uint8_t* l = lateral.ptr<std::uint8_t>(i);
      for (int j = 0; j < C; ++j)
        colsum[static_cast<std::size_t>(i + 1) * C + j] = colsum[static_cast<std::size_t>(i) * C + j] + (l[j] ? 0 : 1);
    }
    for (int i = 0; i < R; ++i) {
      std::uint8_t* out = clear_.ptr<std::uint8_t>(i);
      const int lo = row_lo_[i], hi = row_hi_[i];
      for (int j = 0; j < C; ++j)
        out[j] = colsum[static_cast<std::size_t>(hi + 1) * C + j] - colsum[static_cast<std::size_t>(lo) * C + j] == 0
                     ? 255
                     : 0;
    }
    // Lateral clearance [m] of each clear cell to the nearest cell that is not clear (in cells,
    // as integers, then times the row's cell width), and the cost per metre of a step into each
    // cell: the length weight plus the clearance penalty.
    clearance_.resize(static_cast<std::size_t>(R) * C);
    step_weight_.resize(clearance_.size());
    int* left = prefix_.data();  // cells to the last one not clear on the left (C: none)
    for (int i = 0; i < R; ++i) {
      const std::uint8_t* c = clear_.ptr<std::uint8_t>(i);
      double* out = clearance_.data() + static_cast<std::size_t>(i) * C;
      double* weight = step_weight_.data() + static_cast<std::size_t>(i) * C;
      int last = -1;
      for (int j = 0; j < C; ++j) {
        if (!c[j]) last = j;
        left[j] = last < 0 ? C : j - last;
      }
      last = C;
      for (int j = C - 1; j >= 0; --j) {
        if (!c[j]) last = j;
        out[j] = c[j] ? static_cast<double>(std::min(left[j], last - j)) * lateral_step_[i] : 0.0;
        const double pen = std::max(0.0, 1.0 - out[j] / params_.preferred_clearance);
        weight[j] = params_.length_weight + params_.clearance_weight * pen * pen;
      }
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
    // A step from (i + 1, jb) to (i, j) needs every cell between the two columns clear in both
    // rows: j in the run of such cells that holds jb, within lateral_limit_[i] of it; its floor
    // length from step_len_. The steps into one cell come in the order of jb; ties go to the step
    // with the smaller lateral move, then to the left.
    for (int i = R - 2; i >= 0; --i) {
      const std::uint8_t* c = clear_.ptr<std::uint8_t>(i);
      const std::uint8_t* cb = clear_.ptr<std::uint8_t>(i + 1);
      const int L = lateral_limit_[i];
      if (L <= 0) continue;
      for (int j = 0; j < C;) {
        if (!c[j] || !cb[j]) {
          ++j;
          continue;
        }
        int e = j;
        while (e + 1 < C && c[e + 1] && cb[e + 1]) ++e;
        for (int q = j; q <= e; ++q) {
          run_lo_[q] = j;
          run_hi_[q] = e;
        }
        j = e + 1;
      }
      double* cost = cost_.data() + static_cast<std::size_t>(i) * C;
      int* parent = parent_.data() + static_cast<std::size_t>(i) * C;
      const double* weight = step_weight_.data() + static_cast<std::size_t>(i) * C;
      const double* row_len = step_len_.data() + step_start_[i];
      for (int jb = 0; jb < C; ++jb) {
        const std::size_t kb = static_cast<std::size_t>(i + 1) * C + jb;
        const double base = cost_[kb];
        if (!std::isfinite(base) || !c[jb] || !cb[jb]) continue;
        const double* len = row_len + static_cast<std::size_t>(jb) * (2 * L + 1) + L - jb;
        const int lo = std::max(run_lo_[jb], jb - L), hi = std::min(run_hi_[jb], jb + L);
        for (int j = lo; j <= hi; ++j) {
          if (len[j] < 0.0) continue;  // turns too much
          const double total = base + len[j] * weight[j];
          if (total < cost[j] ||
              (total == cost[j] && parent[j] >= 0 && std::abs(jb - j) < std::abs(parent[j] % C - j))) {
            cost[j] = total;
            parent[j] = static_cast<int>(kb);
          }
        }
      }
    }
    // The end: least path cost plus remaining distance to the goal.
    std::size_t best = floor_.size();
    double best_score = kInf;
    for (std::size_t k = 0; k < floor_.size(); ++k) {
      // the distance to the goal is >= 0: a cell costing more than the best score cannot beat or tie it
      if (!std::isfinite(cost_[k]) || cost_[k] > best_score) continue;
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

}  // namespace harmonav::vision
