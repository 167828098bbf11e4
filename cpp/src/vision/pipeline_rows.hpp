// harmonav::vision (private): the rows of Algorithm 2's stages, shared by the stage
// functions and the pipeline's one-pass path. Each has a plain version and, on x86 CPUs
// with AVX2, a vectorised one with the same arithmetic (integer or the same floating-point
// operations in the same order: the same values), chosen once at run time.
#pragma once

#include <cstdint>
#include <vector>

namespace harmonav::vision::rows {

//! BORDER_REFLECT_101: the index i of a row or column of n mirrored into [0, n).
inline int reflect101(int i, int n) {
  if (n == 1) return 0;
  while (i < 0 || i >= n) i = i < 0 ? -i : 2 * n - 2 - i;
  return i;
}

//! Step 2: 8-bit BGR to grey as cv::cvtColor(COLOR_BGR2GRAY) computes it (15-bit fixed-point
//! weights 3735, 19235, 9798, rounded).
void grey(const std::uint8_t* bgr, std::uint8_t* out, int cols);

//! Step 3 with sigma 0, kernel 3 or 5: OpenCV's bit-exact Gaussian is the binomial kernel
//! (1 2 1 or 1 4 6 4 1) in 8 fractional bits with one rounding at the end, i.e. the integer
//! binomial sum rounded. The vertical pass: v[c] = sum_j w_j g[j][c] over the `kernel` rows g.
void blur_columns(const std::uint8_t* const* g, int kernel, std::uint16_t* v, int cols);
//! The horizontal pass and the rounding: out[c] = (sum_i w_i v[c + i - kernel / 2] + half) >> bits;
//! v must hold kernel / 2 values before v[0] and after v[cols - 1] (the reflected borders).
void blur_row(const std::uint16_t* v, int kernel, std::uint8_t* out, int cols);
//! The same over an interleaved three-channel row of n = 3 cols values, its taps 3 values apart;
//! v must hold 3 (kernel / 2) values before v[0] and after v[n - 1].
void blur_row3(const std::uint16_t* v, int kernel, std::uint8_t* out, int n);

//! The histograms the rows count levels into: kHistograms interleaved ones (int[kHistograms][256],
//! summed for the image's), so that runs of equal levels do not wait on one counter.
constexpr int kHistograms = 8;
//! Counts in[0, cols) into the kHistograms histograms hist[0..kHistograms).
void count_levels(const std::uint8_t* in, int cols, int (*hist)[256]);

struct Table;
//! grey() of one row with, in the same loop, count_levels() of a row of as many levels (unless
//! levels is null) and table_row() of a row of as many bytes into looked_up (unless bytes is null):
//! the vectorised grey waits on the frame's memory, the counting and the lookups fill the time.
void grey_and_count(const std::uint8_t* bgr, std::uint8_t* out, int cols, const std::uint8_t* levels, int (*hist)[256],
                    const std::uint8_t* bytes = nullptr, const Table* table = nullptr, float* looked_up = nullptr);

//! A table of 256 floats with its bytes also in planes: byte j of entry k at planes[256 j + k]
//! (table_planes makes them), for the rows that look up bytes rather than floats.
struct Table {
  const float* values;
  const std::uint8_t* planes;
};
void table_planes(const float* values, std::uint8_t* planes);

//! out[c] = table.values[in[c]] (steps 4 and 5 share one table: ln(1 + contrast(k))).
void table_row(const std::uint8_t* in, const Table& table, float* out, int cols);

//! Step 5 with the 3 x 3 window for one row: out = round(exp(m) - 1), m the window mean of the
//! logs (rows above, here, below; columns reflected), summed as (above + here) + below per
//! column, then (left + centre) + right, times 1/9; exp as cv::exp computes it (hal::exp32f),
//! rounded to nearest (ties to even) and saturated as cv::Mat::convertTo does (the levels through
//! sum_levels(), which gives the same values without exp). hist, if not
//! null, counts the outputs (count_levels). work: 2 cols + 2 floats.
void geometric_mean_row3(const float* above, const float* here, const float* below, int cols, float* work,
                         std::uint8_t* out, int (*hist)[256]);

//! Step 5 with the 3 x 3 window from the ninth roots of (1 + contrast level) instead of the logs:
//! exp of the window mean of the logs is the product of the nine roots, so the level is the
//! product, rounded, minus one, wherever the product is farther from a half-integer than its error
//! bound (6e-6 of it, plus 2e-5: the roots' and products' roundings, 1.0e-6 relative, the float
//! sums of logs and exp32f's error, 2e-6, the subtraction of one, 7.6e-6, twice over); elsewhere the
//! block's sums of logs decide as geometric_mean_row3 sums them, from the bytes (the contrast image's
//! rows, before the table) and the logs table. roots[0..2] and bytes[0..2]: the rows above, here and
//! below; hist as geometric_mean_row3's; work: 2 cols + 2 floats. Only the vectorised versions have
//! it (Kernels::geometric_mean_row3_roots null in plain()).
void geometric_mean_row3_roots(const float* const* roots, const std::uint8_t* const* bytes, const float* logs, int cols,
                               float* work, std::uint8_t* out, int (*hist)[256]);

//! Step 5's last part for the 3 x 3 window: the output grey level of a window whose logs sum to
//! s (summed as geometric_mean_row3 sums them), round(exp(s * (1/9)) - 1) with cv::hal::exp32f's
//! exp, rounded and saturated as geometric_mean_row3 does.
std::uint8_t geometric_mean_of_sum_by_exp(float s);

//! The same without exp: the level is a non-decreasing step function of s (of its bit pattern,
//! s >= 0), so it is found from the 255 sums where it steps up, found once with exp32f itself
//! (bisection over the float bit patterns). buckets[(bits(s) - low) >> kShift] holds, for one
//! span of 2^kShift bit patterns, (the level at the span's start + 1) << 16 | the offset of the
//! step inside the span (kSpan: none); the steps are further apart than a span, so each span holds
//! at most one. valid is false if that failed to hold (then the rows use exp32f).
struct SumLevels {
  static constexpr int kShift = 13;
  static constexpr std::int32_t kSpan = std::int32_t{1} << kShift;
  std::int32_t low{0}, high{0};  //!< the bit patterns clamped to: level 0 at low, 255 from high on
  std::vector<std::uint32_t> buckets;
  bool valid{false};
  //! The level of a sum given as its bit pattern.
  int level(std::int32_t bits) const {
    bits = bits < low ? low : (bits > high ? high : bits);
    const std::uint32_t e = buckets[static_cast<std::size_t>((bits - low) >> kShift)];
    return static_cast<int>(e >> 16) + (((bits & (kSpan - 1)) - static_cast<std::int32_t>(e & 0xffff)) >> 31);
  }
};
const SumLevels& sum_levels();

//! The versions of the row functions above: plain() always, best() the one chosen for this CPU
//! (the functions above call best()); a test checks that both give the same values.
struct Kernels {
  void (*grey)(const std::uint8_t*, std::uint8_t*, int);
  void (*grey_and_count)(const std::uint8_t*, std::uint8_t*, int, const std::uint8_t*, int (*)[256],
                         const std::uint8_t*, const Table*, float*);
  void (*blur_columns)(const std::uint8_t* const*, int, std::uint16_t*, int);
  void (*blur_row)(const std::uint16_t*, int, std::uint8_t*, int);
  void (*blur_row3)(const std::uint16_t*, int, std::uint8_t*, int);
  void (*table_row)(const std::uint8_t*, const Table&, float*, int);
  void (*geometric_mean_row3)(const float*, const float*, const float*, int, float*, std::uint8_t*, int (*)[256]);
  //! null: this version has none (the caller uses geometric_mean_row3 on the logs)
  void (*geometric_mean_row3_roots)(const float* const*, const std::uint8_t* const*, const float*, int, float*,
                                    std::uint8_t*, int (*)[256]);
};
const Kernels& plain();
const Kernels& best();
//! For the tests: the version every caller (the stage functions, the pipeline) uses from now on
//! (one of supported(); null: the one chosen for this CPU again).
void choose(const Kernels* kernels);
//! Every version this CPU can run, plain() first and best() last (the AVX2 rows, then those for
//! AVX-512 with VBMI: byte permutes for the table and grey, wider blur and window mean).
std::vector<const Kernels*> supported();

}  // namespace harmonav::vision::rows
