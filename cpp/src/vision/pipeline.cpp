// harmonav::vision: Algorithm 2.
#include "harmonav/vision/pipeline.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "harmonav/error.hpp"

namespace harmonav::vision {

std::string to_string(ContrastMethod m) {
  switch (m) {
    case ContrastMethod::none:
      return "none";
    case ContrastMethod::linear:
      return "linear";
    case ContrastMethod::equalize:
      return "equalize";
  }
  return "?";
}

std::string to_string(ThresholdMethod m) {
  switch (m) {
    case ThresholdMethod::otsu:
      return "otsu";
    case ThresholdMethod::fixed:
      return "fixed";
    case ThresholdMethod::adaptive_mean:
      return "adaptive_mean";
    case ThresholdMethod::adaptive_gaussian:
      return "adaptive_gaussian";
  }
  return "?";
}

std::string to_string(FreeSide s) { return s == FreeSide::bright ? "bright" : "dark"; }

ContrastMethod contrast_method_from_string(const std::string& name) {
  for (auto m : {ContrastMethod::none, ContrastMethod::linear, ContrastMethod::equalize})
    if (to_string(m) == name) return m;
  throw ConfigError("contrast", "expected none, linear or equalize, got '" + name + "'");
}

ThresholdMethod threshold_method_from_string(const std::string& name) {
  for (auto m : {ThresholdMethod::otsu, ThresholdMethod::fixed, ThresholdMethod::adaptive_mean,
                 ThresholdMethod::adaptive_gaussian})
    if (to_string(m) == name) return m;
  throw ConfigError("threshold", "expected otsu, fixed, adaptive_mean or adaptive_gaussian, got '" + name + "'");
}

FreeSide free_side_from_string(const std::string& name) {
  if (name == "bright") return FreeSide::bright;
  if (name == "dark") return FreeSide::dark;
  throw ConfigError("free_side", "expected bright or dark, got '" + name + "'");
}

std::string to_string(PipelineStatus s) {
  switch (s) {
    case PipelineStatus::ok:
      return "ok";
    case PipelineStatus::empty_image:
      return "empty_image";
    case PipelineStatus::bad_type:
      return "bad_type";
    case PipelineStatus::bad_channels:
      return "bad_channels";
    case PipelineStatus::failed:
      return "failed";
  }
  return "?";
}

void PipelineParams::validate() const {
  auto odd_or_zero = [](int k, const char* field, bool one_ok) {
    if (k == 0 || (one_ok && k == 1)) return;
    if (k < 0 || k % 2 == 0 || k > 255)
      throw ConfigError(field, "must be 0 or an odd size in [1, 255], got " + std::to_string(k));
  };
  odd_or_zero(blur_kernel, "blur_kernel", true);
  require_non_negative(blur_sigma, "blur_sigma");
  require_positive(contrast_gain, "contrast_gain");
  require_in_range(contrast_pivot, 0.0, 255.0, "contrast_pivot");
  odd_or_zero(geometric_mean_kernel, "geometric_mean_kernel", true);
  require_in_range(fixed_threshold, 0.0, 255.0, "fixed_threshold");
  require_in_range(min_class_separation, 0.0, 255.0, "min_class_separation");
  if (adaptive_block < 3 || adaptive_block % 2 == 0)
    throw ConfigError("adaptive_block", "must be an odd size >= 3, got " + std::to_string(adaptive_block));
  require_finite(adaptive_offset, "adaptive_offset");
}

void to_grey(const cv::Mat& image, cv::Mat& grey) {
  if (image.channels() == 3)
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);  // Algorithm 2, step 2
  else
    image.copyTo(grey);
}

void gaussian_blur(const cv::Mat& grey, cv::Mat& out, int kernel, double sigma) {
  if (kernel <= 1) {
    grey.copyTo(out);
    return;
  }
  cv::GaussianBlur(grey, out, cv::Size(kernel, kernel), sigma, sigma, cv::BORDER_REFLECT_101);  // step 3
}

cv::Mat contrast_table(double gain, double pivot) {
  cv::Mat lut(1, 256, CV_8U);
  for (int k = 0; k < 256; ++k) {
    const double v = std::floor(pivot + gain * (k - pivot) + 0.5);
    lut.at<std::uint8_t>(k) = static_cast<std::uint8_t>(v < 0.0 ? 0.0 : (v > 255.0 ? 255.0 : v));
  }
  return lut;
}

void adjust_contrast(const cv::Mat& grey, cv::Mat& out, ContrastMethod method, double gain, double pivot) {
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
}  // namespace

void geometric_mean_filter(const cv::Mat& grey, cv::Mat& out, int kernel) {
  if (kernel <= 1) {
    grey.copyTo(out);
    return;
  }
  // step 5: exp of the window mean of ln(1 + I), minus one
  cv::Mat logs(grey.size(), CV_32F), mean;
  const float* table = log1p_table().ptr<float>();
  for (int r = 0; r < grey.rows; ++r) {
    const std::uint8_t* in = grey.ptr<std::uint8_t>(r);
    float* o = logs.ptr<float>(r);
    for (int c = 0; c < grey.cols; ++c) o[c] = table[in[c]];
  }
  cv::boxFilter(logs, mean, CV_32F, cv::Size(kernel, kernel), cv::Point(-1, -1), true, cv::BORDER_REFLECT_101);
  cv::exp(mean, mean);
  mean.convertTo(out, CV_8U, 1.0, -1.0);
}

double segment(const cv::Mat& grey, cv::Mat& binary, const PipelineParams& p, bool* single_class) {
  const int type = p.free_side == FreeSide::bright ? cv::THRESH_BINARY : cv::THRESH_BINARY_INV;
  if (single_class) *single_class = false;
  switch (p.threshold) {  // step 6
    case ThresholdMethod::fixed:
      return cv::threshold(grey, binary, p.fixed_threshold, 255, type);
    case ThresholdMethod::otsu: {
      const double t = cv::threshold(grey, binary, 0, 255, type | cv::THRESH_OTSU);
      // The two classes' means: with a single class Otsu splits noise, so the
      // fixed threshold decides instead.
      double hist[256] = {0.0};
      for (int r = 0; r < grey.rows; ++r) {
        const std::uint8_t* in = grey.ptr<std::uint8_t>(r);
        for (int c = 0; c < grey.cols; ++c) hist[in[c]] += 1.0;
      }
      double n_lo = 0.0, s_lo = 0.0, n_hi = 0.0, s_hi = 0.0;
      for (int k = 0; k < 256; ++k) {
        if (k <= t) {
          n_lo += hist[k];
          s_lo += k * hist[k];
        } else {
          n_hi += hist[k];
          s_hi += k * hist[k];
        }
      }
      const bool one_class = n_lo == 0.0 || n_hi == 0.0 || s_hi / n_hi - s_lo / n_lo < p.min_class_separation;
      if (!one_class) return t;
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

Pipeline::Pipeline(PipelineParams params) : params_(params) { params_.validate(); }

PipelineStatus Pipeline::check(const cv::Mat& image) noexcept {
  if (image.empty() || image.rows == 0 || image.cols == 0) return PipelineStatus::empty_image;
  if (image.depth() != CV_8U) return PipelineStatus::bad_type;
  if (image.channels() != 1 && image.channels() != 3) return PipelineStatus::bad_channels;
  return PipelineStatus::ok;
}

PipelineStatus Pipeline::run(const cv::Mat& image, PipelineStages& s) noexcept {
  const PipelineStatus status = check(image);
  if (status != PipelineStatus::ok) return status;
  try {
    to_grey(image, s.grey);
    gaussian_blur(s.grey, s.blurred, params_.blur_kernel, params_.blur_sigma);
    adjust_contrast(s.blurred, s.contrast, params_.contrast, params_.contrast_gain, params_.contrast_pivot);
    geometric_mean_filter(s.contrast, s.geometric_mean, params_.geometric_mean_kernel);
    s.threshold = segment(s.geometric_mean, s.binary, params_, &s.single_class);
  } catch (...) {
    return PipelineStatus::failed;
  }
  return PipelineStatus::ok;
}

PipelineStatus Pipeline::run(const cv::Mat& image, cv::Mat& binary) noexcept {
  const PipelineStatus status = run(image, work_);
  if (status != PipelineStatus::ok) return status;
  try {
    work_.binary.copyTo(binary);
  } catch (...) {
    return PipelineStatus::failed;
  }
  return PipelineStatus::ok;
}

}  // namespace harmonav::vision
