// harmonav::vision: Algorithm 2.
#include "harmonav/vision/pipeline.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "harmonav/error.hpp"
#include "harmonav/names.hpp"
#include "harmonav/vision/image_limits.hpp"
#include "pipeline_rows.hpp"

namespace harmonav::vision {

namespace {
constexpr NameTable<ContrastMethod, 3> contrast_method_names{
    {{{ContrastMethod::none, "none"}, {ContrastMethod::linear, "linear"}, {ContrastMethod::equalize, "equalize"}}}};
constexpr NameTable<ThresholdMethod, 4> threshold_method_names{
    {{{ThresholdMethod::otsu, "otsu"},
      {ThresholdMethod::fixed, "fixed"},
      {ThresholdMethod::adaptive_mean, "adaptive_mean"},
      {ThresholdMethod::adaptive_gaussian, "adaptive_gaussian"}}}};
constexpr NameTable<FreeSide, 3> free_side_names{
    {{{FreeSide::bright, "bright"}, {FreeSide::dark, "dark"}, {FreeSide::floor, "floor"}}}};
constexpr NameTable<PipelineStatus, 6> pipeline_status_names{{{{PipelineStatus::ok, "ok"},
                                                               {PipelineStatus::empty_image, "empty_image"},
                                                               {PipelineStatus::bad_type, "bad_type"},
                                                               {PipelineStatus::bad_channels, "bad_channels"},
                                                               {PipelineStatus::failed, "failed"},
                                                               {PipelineStatus::too_large, "too_large"}}}};
}  // namespace

std::string to_string(ContrastMethod v) { return contrast_method_names.name(v); }

std::string to_string(ThresholdMethod v) { return threshold_method_names.name(v); }

std::string to_string(FreeSide v) { return free_side_names.name(v); }

ContrastMethod contrast_method_from_string(const std::string& name) {
  return contrast_method_names.parse(name, "contrast", "contrast method");
}

ThresholdMethod threshold_method_from_string(const std::string& name) {
  return threshold_method_names.parse(name, "threshold", "threshold method");
}

FreeSide free_side_from_string(const std::string& name) {
  return free_side_names.parse(name, "free_side", "free side");
}

std::string to_string(PipelineStatus v) { return pipeline_status_names.name(v); }

void check_kernel(int kernel, const std::string& field) {
  if (kernel == 0 || kernel == 1) return;
  if (kernel < 3 || kernel % 2 == 0 || kernel > 255)
    throw ConfigError(field, "must be 0, 1 or an odd size in [3, 255], got " + std::to_string(kernel));
}

void check_contrast(double gain, double pivot, const std::string& gain_field, const std::string& pivot_field) {
  require_positive(gain, gain_field);
  require_in_range(pivot, 0.0, 255.0, pivot_field);
}

void check_image(const cv::Mat& image, const std::string& field, int channels) {
  if (image.empty()) throw ConfigError(field, "the image is empty");
  check_image_size(image.cols, image.rows, field, field);
  if (image.depth() != CV_8U) throw ConfigError(field, "expected an 8-bit image");
  if (channels == 0 ? (image.channels() != 1 && image.channels() != 3) : image.channels() != channels)
    throw ConfigError(field, std::string("expected ") +
                                 (channels == 0 ? "1 (grey) or 3 (BGR)" : std::to_string(channels)) +
                                 " channels, got " + std::to_string(image.channels()));
}

void PipelineParams::validate() const {
  check_kernel(blur_kernel, "blur_kernel");
  require_non_negative(blur_sigma, "blur_sigma");
  check_contrast(contrast_gain, contrast_pivot);
  check_kernel(geometric_mean_kernel, "geometric_mean_kernel");
  require_in_range(fixed_threshold, 0.0, 255.0, "fixed_threshold");
  require_in_range(min_class_separation, 0.0, 255.0, "min_class_separation");
  if (adaptive_block < 3 || adaptive_block % 2 == 0 || adaptive_block > kMaxImageSide)
    throw ConfigError("adaptive_block", "must be an odd size in [3, " + std::to_string(kMaxImageSide) + "], got " +
                                            std::to_string(adaptive_block));
  require_finite(adaptive_offset, "adaptive_offset");
}

namespace {

using rows::reflect101;

// Step 3 with sigma 0 and kernel 3 or 5 (OpenCV's bit-exact Gaussian: the rounded binomial sum)
// for row y of an image of `rows` rows whose row i grey_row(i) gives, `channels` (1 or 3)
// interleaved values a pixel; v: (cols + 4) channels values.
template <class GreyRow>
void binomial_blur_row(const GreyRow& grey_row, int rows, int cols, int y, int kernel, std::uint16_t* v,
                       std::uint8_t* out, int channels = 1) {
  const int h = kernel / 2, ch = channels;
  const std::uint8_t* g[5];
  for (int j = 0; j < kernel; ++j) g[j] = grey_row(reflect101(y + j - h, rows));
  std::uint16_t* centre = v + 2 * ch;
  rows::blur_columns(g, kernel, centre, cols * ch);
  for (int i = 1; i <= h; ++i)
    for (int c = 0; c < ch; ++c) {
      centre[-i * ch + c] = centre[reflect101(-i, cols) * ch + c];
      centre[(cols - 1 + i) * ch + c] = centre[reflect101(cols - 1 + i, cols) * ch + c];
    }
  if (ch == 1)
    rows::blur_row(centre, kernel, out, cols);
  else
    rows::blur_row3(centre, kernel, out, cols * ch);
}

bool binomial(int kernel, double sigma) { return (kernel == 3 || kernel == 5) && sigma == 0.0; }

}  // namespace

void to_grey(const cv::Mat& image, cv::Mat& grey) {
  check_image(image, "image", 0);
  if (image.channels() != 3) {
    image.copyTo(grey);
    return;
  }
  // Algorithm 2, step 2, as cv::cvtColor(COLOR_BGR2GRAY) computes it
  if (image.depth() != CV_8U) {
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
    return;
  }
  grey.create(image.rows, image.cols, CV_8U);
  for (int r = 0; r < image.rows; ++r) rows::grey(image.ptr<std::uint8_t>(r), grey.ptr<std::uint8_t>(r), image.cols);
}

void gaussian_blur(const cv::Mat& grey, cv::Mat& out, int kernel, double sigma) {
  check_image(grey, "grey", 0);
  check_kernel(kernel, "kernel");
  require_non_negative(sigma, "sigma");
  if (kernel <= 1) {
    grey.copyTo(out);
    return;
  }
  const bool overlap = out.data && out.datastart < grey.dataend && grey.datastart < out.dataend;
  if (!binomial(kernel, sigma) || overlap) {
    cv::GaussianBlur(grey, out, cv::Size(kernel, kernel), sigma, sigma, cv::BORDER_REFLECT_101);  // step 3
    return;
  }
  const int ch = grey.channels();
  out.create(grey.rows, grey.cols, grey.type());
  std::vector<std::uint16_t> v(static_cast<std::size_t>(grey.cols + 4) * ch);
  const auto row = [&](int i) { return grey.ptr<std::uint8_t>(i); };
  for (int y = 0; y < grey.rows; ++y)
    binomial_blur_row(row, grey.rows, grey.cols, y, kernel, v.data(), out.ptr<std::uint8_t>(y), ch);
}

cv::Mat contrast_table(double gain, double pivot) {
  check_contrast(gain, pivot, "gain", "pivot");
  cv::Mat lut(1, 256, CV_8U);
  for (int k = 0; k < 256; ++k) {
    const double v = std::floor(pivot + gain * (k - pivot) + 0.5);
    lut.at<std::uint8_t>(k) = static_cast<std::uint8_t>(v < 0.0 ? 0.0 : (v > 255.0 ? 255.0 : v));
  }
  return lut;
}

void adjust_contrast(const cv::Mat& grey, cv::Mat& out, ContrastMethod method, double gain, double pivot) {
  check_image(grey, "grey");
  if (method == ContrastMethod::linear) check_contrast(gain, pivot, "gain", "pivot");
  switch (method) {  // step 4
    case ContrastMethod::none:
      grey.copyTo(out);
      return;
    case ContrastMethod::linear:
      cv::LUT(grey, contrast_table(gain, pivot), out);
      return;
    case ContrastMethod::equalize:
      cv::equalizeHist(grey, out);
      return;
  }
}

namespace {

const cv::Mat& log1p_table() {
  static const cv::Mat table = [] {
    cv::Mat t(1, 256, CV_32F);
    for (int k = 0; k < 256; ++k) t.at<float>(k) = static_cast<float>(std::log1p(static_cast<double>(k)));
    return t;
  }();
  return table;
}

// The k x k window mean of a float image (BORDER_REFLECT_101), separable, in place of cv::boxFilter
// (the 3 x 3 window: rows::geometric_mean_row3).
void box_mean(const cv::Mat& in, cv::Mat& out, int kernel, std::vector<float>& row) {
  const int rows = in.rows, cols = in.cols, h = kernel / 2;
  out.create(rows, cols, CV_32F);
  row.resize(static_cast<std::size_t>(cols) + 2 * h);
  const float scale = 1.0f / static_cast<float>(kernel * kernel);
  for (int r = 0; r < rows; ++r) {
    float* v = row.data() + h;
    const float* first = in.ptr<float>(reflect101(r - h, rows));
    for (int c = 0; c < cols; ++c) v[c] = first[c];
    for (int d = -h + 1; d <= h; ++d) {
      const float* src = in.ptr<float>(reflect101(r + d, rows));
      for (int c = 0; c < cols; ++c) v[c] += src[c];
    }
    for (int i = 1; i <= h; ++i) {
      v[-i] = v[reflect101(-i, cols)];
      v[cols - 1 + i] = v[reflect101(cols - 1 + i, cols)];
    }
    float* o = out.ptr<float>(r);
    for (int c = 0; c < cols; ++c) {
      float sum = v[c - h];
      for (int d = -h + 1; d <= h; ++d) sum += v[c + d];
      o[c] = sum * scale;
    }
  }
}

// Step 5 with the 3 x 3 window for a whole image, from its logs; hist as rows::geometric_mean_row3's.
void geometric_mean3(const cv::Mat& logs, cv::Mat& out, std::vector<float>& work, int (*hist)[256]) {
  const int rows = logs.rows, cols = logs.cols;
  out.create(rows, cols, CV_8U);
  work.resize(2 * static_cast<std::size_t>(cols) + 2);
  for (int r = 0; r < rows; ++r)
    rows::geometric_mean_row3(logs.ptr<float>(reflect101(r - 1, rows)), logs.ptr<float>(r),
                              logs.ptr<float>(reflect101(r + 1, rows)), cols, work.data(), out.ptr<std::uint8_t>(r),
                              hist);
}

}  // namespace

void geometric_mean_filter(const cv::Mat& grey, cv::Mat& out, int kernel) {
  cv::Mat logs, mean;
  geometric_mean_filter(grey, out, kernel, logs, mean);
}

void geometric_mean_filter(const cv::Mat& grey, cv::Mat& out, int kernel, cv::Mat& logs, cv::Mat& mean) {
  check_image(grey, "grey");
  check_kernel(kernel, "kernel");
  if (kernel <= 1) {
    grey.copyTo(out);
    return;
  }
  // step 5: exp of the window mean of ln(1 + I), minus one
  cv::LUT(grey, log1p_table(), logs);
  if (kernel == 3) {
    std::vector<float> work;
    geometric_mean3(logs, out, work, nullptr);
    return;
  }
  std::vector<float> row;
  box_mean(logs, mean, kernel, row);
  cv::exp(mean, mean);
  mean.convertTo(out, CV_8U, 1.0, -1.0);
}

namespace {

// Otsu's threshold from the interleaved histograms (rows::count_levels) of an image of `total` pixels.
double otsu_from_histograms(const int (*hists)[256], double total, double* mean_below, double* mean_above) {
  double h[256];
  for (int k = 0; k < 256; ++k) {
    int n = 0;
    for (int j = 0; j < rows::kHistograms; ++j) n += hists[j][k];
    h[k] = static_cast<double>(n);
  }
  // As OpenCV's getThreshVal_Otsu_8u.
  const double scale = 1.0 / total;
  double mu = 0.0;
  for (int i = 0; i < 256; ++i) mu += i * h[i];
  mu *= scale;
  double mu1 = 0.0, q1 = 0.0, max_sigma = 0.0, max_val = 0.0;
  const double eps = static_cast<double>(std::numeric_limits<float>::epsilon());
  for (int i = 0; i < 256; ++i) {
    const double p_i = h[i] * scale;
    mu1 *= q1;
    q1 += p_i;
    const double q2 = 1.0 - q1;
    if (std::min(q1, q2) < eps || std::max(q1, q2) > 1.0 - eps) continue;
    mu1 = (mu1 + i * p_i) / q1;
    const double mu2 = (mu - q1 * mu1) / q2;
    const double sigma = q1 * q2 * (mu1 - mu2) * (mu1 - mu2);
    if (sigma > max_sigma) {
      max_sigma = sigma;
      max_val = i;
    }
  }
  double n_lo = 0.0, s_lo = 0.0, n_hi = 0.0, s_hi = 0.0;
  for (int k = 0; k < 256; ++k) {
    if (k <= max_val) {
      n_lo += h[k];
      s_lo += k * h[k];
    } else {
      n_hi += h[k];
      s_hi += k * h[k];
    }
  }
  if (mean_below) *mean_below = n_lo > 0 ? s_lo / n_lo : std::numeric_limits<double>::quiet_NaN();
  if (mean_above) *mean_above = n_hi > 0 ? s_hi / n_hi : std::numeric_limits<double>::quiet_NaN();
  return max_val;
}

}  // namespace

double otsu_threshold(const cv::Mat& grey, double* mean_below, double* mean_above) {
  check_image(grey, "grey");
  int hists[rows::kHistograms][256] = {{0}};
  for (int r = 0; r < grey.rows; ++r) rows::count_levels(grey.ptr<std::uint8_t>(r), grey.cols, hists);
  return otsu_from_histograms(hists, static_cast<double>(grey.rows) * grey.cols, mean_below, mean_above);
}

namespace {

// Step 6; hist: the image's interleaved histograms (rows::count_levels) when already counted (else null).
double segment_impl(const cv::Mat& grey, const int (*hist)[256], cv::Mat& binary, const PipelineParams& p,
                    bool* single_class, FreeSide* used) {
  if (p.free_side == FreeSide::floor) {
    PipelineParams bright = p;
    bright.free_side = FreeSide::bright;
    bool one = false;
    const double t = segment_impl(grey, hist, binary, bright, &one, nullptr);
    if (single_class) *single_class = one;
    // The floor just in front of the robot: the bottom eighth, the middle half of the columns.
    const int rows = std::max(1, binary.rows / 8), cols = std::max(1, binary.cols / 2);
    const cv::Mat band = binary(cv::Rect((binary.cols - cols) / 2, binary.rows - rows, cols, rows));
    const bool dark = !one && 2 * cv::countNonZero(band) < band.rows * band.cols;
    if (dark) cv::bitwise_not(binary, binary);
    if (used) *used = dark ? FreeSide::dark : FreeSide::bright;
    return t;
  }
  if (used) *used = p.free_side;
  const int type = p.free_side == FreeSide::bright ? cv::THRESH_BINARY : cv::THRESH_BINARY_INV;
  if (single_class) *single_class = false;
  switch (p.threshold) {  // step 6
    case ThresholdMethod::fixed:
      return cv::threshold(grey, binary, p.fixed_threshold, 255, type);
    case ThresholdMethod::otsu: {
      double below = 0.0, above = 0.0;
      const double t = hist ? otsu_from_histograms(hist, static_cast<double>(grey.rows) * grey.cols, &below, &above)
                            : otsu_threshold(grey, &below, &above);
      // With a single class Otsu splits noise, so the fixed threshold decides instead.
      const bool one_class = !(above - below >= p.min_class_separation);
      if (!one_class) return cv::threshold(grey, binary, t, 255, type);
      if (single_class) *single_class = true;
      return cv::threshold(grey, binary, p.fixed_threshold, 255, type);
    }
    case ThresholdMethod::adaptive_mean:
    case ThresholdMethod::adaptive_gaussian:
      cv::adaptiveThreshold(
          grey, binary, 255,
          p.threshold == ThresholdMethod::adaptive_mean ? cv::ADAPTIVE_THRESH_MEAN_C : cv::ADAPTIVE_THRESH_GAUSSIAN_C,
          type, p.adaptive_block, p.adaptive_offset);
      return p.adaptive_offset;
  }
  return 0.0;
}

}  // namespace

double segment(const cv::Mat& grey, cv::Mat& binary, const PipelineParams& p, bool* single_class, FreeSide* used) {
  check_image(grey, "grey");
  p.validate();
  return segment_impl(grey, nullptr, binary, p, single_class, used);
}

Pipeline::Pipeline(PipelineParams params) : params_(params) {
  params_.validate();
  // Steps 4 and 5 share one table: ln(1 + contrast(k)), as the stage functions compute it.
  const cv::Mat lut = contrast_table(params_.contrast_gain, params_.contrast_pivot);
  for (int k = 0; k < 256; ++k) {
    const int c = params_.contrast == ContrastMethod::linear ? lut.at<std::uint8_t>(k) : k;
    log_table_[k] = log1p_table().at<float>(c);
    root_table_[k] = static_cast<float>(std::pow(1.0 + c, 1.0 / 9.0));
  }
  rows::table_planes(log_table_, log_planes_);
  rows::table_planes(root_table_, root_planes_);
}

bool Pipeline::fused() const noexcept {
  const PipelineParams& p = params_;
  return (p.blur_kernel <= 1 || binomial(p.blur_kernel, p.blur_sigma)) &&
         (p.contrast == ContrastMethod::linear || p.contrast == ContrastMethod::none) && p.geometric_mean_kernel == 3 &&
         (p.threshold == ThresholdMethod::otsu || p.threshold == ThresholdMethod::fixed);
}

// Steps 2-6 row by row, with the stage functions' rows: each row of grey, of blurred grey and of
// logs (one table for steps 4 and 5) is made when first needed and kept while the rows after it
// need it; the window mean counts the histogram for Otsu on the way, into the output image,
// which step 6 then thresholds in place. With the vectorised rows (AVX2, chosen at run time in
// rows::best()) the table gives ninth roots instead of logs, and the window mean is their product
// (rows::geometric_mean_row3_roots, the logs deciding near the rounding boundaries).
void Pipeline::run_fused(const cv::Mat& image, cv::Mat& binary) {
  PipelineStages& s = work_;
  const int rows = image.rows, cols = image.cols;
  const bool bgr = image.channels() == 3;
  const int blur = params_.blur_kernel <= 1 ? 1 : params_.blur_kernel;
  const std::size_t n = static_cast<std::size_t>(cols);
  const rows::Kernels& kernels = rows::best();
  const bool roots = kernels.geometric_mean_row3_roots != nullptr;
  const rows::Table table = roots ? rows::Table{root_table_, root_planes_} : rows::Table{log_table_, log_planes_};
  grey_rows_.resize(8 * n);
  sums_.resize(n + 4);
  blurred_rows_.resize(3 * n);
  log_rows_.resize(3 * n);
  gm_.resize(2 * n + 2);
  int grey_tag[8] = {-1, -1, -1, -1, -1, -1, -1, -1}, blurred_tag[3] = {-1, -1, -1}, log_tag[3] = {-1, -1, -1};
  int hist[rows::kHistograms][256] = {{0}};
  // The last row of the window mean, its levels not yet counted: the next grey row counts them
  // in its loop (kernels.grey_and_count), or the next row of the window mean before it starts.
  const std::uint8_t* uncounted = nullptr;
  auto grey_of = [&](int y) -> const std::uint8_t* {
    if (!bgr) return image.ptr<std::uint8_t>(y);
    std::uint8_t* dst = grey_rows_.data() + static_cast<std::size_t>(y & 7) * n;
    if (grey_tag[y & 7] != y) {
      grey_tag[y & 7] = y;
      if (uncounted)
        kernels.grey_and_count(image.ptr<std::uint8_t>(y), dst, cols, uncounted, hist, nullptr, nullptr, nullptr);
      else
        kernels.grey(image.ptr<std::uint8_t>(y), dst, cols);
      uncounted = nullptr;
    }
    return dst;
  };
  auto blurred_of = [&](int y) -> const std::uint8_t* {
    if (blur <= 1) return grey_of(y);
    std::uint8_t* dst = blurred_rows_.data() + static_cast<std::size_t>(y % 3) * n;
    if (blurred_tag[y % 3] != y) {
      blurred_tag[y % 3] = y;
      binomial_blur_row(grey_of, rows, cols, y, blur, sums_.data(), dst);
    }
    return dst;
  };
  auto logs_of = [&](int y) -> const float* {
    float* dst = log_rows_.data() + static_cast<std::size_t>(y % 3) * n;
    if (log_tag[y % 3] != y) {
      log_tag[y % 3] = y;
      kernels.table_row(blurred_of(y), table, dst, cols);
    }
    return dst;
  };
  // The geometric mean goes into the output, thresholded there (unless it is the input itself).
  const bool aliased = binary.data && binary.datastart < image.dataend && image.datastart < binary.dataend;
  cv::Mat& geo = aliased ? s.geometric_mean : binary;
  geo.create(rows, cols, CV_8U);
  for (int y = 0; y < rows; ++y) {
    const int ya = reflect101(y - 1, rows), yb = reflect101(y + 1, rows);
    // From a BGR frame: the grey row the next row of the window mean will need first, made now
    // with, in its loop, the logs of row yb looked up and the last row's levels counted.
    const int gy = y + 2 + blur / 2;
    if (bgr && gy < rows && grey_tag[gy & 7] != gy) {
      const std::uint8_t* bytes = log_tag[yb % 3] != yb ? blurred_of(yb) : nullptr;  // may make grey rows
      float* looked_up = log_rows_.data() + static_cast<std::size_t>(yb % 3) * n;
      grey_tag[gy & 7] = gy;
      kernels.grey_and_count(image.ptr<std::uint8_t>(gy), grey_rows_.data() + static_cast<std::size_t>(gy & 7) * n,
                             cols, uncounted, hist, bytes, &table, looked_up);
      uncounted = nullptr;
      if (bytes) log_tag[yb % 3] = yb;
    }
    const float* f[3] = {logs_of(ya), logs_of(y), logs_of(yb)};
    const std::uint8_t* b[3] = {blurred_of(ya), blurred_of(y), blurred_of(yb)};
    if (uncounted) rows::count_levels(uncounted, cols, hist);
    std::uint8_t* out = geo.ptr<std::uint8_t>(y);
    if (roots)
      kernels.geometric_mean_row3_roots(f, b, log_table_, cols, gm_.data(), out, nullptr);
    else
      kernels.geometric_mean_row3(f[0], f[1], f[2], cols, gm_.data(), out, nullptr);
    uncounted = out;
  }
  if (uncounted) rows::count_levels(uncounted, cols, hist);
  s.threshold = segment_impl(geo, hist, binary, params_, &s.single_class, &s.free_side);
}

PipelineStatus Pipeline::check(const cv::Mat& image) noexcept {
  if (image.empty() || image.rows == 0 || image.cols == 0) return PipelineStatus::empty_image;
  if (image.cols > kMaxImageSide || image.rows > kMaxImageSide ||
      static_cast<long long>(image.cols) * image.rows > kMaxImagePixels)
    return PipelineStatus::too_large;
  if (image.depth() != CV_8U) return PipelineStatus::bad_type;
  if (image.channels() != 1 && image.channels() != 3) return PipelineStatus::bad_channels;
  return PipelineStatus::ok;
}

namespace {
//! Pipeline::check(image), then body() with every exception caught: `failed`, the reason in `error`.
template <class Body>
PipelineStatus checked_run(const cv::Mat& image, std::string* error, Body&& body) noexcept {
  const PipelineStatus status = Pipeline::check(image);
  if (status != PipelineStatus::ok) return status;
  try {
    body();
  } catch (const std::exception& e) {
    if (error) *error = e.what();
    return PipelineStatus::failed;
  } catch (...) {
    if (error) *error = "unknown error";
    return PipelineStatus::failed;
  }
  return PipelineStatus::ok;
}
}  // namespace

void Pipeline::run_stages(const cv::Mat& image, PipelineStages& s, cv::Mat& binary) {
  to_grey(image, s.grey);
  gaussian_blur(s.grey, s.blurred, params_.blur_kernel, params_.blur_sigma);
  adjust_contrast(s.blurred, s.contrast, params_.contrast, params_.contrast_gain, params_.contrast_pivot);
  geometric_mean_filter(s.contrast, s.geometric_mean, params_.geometric_mean_kernel, logs_, mean_);
  s.threshold = segment(s.geometric_mean, binary, params_, &s.single_class, &s.free_side);
}

PipelineStatus Pipeline::run(const cv::Mat& image, PipelineStages& s, std::string* error) noexcept {
  return checked_run(image, error, [&] {
    const auto lock = lock_.hold();
    run_stages(image, s, s.binary);
    last_side_ = s.free_side;
  });
}

PipelineStatus Pipeline::run(const cv::Mat& image, cv::Mat& binary, std::string* error) noexcept {
  return checked_run(image, error, [&] {
    const auto lock = lock_.hold();
    if (fused())
      run_fused(image, binary);
    else
      run_stages(image, work_, binary);
    last_side_ = work_.free_side;
  });
}

}  // namespace harmonav::vision
