// Shared by the vision tests: Algorithm 2's step 5 written out as its arithmetic is specified.
#pragma once

#include <cmath>
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "harmonav/vision/pipeline.hpp"

namespace harmonav::test {

//! i reflected into [0, n) without repeating the edge (OpenCV's BORDER_REFLECT_101).
inline int reflect(int i, int n) {
  if (n == 1) return 0;
  while (i < 0 || i >= n) i = i < 0 ? -i : 2 * n - 2 - i;
  return i;
}

//! Step 5, the 3 x 3 geometric mean: the logs, the column sums (above + here) + below and the row
//! sums (left + centre) + right of the window (reflected borders), times 1/9, cv::exp, minus one,
//! cv::Mat::convertTo's rounding.
inline cv::Mat geometric_mean_by_hand(const cv::Mat& grey) {
  const int rows = grey.rows, cols = grey.cols;
  cv::Mat logs(rows, cols, CV_32F), mean(rows, cols, CV_32F), out;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c)
      logs.at<float>(r, c) = static_cast<float>(std::log1p(static_cast<double>(grey.at<std::uint8_t>(r, c))));
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      float v[3];
      for (int k = 0; k < 3; ++k) {
        const int cc = reflect(c + k - 1, cols);
        v[k] =
            logs.at<float>(reflect(r - 1, rows), cc) + logs.at<float>(r, cc) + logs.at<float>(reflect(r + 1, rows), cc);
      }
      mean.at<float>(r, c) = (v[0] + v[1] + v[2]) * (1.0f / 9.0f);
    }
  cv::exp(mean, mean);
  mean.convertTo(out, CV_8U, 1.0, -1.0);
  return out;
}

//! Seven settings of Algorithm 2 that take its different paths: the defaults, free side floor, dark
//! with another contrast, a 3 px blur, no blur, no contrast stretch, a fixed threshold.
inline std::vector<vision::PipelineParams> varied_pipeline_settings() {
  std::vector<vision::PipelineParams> settings(7);
  settings[1].free_side = vision::FreeSide::floor;
  settings[2].free_side = vision::FreeSide::dark;
  settings[2].contrast_gain = 2.3;
  settings[2].contrast_pivot = 90.0;
  settings[3].blur_kernel = 3;
  settings[4].blur_kernel = 0;
  settings[5].contrast = vision::ContrastMethod::none;
  settings[6].threshold = vision::ThresholdMethod::fixed;
  return settings;
}

}  // namespace harmonav::test
