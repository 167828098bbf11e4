// harmonav::vision: the floor appearance model.
#include "harmonav/vision/floor_appearance.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "harmonav/error.hpp"

namespace harmonav::vision {

void FloorAppearanceParams::validate() const {
  require(brightness_bins >= 1 && brightness_bins <= 256, "brightness_bins",
          "must lie in [1, 256], got " + std::to_string(brightness_bins));
  require(chroma_bins >= 1 && chroma_bins <= 256, "chroma_bins",
          "must lie in [1, 256], got " + std::to_string(chroma_bins));
  require(blur_kernel == 0 || (blur_kernel > 0 && blur_kernel % 2 == 1 && blur_kernel <= 31), "blur_kernel",
          "must be 0 or odd in [1, 31], got " + std::to_string(blur_kernel));
  require_in_range(min_share, 0.0, 1.0, "min_share");
  require(region_height > 0.0 && region_height <= 1.0, "region_height",
          "must lie in (0, 1], got " + detail::to_text(region_height));
  require(region_width > 0.0 && region_width <= 1.0, "region_width",
          "must lie in (0, 1], got " + detail::to_text(region_width));
  require_in_range(update_rate, 0.0, 1.0, "update_rate");
  require(
      median_kernel == 0 || median_kernel == 1 || (median_kernel % 2 == 1 && median_kernel <= 7 && median_kernel > 0),
      "median_kernel", "must be 0, 1, 3, 5 or 7, got " + std::to_string(median_kernel));
  require(std::isfinite(edge_threshold) && edge_threshold >= 0.0, "edge_threshold",
          "must be >= 0 (0: off), got " + detail::to_text(edge_threshold));
  require(edge_gap >= 0 && edge_gap <= 32, "edge_gap", "must lie in [0, 32], got " + std::to_string(edge_gap));
}

FloorAppearance::FloorAppearance(FloorAppearanceParams params) : params_(params) {
  params_.validate();
  reset();
}

void FloorAppearance::reset() noexcept {
  const std::size_t n = static_cast<std::size_t>(params_.brightness_bins) * params_.chroma_bins * params_.chroma_bins;
  hist_.assign(n, 0.0);
  smooth_.assign(n, 0.0);
  total_ = 0.0;
}

cv::Rect FloorAppearance::region(cv::Size size) const noexcept {
  const int h = std::max(1, static_cast<int>(std::lround(size.height * params_.region_height)));
  const int w = std::max(1, static_cast<int>(std::lround(size.width * params_.region_width)));
  return {(size.width - w) / 2, size.height - h, w, h};
}

cv::Mat FloorAppearance::prepare(const cv::Mat& image) const {
  if (image.empty()) throw ConfigError("image", "empty");
  if (image.depth() != CV_8U) throw ConfigError("image", "must be 8-bit, got depth " + std::to_string(image.depth()));
  cv::Mat bgr;
  if (image.channels() == 3)
    bgr = image;
  else if (image.channels() == 1)
    cv::cvtColor(image, bgr, cv::COLOR_GRAY2BGR);
  else
    throw ConfigError("image", "must have 1 or 3 channels, got " + std::to_string(image.channels()));
  cv::Mat out;
  if (params_.blur_kernel > 1)
    cv::GaussianBlur(bgr, out, cv::Size(params_.blur_kernel, params_.blur_kernel), 0.0);
  else
    out = bgr;
  return out;
}

void FloorAppearance::find_edges(const cv::Mat& img, cv::Mat& edges, cv::Mat& grey) const {
  edges = cv::Mat::zeros(img.size(), CV_8UC1);
  if (params_.edge_threshold <= 0.0) return;
  grey.create(img.size(), CV_8UC1);
  for (int y = 0; y < img.rows; ++y) {
    const auto* p = img.ptr<cv::Vec3b>(y);
    std::uint8_t* g = grey.ptr<std::uint8_t>(y);
    for (int x = 0; x < img.cols; ++x) g[x] = static_cast<std::uint8_t>((p[x][0] + p[x][1] + p[x][2]) / 3);
  }
  cv::Mat spread;  // max - min over the 3 x 3 window
  cv::morphologyEx(grey, spread, cv::MORPH_GRADIENT, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)),
                   cv::Point(-1, -1), 1, cv::BORDER_REPLICATE);
  cv::compare(spread, params_.edge_threshold, edges, cv::CMP_GT);
}

int FloorAppearance::bin_of(const cv::Vec3b& p) const noexcept {
  const int b = p[0], g = p[1], r = p[2];
  const int sum = b + g + r;
  const int nb = params_.brightness_bins, nc = params_.chroma_bins;
  const int ib = std::min(nb - 1, sum * nb / 768);
  int ir = 0, ig = 0;
  if (sum > 0) {
    ir = std::min(nc - 1, r * nc / sum);
    ig = std::min(nc - 1, g * nc / sum);
  } else {
    ir = ig = nc / 3;  // black: grey's chromaticity
  }
  return (ib * nc + ir) * nc + ig;
}

double FloorAppearance::share(int ib, int ir, int ig) const noexcept {
  const int nb = params_.brightness_bins, nc = params_.chroma_bins;
  if (ib < 0 || ir < 0 || ig < 0 || ib >= nb || ir >= nc || ig >= nc) return 0.0;
  return smooth_[static_cast<std::size_t>((ib * nc + ir) * nc + ig)];
}

void FloorAppearance::smooth() {
  const int nb = params_.brightness_bins, nc = params_.chroma_bins;
  const double scale = total_ > 0.0 ? 1.0 / total_ : 0.0;
  for (int ib = 0; ib < nb; ++ib)
    for (int ir = 0; ir < nc; ++ir)
      for (int ig = 0; ig < nc; ++ig) {
        double s = 0.0;
        for (int db = -1; db <= 1; ++db)
          for (int dr = -1; dr <= 1; ++dr)
            for (int dg = -1; dg <= 1; ++dg) {
              const int b = ib + db, r = ir + dr, g = ig + dg;
              if (b < 0 || r < 0 || g < 0 || b >= nb || r >= nc || g >= nc) continue;
              s += hist_[static_cast<std::size_t>((b * nc + r) * nc + g)];
            }
        smooth_[static_cast<std::size_t>((ib * nc + ir) * nc + ig)] = s * scale;
      }
}

int FloorAppearance::learn(const cv::Mat& image, const cv::Mat& mask, bool only_floor) {
  const cv::Mat img = prepare(image);
  cv::Mat use;
  if (mask.empty()) {
    use = cv::Mat::zeros(img.size(), CV_8UC1);
    use(region(img.size())).setTo(255);
  } else {
    if (mask.size() != img.size() || mask.type() != CV_8UC1)
      throw ConfigError("mask", "must be 8-bit, one channel, the image's size");
    use = mask;
  }
  cv::Mat edges, grey;
  find_edges(img, edges, grey);
  std::vector<double> fresh(hist_.size(), 0.0);
  double count = 0.0;
  const bool check = only_floor && learned();
  for (int y = 0; y < img.rows; ++y) {
    const auto* p = img.ptr<cv::Vec3b>(y);
    const std::uint8_t* m = use.ptr<std::uint8_t>(y);
    const std::uint8_t* e = edges.ptr<std::uint8_t>(y);
    for (int x = 0; x < img.cols; ++x) {
      if (!m[x] || e[x]) continue;
      const int k = bin_of(p[x]);
      if (check && smooth_[static_cast<std::size_t>(k)] < params_.min_share) continue;
      fresh[static_cast<std::size_t>(k)] += 1.0;
      count += 1.0;
    }
  }
  if (count <= 0.0) return 0;
  if (!learned()) {
    hist_ = fresh;
    total_ = count;
  } else {
    // The new look's pixels weigh update_rate of the whole, what was learned before the rest.
    const double a = params_.update_rate;
    for (std::size_t k = 0; k < hist_.size(); ++k) hist_[k] = (1.0 - a) * hist_[k] / total_ + a * fresh[k] / count;
    total_ = 1.0;
  }
  smooth();
  return static_cast<int>(count);
}

void FloorAppearance::classify(const cv::Mat& image, cv::Mat& binary) const {
  const cv::Mat img = prepare(image);
  binary.create(img.size(), CV_8UC1);
  for (int y = 0; y < img.rows; ++y) {
    const auto* p = img.ptr<cv::Vec3b>(y);
    std::uint8_t* out = binary.ptr<std::uint8_t>(y);
    for (int x = 0; x < img.cols; ++x)
      out[x] = smooth_[static_cast<std::size_t>(bin_of(p[x]))] >= params_.min_share && learned() ? 255 : 0;
  }
  if (params_.edge_threshold > 0.0 && params_.edge_gap > 0 && learned()) {
    // Edge pixels of no learned colour: floor where floor lies on both sides of them across the
    // edge within edge_gap (the border of two tiles), not where the edge is an obstacle's outline.
    cv::Mat edges, grey, gx, gy;
    find_edges(img, edges, grey);
    cv::Sobel(grey, gx, CV_16S, 1, 0, 3, 1.0, 0.0, cv::BORDER_REPLICATE);
    cv::Sobel(grey, gy, CV_16S, 0, 1, 3, 1.0, 0.0, cv::BORDER_REPLICATE);
    const cv::Mat base = binary.clone();
    const int gap = params_.edge_gap, w = img.cols, h = img.rows;
    auto floor_at = [&](int x, int y) { return x >= 0 && y >= 0 && x < w && y < h && base.at<std::uint8_t>(y, x); };
    for (int y = 0; y < h; ++y) {
      const std::uint8_t* e = edges.ptr<std::uint8_t>(y);
      const std::int16_t* ax = gx.ptr<std::int16_t>(y);
      const std::int16_t* ay = gy.ptr<std::int16_t>(y);
      std::uint8_t* out = binary.ptr<std::uint8_t>(y);
      for (int x = 0; x < w; ++x) {
        if (!e[x] || out[x]) continue;
        // Across the edge: the gradient's direction, to the nearest of the 8 neighbours.
        const int mx = std::abs(ax[x]), my = std::abs(ay[x]);
        int dx = 0, dy = 0;
        if (mx * 5 > my * 12)
          dx = 1;
        else if (my * 5 > mx * 12)
          dy = 1;
        else {
          dx = 1;
          dy = (ax[x] > 0) == (ay[x] > 0) ? 1 : -1;
        }
        int k1 = 1, k2 = 1;
        while (k1 <= gap && !floor_at(x + k1 * dx, y + k1 * dy)) ++k1;
        if (k1 > gap) continue;
        while (k1 + k2 - 1 <= gap && !floor_at(x - k2 * dx, y - k2 * dy)) ++k2;
        if (k1 + k2 - 1 <= gap) out[x] = 255;
      }
    }
  }
  if (params_.median_kernel > 1) cv::medianBlur(binary, binary, params_.median_kernel);
}

}  // namespace harmonav::vision
