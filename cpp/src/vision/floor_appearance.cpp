// harmonav::vision: the floor appearance model.
#include "harmonav/vision/floor_appearance.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <opencv2/imgproc.hpp>

#include "floor_appearance_rows.hpp"
#include "harmonav/error.hpp"
#include "harmonav/vision/pipeline.hpp"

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
  require_in_range(sharp_rows, 0.0, 1.0, "sharp_rows");
}

FloorAppearance::FloorAppearance(FloorAppearanceParams params) : params_(params) {
  params_.validate();
  reset();
}

void FloorAppearance::reset() noexcept {
  const std::size_t n = static_cast<std::size_t>(params_.brightness_bins) * params_.chroma_bins * params_.chroma_bins;
  blurred_.clear(n);
  sharp_.clear(n);
  if (brightness_bin_.empty()) {
    brightness_bin_.resize(766);
    reciprocal_.resize(766);
    for (int sum = 0; sum < 766; ++sum) {
      brightness_bin_[static_cast<std::size_t>(sum)] =
          static_cast<std::uint8_t>(std::min(params_.brightness_bins - 1, sum * params_.brightness_bins / 768));
      reciprocal_[static_cast<std::size_t>(sum)] =
          sum > 0 ? static_cast<std::uint32_t>((std::uint64_t{1} << 32) / static_cast<std::uint64_t>(sum) + 1) : 0u;
    }
  }
}

cv::Rect FloorAppearance::region(cv::Size size) const noexcept {
  const int h = std::max(1, static_cast<int>(std::lround(size.height * params_.region_height)));
  const int w = std::max(1, static_cast<int>(std::lround(size.width * params_.region_width)));
  return {(size.width - w) / 2, size.height - h, w, h};
}

int FloorAppearance::sharp_end(int rows) const noexcept {
  return static_cast<int>(std::lround(rows * params_.sharp_rows));
}

cv::Mat FloorAppearance::prepare(const cv::Mat& image, cv::Mat& raw) const {
  if (image.empty()) throw ConfigError("image", "empty");
  if (image.depth() != CV_8U) throw ConfigError("image", "must be 8-bit, got depth " + std::to_string(image.depth()));
  cv::Mat bgr;
  if (image.channels() == 3) {
    bgr = image;
  } else if (image.channels() == 1) {
    cv::cvtColor(image, scratch_.colour, cv::COLOR_GRAY2BGR);
    bgr = scratch_.colour;
  } else {
    throw ConfigError("image", "must have 1 or 3 channels, got " + std::to_string(image.channels()));
  }
  raw = bgr;
  if (params_.blur_kernel <= 1) return bgr;
  gaussian_blur(bgr, scratch_.blurred_image, params_.blur_kernel, 0.0);  // cv::GaussianBlur's bytes
  return scratch_.blurred_image;
}

void FloorAppearance::find_edges(const cv::Mat& img, cv::Mat& edges, cv::Mat& grey) const {
  edges.create(img.size(), CV_8UC1);
  if (params_.edge_threshold <= 0.0) {
    edges.setTo(0);
    return;
  }
  grey.create(img.size(), CV_8UC1);
  for (int y = 0; y < img.rows; ++y)
    appearance_rows::grey_row(img.ptr<std::uint8_t>(y), img.cols, grey.ptr<std::uint8_t>(y));
  // max - min over the 3 x 3 window, the edge pixels replicated outward (cv::morphologyEx's
  // MORPH_GRADIENT with BORDER_REPLICATE), above the threshold (cv::compare's CMP_GT): an integer
  // spread d is above it exactly when d > floor(threshold).
  const int rows = img.rows, cols = img.cols;
  const double t = std::floor(params_.edge_threshold);
  const int above = t >= 255.0 ? 255 : static_cast<int>(t);  // the threshold is > 0
  scratch_.spread.create(1, 2 * (cols + 2), CV_8U);
  for (int y = 0; y < rows; ++y)
    appearance_rows::edge_row(grey.ptr<std::uint8_t>(std::max(y - 1, 0)), grey.ptr<std::uint8_t>(y),
                              grey.ptr<std::uint8_t>(std::min(y + 1, rows - 1)), cols, above,
                              scratch_.spread.ptr<std::uint8_t>(), edges.ptr<std::uint8_t>(y));
}

double FloorAppearance::share(int ib, int ir, int ig) const noexcept {
  const int nb = params_.brightness_bins, nc = params_.chroma_bins;
  if (ib < 0 || ir < 0 || ig < 0 || ib >= nb || ir >= nc || ig >= nc) return 0.0;
  return blurred_.shares[static_cast<std::size_t>((ib * nc + ir) * nc + ig)];
}

void FloorAppearance::Histogram::clear(std::size_t n) {
  counts.assign(n, 0.0);
  shares.assign(n, 0.0);
  floor.assign(n, 0);
  bits.assign((n + 31) / 32, 0u);
  total = 0.0;
  box = BinBox{};
  fresh.assign(n, 0.0);
  touched.clear();
}

void FloorAppearance::widen(BinBox& box, int k) const noexcept {
  const int nc = params_.chroma_bins;
  const int v[3] = {k / (nc * nc), (k / nc) % nc, k % nc};
  for (int d = 0; d < 3; ++d) {
    box.lo[d] = std::min(box.lo[d], v[d]);
    box.hi[d] = std::max(box.hi[d], v[d]);
  }
}

void FloorAppearance::smooth(Histogram& h) {
  // The sum over each bin's 3 x 3 x 3 neighbourhood (bins beyond the edges count 0), as three
  // passes of three along g, r and brightness; then as shares, and floor or not per bin. Only
  // the bins within one of the box can have a sum above 0; each pass covers what the next reads.
  const int nb = params_.brightness_bins, nc = params_.chroma_bins;
  const std::vector<double>& hist = h.counts;
  const BinBox& box = h.box;
  std::vector<double>& out = h.shares;
  std::vector<std::uint8_t>& floor = h.floor;
  const double scale = h.total > 0.0 ? 1.0 / h.total : 0.0;
  std::vector<double>& a = pass2_;
  std::vector<double>& t = pass_;
  a.resize(hist.size());
  t.resize(hist.size());
  auto idx = [nc](int ib, int ir, int ig) { return static_cast<std::size_t>((ib * nc + ir) * nc + ig); };
  // A bin of sum 0 is floor only when min_share is 0: then every bin, and the box does not help.
  const bool all = params_.min_share <= 0.0 || box.empty();
  const int n[3] = {nb, nc, nc};
  auto lo = [&](int d, int w) { return all ? 0 : std::max(0, box.lo[d] - w); };
  auto hi = [&](int d, int w) { return all ? n[d] - 1 : std::min(n[d] - 1, box.hi[d] + w); };
  for (int ib = lo(0, 2); ib <= hi(0, 2); ++ib)
    for (int ir = lo(1, 2); ir <= hi(1, 2); ++ir)
      for (int ig = lo(2, 1); ig <= hi(2, 1); ++ig) {
        double s = hist[idx(ib, ir, ig)];
        if (ig > 0) s += hist[idx(ib, ir, ig - 1)];
        if (ig + 1 < nc) s += hist[idx(ib, ir, ig + 1)];
        t[idx(ib, ir, ig)] = s;
      }
  for (int ib = lo(0, 2); ib <= hi(0, 2); ++ib)
    for (int ir = lo(1, 1); ir <= hi(1, 1); ++ir)
      for (int ig = lo(2, 1); ig <= hi(2, 1); ++ig) {
        double s = t[idx(ib, ir, ig)];
        if (ir > 0) s += t[idx(ib, ir - 1, ig)];
        if (ir + 1 < nc) s += t[idx(ib, ir + 1, ig)];
        a[idx(ib, ir, ig)] = s;
      }
  for (int ib = lo(0, 1); ib <= hi(0, 1); ++ib)
    for (int ir = lo(1, 1); ir <= hi(1, 1); ++ir)
      for (int ig = lo(2, 1); ig <= hi(2, 1); ++ig) {
        const std::size_t k = idx(ib, ir, ig);
        double s = a[k];
        if (ib > 0) s += a[idx(ib - 1, ir, ig)];
        if (ib + 1 < nb) s += a[idx(ib + 1, ir, ig)];
        out[k] = s * scale;
        floor[k] = out[k] >= params_.min_share ? 255 : 0;
      }
}

int FloorAppearance::learn(const cv::Mat& image, const cv::Mat& mask, bool only_floor) {
  cv::Mat raw;
  const cv::Mat img = prepare(image, raw);
  find_edges(img, scratch_.edges, scratch_.grey);
  return learn_prepared(img, raw, scratch_.edges, mask, only_floor);
}

void FloorAppearance::classify(const cv::Mat& image, cv::Mat& binary) const {
  cv::Mat raw;
  const cv::Mat img = prepare(image, raw);
  find_edges(img, scratch_.edges, scratch_.grey);
  classify_prepared(img, raw, scratch_.edges, scratch_.grey, binary);
}

int FloorAppearance::learn_and_classify(const cv::Mat& image, bool only_floor, cv::Mat& binary, const cv::Mat& mask) {
  cv::Mat raw;
  const cv::Mat img = prepare(image, raw);
  find_edges(img, scratch_.edges, scratch_.grey);
  const int n = learn_prepared(img, raw, scratch_.edges, mask, only_floor);
  classify_prepared(img, raw, scratch_.edges, scratch_.grey, binary);
  return n;
}

void FloorAppearance::update(Histogram& h, double count) {
  for (int k : h.touched) widen(h.box, k);
  if (h.total <= 0.0) {
    h.counts = h.fresh;
    h.total = count;
  } else {
    // The new look's pixels weigh update_rate of the whole, what was learned before the rest. A
    // colour learned with at least min_share of its own keeps that much: looks from one place on
    // one tile would otherwise forget the other tiles (0.7^n), which then read as obstacle.
    // (Outside the box both counts are 0, and so is the update.)
    const double a = params_.update_rate, keep = params_.min_share;
    const int nc = params_.chroma_bins;
    for (int ib = h.box.lo[0]; ib <= h.box.hi[0]; ++ib)
      for (int ir = h.box.lo[1]; ir <= h.box.hi[1]; ++ir)
        for (int ig = h.box.lo[2]; ig <= h.box.hi[2]; ++ig) {
          const std::size_t k = static_cast<std::size_t>((ib * nc + ir) * nc + ig);
          const double was = h.counts[k] / h.total;
          h.counts[k] = (1.0 - a) * was + a * h.fresh[k] / count;
          if (was >= keep) h.counts[k] = std::max(h.counts[k], keep);
        }
    h.total = 1.0;
  }
  smooth(h);
  std::fill(h.bits.begin(), h.bits.end(), 0u);
  for (std::size_t k = 0; k < h.floor.size(); ++k)
    if (h.floor[k]) h.bits[k >> 5] |= 1u << (k & 31);
  for (int k : h.touched) h.fresh[static_cast<std::size_t>(k)] = 0.0;
  h.touched.clear();
}

int FloorAppearance::learn_prepared(const cv::Mat& img, const cv::Mat& raw, const cv::Mat& edges, const cv::Mat& mask,
                                    bool only_floor) {
  cv::Rect area(0, 0, img.cols, img.rows);
  if (mask.empty())
    area = region(img.size());
  else if (mask.size() != img.size() || mask.type() != CV_8UC1)
    throw ConfigError("mask", "must be 8-bit, one channel, the image's size");
  else
    area = cv::boundingRect(mask);  // the mask's pixels only (the look's lie in the reference region)
  // The same pixels unblurred, for the far floor (nothing with sharp_rows 0).
  const bool sharp = params_.sharp_rows > 0.0;
  double count = 0.0;
  const bool check = only_floor && learned();
  for (int y = area.y; y < area.y + area.height; ++y) {
    const auto* p = img.ptr<cv::Vec3b>(y);
    const auto* q = raw.ptr<cv::Vec3b>(y);
    const std::uint8_t* m = mask.empty() ? nullptr : mask.ptr<std::uint8_t>(y);
    const std::uint8_t* e = edges.ptr<std::uint8_t>(y);
    for (int x = area.x; x < area.x + area.width; ++x) {
      if ((m && !m[x]) || e[x]) continue;
      const int k = bin_of(p[x]);
      if (check && !blurred_.floor[static_cast<std::size_t>(k)]) continue;
      blurred_.add(k);
      if (sharp) sharp_.add(bin_of(q[x]));
      count += 1.0;
    }
  }
  if (count <= 0.0) return 0;
  update(blurred_, count);
  if (sharp) update(sharp_, count);
  return static_cast<int>(count);
}

namespace {

// The median of a binary (0 / 255) image over a K x K window with replicated borders, as
// cv::medianBlur gives it: 255 where more than half the window is 255. Counted with running
// sums: per column over K rows (bytes: at most 49), then each output the sum of K of them in a
// row padded with its end columns (K adds a byte, which the compiler vectorises).
template <int K>
void binary_median(const cv::Mat& in, cv::Mat& out, std::vector<std::uint8_t>& work) {
  constexpr int r = K / 2, half = K * K / 2;
  const int w = in.cols, h = in.rows;
  out.create(in.size(), CV_8UC1);
  work.assign(static_cast<std::size_t>(w + 2 * r), 0);
  std::uint8_t* ext = work.data();
  std::uint8_t* col = ext + r;  // the column counts, with r padding bytes either side
  auto add_row = [&](int y) {
    const std::uint8_t* p = in.ptr<std::uint8_t>(std::clamp(y, 0, h - 1));
    for (int x = 0; x < w; ++x) col[x] = static_cast<std::uint8_t>(col[x] + (p[x] >> 7));
  };
  auto drop_row = [&](int y) {
    const std::uint8_t* p = in.ptr<std::uint8_t>(std::clamp(y, 0, h - 1));
    for (int x = 0; x < w; ++x) col[x] = static_cast<std::uint8_t>(col[x] - (p[x] >> 7));
  };
  for (int dy = -r; dy <= r; ++dy) add_row(dy);
  for (int y = 0; y < h; ++y) {
    if (y > 0) {
      add_row(y + r);
      drop_row(y - r - 1);
    }
    for (int i = 1; i <= r; ++i) {
      col[-i] = col[0];
      col[w - 1 + i] = col[w - 1];
    }
    std::uint8_t* o = out.ptr<std::uint8_t>(y);
    for (int x = 0; x < w; ++x) {
      std::uint8_t s = 0;
      for (int j = 0; j < K; ++j) s = static_cast<std::uint8_t>(s + ext[x + j]);
      o[x] = static_cast<std::uint8_t>(s > half ? 255 : 0);
    }
  }
}

void binary_median(const cv::Mat& in, cv::Mat& out, int k, std::vector<std::uint8_t>& work) {
  if (k == 3)
    binary_median<3>(in, out, work);
  else if (k == 5)
    binary_median<5>(in, out, work);
  else
    binary_median<7>(in, out, work);
}

}  // namespace

void FloorAppearance::classify_prepared(const cv::Mat& img, const cv::Mat& raw, const cv::Mat& edges,
                                        const cv::Mat& grey, cv::Mat& binary) const {
  if (!learned()) {
    binary.create(img.size(), CV_8UC1);
    binary.setTo(0);
    return;
  }
  // Without the median the rows go straight into `binary`, else into scratch_.binned first.
  const bool median = params_.median_kernel > 1;
  cv::Mat& bin = median ? scratch_.binned : binary;
  bin.create(img.size(), CV_8UC1);
  const appearance_rows::Bins blurred_bins{params_.brightness_bins, params_.chroma_bins, blurred_.bits.data()};
  for (int y = 0; y < img.rows; ++y)
    appearance_rows::floor_row(img.ptr<std::uint8_t>(y), img.cols, blurred_bins, bin.ptr<std::uint8_t>(y), false);
  // The far floor (the top sharp_rows share of the rows): also floor by the unblurred colour, where
  // tiles a few pixels wide are mixed by the blur into colours that are no tile's.
  const int sharp_end_row = sharp_.total > 0.0 ? std::min(img.rows, sharp_end(img.rows)) : 0;
  const appearance_rows::Bins sharp_bins{params_.brightness_bins, params_.chroma_bins, sharp_.bits.data()};
  for (int y = 0; y < sharp_end_row; ++y)
    appearance_rows::floor_row(raw.ptr<std::uint8_t>(y), img.cols, sharp_bins, bin.ptr<std::uint8_t>(y), true);
  if (params_.edge_threshold > 0.0 && params_.edge_gap > 0) {
    // Edge pixels of no learned colour: floor where floor lies on both sides of them across the
    // edge within edge_gap (the border of two tiles), not where the edge is an obstacle's outline.
    bin.copyTo(scratch_.edge_base);
    const cv::Mat& base = scratch_.edge_base;
    const int gap = params_.edge_gap, w = img.cols, h = img.rows;
    auto floor_at = [&](int x, int y) { return x >= 0 && y >= 0 && x < w && y < h && base.at<std::uint8_t>(y, x); };
    auto g_at = [&](int x, int y) {
      return static_cast<int>(grey.at<std::uint8_t>(std::clamp(y, 0, h - 1), std::clamp(x, 0, w - 1)));
    };
    for (int y = 0; y < h; ++y) {
      const std::uint8_t* e = edges.ptr<std::uint8_t>(y);
      std::uint8_t* out = bin.ptr<std::uint8_t>(y);
      for (int x = 0; x < w; ++x) {
        // Eight at a time past the pixels that are no edge or already floor (most of them).
        while (x + 8 <= w) {
          std::uint64_t ew, ow;
          std::memcpy(&ew, e + x, 8);
          std::memcpy(&ow, out + x, 8);
          if (ew & ~ow) break;
          x += 8;
        }
        if (x >= w) break;
        if (!e[x] || out[x]) continue;
        // The 3 x 3 Sobel gradient of the brightness (replicated borders), here only.
        const int ax = (g_at(x + 1, y - 1) + 2 * g_at(x + 1, y) + g_at(x + 1, y + 1)) -
                       (g_at(x - 1, y - 1) + 2 * g_at(x - 1, y) + g_at(x - 1, y + 1));
        const int ay = (g_at(x - 1, y + 1) + 2 * g_at(x, y + 1) + g_at(x + 1, y + 1)) -
                       (g_at(x - 1, y - 1) + 2 * g_at(x, y - 1) + g_at(x + 1, y - 1));
        // Across the edge: the gradient's direction, to the nearest of the 8 neighbours.
        const int mx = std::abs(ax), my = std::abs(ay);
        int dx = 0, dy = 0;
        if (mx * 5 > my * 12)
          dx = 1;
        else if (my * 5 > mx * 12)
          dy = 1;
        else {
          dx = 1;
          dy = (ax > 0) == (ay > 0) ? 1 : -1;
        }
        int k1 = 1, k2 = 1;
        while (k1 <= gap && !floor_at(x + k1 * dx, y + k1 * dy)) ++k1;
        if (k1 > gap) continue;
        while (k1 + k2 - 1 <= gap && !floor_at(x - k2 * dx, y - k2 * dy)) ++k2;
        if (k1 + k2 - 1 <= gap) out[x] = 255;
      }
    }
  }
  if (median) binary_median(bin, binary, params_.median_kernel, scratch_.median_work);
}

}  // namespace harmonav::vision
