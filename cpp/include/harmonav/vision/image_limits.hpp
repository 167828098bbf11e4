// harmonav::vision: the largest images harmonav handles, checked before anything
// of that size is allocated (camera models, frames handed to the pipeline, the
// simulated camera).
#pragma once

#include <string>

namespace harmonav::vision {

constexpr int kMaxImageSide = 16384;              //!< [px], either side
constexpr long long kMaxImagePixels = 1LL << 26;  //!< 67 million pixels (8192 x 8192)

//! Throws ConfigError naming the field unless min_side <= width, height <= kMaxImageSide
//! and width x height <= kMaxImagePixels; the message gives the size and the limit.
void check_image_size(long long width, long long height, const std::string& width_field,
                      const std::string& height_field, int min_side = 1);

}  // namespace harmonav::vision
