// harmonav::vision: image size limits.
#include "harmonav/vision/image_limits.hpp"

#include "harmonav/error.hpp"

namespace harmonav::vision {

void check_image_size(long long width, long long height, const std::string& width_field,
                      const std::string& height_field, int min_side) {
  const std::string range =
      "[" + std::to_string(min_side) + ", " + std::to_string(kMaxImageSide) + "] px (the limit of a side)";
  require(width >= min_side && width <= kMaxImageSide, width_field,
          "must lie in " + range + ", got " + std::to_string(width));
  require(height >= min_side && height <= kMaxImageSide, height_field,
          "must lie in " + range + ", got " + std::to_string(height));
  require(width * height <= kMaxImagePixels, width_field,
          std::to_string(width) + " x " + std::to_string(height) + " = " + std::to_string(width * height) +
              " pixels, more than the limit of " + std::to_string(kMaxImagePixels));
}

}  // namespace harmonav::vision
