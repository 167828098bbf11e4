// harmonav::vision: the image processing pipeline of Algorithm 2 (sect. 4.2).
//
// Colour -> grey, Gaussian blur, contrast adjustment, geometric mean filter,
// threshold segmentation: a camera frame becomes a binary image in which free
// floor is 255 and everything else (obstacles, walls, the sky) is 0. Each stage
// is a free function as well, so that it can be checked on its own.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "harmonav/call_lock.hpp"

namespace harmonav::vision {

//! Step 4 of Algorithm 2.
enum class ContrastMethod {
  none,      //!< the image as is
  linear,    //!< out = pivot + gain (in - pivot), saturated, through a 256-entry table
  equalize,  //!< histogram equalisation (cv::equalizeHist)
};
//! Step 6 of Algorithm 2.
enum class ThresholdMethod {
  otsu,               //!< Otsu's threshold (cv::THRESH_OTSU), fixed_threshold when the image has a single class
  fixed,              //!< fixed_threshold
  adaptive_mean,      //!< cv::adaptiveThreshold, ADAPTIVE_THRESH_MEAN_C
  adaptive_gaussian,  //!< cv::adaptiveThreshold, ADAPTIVE_THRESH_GAUSSIAN_C
};
//! Which side of the threshold is free floor.
//! Which side of the threshold is free floor. `floor`: the side that covers most of the
//! floor just in front of the robot (the bottom eighth of the image, its middle half of
//! columns), decided per frame; the navigator decides it on its first frame and keeps it.
enum class FreeSide { bright, dark, floor };

std::string to_string(ContrastMethod m);
std::string to_string(ThresholdMethod m);
std::string to_string(FreeSide s);
ContrastMethod contrast_method_from_string(const std::string& name);    //!< throws ConfigError
ThresholdMethod threshold_method_from_string(const std::string& name);  //!< throws ConfigError
FreeSide free_side_from_string(const std::string& name);                //!< throws ConfigError

struct PipelineParams {
  int blur_kernel{5};      //!< step 3: odd Gaussian kernel size [px]; 0: no blur
  double blur_sigma{0.0};  //!< [px]; 0: from the kernel size (OpenCV's rule)
  ContrastMethod contrast{ContrastMethod::linear};
  double contrast_gain{1.5};     //!< step 4, linear: slope
  double contrast_pivot{128.0};  //!< step 4, linear: grey level kept fixed
  int geometric_mean_kernel{3};  //!< step 5: odd window size [px]; 0 or 1: no filter
  ThresholdMethod threshold{ThresholdMethod::otsu};
  double fixed_threshold{110.0};  //!< grey level; pixels above it are "bright"
  //! Otsu: when the means of the two classes differ by less than this, the image
  //! holds one class only (all floor or all obstacle) and fixed_threshold decides.
  double min_class_separation{40.0};
  int adaptive_block{31};        //!< odd block size for the adaptive methods [px]
  double adaptive_offset{-5.0};  //!< the constant C of cv::adaptiveThreshold
  FreeSide free_side{FreeSide::bright};
  void validate() const;  //!< throws ConfigError naming the field
};

enum class PipelineStatus {
  ok,
  empty_image,   //!< no pixels
  bad_type,      //!< not 8-bit
  bad_channels,  //!< not 1 (grey) or 3 (BGR) channels
  failed,        //!< an OpenCV error (the message says which)
  too_large,     //!< more than kMaxImageSide or kMaxImagePixels (image_limits.hpp)
};
std::string to_string(PipelineStatus s);

//! Every intermediate image of one run (each 8-bit, one channel, the frame's size).
struct PipelineStages {
  cv::Mat grey, blurred, contrast, geometric_mean, binary;
  double threshold{0.0};                 //!< the threshold used by step 6 (grey level; the offset for adaptive methods)
  bool single_class{false};              //!< Otsu found one class only and used fixed_threshold
  FreeSide free_side{FreeSide::bright};  //!< the side taken as free (bright or dark)
};

// The checks shared by PipelineParams::validate() and the free functions below:
// each throws ConfigError naming `field` and the value.
//! A kernel or window size: 0 or 1 (the stage does nothing) or odd in [3, 255].
void check_kernel(int kernel, const std::string& field);
//! The linear contrast table's gain (finite, > 0) and pivot (in [0, 255]).
void check_contrast(double gain, double pivot, const std::string& gain_field = "contrast_gain",
                    const std::string& pivot_field = "contrast_pivot");
//! An image a stage can take: not empty, 8-bit, `channels` channels (0: 1 or 3), within the size limits.
void check_image(const cv::Mat& image, const std::string& field, int channels = 1);

// The stages as free functions (OpenCV's conventions, border BORDER_REFLECT_101); they
// throw ConfigError for an argument the checks above refuse (an even or negative
// kernel, a NaN gain, an image of the wrong type).
//! Step 2: BGR (3 channels) to grey by cv::cvtColor(COLOR_BGR2GRAY); a grey image is copied.
void to_grey(const cv::Mat& image, cv::Mat& grey);
//! Step 3: cv::GaussianBlur(kernel x kernel, sigma, BORDER_REFLECT_101) of a grey or BGR image, the same
//! bytes; kernel 0: a copy.
void gaussian_blur(const cv::Mat& grey, cv::Mat& out, int kernel, double sigma);
//! Step 4. The linear table is entry k = clamp(floor(pivot + gain (k - pivot) + 0.5), 0, 255).
void adjust_contrast(const cv::Mat& grey, cv::Mat& out, ContrastMethod method, double gain, double pivot);
//! The 256-entry table of the linear contrast adjustment.
cv::Mat contrast_table(double gain, double pivot);
//! Step 5: out = round(exp(mean over the k x k window of ln(1 + in)) - 1), the
//! geometric mean of (1 + in) shifted back by one so that black pixels do not
//! annihilate their window. k 0 or 1: a copy.
void geometric_mean_filter(const cv::Mat& grey, cv::Mat& out, int kernel);
//! The same with caller-provided float work buffers (kept between frames).
void geometric_mean_filter(const cv::Mat& grey, cv::Mat& out, int kernel, cv::Mat& logs, cv::Mat& mean);
//! Otsu's threshold of an 8-bit image from its histogram (OpenCV's computation), with the means of the two classes.
double otsu_threshold(const cv::Mat& grey, double* mean_below = nullptr, double* mean_above = nullptr);
//! Step 6: binary image (free 255, other 0); returns the threshold used. With
//! FreeSide::floor the bright side is free unless less than half of the bottom band is
//! (then the dark side; an image of one class keeps the bright rule); `used` gets the side.
double segment(const cv::Mat& grey, cv::Mat& binary, const PipelineParams& params, bool* single_class = nullptr,
               FreeSide* used = nullptr);

//! Algorithm 2 with its working buffers (kept between frames: a frame of the same
//! size allocates nothing). Safe to share between threads: concurrent run() calls on
//! one Pipeline take turns (a lock); for frames in parallel, one Pipeline per thread.
//!
//! run(image, binary) takes the default path (blur kernel 0, 1, 3 or 5 with sigma 0, linear or
//! no contrast adjustment, the 3 x 3 geometric mean, Otsu's or the fixed threshold) in one pass
//! over the rows: grey, blur, contrast and logs, the window mean, exp and the histogram for Otsu
//! together, with the stage functions' arithmetic (the same images to the pixel; on CPUs with
//! AVX2 the window's level comes from the product of ninth roots, the sums of logs deciding near
//! the rounding boundaries: rows::geometric_mean_row3_roots); other settings run the stages one
//! after the other.
class Pipeline {
 public:
  explicit Pipeline(PipelineParams params = {});
  const PipelineParams& params() const noexcept { return params_; }

  //! A frame (8-bit grey or BGR, up to the size limits) to the binary image. Never
  //! throws; on `failed`, `error` (when given) receives the reason.
  PipelineStatus run(const cv::Mat& image, cv::Mat& binary, std::string* error = nullptr) noexcept;
  //! The same, keeping every stage's output.
  PipelineStatus run(const cv::Mat& image, PipelineStages& stages, std::string* error = nullptr) noexcept;
  //! Checks that a frame can go through the pipeline.
  static PipelineStatus check(const cv::Mat& image) noexcept;
  //! The side taken as free by the last run (bright or dark; FreeSide::floor resolved).
  FreeSide last_free_side() const {
    const auto lock = lock_.hold();
    return last_side_;
  }

 private:
  bool fused() const noexcept;
  void run_fused(const cv::Mat& image, cv::Mat& binary);
  //! Algorithm 2 stage by stage into `s`, the binary image into `binary`.
  void run_stages(const cv::Mat& image, PipelineStages& s, cv::Mat& binary);
  CallLock lock_;
  PipelineParams params_;
  PipelineStages work_;
  cv::Mat logs_, mean_;
  float log_table_[256];                                // ln(1 + contrast(k)): steps 4 and 5 in one table
  float root_table_[256];                               // (1 + contrast(k))^(1/9): its exp(x / 9)
  std::uint8_t log_planes_[1024], root_planes_[1024];   // their bytes, plane by plane
  std::vector<std::uint16_t> sums_;                     // the blur's column sums of a row, borders included
  std::vector<std::uint8_t> grey_rows_, blurred_rows_;  // five rows of grey; three blurred
  std::vector<float> log_rows_, gm_;                    // three rows of logs (or roots); the window mean's work
  FreeSide last_side_{FreeSide::bright};
};

}  // namespace harmonav::vision
