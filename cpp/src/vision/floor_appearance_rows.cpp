// harmonav::vision (private): the rows of the floor appearance model's classification.
#include "floor_appearance_rows.hpp"

#include <algorithm>
#include <array>
#include <cstring>

#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
#define HARMONAV_APPEARANCE_AVX2 1
#include <immintrin.h>
#define HARMONAV_AVX2 __attribute__((target("avx2")))
#endif

namespace harmonav::vision::appearance_rows {

namespace {

// The divisions by multiplication: v * chroma / sum is ((v * chroma) * m) >> 32 with
// m = floor(2^32 / sum) + 1, exact for numerators below 2^16 and sums below 2^10
// (FloorAppearanceFast.BinsByMultiplicationAreTheDivisionsForEveryPixel), except for sum 1,
// whose multiplier 2^32 + 1 wraps to 1 in 32 bits (r and g bin 0: bin_of keeps that).
struct Reciprocals {
  std::array<std::uint32_t, 766> m{};
  Reciprocals() {
    for (int sum = 1; sum < 766; ++sum)
      m[static_cast<std::size_t>(sum)] =
          static_cast<std::uint32_t>((std::uint64_t{1} << 32) / static_cast<std::uint64_t>(sum) + 1);
  }
};

const Reciprocals& reciprocals() {
  static const Reciprocals r;
  return r;
}

#if HARMONAV_APPEARANCE_AVX2
// Per 8-bit mask of 8 pixels: their 8 output bytes (bit i set: byte i 255).
struct ByteMasks {
  std::array<std::uint64_t, 256> v{};
  ByteMasks() {
    for (int m = 0; m < 256; ++m)
      for (int i = 0; i < 8; ++i)
        if (m >> i & 1) v[static_cast<std::size_t>(m)] |= std::uint64_t{0xff} << (8 * i);
  }
};

const ByteMasks& byte_masks() {
  static const ByteMasks b;
  return b;
}

// Pixels x .. x + 7 of a BGR row at p (bytes 0 .. 27: two 16-byte loads, 12 bytes apart), each
// channel in 32-bit lanes.
struct Bgr8 {
  __m256i b, g, r;
};
HARMONAV_AVX2 inline Bgr8 load_bgr8(const std::uint8_t* p) {
  const __m256i lane_b = _mm256_setr_epi8(0, -1, -1, -1, 3, -1, -1, -1, 6, -1, -1, -1, 9, -1, -1, -1, 0, -1, -1, -1, 3,
                                          -1, -1, -1, 6, -1, -1, -1, 9, -1, -1, -1);
  const __m256i v =
      _mm256_inserti128_si256(_mm256_castsi128_si256(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p))),
                              _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + 12)), 1);
  return {_mm256_shuffle_epi8(v, lane_b), _mm256_shuffle_epi8(v, _mm256_add_epi32(lane_b, _mm256_set1_epi32(1))),
          _mm256_shuffle_epi8(v, _mm256_add_epi32(lane_b, _mm256_set1_epi32(2)))};
}

// Eight pixels at a time in 32-bit lanes. The divisions in single precision are exact: every
// numerator (at most 255 * 256 and 765 * 256) and divisor is an integer below 2^24, so a quotient
// that is an integer is exact, and one that is not lies at least 1 / 765 below the next integer
// (at most 256), more than single precision's rounding of it; truncation is then the floor.
// The brightness bin sum * n / 768 as ((sum * n) >> 8) / 3, the last by (t * 43691) >> 17 (exact
// for t below 2^16). A test compares every 24-bit colour with the plain row.
HARMONAV_AVX2 void floor_row_avx2(const std::uint8_t* bgr, int cols, const Bins& bins, std::uint8_t* out, bool or_into,
                                  int& done) {
  const __m256i nb = _mm256_set1_epi32(bins.brightness), nc = _mm256_set1_epi32(bins.chroma);
  const __m256i nb1 = _mm256_set1_epi32(bins.brightness - 1), nc1 = _mm256_set1_epi32(bins.chroma - 1);
  const __m256i grey_chroma = _mm256_set1_epi32(bins.chroma / 3), third = _mm256_set1_epi32(43691);
  const __m256 ncf = _mm256_set1_ps(static_cast<float>(bins.chroma));
  const __m256i zero = _mm256_setzero_si256(), one = _mm256_set1_epi32(1), low5 = _mm256_set1_epi32(31);
  const std::uint64_t* masks = byte_masks().v.data();
  const int* words = reinterpret_cast<const int*>(bins.bits);
  int x = 0;
  // Pixels x .. x + 7 read bytes 3x .. 3x + 27.
  for (; x + 10 <= cols; x += 8) {
    const auto [b, g, r] = load_bgr8(bgr + 3 * x);
    const __m256i sum = _mm256_add_epi32(_mm256_add_epi32(b, g), r);
    const __m256i t = _mm256_srli_epi32(_mm256_mullo_epi32(sum, nb), 8);
    const __m256i ib = _mm256_min_epi32(_mm256_srli_epi32(_mm256_mullo_epi32(t, third), 17), nb1);
    const __m256i black = _mm256_cmpeq_epi32(sum, zero);
    const __m256 sumf = _mm256_cvtepi32_ps(_mm256_max_epi32(sum, one));
    __m256i ir = _mm256_cvttps_epi32(_mm256_div_ps(_mm256_mul_ps(_mm256_cvtepi32_ps(r), ncf), sumf));
    __m256i ig = _mm256_cvttps_epi32(_mm256_div_ps(_mm256_mul_ps(_mm256_cvtepi32_ps(g), ncf), sumf));
    const __m256i sum1 = _mm256_cmpeq_epi32(sum, one);  // r and g bin 0 (bin_of)
    ir = _mm256_blendv_epi8(_mm256_andnot_si256(sum1, _mm256_min_epi32(ir, nc1)), grey_chroma, black);
    ig = _mm256_blendv_epi8(_mm256_andnot_si256(sum1, _mm256_min_epi32(ig, nc1)), grey_chroma, black);
    const __m256i k = _mm256_add_epi32(_mm256_mullo_epi32(_mm256_add_epi32(_mm256_mullo_epi32(ib, nc), ir), nc), ig);
    const __m256i word = _mm256_i32gather_epi32(words, _mm256_srli_epi32(k, 5), 4);
    const __m256i bit = _mm256_and_si256(_mm256_srlv_epi32(word, _mm256_and_si256(k, low5)), one);
    const int m = _mm256_movemask_ps(_mm256_castsi256_ps(_mm256_cmpeq_epi32(bit, one)));
    std::uint64_t o = masks[m];
    if (or_into) {
      std::uint64_t was;
      std::memcpy(&was, out + x, 8);
      o |= was;
    }
    std::memcpy(out + x, &o, 8);
  }
  done = x;
}

// (B + G + R) / 3 eight pixels at a time, the division as (sum * 43691) >> 17 (exact below 2^16).
HARMONAV_AVX2 void grey_row_avx2(const std::uint8_t* bgr, int cols, std::uint8_t* out, int& done) {
  const __m256i low_bytes = _mm256_setr_epi8(0, 4, 8, 12, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, 0, 4, 8, 12,
                                             -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1);
  const __m256i third = _mm256_set1_epi32(43691);
  int x = 0;
  for (; x + 10 <= cols; x += 8) {
    const auto [b, g, r] = load_bgr8(bgr + 3 * x);
    const __m256i sum = _mm256_add_epi32(_mm256_add_epi32(b, g), r);
    const __m256i q = _mm256_shuffle_epi8(_mm256_srli_epi32(_mm256_mullo_epi32(sum, third), 17), low_bytes);
    const int lo = _mm_cvtsi128_si32(_mm256_castsi256_si128(q)), hi = _mm_cvtsi128_si32(_mm256_extracti128_si256(q, 1));
    std::memcpy(out + x, &lo, 4);
    std::memcpy(out + x + 4, &hi, 4);
  }
  done = x;
}
#endif

void grey_from(const std::uint8_t* bgr, int from, int cols, std::uint8_t* out) {
  for (int x = from; x < cols; ++x)
    out[x] = static_cast<std::uint8_t>((bgr[3 * x] + bgr[3 * x + 1] + bgr[3 * x + 2]) / 3);
}

void plain_from(const std::uint8_t* bgr, int from, int cols, const Bins& bins, std::uint8_t* out, bool or_into) {
  const std::uint32_t* m = reciprocals().m.data();
  const int nb = bins.brightness, nc = bins.chroma;
  for (int x = from; x < cols; ++x) {
    const int b = bgr[3 * x], g = bgr[3 * x + 1], r = bgr[3 * x + 2], sum = b + g + r;
    const int ib = std::min(nb - 1, sum * nb / 768);
    int ir = nc / 3, ig = nc / 3;
    if (sum > 0) {
      const std::uint64_t q = m[sum];
      ir = std::min(nc - 1, static_cast<int>((static_cast<std::uint64_t>(r * nc) * q) >> 32));
      ig = std::min(nc - 1, static_cast<int>((static_cast<std::uint64_t>(g * nc) * q) >> 32));
    }
    const int k = (ib * nc + ir) * nc + ig;
    const std::uint8_t f = (bins.bits[k >> 5] >> (k & 31) & 1u) ? 255 : 0;
    out[x] = or_into ? static_cast<std::uint8_t>(out[x] | f) : f;
  }
}

bool avx2() {
#if HARMONAV_APPEARANCE_AVX2
  static const bool yes = __builtin_cpu_supports("avx2");
  return yes;
#else
  return false;
#endif
}

}  // namespace

void floor_row_plain(const std::uint8_t* bgr, int cols, const Bins& bins, std::uint8_t* out, bool or_into) {
  plain_from(bgr, 0, cols, bins, out, or_into);
}

bool floor_row_vectorised(const std::uint8_t* bgr, int cols, const Bins& bins, std::uint8_t* out, bool or_into) {
#if HARMONAV_APPEARANCE_AVX2
  if (!avx2()) return false;
  int done = 0;
  floor_row_avx2(bgr, cols, bins, out, or_into, done);
  plain_from(bgr, done, cols, bins, out, or_into);
  return true;
#else
  (void)bgr, (void)cols, (void)bins, (void)out, (void)or_into;
  return false;
#endif
}

void grey_row(const std::uint8_t* bgr, int cols, std::uint8_t* out) {
  int done = 0;
#if HARMONAV_APPEARANCE_AVX2
  if (avx2()) grey_row_avx2(bgr, cols, out, done);
#endif
  grey_from(bgr, done, cols, out);
}

void floor_row(const std::uint8_t* bgr, int cols, const Bins& bins, std::uint8_t* out, bool or_into) {
  if (!floor_row_vectorised(bgr, cols, bins, out, or_into)) floor_row_plain(bgr, cols, bins, out, or_into);
}

void edge_row(const std::uint8_t* a, const std::uint8_t* b, const std::uint8_t* c, int cols, int above,
              std::uint8_t* work, std::uint8_t* out) {
  // the column maxima and minima (plain loops: the compiler vectorises them), then across
  std::uint8_t* hi = work;
  std::uint8_t* lo = work + cols + 2;
  for (int x = 0; x < cols; ++x) {
    hi[x + 1] = std::max(std::max(a[x], b[x]), c[x]);
    lo[x + 1] = std::min(std::min(a[x], b[x]), c[x]);
  }
  hi[0] = hi[1];
  lo[0] = lo[1];
  hi[cols + 1] = hi[cols];
  lo[cols + 1] = lo[cols];
  for (int x = 0; x < cols; ++x) {
    const int d = std::max(std::max(hi[x], hi[x + 1]), hi[x + 2]) - std::min(std::min(lo[x], lo[x + 1]), lo[x + 2]);
    out[x] = d > above ? 255 : 0;
  }
}

}  // namespace harmonav::vision::appearance_rows
