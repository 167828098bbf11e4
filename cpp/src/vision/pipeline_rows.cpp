// harmonav::vision (private): the rows of Algorithm 2's stages, plain and AVX2.
#include "pipeline_rows.hpp"

#include <array>
#include <atomic>
#include <cmath>
#include <cstring>
#include <opencv2/core/hal/hal.hpp>

#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
#define HARMONAV_ROWS_AVX2 1
#include <immintrin.h>
#define HARMONAV_ALWAYS_INLINE inline __attribute__((always_inline))
#define HARMONAV_AVX2 __attribute__((target("avx2")))  // no "fma": no contraction of a * b + c
// The window mean's levels, whose exp approximation uses fused multiply-adds (and has no other a * b + c)
#define HARMONAV_AVX2_FMA __attribute__((target("avx2,fma")))
#else
#define HARMONAV_ALWAYS_INLINE inline
#endif

namespace harmonav::vision::rows {

namespace {

// ------------------------------------------------------------------ the levels of the window sums

std::int32_t bits_of(float x) {
  std::int32_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

float float_of(std::int32_t b) {
  float x;
  std::memcpy(&x, &b, sizeof x);
  return x;
}

// round(x) saturated to [0, 255] as _mm_cvtps_epi32 (nearest, ties to even) and the packs do.
inline std::uint8_t saturate_level(float x) {
  x = std::nearbyint(x);
  return static_cast<std::uint8_t>(x <= 0.0f ? 0.0f : (x >= 255.0f ? 255.0f : x));
}

constexpr float kNinth = 1.0f / 9.0f;

SumLevels make_sum_levels() {
  SumLevels t;
  const auto level_at = [](std::int32_t bits) { return geometric_mean_of_sum_by_exp(float_of(bits)); };
  // step[k]: the least bit pattern whose level is at least k (bisection; the level is 0 at 0 and
  // 255 at 64, beyond the largest sum 9 ln 256 of nine logs).
  std::int32_t step[256];
  const std::int32_t top = bits_of(64.0f);
  if (level_at(0) != 0 || level_at(top) != 255) return t;
  for (int k = 1; k < 256; ++k) {
    std::int32_t lo = 0, hi = top;  // level(lo) < k <= level(hi)
    while (hi - lo > 1) {
      const std::int32_t mid = lo + (hi - lo) / 2;
      (level_at(mid) >= k ? hi : lo) = mid;
    }
    step[k] = hi;
  }
  t.low = ((step[1] - 1) >> SumLevels::kShift) << SumLevels::kShift;  // level 0 there
  t.high = step[255];
  const std::int32_t spans = ((t.high - t.low) >> SumLevels::kShift) + 1;
  t.buckets.assign(static_cast<std::size_t>(spans), 0);
  int k = 1;  // the next step not yet passed
  for (std::int32_t i = 0; i < spans; ++i) {
    const std::int32_t start = t.low + (i << SumLevels::kShift), end = start + SumLevels::kSpan;
    while (k < 256 && step[k] <= start) ++k;
    std::int32_t offset = SumLevels::kSpan;
    if (k < 256 && step[k] < end) {
      offset = step[k] - start;
      if (k + 1 < 256 && step[k + 1] < end) return SumLevels{};  // two steps in one span
    }
    t.buckets[static_cast<std::size_t>(i)] = static_cast<std::uint32_t>(k) << 16 | static_cast<std::uint32_t>(offset);
  }
  t.valid = true;
  return t;
}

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

// The horizontal pass over values S apart (S = 1: one channel; 3: an interleaved BGR row).
template <int S = 1>
HARMONAV_ALWAYS_INLINE void blur_row_tail(const std::uint16_t* v, int kernel, std::uint8_t* out, int from, int cols) {
  if (kernel == 5) {
    for (int c = from; c < cols; ++c)  // the sum is at most 256 * 255
      out[c] =
          static_cast<std::uint8_t>((v[c - 2 * S] + v[c + 2 * S] + 4 * (v[c - S] + v[c + S]) + 6 * v[c] + 128) >> 8);
  } else {
    for (int c = from; c < cols; ++c) out[c] = static_cast<std::uint8_t>((v[c - S] + v[c + S] + 2 * v[c] + 8) >> 4);
  }
}

void blur_row_plain(const std::uint16_t* v, int kernel, std::uint8_t* out, int cols) {
  blur_row_tail(v, kernel, out, 0, cols);
}

void blur_row3_plain(const std::uint16_t* v, int kernel, std::uint8_t* out, int n) {
  blur_row_tail<3>(v, kernel, out, 0, n);
}

void table_row_plain(const std::uint8_t* in, const Table& table, float* out, int cols) {
  const float* values = table.values;
  for (int c = 0; c < cols; ++c) out[c] = values[in[c]];
}

// count_levels: eight levels per load, one to each histogram.
HARMONAV_ALWAYS_INLINE void count_levels_body(const std::uint8_t* in, int cols, int (*hist)[256]) {
  static_assert(kHistograms == 8, "one histogram per byte of a load");
  int k = 0;
  for (; k + 8 <= cols; k += 8) {
    std::uint64_t x;
    std::memcpy(&x, in + k, sizeof x);
    ++hist[0][x & 0xff];
    ++hist[1][(x >> 8) & 0xff];
    ++hist[2][(x >> 16) & 0xff];
    ++hist[3][(x >> 24) & 0xff];
    ++hist[4][(x >> 32) & 0xff];
    ++hist[5][(x >> 40) & 0xff];
    ++hist[6][(x >> 48) & 0xff];
    ++hist[7][x >> 56];
  }
  for (; k < cols; ++k) ++hist[k & 7][in[k]];
}

// The column sums (above + here) + below into work + 1, reflected one column out on each side.
HARMONAV_ALWAYS_INLINE float* column_sums3(const float* above, const float* here, const float* below, int cols,
                                           float* work) {
  float* v = work + 1;
  for (int c = 0; c < cols; ++c) v[c] = above[c] + here[c] + below[c];
  v[-1] = v[reflect101(-1, cols)];
  v[cols] = v[reflect101(cols, cols)];
  return v;
}

// The same rows through exp32f (used when sum_levels() is not valid).
void geometric_mean_row3_exp(const float* above, const float* here, const float* below, int cols, float* work,
                             std::uint8_t* out, int (*hist)[256]) {
  const float* v = column_sums3(above, here, below, cols, work);
  float* m = work + cols + 2;
  for (int c = 0; c < cols; ++c) m[c] = (v[c - 1] + v[c] + v[c + 1]) * kNinth;
  cv::hal::exp32f(m, m, cols);  // elementwise: the same values whatever the chunking
  for (int c = 0; c < cols; ++c) out[c] = saturate_level(m[c] - 1.0f);
  if (hist) count_levels_body(out, cols, hist);
}

void geometric_mean_row3_plain(const float* above, const float* here, const float* below, int cols, float* work,
                               std::uint8_t* out, int (*hist)[256]) {
  const SumLevels& t = sum_levels();
  if (!t.valid) return geometric_mean_row3_exp(above, here, below, cols, work, out, hist);
  const float* v = column_sums3(above, here, below, cols, work);
  for (int c = 0; c < cols; ++c) out[c] = static_cast<std::uint8_t>(t.level(bits_of(v[c - 1] + v[c] + v[c + 1])));
  if (hist) count_levels_body(out, cols, hist);
}

void grey_and_count_plain(const std::uint8_t* in, std::uint8_t* out, int cols, const std::uint8_t* levels,
                          int (*hist)[256], const std::uint8_t* bytes, const Table* table, float* looked_up) {
  grey_plain(in, out, cols);
  if (levels) count_levels_body(levels, cols, hist);
  if (bytes) table_row_plain(bytes, *table, looked_up, cols);
}

void blur_columns_plain(const std::uint8_t* const* g, int kernel, std::uint16_t* v, int cols) {
  blur_columns_body(g, kernel, v, cols);
}

#if HARMONAV_ROWS_AVX2
// ------------------------------------------------------------------ AVX2

// Eight entries of the table for the bytes at p in one vector (the AVX2 gather is slower here).
HARMONAV_AVX2 HARMONAV_ALWAYS_INLINE __m256 lookup8(const std::uint8_t* p, const float* values) {
  __m128 lo = _mm_load_ss(values + p[0]), hi = _mm_load_ss(values + p[4]);
  lo = _mm_insert_ps(lo, _mm_load_ss(values + p[1]), 0x10);
  hi = _mm_insert_ps(hi, _mm_load_ss(values + p[5]), 0x10);
  lo = _mm_insert_ps(lo, _mm_load_ss(values + p[2]), 0x20);
  hi = _mm_insert_ps(hi, _mm_load_ss(values + p[6]), 0x20);
  lo = _mm_insert_ps(lo, _mm_load_ss(values + p[3]), 0x30);
  hi = _mm_insert_ps(hi, _mm_load_ss(values + p[7]), 0x30);
  return _mm256_set_m128(hi, lo);
}

// Per 128-bit lane, four pixels: (B, G) and (R, 0) as 16-bit pairs, multiplied and added
// pairwise (pmaddwd) with the weights; with levels, eight of them counted per eight pixels, with
// bytes, eight of them looked up in the table.
template <bool Count, bool Lookup>
HARMONAV_AVX2 HARMONAV_ALWAYS_INLINE void grey_avx2_body(const std::uint8_t* in, std::uint8_t* out, int cols,
                                                         const std::uint8_t* levels, int (*hist)[256],
                                                         const std::uint8_t* bytes, const float* values,
                                                         float* looked_up) {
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
    if (Count) count_levels_body(levels + c, 8, hist);
    if (Lookup) _mm256_storeu_ps(looked_up + c, lookup8(bytes + c, values));
  }
  if (Count) count_levels_body(levels + c, cols - c, hist);
  if (Lookup)
    for (int k = c; k < cols; ++k) looked_up[k] = values[bytes[k]];
  for (; c < cols; ++c) out[c] = grey_of(in + 3 * c);
}

HARMONAV_AVX2 void grey_avx2(const std::uint8_t* in, std::uint8_t* out, int cols) {
  grey_avx2_body<false, false>(in, out, cols, nullptr, nullptr, nullptr, nullptr, nullptr);
}

HARMONAV_AVX2 void grey_and_count_avx2(const std::uint8_t* in, std::uint8_t* out, int cols, const std::uint8_t* levels,
                                       int (*hist)[256], const std::uint8_t* bytes, const Table* table,
                                       float* looked_up) {
  if (levels && bytes)
    grey_avx2_body<true, true>(in, out, cols, levels, hist, bytes, table->values, looked_up);
  else if (levels)
    grey_avx2_body<true, false>(in, out, cols, levels, hist, nullptr, nullptr, nullptr);
  else if (bytes)
    grey_avx2_body<false, true>(in, out, cols, nullptr, nullptr, bytes, table->values, looked_up);
  else
    grey_avx2(in, out, cols);
}

// The table's entries gathered into a vector per eight pixels (one store instead of eight).
HARMONAV_AVX2 void table_row_avx2(const std::uint8_t* in, const Table& table, float* out, int cols) {
  int c = 0;
  for (; c + 8 <= cols; c += 8) _mm256_storeu_ps(out + c, lookup8(in + c, table.values));
  for (; c < cols; ++c) out[c] = table.values[in[c]];
}

HARMONAV_AVX2 HARMONAV_ALWAYS_INLINE __m256i widen16(const std::uint8_t* p) {
  return _mm256_cvtepu8_epi16(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p)));
}

// 16 columns at a time in 16-bit lanes (the sums stay below 65536), 4 x and 6 x as shifts and adds.
HARMONAV_AVX2 void blur_columns_avx2(const std::uint8_t* const* g, int kernel, std::uint16_t* v, int cols) {
  int c = 0;
  if (kernel == 5) {
    const std::uint8_t *g0 = g[0], *g1 = g[1], *g2 = g[2], *g3 = g[3], *g4 = g[4];
    for (; c + 16 <= cols; c += 16) {
      const __m256i m = widen16(g2 + c);
      const __m256i s = _mm256_add_epi16(
          _mm256_add_epi16(widen16(g0 + c), widen16(g4 + c)),
          _mm256_add_epi16(
              _mm256_slli_epi16(_mm256_add_epi16(_mm256_add_epi16(widen16(g1 + c), widen16(g3 + c)), m), 2),
              _mm256_add_epi16(m, m)));
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(v + c), s);
    }
  } else {
    const std::uint8_t *g0 = g[0], *g1 = g[1], *g2 = g[2];
    for (; c + 16 <= cols; c += 16) {
      const __m256i m = widen16(g1 + c);
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(v + c),
                          _mm256_add_epi16(_mm256_add_epi16(widen16(g0 + c), widen16(g2 + c)), _mm256_add_epi16(m, m)));
    }
  }
  const std::uint8_t* rest[5];
  for (int j = 0; j < kernel; ++j) rest[j] = g[j] + c;
  blur_columns_body(rest, kernel, v + c, cols - c);
}

template <int S>
HARMONAV_AVX2 HARMONAV_ALWAYS_INLINE void blur_row_avx2_body(const std::uint16_t* v, int kernel, std::uint8_t* out,
                                                             int cols) {
  // 16-bit lanes: every partial sum stays below 65536
  int c = 0;
  if (kernel == 5) {
    const __m256i four = _mm256_set1_epi16(4), six = _mm256_set1_epi16(6), round = _mm256_set1_epi16(128);
    for (; c + 16 <= cols; c += 16) {
      const std::uint16_t* p = v + c;
      const __m256i m2 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p - 2 * S));
      const __m256i m1 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p - S));
      const __m256i m0 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p));
      const __m256i p1 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p + S));
      const __m256i p2 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p + 2 * S));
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
      const __m256i m1 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p - S));
      const __m256i m0 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p));
      const __m256i p1 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p + S));
      const __m256i s = _mm256_add_epi16(_mm256_add_epi16(m1, p1), _mm256_add_epi16(m0, m0));
      const __m256i b = _mm256_srli_epi16(_mm256_add_epi16(s, round), 4);
      const __m128i packed = _mm_packus_epi16(_mm256_castsi256_si128(b), _mm256_extracti128_si256(b, 1));
      _mm_storeu_si128(reinterpret_cast<__m128i*>(out + c), packed);
    }
  }
  blur_row_tail<S>(v, kernel, out, c, cols);
}

HARMONAV_AVX2 void blur_row_avx2(const std::uint16_t* v, int kernel, std::uint8_t* out, int cols) {
  blur_row_avx2_body<1>(v, kernel, out, cols);
}

HARMONAV_AVX2 void blur_row3_avx2(const std::uint16_t* v, int kernel, std::uint8_t* out, int n) {
  blur_row_avx2_body<3>(v, kernel, out, n);
}

// 2^f for f in [-0.5, 0.5] to 2.7e-6 (relative): a degree-4 polynomial fitted to the relative
// error, highest power first.
constexpr float kExp2[5] = {0.009570100344717503f, 0.05591785907745361f, 0.240247443318367f, 0.6931217908859253f,
                            0.9999992847442627f};

// The levels of eight window sums s through the table sum_levels().
HARMONAV_AVX2_FMA HARMONAV_ALWAYS_INLINE __m256i table_levels8(__m256 s, const SumLevels& t) {
  const __m256i low = _mm256_set1_epi32(t.low);
  const __m256i bits = _mm256_min_epi32(_mm256_max_epi32(_mm256_castps_si256(s), low), _mm256_set1_epi32(t.high));
  const __m256i e = _mm256_i32gather_epi32(reinterpret_cast<const int*>(t.buckets.data()),
                                           _mm256_srli_epi32(_mm256_sub_epi32(bits, low), SumLevels::kShift), 4);
  const __m256i below =
      _mm256_srai_epi32(_mm256_sub_epi32(_mm256_and_si256(bits, _mm256_set1_epi32(SumLevels::kSpan - 1)),
                                         _mm256_and_si256(e, _mm256_set1_epi32(0xffff))),
                        31);
  return _mm256_add_epi32(_mm256_srli_epi32(e, 16), below);
}

// The levels of the eight window sums (left + centre) + right from the column sums at v - 1, v,
// v + 1, mostly without the table: y = exp(s / 9) - 1 to about 3e-6 (relative; 2^x as 2^n
// times kExp2 of the rest), rounded, is the level unless y lies within
// 0.002 of a half-integer, where a few units of exp32f's last place could tip the rounding: then
// the table decides the eight. (The suite checks every float sum of the range both ways.)
HARMONAV_AVX2_FMA HARMONAV_ALWAYS_INLINE __m256i levels8(const float* v, const SumLevels& t) {
  // No clamping: the sums of nine logs of the table lie in [0, 9 ln 256], below 50, where the
  // approximation holds (the suite checks every float sum in [0, 64]).
  const __m256 s = _mm256_add_ps(_mm256_add_ps(_mm256_loadu_ps(v - 1), _mm256_loadu_ps(v)), _mm256_loadu_ps(v + 1));
  const __m256 x = _mm256_mul_ps(s, _mm256_set1_ps(0.16029944898766260f));  // log2(e) / 9
  const __m256 n = _mm256_round_ps(x, _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
  const __m256 f = _mm256_sub_ps(x, n);  // in [-0.5, 0.5]
  __m256 p = _mm256_set1_ps(kExp2[0]);
  p = _mm256_fmadd_ps(p, f, _mm256_set1_ps(kExp2[1]));
  p = _mm256_fmadd_ps(p, f, _mm256_set1_ps(kExp2[2]));
  p = _mm256_fmadd_ps(p, f, _mm256_set1_ps(kExp2[3]));
  p = _mm256_fmadd_ps(p, f, _mm256_set1_ps(kExp2[4]));  // 2^f
  const __m256 e = _mm256_castsi256_ps(
      _mm256_add_epi32(_mm256_castps_si256(p), _mm256_slli_epi32(_mm256_cvtps_epi32(n), 23)));  // 2^n 2^f
  const __m256 y = _mm256_sub_ps(e, _mm256_set1_ps(1.0f));
  const __m256 r = _mm256_round_ps(y, _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
  const __m256 d = _mm256_andnot_ps(_mm256_set1_ps(-0.0f), _mm256_sub_ps(y, r));
  if (_mm256_movemask_ps(_mm256_cmp_ps(d, _mm256_set1_ps(0.498f), _CMP_GT_OQ))) return table_levels8(s, t);
  return _mm256_cvtps_epi32(r);
}

HARMONAV_AVX2_FMA void geometric_mean_row3_avx2(const float* above, const float* here, const float* below, int cols,
                                                float* work, std::uint8_t* out, int (*hist)[256]) {
  const SumLevels& t = sum_levels();
  if (!t.valid) return geometric_mean_row3_exp(above, here, below, cols, work, out, hist);
  const float* v = column_sums3(above, here, below, cols, work);
  const __m256i order = _mm256_setr_epi32(0, 4, 1, 5, 2, 6, 3, 7);
  int c = 0;
  for (; c + 32 <= cols; c += 32) {
    const __m256i k0 = levels8(v + c, t);
    const __m256i k1 = levels8(v + c + 8, t);
    const __m256i k2 = levels8(v + c + 16, t);
    const __m256i k3 = levels8(v + c + 24, t);
    // the packs work per 128-bit lane: four-byte groups 0 2 4 6 | 1 3 5 7, put back in order
    const __m256i packed = _mm256_packus_epi16(_mm256_packs_epi32(k0, k1), _mm256_packs_epi32(k2, k3));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + c), _mm256_permutevar8x32_epi32(packed, order));
  }
  for (; c < cols; ++c) out[c] = static_cast<std::uint8_t>(t.level(bits_of(v[c - 1] + v[c] + v[c + 1])));
  if (hist) count_levels_body(out, cols, hist);
}
// The level of the window centred on column c from the bytes and the logs table, with the
// arithmetic of geometric_mean_row3 (column sums (above + here) + below, reflected columns, then
// (left + centre) + right).
inline int exact_level(const std::uint8_t* const* bytes, const float* logs, int c, int cols, const SumLevels& t) {
  float v[3];
  for (int k = 0; k < 3; ++k) {
    const int x = reflect101(c + k - 1, cols);
    v[k] = logs[bytes[0][x]] + logs[bytes[1][x]] + logs[bytes[2][x]];
  }
  const float s = v[0] + v[1] + v[2];
  return t.valid ? t.level(bits_of(s)) : geometric_mean_of_sum_by_exp(s);
}

HARMONAV_AVX2_FMA void geometric_mean_row3_roots_avx2(const float* const* roots, const std::uint8_t* const* bytes,
                                                      const float* logs, int cols, float* work, std::uint8_t* out,
                                                      int (*hist)[256]) {
  const SumLevels& t = sum_levels();
  // column products, reflected one column out on each side (the order of the products is free:
  // the bound covers any)
  float* v = work + 1;
  const float *a = roots[0], *h = roots[1], *b = roots[2];
  for (int c = 0; c < cols; ++c) v[c] = a[c] * h[c] * b[c];
  v[-1] = v[reflect101(-1, cols)];
  v[cols] = v[reflect101(cols, cols)];
  const __m256i order = _mm256_setr_epi32(0, 4, 1, 5, 2, 6, 3, 7);
  const __m256 abs_mask = _mm256_set1_ps(-0.0f), rel = _mm256_set1_ps(6e-6f), limit = _mm256_set1_ps(0.5f - 2e-5f);
  const __m256i one = _mm256_set1_epi32(1);
  int c = 0;
  for (; c + 32 <= cols; c += 32) {
    __m256i k[4];
    for (int q = 0; q < 4; ++q) {
      const float* p = v + c + 8 * q;
      const __m256 prod =
          _mm256_mul_ps(_mm256_mul_ps(_mm256_loadu_ps(p - 1), _mm256_loadu_ps(p)), _mm256_loadu_ps(p + 1));
      const __m256 r = _mm256_round_ps(prod, _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
      // |prod - r| + 6e-6 prod > 0.5 - 2e-5: within the bound of a half-integer
      const __m256 d = _mm256_fmadd_ps(prod, rel, _mm256_andnot_ps(abs_mask, _mm256_sub_ps(prod, r)));
      k[q] = _mm256_sub_epi32(_mm256_cvtps_epi32(r), one);
      if (_mm256_movemask_ps(_mm256_cmp_ps(d, limit, _CMP_GT_OQ))) {
        alignas(32) std::int32_t exact[8];
        for (int z = 0; z < 8; ++z) exact[z] = exact_level(bytes, logs, c + 8 * q + z, cols, t);
        k[q] = _mm256_load_si256(reinterpret_cast<const __m256i*>(exact));
      }
    }
    const __m256i packed = _mm256_packus_epi16(_mm256_packs_epi32(k[0], k[1]), _mm256_packs_epi32(k[2], k[3]));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + c), _mm256_permutevar8x32_epi32(packed, order));
  }
  for (; c < cols; ++c) out[c] = static_cast<std::uint8_t>(exact_level(bytes, logs, c, cols, t));
  if (hist) count_levels_body(out, cols, hist);
}

// ------------------------------------------------------------------ AVX-512 VBMI

#define HARMONAV_VBMI __attribute__((target("avx2,fma,avx512f,avx512bw,avx512vbmi")))

// Byte 16 lane + 4 q + i of the indices: pixel 16 q + 4 lane + i.
constexpr std::array<std::uint8_t, 64> kVbmiOrder = [] {
  std::array<std::uint8_t, 64> order{};
  for (int lane = 0; lane < 4; ++lane)
    for (int q = 0; q < 4; ++q)
      for (int i = 0; i < 4; ++i) order[16 * lane + 4 * q + i] = static_cast<std::uint8_t>(16 * q + 4 * lane + i);
  return order;
}();

// The table's four byte planes looked up 64 bytes at a time (two two-register byte permutes per
// plane, the eighth bit choosing between them), then interleaved into floats. The interleaving
// works within 128-bit lanes; the indices are put in the order that makes the floats come out in
// the pixels' order.
HARMONAV_VBMI void table_row_vbmi(const std::uint8_t* in, const Table& table, float* out, int cols) {
  __m512i plane[4][4];
  for (int j = 0; j < 4; ++j)
    for (int q = 0; q < 4; ++q) plane[j][q] = _mm512_loadu_si512(table.planes + 256 * j + 64 * q);
  const __m512i order = _mm512_loadu_si512(kVbmiOrder.data());
  int c = 0;
  for (; c + 64 <= cols; c += 64) {
    const __m512i idx = _mm512_permutexvar_epi8(order, _mm512_loadu_si512(in + c));
    const __mmask64 high = _mm512_movepi8_mask(idx);
    __m512i b[4];
    for (int j = 0; j < 4; ++j)
      b[j] = _mm512_mask_blend_epi8(high, _mm512_permutex2var_epi8(plane[j][0], idx, plane[j][1]),
                                    _mm512_permutex2var_epi8(plane[j][2], idx, plane[j][3]));
    const __m512i lo01 = _mm512_unpacklo_epi8(b[0], b[1]), hi01 = _mm512_unpackhi_epi8(b[0], b[1]);
    const __m512i lo23 = _mm512_unpacklo_epi8(b[2], b[3]), hi23 = _mm512_unpackhi_epi8(b[2], b[3]);
    _mm512_storeu_si512(out + c, _mm512_unpacklo_epi16(lo01, lo23));
    _mm512_storeu_si512(out + c + 16, _mm512_unpackhi_epi16(lo01, lo23));
    _mm512_storeu_si512(out + c + 32, _mm512_unpacklo_epi16(hi01, hi23));
    _mm512_storeu_si512(out + c + 48, _mm512_unpackhi_epi16(hi01, hi23));
  }
  const float* values = table.values;
  for (; c < cols; ++c) out[c] = values[in[c]];
}

// Step 3 32 columns at a time (16-bit lanes, as blur_row_avx2).
HARMONAV_VBMI HARMONAV_ALWAYS_INLINE __m512i load_widened(const std::uint8_t* p) {
  return _mm512_cvtepu8_epi16(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(p)));
}

HARMONAV_VBMI void blur_columns_vbmi(const std::uint8_t* const* g, int kernel, std::uint16_t* v, int cols) {
  int c = 0;
  if (kernel == 5) {
    for (; c + 32 <= cols; c += 32) {
      const __m512i s = _mm512_add_epi16(
          _mm512_add_epi16(load_widened(g[0] + c), load_widened(g[4] + c)),
          _mm512_add_epi16(_mm512_slli_epi16(_mm512_add_epi16(load_widened(g[1] + c), load_widened(g[3] + c)), 2),
                           _mm512_mullo_epi16(load_widened(g[2] + c), _mm512_set1_epi16(6))));
      _mm512_storeu_si512(v + c, s);
    }
  } else {
    for (; c + 32 <= cols; c += 32)
      _mm512_storeu_si512(v + c, _mm512_add_epi16(_mm512_add_epi16(load_widened(g[0] + c), load_widened(g[2] + c)),
                                                  _mm512_slli_epi16(load_widened(g[1] + c), 1)));
  }
  const std::uint8_t* rest[5];
  for (int j = 0; j < kernel; ++j) rest[j] = g[j] + c;
  blur_columns_body(rest, kernel, v + c, cols - c);
}

HARMONAV_VBMI void blur_row_vbmi(const std::uint16_t* v, int kernel, std::uint8_t* out, int cols) {
  int c = 0;
  if (kernel == 5) {
    for (; c + 32 <= cols; c += 32) {
      const std::uint16_t* p = v + c;
      __m512i s = _mm512_add_epi16(_mm512_loadu_si512(p - 2), _mm512_loadu_si512(p + 2));
      s = _mm512_add_epi16(
          s, _mm512_slli_epi16(_mm512_add_epi16(_mm512_loadu_si512(p - 1), _mm512_loadu_si512(p + 1)), 2));
      s = _mm512_add_epi16(s, _mm512_mullo_epi16(_mm512_loadu_si512(p), _mm512_set1_epi16(6)));
      const __m512i b = _mm512_srli_epi16(_mm512_add_epi16(s, _mm512_set1_epi16(128)), 8);
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + c), _mm512_cvtepi16_epi8(b));
    }
  } else {
    for (; c + 32 <= cols; c += 32) {
      const std::uint16_t* p = v + c;
      const __m512i s = _mm512_add_epi16(_mm512_add_epi16(_mm512_loadu_si512(p - 1), _mm512_loadu_si512(p + 1)),
                                         _mm512_slli_epi16(_mm512_loadu_si512(p), 1));
      const __m512i b = _mm512_srli_epi16(_mm512_add_epi16(s, _mm512_set1_epi16(8)), 4);
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + c), _mm512_cvtepi16_epi8(b));
    }
  }
  blur_row_tail(v, kernel, out, c, cols);
}

// Step 2 sixteen pixels at a time: the bytes of each pixel as (B, G) and (R, 0) 16-bit pairs by a
// byte permute (zeros where the mask says), multiplied and added pairwise with the weights.
constexpr std::array<std::uint8_t, 64> kGreyBG = [] {
  std::array<std::uint8_t, 64> idx{};
  for (int p = 0; p < 16; ++p) {
    idx[4 * p] = static_cast<std::uint8_t>(3 * p);
    idx[4 * p + 2] = static_cast<std::uint8_t>(3 * p + 1);
  }
  return idx;
}();
constexpr std::array<std::uint8_t, 64> kGreyR = [] {
  std::array<std::uint8_t, 64> idx{};
  for (int p = 0; p < 16; ++p) idx[4 * p] = static_cast<std::uint8_t>(3 * p + 2);
  return idx;
}();

HARMONAV_VBMI void grey_vbmi(const std::uint8_t* in, std::uint8_t* out, int cols) {
  const __m512i bg = _mm512_loadu_si512(kGreyBG.data()), rr = _mm512_loadu_si512(kGreyR.data());
  const __m512i wbg = _mm512_set1_epi32((19235 << 16) | 3735), wr = _mm512_set1_epi32(9798);
  const __m512i half = _mm512_set1_epi32(16384);
  const __mmask64 bg_bytes = 0x5555555555555555ull, r_bytes = 0x1111111111111111ull;
  int c = 0;
  for (; c + 22 <= cols; c += 16) {  // reads 64 bytes from pixel c
    const __m512i px = _mm512_loadu_si512(in + 3 * c);
    const __m512i sum =
        _mm512_add_epi32(_mm512_add_epi32(_mm512_madd_epi16(_mm512_maskz_permutexvar_epi8(bg_bytes, bg, px), wbg),
                                          _mm512_madd_epi16(_mm512_maskz_permutexvar_epi8(r_bytes, rr, px), wr)),
                         half);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + c), _mm512_cvtepi32_epi8(_mm512_srli_epi32(sum, 15)));
  }
  for (; c < cols; ++c) out[c] = grey_of(in + 3 * c);
}

// geometric_mean_row3_avx2's levels sixteen at a time (the table, where needed, per eight).
HARMONAV_VBMI HARMONAV_ALWAYS_INLINE __m128i levels16(const float* v, const SumLevels& t) {
  __m512 s = _mm512_add_ps(_mm512_add_ps(_mm512_loadu_ps(v - 1), _mm512_loadu_ps(v)), _mm512_loadu_ps(v + 1));
  s = _mm512_min_ps(_mm512_max_ps(s, _mm512_setzero_ps()), _mm512_set1_ps(64.0f));
  const __m512 x = _mm512_mul_ps(s, _mm512_set1_ps(0.16029944898766260f));  // log2(e) / 9
  const __m512 n = _mm512_roundscale_ps(x, _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
  const __m512 f = _mm512_sub_ps(x, n);
  __m512 p = _mm512_set1_ps(kExp2[0]);
  p = _mm512_fmadd_ps(p, f, _mm512_set1_ps(kExp2[1]));
  p = _mm512_fmadd_ps(p, f, _mm512_set1_ps(kExp2[2]));
  p = _mm512_fmadd_ps(p, f, _mm512_set1_ps(kExp2[3]));
  p = _mm512_fmadd_ps(p, f, _mm512_set1_ps(kExp2[4]));
  const __m512 e =
      _mm512_castsi512_ps(_mm512_add_epi32(_mm512_castps_si512(p), _mm512_slli_epi32(_mm512_cvtps_epi32(n), 23)));
  const __m512 y = _mm512_sub_ps(e, _mm512_set1_ps(1.0f));
  const __m512 r = _mm512_roundscale_ps(y, _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
  const __mmask16 near = _mm512_cmp_ps_mask(_mm512_abs_ps(_mm512_sub_ps(y, r)), _mm512_set1_ps(0.498f), _CMP_GT_OQ);
  __m512i k = _mm512_cvtps_epi32(r);
  if (near) {
    const __m256i lo = (near & 0xff) ? table_levels8(_mm512_castps512_ps256(s), t) : _mm512_castsi512_si256(k);
    const __m256i hi = (near >> 8) ? table_levels8(_mm256_castpd_ps(_mm512_extractf64x4_pd(_mm512_castps_pd(s), 1)), t)
                                   : _mm512_extracti64x4_epi64(k, 1);
    k = _mm512_inserti64x4(_mm512_castsi256_si512(lo), hi, 1);
  }
  return _mm512_cvtusepi32_epi8(_mm512_max_epi32(k, _mm512_setzero_si512()));
}

HARMONAV_VBMI void geometric_mean_row3_avx512(const float* above, const float* here, const float* below, int cols,
                                              float* work, std::uint8_t* out, int (*hist)[256]) {
  const SumLevels& t = sum_levels();
  if (!t.valid) return geometric_mean_row3_exp(above, here, below, cols, work, out, hist);
  const float* v = column_sums3(above, here, below, cols, work);
  int c = 0;
  for (; c + 16 <= cols; c += 16) _mm_storeu_si128(reinterpret_cast<__m128i*>(out + c), levels16(v + c, t));
  for (; c < cols; ++c) out[c] = static_cast<std::uint8_t>(t.level(bits_of(v[c - 1] + v[c] + v[c + 1])));
  if (hist) count_levels_body(out, cols, hist);
}
#endif

}  // namespace

void table_planes(const float* values, std::uint8_t* planes) {
  for (int k = 0; k < 256; ++k) {
    std::uint8_t bytes[4];
    std::memcpy(bytes, values + k, sizeof bytes);
    for (int j = 0; j < 4; ++j) planes[256 * j + k] = bytes[j];
  }
}

void count_levels(const std::uint8_t* in, int cols, int (*hist)[256]) { count_levels_body(in, cols, hist); }

std::uint8_t geometric_mean_of_sum_by_exp(float s) {
  float m = s * kNinth;
  cv::hal::exp32f(&m, &m, 1);
  return saturate_level(m - 1.0f);
}

const SumLevels& sum_levels() {
  static const SumLevels t = make_sum_levels();
  return t;
}

// ------------------------------------------------------------------ the choice, once

const Kernels& plain() {
  static const Kernels k{grey_plain,      grey_and_count_plain, blur_columns_plain,        blur_row_plain,
                         blur_row3_plain, table_row_plain,      geometric_mean_row3_plain, nullptr};
  return k;
}

std::vector<const Kernels*> supported() {
  static const std::vector<const Kernels*> sets = [] {
    std::vector<const Kernels*> r{&plain()};
#if HARMONAV_ROWS_AVX2
    if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) {
      static const Kernels avx2{
          grey_avx2,      grey_and_count_avx2, blur_columns_avx2,        blur_row_avx2,
          blur_row3_avx2, table_row_avx2,      geometric_mean_row3_avx2, geometric_mean_row3_roots_avx2};
      r.push_back(&avx2);
      if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
          __builtin_cpu_supports("avx512vbmi")) {
        static const Kernels vbmi{
            grey_vbmi,      grey_and_count_avx2, blur_columns_vbmi,          blur_row_vbmi,
            blur_row3_avx2, table_row_vbmi,      geometric_mean_row3_avx512, geometric_mean_row3_roots_avx2};
        r.push_back(&vbmi);
      }
    }
#endif
    return r;
  }();
  return sets;
}

namespace {
std::atomic<const Kernels*>& chosen() {
  static std::atomic<const Kernels*> k{nullptr};
  return k;
}
}  // namespace

// The SIMD paths are chosen here, once per process: the last of supported(), which asks the CPU
// (__builtin_cpu_supports) for AVX2 and FMA, then AVX-512 F, BW and VBMI; plain() otherwise.
const Kernels& best() {
  static const Kernels& detected = *supported().back();
  const Kernels* k = chosen().load(std::memory_order_relaxed);
  return k ? *k : detected;
}

void choose(const Kernels* kernels) { chosen().store(kernels, std::memory_order_relaxed); }

void grey(const std::uint8_t* bgr, std::uint8_t* out, int cols) { best().grey(bgr, out, cols); }

void grey_and_count(const std::uint8_t* bgr, std::uint8_t* out, int cols, const std::uint8_t* levels, int (*hist)[256],
                    const std::uint8_t* bytes, const Table* table, float* looked_up) {
  best().grey_and_count(bgr, out, cols, levels, hist, bytes, table, looked_up);
}

void blur_columns(const std::uint8_t* const* g, int kernel, std::uint16_t* v, int cols) {
  best().blur_columns(g, kernel, v, cols);
}

void blur_row(const std::uint16_t* v, int kernel, std::uint8_t* out, int cols) {
  best().blur_row(v, kernel, out, cols);
}

void blur_row3(const std::uint16_t* v, int kernel, std::uint8_t* out, int n) { best().blur_row3(v, kernel, out, n); }

void table_row(const std::uint8_t* in, const Table& table, float* out, int cols) {
  best().table_row(in, table, out, cols);
}

void geometric_mean_row3(const float* above, const float* here, const float* below, int cols, float* work,
                         std::uint8_t* out, int (*hist)[256]) {
  best().geometric_mean_row3(above, here, below, cols, work, out, hist);
}

void geometric_mean_row3_roots(const float* const* roots, const std::uint8_t* const* bytes, const float* logs, int cols,
                               float* work, std::uint8_t* out, int (*hist)[256]) {
  best().geometric_mean_row3_roots(roots, bytes, logs, cols, work, out, hist);
}

}  // namespace harmonav::vision::rows
