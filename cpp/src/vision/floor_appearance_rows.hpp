// harmonav::vision (private): the rows of the floor appearance model's classification, a plain
// version and, on x86 CPUs with AVX2, a vectorised one giving the same bytes, chosen once at run
// time.
#pragma once

#include <cstdint>

namespace harmonav::vision::appearance_rows {

//! The bins of a model: `brightness` bins of (B + G + R) / 3 over [0, 256) and `chroma` bins of
//! r = R / (B + G + R) and g = G / (B + G + R) over [0, 1] (black: grey's chromaticity); per
//! bin one bit, bit k % 32 of bits[k / 32] (1: floor), bin k = (ib * chroma + ir) * chroma + ig.
struct Bins {
  int brightness;
  int chroma;
  const std::uint32_t* bits;
};

//! A pixel's bin by the divisions that define it, as the model has always binned: a pixel of
//! B + G + R = 1 has r and g bins 0 (the multiplier floor(2^32 / 1) + 1 of the divisions by
//! multiplication does not fit its 32 bits and wraps to 1), kept so that the binary images stay
//! the same.
inline int bin_of(int b, int g, int r, int brightness, int chroma) {
  const int sum = b + g + r;
  if (sum == 1) return 0;  // brightness bin 0 too (at most 256 bins)
  const int ib = sum * brightness / 768 < brightness - 1 ? sum * brightness / 768 : brightness - 1;
  int ir = chroma / 3, ig = chroma / 3;
  if (sum > 0) {
    ir = r * chroma / sum < chroma - 1 ? r * chroma / sum : chroma - 1;
    ig = g * chroma / sum < chroma - 1 ? g * chroma / sum : chroma - 1;
  }
  return (ib * chroma + ir) * chroma + ig;
}

//! out[x] = 255 where pixel x of the BGR row `bgr` (3 bytes a pixel) lies in a floor bin, else 0;
//! with `or_into`, out[x] |= that.
void floor_row(const std::uint8_t* bgr, int cols, const Bins& bins, std::uint8_t* out, bool or_into);
//! out[x] = (B + G + R) / 3 of pixel x of the BGR row `bgr`.
void grey_row(const std::uint8_t* bgr, int cols, std::uint8_t* out);
//! One row of edges: out[x] = 255 where max - min over the 3 x 3 window of the rows a (above), b
//! and c (below) around column x, the end columns replicated outward, exceeds `above`, else 0 (as
//! cv::morphologyEx's MORPH_GRADIENT with BORDER_REPLICATE, then cv::compare's CMP_GT with a
//! threshold whose floor is `above`); work: 2 cols + 4 bytes.
void edge_row(const std::uint8_t* a, const std::uint8_t* b, const std::uint8_t* c, int cols, int above,
              std::uint8_t* work, std::uint8_t* out);
//! The same, plain and (x86 with AVX2 only; false when not available) vectorised, for the tests.
void floor_row_plain(const std::uint8_t* bgr, int cols, const Bins& bins, std::uint8_t* out, bool or_into);
bool floor_row_vectorised(const std::uint8_t* bgr, int cols, const Bins& bins, std::uint8_t* out, bool or_into);

}  // namespace harmonav::vision::appearance_rows
