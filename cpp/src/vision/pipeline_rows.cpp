// harmonav::vision (private): the rows of Algorithm 2's stages, plain and AVX2.
#include "pipeline_rows.hpp"

#include <cmath>
#include <opencv2/core/hal/hal.hpp>

#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
#define HARMONAV_ROWS_AVX2 1
#include <immintrin.h>
#define HARMONAV_ALWAYS_INLINE inline __attribute__((always_inline))
#define HARMONAV_AVX2 __attribute__((target("avx2")))  // no "fma": no contraction of a * b + c
#else
#define HARMONAV_ALWAYS_INLINE inline
#endif

namespace harmonav::vision::rows {

namespace {

// ------------------------------------------------------------------ plain versions

inline std::uint8_t grey_of(const std::uint8_t* p) {
  return static_cast<std::uint8_t>((p[0] * 3735 + p[1] * 19235 + p[2] * 9798 + 16384) >> 15);
}

void grey_plain(const std::uint8_t* in, std::uint8_t* out, int cols) {
  for (int c = 0; c < cols; ++c) out[c] = grey_of(in + 3 * c);
}

// Loops the compiler vectorises; compiled once plainly and once for AVX2.
HARMONAV_ALWAYS_INLINE void blur_columns_body(const std::uint8_t* const* g, int kernel, std::uint16_t* v, int cols) {
  if (kernel == 5) {
    const std::uint8_t *g0 = g[0], *g1 = g[1], *g2 = g[2], *g3 = g[3], *g4 = g[4];
    for (int c = 0; c < cols; ++c)  // <= 16 * 255
      v[c] = static_cast<std::uint16_t>(g0[c] + g4[c] + 4 * (g1[c] + g3[c]) + 6 * g2[c]);
  } else {
    const std::uint8_t *g0 = g[0], *g1 = g[1], *g2 = g[2];
    for (int c = 0; c < cols; ++c) v[c] = static_cast<std::uint16_t>(g0[c] + g2[c] + 2 * g1[c]);  // <= 4 * 255
  }
}

HARMONAV_ALWAYS_INLINE void blur_row_tail(const std::uint16_t* v, int kernel, std::uint8_t* out, int from, int cols) {
  if (kernel == 5) {
    for (int c = from; c < cols; ++c)  // the sum is at most 256 * 255
      out[c] = static_cast<std::uint8_t>((v[c - 2] + v[c + 2] + 4 * (v[c - 1] + v[c + 1]) + 6 * v[c] + 128) >> 8);
  } else {
    for (int c = from; c < cols; ++c) out[c] = static_cast<std::uint8_t>((v[c - 1] + v[c + 1] + 2 * v[c] + 8) >> 4);
  }
}

void blur_row_plain(const std::uint16_t* v, int kernel, std::uint8_t* out, int cols) {
  blur_row_tail(v, kernel, out, 0, cols);
}

void table_row_plain(const std::uint8_t* in, const float* table, float* out, int cols) {
  for (int c = 0; c < cols; ++c) out[c] = table[in[c]];
}

HARMONAV_ALWAYS_INLINE void geometric_mean_row3_body(const float* above, const float* here, const float* below,
                                                     int cols, float* work, std::uint8_t* out, int (*hist)[256]) {
  float* v = work + 1;  // column sums, v[-1] and v[cols] reflected
  for (int c = 0; c < cols; ++c) v[c] = above[c] + here[c] + below[c];
  v[-1] = v[reflect101(-1, cols)];
  v[cols] = v[reflect101(cols, cols)];
  float* m = work + cols + 2;
  const float scale = 1.0f / 9.0f;
  for (int c = 0; c < cols; ++c) m[c] = (v[c - 1] + v[c] + v[c + 1]) * scale;
  cv::hal::exp32f(m, m, cols);  // elementwise: the same values whatever the chunking (checked for every m)
  int c = 0;
#if defined(__SSE2__)
  const __m128 one = _mm_set1_ps(1.0f);
  for (; c + 16 <= cols; c += 16) {
    // _mm_cvtps_epi32 rounds to nearest even (the default MXCSR mode), the packs saturate
    const __m128i a0 = _mm_cvtps_epi32(_mm_sub_ps(_mm_loadu_ps(m + c), one));
    const __m128i a1 = _mm_cvtps_epi32(_mm_sub_ps(_mm_loadu_ps(m + c + 4), one));
    const __m128i a2 = _mm_cvtps_epi32(_mm_sub_ps(_mm_loadu_ps(m + c + 8), one));
    const __m128i a3 = _mm_cvtps_epi32(_mm_sub_ps(_mm_loadu_ps(m + c + 12), one));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + c),
                     _mm_packus_epi16(_mm_packs_epi32(a0, a1), _mm_packs_epi32(a2, a3)));
  }
#endif
  for (; c < cols; ++c) {
    const float x = std::nearbyint(m[c] - 1.0f);
    out[c] = static_cast<std::uint8_t>(x <= 0.0f ? 0.0f : (x >= 255.0f ? 255.0f : x));
  }
  if (hist) {
    int k = 0;
    for (; k + 4 <= cols; k += 4) {
      ++hist[0][out[k]];
      ++hist[1][out[k + 1]];
      ++hist[2][out[k + 2]];
      ++hist[3][out[k + 3]];
    }
    for (; k < cols; ++k) ++hist[0][out[k]];
  }
}

void blur_columns_plain(const std::uint8_t* const* g, int kernel, std::uint16_t* v, int cols) {
  blur_columns_body(g, kernel, v, cols);
}

void geometric_mean_row3_plain(const float* above, const float* here, const float* below, int cols, float* work,
                               std::uint8_t* out, int (*hist)[256]) {
  geometric_mean_row3_body(above, here, below, cols, work, out, hist);
}

#if HARMONAV_ROWS_AVX2
// ------------------------------------------------------------------ AVX2

HARMONAV_AVX2 void grey_avx2(const std::uint8_t* in, std::uint8_t* out, int cols) {
  // Per 128-bit lane, four pixels: (B, G) and (R, 0) as 16-bit pairs, multiplied and added
  // pairwise (pmaddwd) with the weights.
  const __m256i bg = _mm256_setr_epi8(0, -1, 1, -1, 3, -1, 4, -1, 6, -1, 7, -1, 9, -1, 10, -1, 0, -1, 1, -1, 3, -1, 4,
                                      -1, 6, -1, 7, -1, 9, -1, 10, -1);
  const __m256i rr = _mm256_setr_epi8(2, -1, -1, -1, 5, -1, -1, -1, 8, -1, -1, -1, 11, -1, -1, -1, 2, -1, -1, -1, 5, -1,
                                      -1, -1, 8, -1, -1, -1, 11, -1, -1, -1);
  const __m256i wbg = _mm256_set1_epi32((19235 << 16) | 3735);
  const __m256i wr = _mm256_set1_epi32(9798);
  const __m256i half = _mm256_set1_epi32(16384);
  int c = 0;
  for (; c + 10 <= cols; c += 8) {  // the second lane reads 16 bytes from pixel c + 4
    const __m256i px =
        _mm256_inserti128_si256(_mm256_castsi128_si256(_mm_loadu_si128(reinterpret_cast<const __m128i*>(in + 3 * c))),
                                _mm_loadu_si128(reinterpret_cast<const __m128i*>(in + 3 * c + 12)), 1);
    const __m256i sum = _mm256_add_epi32(_mm256_add_epi32(_mm256_madd_epi16(_mm256_shuffle_epi8(px, bg), wbg),
                                                          _mm256_madd_epi16(_mm256_shuffle_epi8(px, rr), wr)),
                                         half);
    const __m256i y = _mm256_srli_epi32(sum, 15);
    const __m128i w = _mm_packs_epi32(_mm256_castsi256_si128(y), _mm256_extracti128_si256(y, 1));
    _mm_storel_epi64(reinterpret_cast<__m128i*>(out + c), _mm_packus_epi16(w, w));
  }
  for (; c < cols; ++c) out[c] = grey_of(in + 3 * c);
}

HARMONAV_AVX2 void blur_columns_avx2(const std::uint8_t* const* g, int kernel, std::uint16_t* v, int cols) {
  blur_columns_body(g, kernel, v, cols);
}

HARMONAV_AVX2 void blur_row_avx2(const std::uint16_t* v, int kernel, std::uint8_t* out, int cols) {
  // 16-bit lanes: every partial sum stays below 65536
  int c = 0;
  if (kernel == 5) {
    const __m256i four = _mm256_set1_epi16(4), six = _mm256_set1_epi16(6), round = _mm256_set1_epi16(128);
    for (; c + 16 <= cols; c += 16) {
      const std::uint16_t* p = v + c;
      const __m256i m2 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p - 2));
      const __m256i m1 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p - 1));
      const __m256i m0 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p));
      const __m256i p1 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p + 1));
      const __m256i p2 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p + 2));
      __m256i s = _mm256_add_epi16(m2, p2);
      s = _mm256_add_epi16(s, _mm256_mullo_epi16(_mm256_add_epi16(m1, p1), four));
      s = _mm256_add_epi16(s, _mm256_mullo_epi16(m0, six));
      const __m256i b = _mm256_srli_epi16(_mm256_add_epi16(s, round), 8);
      const __m128i packed = _mm_packus_epi16(_mm256_castsi256_si128(b), _mm256_extracti128_si256(b, 1));
      _mm_storeu_si128(reinterpret_cast<__m128i*>(out + c), packed);
    }
  } else {
    const __m256i round = _mm256_set1_epi16(8);
    for (; c + 16 <= cols; c += 16) {
      const std::uint16_t* p = v + c;
      const __m256i m1 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p - 1));
      const __m256i m0 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p));
      const __m256i p1 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p + 1));
      const __m256i s = _mm256_add_epi16(_mm256_add_epi16(m1, p1), _mm256_add_epi16(m0, m0));
      const __m256i b = _mm256_srli_epi16(_mm256_add_epi16(s, round), 4);
      const __m128i packed = _mm_packus_epi16(_mm256_castsi256_si128(b), _mm256_extracti128_si256(b, 1));
      _mm_storeu_si128(reinterpret_cast<__m128i*>(out + c), packed);
    }
  }
  blur_row_tail(v, kernel, out, c, cols);
}

HARMONAV_AVX2 void table_row_avx2(const std::uint8_t* in, const float* table, float* out, int cols) {
  int c = 0;
  for (; c + 8 <= cols; c += 8) {
    const __m256i idx = _mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(in + c)));
    _mm256_storeu_ps(out + c, _mm256_i32gather_ps(table, idx, 4));
  }
  for (; c < cols; ++c) out[c] = table[in[c]];
}

HARMONAV_AVX2 void geometric_mean_row3_avx2(const float* above, const float* here, const float* below, int cols,
                                            float* work, std::uint8_t* out, int (*hist)[256]) {
  geometric_mean_row3_body(above, here, below, cols, work, out, hist);
}
#endif

}  // namespace

// ------------------------------------------------------------------ the choice, once

const Kernels& plain() {
  static const Kernels k{grey_plain, blur_columns_plain, blur_row_plain, table_row_plain, geometric_mean_row3_plain};
  return k;
}

const Kernels& best() {
  static const Kernels k = [] {
    Kernels r = plain();
#if HARMONAV_ROWS_AVX2
    if (__builtin_cpu_supports("avx2"))
      r = Kernels{grey_avx2, blur_columns_avx2, blur_row_avx2, table_row_avx2, geometric_mean_row3_avx2};
#endif
    return r;
  }();
  return k;
}

void grey(const std::uint8_t* bgr, std::uint8_t* out, int cols) { best().grey(bgr, out, cols); }

void blur_columns(const std::uint8_t* const* g, int kernel, std::uint16_t* v, int cols) {
  best().blur_columns(g, kernel, v, cols);
}

void blur_row(const std::uint16_t* v, int kernel, std::uint8_t* out, int cols) {
  best().blur_row(v, kernel, out, cols);
}

void table_row(const std::uint8_t* in, const float* table, float* out, int cols) {
  best().table_row(in, table, out, cols);
}

void geometric_mean_row3(const float* above, const float* here, const float* below, int cols, float* work,
                         std::uint8_t* out, int (*hist)[256]) {
  best().geometric_mean_row3(above, here, below, cols, work, out, hist);
}

}  // namespace harmonav::vision::rows
