// harmonav::nav: the simulated camera.
#include "harmonav/nav/render.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <mutex>
#include <string>
#include <utility>

#include "harmonav/error.hpp"
#include "harmonav/nav/frames.hpp"
#include "harmonav/rng.hpp"

#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
#define HARMONAV_RENDER_AVX2 1
#include <immintrin.h>
#define HARMONAV_AVX2 __attribute__((target("avx2")))  // no "fma": no contraction of a * b + c
#endif

namespace harmonav::nav {

namespace {

constexpr double kPi = 3.14159265358979323846;

inline std::uint32_t hash2(std::int64_t a, std::int64_t b) noexcept {
  std::uint64_t h =
      static_cast<std::uint64_t>(a) * 0x9E3779B97F4A7C15ULL ^ static_cast<std::uint64_t>(b) * 0xC2B2AE3D27D4EB4FULL;
  h ^= h >> 31;
  h *= 0xBF58476D1CE4E5B9ULL;
  h ^= h >> 29;
  return static_cast<std::uint32_t>(h >> 32);
}

inline std::uint8_t clamp8(double v) noexcept {
  return static_cast<std::uint8_t>(v <= 0.0 ? 0.0 : (v >= 255.0 ? 255.0 : v + 0.5));
}

// floor(v) as an integer, without a library call: truncation, one down for negative fractions.
// The same value as static_cast<int64_t>(std::floor(v)) wherever that is defined (|v| < 2^63).
inline std::int64_t floor_i64(double v) noexcept {
  if (!(std::abs(v) < 4.0e18)) return static_cast<std::int64_t>(std::floor(v));
  const auto t = static_cast<std::int64_t>(v);
  return t - (static_cast<double>(t) > v ? 1 : 0);
}

// The floor's texture (tiles of two colours, a hashed grain per grain cell), lit by `light`:
// Renderer::floor_colour (light 1) and every floor pixel of a frame. A point's colour depends on
// its cell only (the grain cell and the tile's parity): a frame's neighbouring pixels mostly share
// cells, and the colour is computed once per run of them.
class FloorTexture {
 public:
  struct Cell {
    std::int64_t gx{0}, gy{0};
    bool odd{false};
    bool operator==(const Cell& o) const noexcept { return gx == o.gx && gy == o.gy && odd == o.odd; }
  };
  explicit FloorTexture(const FloorStyle& s) noexcept : s_(s), inv_tile_(1.0 / s.tile), inv_grain_(1.0 / s.grain) {}
  template <bool kFast = true>
  Cell cell(double x, double y) const noexcept {
    auto fl = [](double v) { return kFast ? floor_i64(v) : static_cast<std::int64_t>(std::floor(v)); };
    const std::int64_t tx = fl(x * inv_tile_), ty = fl(y * inv_tile_);
    return {fl(x * inv_grain_), fl(y * inv_grain_), ((tx + ty) & 1) != 0};
  }
  Colour colour(const Cell& c, double light) const noexcept {
    const Colour& base = c.odd ? s_.colour2 : s_.colour;
    const double grain = (static_cast<double>(hash2(c.gx, c.gy) & 0xFFFF) * (2.0 / 65535.0) - 1.0) * s_.noise;
    return {clamp8((base[0] + grain) * light), clamp8((base[1] + grain) * light), clamp8((base[2] + grain) * light)};
  }
  Colour at(double x, double y, double light) const noexcept { return colour(cell(x, y), light); }
  double inv_tile() const noexcept { return inv_tile_; }
  const FloorStyle& style() const noexcept { return s_; }
  double inv_grain() const noexcept { return inv_grain_; }

 private:
  const FloorStyle& s_;
  double inv_tile_, inv_grain_;
};

// Whether sin(x) > 0, from x / pi: false at and next to multiples of pi (the caller then asks
// std::sin), else the parity of the half-turn. `known` says whether the answer is certain.
inline bool sine_positive(double x, bool& known) noexcept {
  const double k = x * (1.0 / kPi);
  known = false;
  if (!(std::abs(k) < 1e15)) return false;
  const std::int64_t m = floor_i64(k);
  const double frac = k - static_cast<double>(m);
  const double margin = 1e-9 * (1.0 + std::abs(k));
  if (!(frac > margin && frac < 1.0 - margin)) return false;
  known = true;
  return (m & 1) == 0;
}

// ------------------------------------------------------------------ the floor, row by row

// What a frame's floor rows need: the pose, the texture, the lighting and the sky's colour.
struct FloorFrame {
  const RobotFrame& robot;
  double x, y;  // the pose's position (RobotFrame's translation)
  const FloorTexture& texture;
  double light;
  std::uint8_t sky[3];
};

// Per row: fx, fy, fs the floor point (robot frame) and ray length of each pixel (NaN off the
// floor); z the depth written, out the BGR pixels.
using FloorRowFn = void (*)(const FloorFrame&, const float*, const float*, const float*, float*, std::uint8_t*, int);

inline void put(std::uint8_t* p, const Colour& c) noexcept {
  p[0] = c[0];
  p[1] = c[1];
  p[2] = c[2];
}

void floor_row_reference(const FloorFrame& F, const float* fx, const float* fy, const float* fs, float* z,
                         std::uint8_t* out, int n) {
  for (int u = 0; u < n; ++u, out += 3) {
    if (!(fs[u] == fs[u])) {
      z[u] = std::numeric_limits<float>::infinity();
      put(out, {F.sky[0], F.sky[1], F.sky[2]});
      continue;
    }
    const Eigen::Vector2d wp = F.robot.to_world(fx[u], fy[u]);
    z[u] = fs[u];
    put(out, F.texture.colour(F.texture.cell<false>(wp.x(), wp.y()), F.light));
  }
}

// The texture colour of the last cell met in a row: pixels in a row of one cell take it.
struct CellCache {
  FloorTexture::Cell cell;
  Colour colour{0, 0, 0};
  bool valid{false};
  const Colour& get(const FloorFrame& F, const FloorTexture::Cell& c) noexcept {
    if (!valid || !(c == cell)) {
      cell = c;
      colour = F.texture.colour(c, F.light);
      valid = true;
    }
    return colour;
  }
};

inline void floor_pixel(const FloorFrame& F, float x, float y, float s, float& z, std::uint8_t* out,
                        CellCache& cache) noexcept {
  if (!(s == s)) {
    z = std::numeric_limits<float>::infinity();
    put(out, {F.sky[0], F.sky[1], F.sky[2]});
    return;
  }
  const Eigen::Vector2d wp = F.robot.to_world(x, y);
  z = s;
  put(out, cache.get(F, F.texture.cell(wp.x(), wp.y())));
}

void floor_row_plain(const FloorFrame& F, const float* fx, const float* fy, const float* fs, float* z,
                     std::uint8_t* out, int n) {
  CellCache cache;
  for (int u = 0; u < n; ++u) floor_pixel(F, fx[u], fy[u], fs[u], z[u], out + 3 * u, cache);
}

#if HARMONAV_RENDER_AVX2
// 64-bit lanes: the low 64 bits of a * k (k a constant), from 32-bit products.
HARMONAV_AVX2 inline __m256i mul64(__m256i a, std::uint64_t k) {
  const __m256i klo = _mm256_set1_epi64x(static_cast<long long>(k & 0xFFFFFFFFULL));
  const __m256i khi = _mm256_set1_epi64x(static_cast<long long>(k >> 32));
  const __m256i lo = _mm256_mul_epu32(a, klo);
  const __m256i cross = _mm256_add_epi64(_mm256_mul_epu32(_mm256_srli_epi64(a, 32), klo), _mm256_mul_epu32(a, khi));
  return _mm256_add_epi64(lo, _mm256_slli_epi64(cross, 32));
}

// Integral doubles below 2^51 to int64 lanes (adding 1.5 * 2^52 puts the integer in the low bits).
HARMONAV_AVX2 inline __m256i to_int64(__m256d v) {
  const __m256d magic = _mm256_set1_pd(0x1.8p52);
  return _mm256_sub_epi64(_mm256_castpd_si256(_mm256_add_pd(v, magic)), _mm256_castpd_si256(magic));
}

// Four pixels at a time, every step in lanes: the world point by the same operations as
// RobotFrame::to_world, the cells by vroundpd (std::floor's value), the tile's parity from the sum
// of the tile indices, hash2 in 64-bit lanes, the grain and the lit colour as FloorTexture::colour
// computes them (clamp8 as min, max and a truncation: the same value for every finite input).
// Groups with a pixel off the floor, or with an index beyond 2^50, go pixel by pixel.
HARMONAV_AVX2 void floor_row_avx2(const FloorFrame& F, const float* fx, const float* fy, const float* fs, float* z,
                                  std::uint8_t* out, int n) {
  const RobotFrame& R = F.robot;
  const FloorStyle& style = F.texture.style();
  const __m256d X = _mm256_set1_pd(F.x), Y = _mm256_set1_pd(F.y);
  const __m256d C = _mm256_set1_pd(R.cos_phi()), S = _mm256_set1_pd(R.sin_phi());
  const __m256d it = _mm256_set1_pd(F.texture.inv_tile()), ig = _mm256_set1_pd(F.texture.inv_grain());
  const __m256d half = _mm256_set1_pd(0.5), two = _mm256_set1_pd(2.0), limit = _mm256_set1_pd(0x1.0p50);
  const __m256d sign = _mm256_set1_pd(-0.0), zero = _mm256_setzero_pd(), top = _mm256_set1_pd(255.0);
  const __m256d scale = _mm256_set1_pd(2.0 / 65535.0), one = _mm256_set1_pd(1.0);
  const __m256d noise = _mm256_set1_pd(style.noise), light = _mm256_set1_pd(F.light);
  __m256d base0[3], base1[3];
  for (int c = 0; c < 3; ++c) {
    base0[c] = _mm256_set1_pd(static_cast<double>(style.colour[c]));
    base1[c] = _mm256_set1_pd(static_cast<double>(style.colour2[c]));
  }
  CellCache cache;
  // the cell of the last pixel coloured in lanes (no cell at first: NaN), its colour four times
  __m256d last_gx = _mm256_set1_pd(std::numeric_limits<double>::quiet_NaN()), last_gy = last_gx, last_odd = last_gx;
  std::uint8_t last_four[12];
  int u = 0;
  for (; u + 4 <= n; u += 4) {
    const __m128 s4 = _mm_loadu_ps(fs + u);
    if (_mm_movemask_ps(_mm_cmpunord_ps(s4, s4))) {
      for (int j = 0; j < 4; ++j) floor_pixel(F, fx[u + j], fy[u + j], fs[u + j], z[u + j], out + 3 * (u + j), cache);
      continue;
    }
    const __m256d r = _mm256_cvtps_pd(_mm_loadu_ps(fx + u)), f = _mm256_cvtps_pd(_mm_loadu_ps(fy + u));
    const __m256d x = _mm256_add_pd(_mm256_add_pd(X, _mm256_mul_pd(r, S)), _mm256_mul_pd(f, C));
    const __m256d y = _mm256_add_pd(_mm256_sub_pd(Y, _mm256_mul_pd(r, C)), _mm256_mul_pd(f, S));
    const __m256d tx = _mm256_floor_pd(_mm256_mul_pd(x, it)), ty = _mm256_floor_pd(_mm256_mul_pd(y, it));
    const __m256d gx = _mm256_floor_pd(_mm256_mul_pd(x, ig)), gy = _mm256_floor_pd(_mm256_mul_pd(y, ig));
    const __m256d big = _mm256_max_pd(_mm256_max_pd(_mm256_andnot_pd(sign, tx), _mm256_andnot_pd(sign, ty)),
                                      _mm256_max_pd(_mm256_andnot_pd(sign, gx), _mm256_andnot_pd(sign, gy)));
    if (_mm256_movemask_pd(_mm256_cmp_pd(big, limit, _CMP_NLT_UQ))) {
      for (int j = 0; j < 4; ++j) floor_pixel(F, fx[u + j], fy[u + j], fs[u + j], z[u + j], out + 3 * (u + j), cache);
      continue;
    }
    _mm_storeu_ps(z + u, s4);
    const __m256d sum = _mm256_add_pd(tx, ty);  // exact below 2^51
    const __m256d odd = _mm256_cmp_pd(_mm256_sub_pd(sum, _mm256_mul_pd(two, _mm256_floor_pd(_mm256_mul_pd(sum, half)))),
                                      zero, _CMP_NEQ_OQ);
    // four pixels in the cell of the last one before them: its colour again
    const __m256d same =
        _mm256_and_pd(_mm256_and_pd(_mm256_cmp_pd(gx, last_gx, _CMP_EQ_OQ), _mm256_cmp_pd(gy, last_gy, _CMP_EQ_OQ)),
                      _mm256_castsi256_pd(_mm256_cmpeq_epi64(_mm256_castpd_si256(odd), _mm256_castpd_si256(last_odd))));
    std::uint8_t* o = out + 3 * u;
    if (_mm256_movemask_pd(same) == 0xF) {
      std::memcpy(o, last_four, 12);
      continue;
    }
    last_gx = _mm256_permute4x64_pd(gx, 0xFF);
    last_gy = _mm256_permute4x64_pd(gy, 0xFF);
    last_odd = _mm256_permute4x64_pd(odd, 0xFF);
    // hash2(gx, gy): (gx K1 ^ gy K2), then two xor-shifts around a multiplication; the grain takes 16 bits of it
    __m256i h =
        _mm256_xor_si256(mul64(to_int64(gx), 0x9E3779B97F4A7C15ULL), mul64(to_int64(gy), 0xC2B2AE3D27D4EB4FULL));
    h = _mm256_xor_si256(h, _mm256_srli_epi64(h, 31));
    h = mul64(h, 0xBF58476D1CE4E5B9ULL);
    h = _mm256_xor_si256(h, _mm256_srli_epi64(h, 29));
    const __m256i bits = _mm256_and_si256(_mm256_srli_epi64(h, 32), _mm256_set1_epi64x(0xFFFF));
    // the four 64-bit lanes' low halves, then to double
    const __m128i bits32 =
        _mm256_castsi256_si128(_mm256_permutevar8x32_epi32(bits, _mm256_setr_epi32(0, 2, 4, 6, 0, 0, 0, 0)));
    const __m256d grain = _mm256_mul_pd(_mm256_sub_pd(_mm256_mul_pd(_mm256_cvtepi32_pd(bits32), scale), one), noise);
    __m128i ch[3];
    for (int c = 0; c < 3; ++c) {
      const __m256d v = _mm256_mul_pd(_mm256_add_pd(_mm256_blendv_pd(base0[c], base1[c], odd), grain), light);
      ch[c] = _mm256_cvttpd_epi32(_mm256_add_pd(_mm256_min_pd(_mm256_max_pd(v, zero), top), half));
    }
    // (B, G, R) of four pixels: lanes b0 g0 r0 b1 g1 r1 ... as bytes
    const __m128i bg = _mm_or_si128(ch[0], _mm_slli_epi32(ch[1], 8));
    const __m128i bgr = _mm_or_si128(bg, _mm_slli_epi32(ch[2], 16));
    // bytes 0-2 of each 32-bit lane, in order: shuffle the 12 wanted bytes to the front
    const __m128i packed = _mm_shuffle_epi8(bgr, _mm_setr_epi8(0, 1, 2, 4, 5, 6, 8, 9, 10, 12, 13, 14, -1, -1, -1, -1));
    _mm_storel_epi64(reinterpret_cast<__m128i*>(o), packed);
    const int last = _mm_extract_epi32(packed, 2);
    std::memcpy(o + 8, &last, 4);
    for (int j = 0; j < 4; ++j) std::memcpy(last_four + 3 * j, o + 9, 3);
  }
  for (; u < n; ++u) floor_pixel(F, fx[u], fy[u], fs[u], z[u], out + 3 * u, cache);
}
#endif

// ------------------------------------------------------------------ obstacles, four rays at a time

// A cylinder in the camera's frame (its centre at the origin): the camera o, c = |o|^2 - r^2.
struct CylinderRays {
  double ox, oy, oz, cc, height, r2;
  // shading (as draw's shade()): the radius, the light in the robot frame, light * 1, the ambient
  // share and its complement, the stripes' dark factor and the stripes' e^(6 i beta) and margin
  double radius, lrx, lry, light, ambient, diffuse_share, dark;
  double c6b, s6b, margin;
  double colour[3];
  Colour cap;  // the top's colour
};
// A box in its own frame: the rotation, and the slabs' bounds less the camera's position.
struct BoxRays {
  double cyw, syw;
  double lo[3], hi[3];
  // the cull by the floor point (see draw): the box's centre, the faces' planes pushed out by the
  // margin, and which faces the camera is beyond (+x, -x, +y, -y)
  bool cull;
  double cx, cy, px_hi, px_lo, py_hi, py_lo;
  bool beyond[4];
  const float *floor_x, *floor_y, *floor_s;
};
struct BoxHits4 {
  int drawn{0};   // lanes whose hit is nearer than the depth so far
  int scalar{0};  // lanes with a direction component below 1e-12: the scalar code decides
  alignas(32) double hit[4], axis[4], sign[4], dx[4], dy[4];
};

#if HARMONAV_RENDER_AVX2
// Draws the cylinder on the lanes whose ray hits it nearer than the depth so far (side or top), by
// the scalar code's operations in the same order; returns the lanes left to the scalar code (next
// to a stripe's edge).
HARMONAV_AVX2 int cylinder_draw4(const CylinderRays& g, const float* rx, const float* ry, const float* rz, float* depth,
                                 std::uint8_t* out) {
  const __m256d tx = _mm256_cvtps_pd(_mm_loadu_ps(rx)), ty = _mm256_cvtps_pd(_mm_loadu_ps(ry));
  const __m256d tz = _mm256_cvtps_pd(_mm_loadu_ps(rz)), d = _mm256_cvtps_pd(_mm_loadu_ps(depth));
  const __m256d ox = _mm256_set1_pd(g.ox), oy = _mm256_set1_pd(g.oy), oz = _mm256_set1_pd(g.oz);
  const __m256d height = _mm256_set1_pd(g.height), zero = _mm256_setzero_pd();
  const __m256d a = _mm256_add_pd(_mm256_mul_pd(tx, tx), _mm256_mul_pd(ty, ty));
  __m256d ok = _mm256_cmp_pd(a, _mm256_set1_pd(1e-12), _CMP_NLT_UQ);
  const __m256d b = _mm256_add_pd(_mm256_mul_pd(ox, tx), _mm256_mul_pd(oy, ty));
  const __m256d disc = _mm256_sub_pd(_mm256_mul_pd(b, b), _mm256_mul_pd(a, _mm256_set1_pd(g.cc)));
  ok = _mm256_and_pd(ok, _mm256_cmp_pd(disc, zero, _CMP_NLT_UQ));
  if (!_mm256_movemask_pd(ok)) return 0;
  const __m256d nb = _mm256_xor_pd(b, _mm256_set1_pd(-0.0));
  const __m256d s = _mm256_div_pd(_mm256_sub_pd(nb, _mm256_sqrt_pd(disc)), a);
  ok = _mm256_and_pd(ok, _mm256_cmp_pd(s, zero, _CMP_GT_OQ));
  const __m256d z = _mm256_add_pd(oz, _mm256_mul_pd(s, tz));
  const __m256d side = _mm256_and_pd(_mm256_cmp_pd(z, zero, _CMP_GE_OQ), _mm256_cmp_pd(z, height, _CMP_LE_OQ));
  const __m256d st = _mm256_div_pd(_mm256_sub_pd(height, oz), tz);
  const __m256d px = _mm256_add_pd(ox, _mm256_mul_pd(st, tx)), py = _mm256_add_pd(oy, _mm256_mul_pd(st, ty));
  const __m256d cap =
      _mm256_and_pd(_mm256_and_pd(_mm256_cmp_pd(z, height, _CMP_GT_OQ), _mm256_cmp_pd(tz, zero, _CMP_LT_OQ)),
                    _mm256_and_pd(_mm256_cmp_pd(st, zero, _CMP_GT_OQ),
                                  _mm256_cmp_pd(_mm256_add_pd(_mm256_mul_pd(px, px), _mm256_mul_pd(py, py)),
                                                _mm256_set1_pd(g.r2), _CMP_LE_OQ)));
  const __m256d hit = _mm256_blendv_pd(st, s, side);
  const __m256d drawn = _mm256_and_pd(_mm256_and_pd(ok, _mm256_or_pd(side, cap)), _mm256_cmp_pd(hit, d, _CMP_LT_OQ));
  const int drawn_bits = _mm256_movemask_pd(drawn);
  if (!drawn_bits) return 0;
  // the side's shading: the normal, Lambert, the stripe's sign from Im(n^6 e^(6 i beta))
  const __m256d radius = _mm256_set1_pd(g.radius);
  const __m256d nx = _mm256_div_pd(_mm256_add_pd(ox, _mm256_mul_pd(s, tx)), radius);
  const __m256d ny = _mm256_div_pd(_mm256_add_pd(oy, _mm256_mul_pd(s, ty)), radius);
  const __m256d dot = _mm256_add_pd(_mm256_mul_pd(nx, _mm256_set1_pd(g.lrx)), _mm256_mul_pd(ny, _mm256_set1_pd(g.lry)));
  const __m256d diffuse = _mm256_max_pd(dot, zero);  // std::max(0.0, dot): +0 for a zero of either sign
  const __m256d two = _mm256_set1_pd(2.0);
  const __m256d x2 = _mm256_sub_pd(_mm256_mul_pd(nx, nx), _mm256_mul_pd(ny, ny));
  const __m256d y2 = _mm256_mul_pd(_mm256_mul_pd(two, nx), ny);
  const __m256d x3 = _mm256_sub_pd(_mm256_mul_pd(x2, nx), _mm256_mul_pd(y2, ny));
  const __m256d y3 = _mm256_add_pd(_mm256_mul_pd(x2, ny), _mm256_mul_pd(y2, nx));
  const __m256d x6 = _mm256_sub_pd(_mm256_mul_pd(x3, x3), _mm256_mul_pd(y3, y3));
  const __m256d y6 = _mm256_mul_pd(_mm256_mul_pd(two, x3), y3);
  const __m256d im = _mm256_add_pd(_mm256_mul_pd(x6, _mm256_set1_pd(g.s6b)), _mm256_mul_pd(y6, _mm256_set1_pd(g.c6b)));
  const __m256d r2 = _mm256_add_pd(_mm256_mul_pd(nx, nx), _mm256_mul_pd(ny, ny));
  const __m256d known =
      _mm256_cmp_pd(_mm256_andnot_pd(_mm256_set1_pd(-0.0), im),
                    _mm256_mul_pd(_mm256_set1_pd(g.margin), _mm256_mul_pd(_mm256_mul_pd(r2, r2), r2)), _CMP_GT_OQ);
  const __m256d bright = _mm256_cmp_pd(im, zero, _CMP_GT_OQ);
  const __m256d stripe = _mm256_blendv_pd(_mm256_set1_pd(g.dark), _mm256_set1_pd(1.0), bright);
  const __m256d k = _mm256_mul_pd(
      _mm256_mul_pd(_mm256_set1_pd(g.light),
                    _mm256_add_pd(_mm256_set1_pd(g.ambient), _mm256_mul_pd(_mm256_set1_pd(g.diffuse_share), diffuse))),
      stripe);
  alignas(16) std::int32_t ch[3][4];
  for (int c = 0; c < 3; ++c) {
    const __m256d v = _mm256_mul_pd(_mm256_set1_pd(g.colour[c]), k);
    _mm_store_si128(reinterpret_cast<__m128i*>(ch[c]),
                    _mm256_cvttpd_epi32(_mm256_add_pd(_mm256_min_pd(_mm256_max_pd(v, zero), _mm256_set1_pd(255.0)),
                                                      _mm256_set1_pd(0.5))));
  }
  alignas(16) float z4[4];
  _mm_store_ps(z4, _mm256_cvtpd_ps(hit));
  const int side_bits = _mm256_movemask_pd(side), known_bits = _mm256_movemask_pd(known);
  const int scalar = drawn_bits & side_bits & ~known_bits;  // a stripe's edge: the scalar code decides
  for (int m = drawn_bits & ~scalar; m; m &= m - 1) {
    const int j = __builtin_ctz(static_cast<unsigned>(m));
    depth[j] = z4[j];
    std::uint8_t* p = out + 3 * j;
    if (side_bits >> j & 1) {
      p[0] = static_cast<std::uint8_t>(ch[0][j]);
      p[1] = static_cast<std::uint8_t>(ch[1][j]);
      p[2] = static_cast<std::uint8_t>(ch[2][j]);
    } else {
      put(p, g.cap);
    }
  }
  return scalar;
}

// The slab method for four rays, as the scalar code runs it (a lane that misses stays missed:
// the scalar code stops there, the lanes go on without effect).
HARMONAV_AVX2 void box_drawn4(const BoxRays& g, std::size_t idx, const float* rx, const float* ry, const float* rz,
                              const float* depth, BoxHits4& out) {
  __m256d culled = _mm256_setzero_pd();
  if (g.cull) {  // the scalar code's cull, lane by lane
    const __m256d fs = _mm256_cvtps_pd(_mm_loadu_ps(g.floor_s + idx));
    const __m256d qx = _mm256_sub_pd(_mm256_cvtps_pd(_mm_loadu_ps(g.floor_x + idx)), _mm256_set1_pd(g.cx));
    const __m256d qy = _mm256_sub_pd(_mm256_cvtps_pd(_mm_loadu_ps(g.floor_y + idx)), _mm256_set1_pd(g.cy));
    const __m256d c = _mm256_set1_pd(g.cyw), s = _mm256_set1_pd(g.syw), ns = _mm256_set1_pd(-g.syw);
    const __m256d px = _mm256_add_pd(_mm256_mul_pd(c, qx), _mm256_mul_pd(s, qy));
    const __m256d py = _mm256_add_pd(_mm256_mul_pd(ns, qx), _mm256_mul_pd(c, qy));
    __m256d face[4];  // all ones for the faces the camera is beyond
    for (int k = 0; k < 4; ++k) face[k] = _mm256_castsi256_pd(_mm256_set1_epi64x(g.beyond[k] ? -1 : 0));
    culled = _mm256_or_pd(_mm256_or_pd(_mm256_and_pd(face[0], _mm256_cmp_pd(px, _mm256_set1_pd(g.px_hi), _CMP_GT_OQ)),
                                       _mm256_and_pd(face[1], _mm256_cmp_pd(px, _mm256_set1_pd(g.px_lo), _CMP_LT_OQ))),
                          _mm256_or_pd(_mm256_and_pd(face[2], _mm256_cmp_pd(py, _mm256_set1_pd(g.py_hi), _CMP_GT_OQ)),
                                       _mm256_and_pd(face[3], _mm256_cmp_pd(py, _mm256_set1_pd(g.py_lo), _CMP_LT_OQ))));
    culled = _mm256_and_pd(culled, _mm256_cmp_pd(fs, fs, _CMP_ORD_Q));
    if (_mm256_movemask_pd(culled) == 0xF) {
      out.drawn = out.scalar = 0;
      return;
    }
  }
  const __m256d tx = _mm256_cvtps_pd(_mm_loadu_ps(rx)), ty = _mm256_cvtps_pd(_mm_loadu_ps(ry));
  const __m256d tz = _mm256_cvtps_pd(_mm_loadu_ps(rz)), d = _mm256_cvtps_pd(_mm_loadu_ps(depth));
  const __m256d c = _mm256_set1_pd(g.cyw), s = _mm256_set1_pd(g.syw), ns = _mm256_set1_pd(-g.syw);
  const __m256d dx = _mm256_add_pd(_mm256_mul_pd(c, tx), _mm256_mul_pd(s, ty));
  const __m256d dy = _mm256_add_pd(_mm256_mul_pd(ns, tx), _mm256_mul_pd(c, ty));
  const __m256d d3[3] = {dx, dy, tz};
  const __m256d sign_bit = _mm256_set1_pd(-0.0), tiny = _mm256_set1_pd(1e-12);
  const __m256d minus = _mm256_set1_pd(-1.0), plus = _mm256_set1_pd(1.0);
  __m256d small = _mm256_setzero_pd(), miss = _mm256_setzero_pd();
  __m256d tmin = _mm256_setzero_pd(), tmax = _mm256_set1_pd(std::numeric_limits<double>::infinity());
  __m256d axis = _mm256_set1_pd(-1.0), sign = _mm256_setzero_pd();
  for (int k = 0; k < 3; ++k) {
    small = _mm256_or_pd(small, _mm256_cmp_pd(_mm256_andnot_pd(sign_bit, d3[k]), tiny, _CMP_LT_OQ));
    const __m256d t0 = _mm256_div_pd(_mm256_set1_pd(g.lo[k]), d3[k]);
    const __m256d t1 = _mm256_div_pd(_mm256_set1_pd(g.hi[k]), d3[k]);
    const __m256d swap = _mm256_cmp_pd(t0, t1, _CMP_GT_OQ);
    const __m256d lo = _mm256_blendv_pd(t0, t1, swap), hi = _mm256_blendv_pd(t1, t0, swap);
    const __m256d up = _mm256_cmp_pd(lo, tmin, _CMP_GT_OQ);
    tmin = _mm256_blendv_pd(tmin, lo, up);
    axis = _mm256_blendv_pd(axis, _mm256_set1_pd(static_cast<double>(k)), up);
    sign = _mm256_blendv_pd(sign, _mm256_blendv_pd(minus, plus, swap), up);
    tmax = _mm256_blendv_pd(tmax, hi, _mm256_cmp_pd(hi, tmax, _CMP_LT_OQ));
    miss = _mm256_or_pd(miss, _mm256_cmp_pd(tmin, tmax, _CMP_GT_OQ));
  }
  __m256d hit_ok = _mm256_andnot_pd(miss, _mm256_cmp_pd(axis, _mm256_setzero_pd(), _CMP_GE_OQ));
  out.scalar = _mm256_movemask_pd(_mm256_andnot_pd(culled, small));
  hit_ok = _mm256_andnot_pd(culled, hit_ok);
  out.drawn = _mm256_movemask_pd(_mm256_and_pd(hit_ok, _mm256_cmp_pd(tmin, d, _CMP_LT_OQ))) & ~out.scalar;
  if (!out.drawn) return;
  _mm256_store_pd(out.hit, tmin);
  _mm256_store_pd(out.axis, axis);
  _mm256_store_pd(out.sign, sign);
  _mm256_store_pd(out.dx, dx);
  _mm256_store_pd(out.dy, dy);
}
#endif

bool cpu_has_avx2() {
#if HARMONAV_RENDER_AVX2
  static const bool yes = __builtin_cpu_supports("avx2");
  return yes;
#else
  return false;
#endif
}

#if HARMONAV_RENDER_AVX2
// The AVX2 row's steps eight pixels at a time (AVX-512: 64-bit products and conversions in one
// instruction each). fp-contract off: AVX-512F has fused multiply-adds, which would round a * b + c
// once instead of twice and move a point across a cell's edge now and then.
#pragma GCC push_options
#pragma GCC optimize("fp-contract=off")
__attribute__((target("avx512f,avx512dq,avx512vl,avx2"))) void floor_row_avx512(const FloorFrame& F, const float* fx,
                                                                                const float* fy, const float* fs,
                                                                                float* z, std::uint8_t* out, int n) {
  const RobotFrame& R = F.robot;
  const FloorStyle& style = F.texture.style();
  const __m512d X = _mm512_set1_pd(F.x), Y = _mm512_set1_pd(F.y);
  const __m512d C = _mm512_set1_pd(R.cos_phi()), S = _mm512_set1_pd(R.sin_phi());
  const __m512d it = _mm512_set1_pd(F.texture.inv_tile()), ig = _mm512_set1_pd(F.texture.inv_grain());
  const __m512d half = _mm512_set1_pd(0.5), two = _mm512_set1_pd(2.0), limit = _mm512_set1_pd(0x1.0p50);
  const __m512d zero = _mm512_setzero_pd(), top = _mm512_set1_pd(255.0);
  const __m512d scale = _mm512_set1_pd(2.0 / 65535.0), one = _mm512_set1_pd(1.0);
  const __m512d noise = _mm512_set1_pd(style.noise), light = _mm512_set1_pd(F.light);
  const __m512i k1 = _mm512_set1_epi64(static_cast<long long>(0x9E3779B97F4A7C15ULL));
  const __m512i k2 = _mm512_set1_epi64(static_cast<long long>(0xC2B2AE3D27D4EB4FULL));
  const __m512i k3 = _mm512_set1_epi64(static_cast<long long>(0xBF58476D1CE4E5B9ULL));
  __m512d base0[3], base1[3];
  for (int c = 0; c < 3; ++c) {
    base0[c] = _mm512_set1_pd(static_cast<double>(style.colour[c]));
    base1[c] = _mm512_set1_pd(static_cast<double>(style.colour2[c]));
  }
  const __m128i pack = _mm_setr_epi8(0, 1, 2, 4, 5, 6, 8, 9, 10, 12, 13, 14, -1, -1, -1, -1);
  constexpr int kFloor = _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC;
  CellCache cache;
  int u = 0;
  for (; u + 8 <= n; u += 8) {
    const __m256 s8 = _mm256_loadu_ps(fs + u);
    if (_mm256_movemask_ps(_mm256_cmp_ps(s8, s8, _CMP_UNORD_Q))) {
      for (int j = 0; j < 8; ++j) floor_pixel(F, fx[u + j], fy[u + j], fs[u + j], z[u + j], out + 3 * (u + j), cache);
      continue;
    }
    const __m512d r = _mm512_cvtps_pd(_mm256_loadu_ps(fx + u)), f = _mm512_cvtps_pd(_mm256_loadu_ps(fy + u));
    const __m512d x = _mm512_add_pd(_mm512_add_pd(X, _mm512_mul_pd(r, S)), _mm512_mul_pd(f, C));
    const __m512d y = _mm512_add_pd(_mm512_sub_pd(Y, _mm512_mul_pd(r, C)), _mm512_mul_pd(f, S));
    const __m512d tx = _mm512_roundscale_pd(_mm512_mul_pd(x, it), kFloor);
    const __m512d ty = _mm512_roundscale_pd(_mm512_mul_pd(y, it), kFloor);
    const __m512d gx = _mm512_roundscale_pd(_mm512_mul_pd(x, ig), kFloor);
    const __m512d gy = _mm512_roundscale_pd(_mm512_mul_pd(y, ig), kFloor);
    const __m512d big = _mm512_max_pd(_mm512_max_pd(_mm512_abs_pd(tx), _mm512_abs_pd(ty)),
                                      _mm512_max_pd(_mm512_abs_pd(gx), _mm512_abs_pd(gy)));
    if (_mm512_cmp_pd_mask(big, limit, _CMP_NLT_UQ)) {
      for (int j = 0; j < 8; ++j) floor_pixel(F, fx[u + j], fy[u + j], fs[u + j], z[u + j], out + 3 * (u + j), cache);
      continue;
    }
    _mm256_storeu_ps(z + u, s8);
    const __m512d sum = _mm512_add_pd(tx, ty);  // exact below 2^51
    const __mmask8 odd = _mm512_cmp_pd_mask(
        _mm512_sub_pd(sum, _mm512_mul_pd(two, _mm512_roundscale_pd(_mm512_mul_pd(sum, half), kFloor))), zero,
        _CMP_NEQ_OQ);
    __m512i h = _mm512_xor_si512(_mm512_mullo_epi64(_mm512_cvtpd_epi64(gx), k1),
                                 _mm512_mullo_epi64(_mm512_cvtpd_epi64(gy), k2));
    h = _mm512_xor_si512(h, _mm512_srli_epi64(h, 31));
    h = _mm512_mullo_epi64(h, k3);
    h = _mm512_xor_si512(h, _mm512_srli_epi64(h, 29));
    const __m512i bits = _mm512_and_si512(_mm512_srli_epi64(h, 32), _mm512_set1_epi64(0xFFFF));
    const __m512d grain = _mm512_mul_pd(_mm512_sub_pd(_mm512_mul_pd(_mm512_cvtepi64_pd(bits), scale), one), noise);
    __m256i ch[3];
    for (int c = 0; c < 3; ++c) {
      const __m512d v = _mm512_mul_pd(_mm512_add_pd(_mm512_mask_blend_pd(odd, base0[c], base1[c]), grain), light);
      ch[c] = _mm512_cvttpd_epi32(_mm512_add_pd(_mm512_min_pd(_mm512_max_pd(v, zero), top), half));
    }
    const __m256i bgr =
        _mm256_or_si256(_mm256_or_si256(ch[0], _mm256_slli_epi32(ch[1], 8)), _mm256_slli_epi32(ch[2], 16));
    std::uint8_t* o = out + 3 * u;
    const __m128i lo = _mm_shuffle_epi8(_mm256_castsi256_si128(bgr), pack);
    const __m128i hi = _mm_shuffle_epi8(_mm256_extracti128_si256(bgr, 1), pack);
    _mm_storel_epi64(reinterpret_cast<__m128i*>(o), lo);
    const int lo_last = _mm_extract_epi32(lo, 2);
    std::memcpy(o + 8, &lo_last, 4);
    _mm_storel_epi64(reinterpret_cast<__m128i*>(o + 12), hi);
    const int hi_last = _mm_extract_epi32(hi, 2);
    std::memcpy(o + 20, &hi_last, 4);
  }
  for (; u < n; ++u) floor_pixel(F, fx[u], fy[u], fs[u], z[u], out + 3 * u, cache);
}
#pragma GCC pop_options
#endif

FloorRowFn floor_row_fast() {
  static const FloorRowFn fn = [] {
#if HARMONAV_RENDER_AVX2
    if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl"))
      return &floor_row_avx512;
    if (__builtin_cpu_supports("avx2")) return &floor_row_avx2;
#endif
    return &floor_row_plain;
  }();
  return fn;
}

}  // namespace

void RenderParams::validate() const {
  require_non_negative(noise_std, "noise_std");
  require_positive(light_gain, "light_gain");
  require_in_range(light_variation, 0.0, 1.0, "light_variation");
  require_positive(light_period, "light_period");
  require_positive(max_range, "max_range");
  require_in_range(ambient, 0.0, 1.0, "ambient");
}

Renderer::Renderer(std::shared_ptr<const vision::CameraModel> camera, RenderParams params)
    : camera_(std::move(camera)), params_(params) {
  if (!camera_) throw ConfigError("camera", "missing");
  params_.validate();
  tables_ = tables_for(*camera_, params_.max_range);
  depth_.resize(static_cast<std::size_t>(camera_->width()) * camera_->height());
}

std::shared_ptr<const Renderer::Tables> Renderer::tables_for(const vision::CameraModel& camera, double max_range) {
  // A few cameras at a time (a study's robots); the oldest goes first.
  static std::mutex mutex;
  static std::vector<std::pair<std::string, std::shared_ptr<const Tables>>> cache;
  constexpr std::size_t kKept = 4;
  char range[32];
  std::snprintf(range, sizeof range, "|%.17g", max_range);
  const std::string key = camera.to_json(-1) + range;
  {
    std::lock_guard<std::mutex> hold(mutex);
    for (const auto& [k, t] : cache)
      if (k == key) return t;
  }
  std::shared_ptr<const Tables> t = build_tables(camera, max_range);  // outside the lock: other cameras go on
  std::lock_guard<std::mutex> hold(mutex);
  for (const auto& [k, other] : cache)
    if (k == key) return other;  // built meanwhile by another thread: the same tables
  if (cache.size() >= kKept) cache.erase(cache.begin());
  cache.emplace_back(key, t);
  return t;
}

std::shared_ptr<const Renderer::Tables> Renderer::build_tables(const vision::CameraModel& camera, double max_range) {
  auto tables = std::make_shared<Tables>();
  const int w = camera.width(), h = camera.height();
  std::vector<float>& ray = tables->ray;
  std::vector<float>& floor = tables->floor;
  ray.resize(static_cast<std::size_t>(w) * h * 3);
  floor.assign(static_cast<std::size_t>(w) * h * 3, std::numeric_limits<float>::quiet_NaN());
  const std::size_t plane = static_cast<std::size_t>(w) * h;
  const int spans = (w + kSpan - 1) / kSpan;
  tables->span_bounds.assign(static_cast<std::size_t>(spans) * h * 4, std::numeric_limits<float>::quiet_NaN());
  const Eigen::Vector3d c = camera.centre();
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const Eigen::Vector3d d = camera.ray({static_cast<double>(u), static_cast<double>(v)});
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      ray[i] = static_cast<float>(d.x());
      ray[plane + i] = static_cast<float>(d.y());
      ray[2 * plane + i] = static_cast<float>(d.z());
      if (d.z() < 0.0) {
        const double s = -c.z() / d.z();
        const double fx = c.x() + s * d.x(), fy = c.y() + s * d.y();
        if (fx * fx + fy * fy <= max_range * max_range) {
          floor[i] = static_cast<float>(fx);
          floor[plane + i] = static_cast<float>(fy);
          floor[2 * plane + i] = static_cast<float>(s);
        }
      }
    }
  for (int v = 0; v < h; ++v)
    for (int k = 0; k < spans; ++k) {
      float b[4] = {std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
                    std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity()};
      bool all = true;
      for (int u = k * kSpan; u < std::min(w, (k + 1) * kSpan); ++u) {
        const std::size_t i = static_cast<std::size_t>(v) * w + u;
        if (!(floor[2 * plane + i] == floor[2 * plane + i])) all = false;
        b[0] = std::min(b[0], floor[i]);
        b[1] = std::max(b[1], floor[i]);
        b[2] = std::min(b[2], floor[plane + i]);
        b[3] = std::max(b[3], floor[plane + i]);
      }
      if (all) std::copy(b, b + 4, tables->span_bounds.begin() + (static_cast<std::ptrdiff_t>(v) * spans + k) * 4);
    }
  // The horizontal field of view, for culling: the largest azimuth on the image border.
  double az = 0.0;
  bool forward = true;
  auto border = [&](int u, int v) {
    const Eigen::Vector3d d = camera.ray({static_cast<double>(u), static_cast<double>(v)});
    if (!(d.y() > 1e-6)) forward = false;
    az = std::max(az, std::atan2(std::abs(d.x()), d.y()));
  };
  for (int u = 0; u < w; ++u) {
    border(u, 0);
    border(u, h - 1);
  }
  for (int v = 0; v < h; ++v) {
    border(0, v);
    border(w - 1, v);
  }
  tables->max_azimuth = forward ? az + 0.02 : 4.0;
  return tables;
}

Colour Renderer::floor_colour(const FloorStyle& s, double x, double y) noexcept {
  return FloorTexture(s).at(x, y, 1.0);
}

bool Renderer::render(const World& world, const sim::Pose& pose, double t, cv::Mat& frame) noexcept {
  return draw<true>(world, pose, t, frame);
}

bool Renderer::render_reference(const World& world, const sim::Pose& pose, double t, cv::Mat& frame) noexcept {
  return draw<false>(world, pose, t, frame);
}

// kFast: floors without library calls, one texture colour per run of pixels in one cell, and the
// stripes' sign of a sine decided without std::sin and std::atan2 wherever it is certain (next to
// a stripe's edge the reference's own expression decides): the same bytes as kFast = false, the
// first implementation, kept for the tests and bench/nav/bench_render.
template <bool kFast>
bool Renderer::draw(const World& world, const sim::Pose& pose, double t, cv::Mat& frame) noexcept {
  const int w = camera_->width(), h = camera_->height();
  std::unique_lock<std::mutex> lock;
  try {
    lock = lock_.hold();
    frame.create(h, w, CV_8UC3);
  } catch (...) {
    return false;
  }
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.phi) || !std::isfinite(t)) {
    frame.setTo(cv::Scalar::all(0));
    return false;
  }
  const Eigen::Vector3d c = camera_->centre();
  const RobotFrame robot(pose);
  // The camera's lighting (RenderParams) and the world's (World::light), one on top of the other.
  const double light = params_.light_gain *
                       (1.0 + params_.light_variation * std::sin(2.0 * kPi * t / params_.light_period)) *
                       world.light.gain * (1.0 + world.light.variation * std::sin(2.0 * kPi * t / world.light.period));
  const Colour sky = world.sky;
  // Floor and sky.
  const FloorTexture floor(world.floor);
  const std::uint8_t sky0 = clamp8(sky[0] * light), sky1 = clamp8(sky[1] * light), sky2 = clamp8(sky[2] * light);
  const FloorFrame ff{robot, pose.x, pose.y, floor, light, {sky0, sky1, sky2}};
  const std::size_t plane = static_cast<std::size_t>(w) * h;
  const FloorRowFn row_fn = kFast ? floor_row_fast() : floor_row_reference;
  for (int v = 0; v < h; ++v) {
    const std::size_t i = static_cast<std::size_t>(v) * w;
    row_fn(ff, tables_->floor.data() + i, tables_->floor.data() + plane + i, tables_->floor.data() + 2 * plane + i,
           depth_.data() + i, frame.ptr<std::uint8_t>(v), w);
  }
  // Obstacles, each inside its projected bounding rectangle.
  const Eigen::Vector3d light_dir = Eigen::Vector3d(0.4, 0.5, 0.75).normalized();
  const Eigen::Vector2d light_h = robot.direction_to_robot(light_dir.x(), light_dir.y());
  const Eigen::Vector3d lr(light_h.x(), light_h.y(), light_dir.z());
  // Nearest first (by the nearest their outlines can come), so that farther ones find more of
  // their pixels already nearer (kFast: the skip below); equal distances keep the world's order.
  order_.clear();
  for (std::size_t i = 0; i < world.obstacles.size(); ++i) {
    const Obstacle& o = world.obstacles[i];
    const Eigen::Vector2d centre = robot.to_robot(o.position_at(t));
    const double br = o.bounding_radius(), horiz = (centre - c.head<2>()).norm();
    order_.push_back({kFast ? horiz - br : 0.0, i, centre, horiz, br});
  }
  std::stable_sort(order_.begin(), order_.end(), [](const auto& a, const auto& b) { return a.key < b.key; });
  for (const DrawOrder& entry : order_) {
    const Obstacle& o = world.obstacles[entry.index];
    const Eigen::Vector2d& centre = entry.centre;  // robot frame
    const double br = entry.bounding_radius, horiz = entry.horiz;
    if (horiz - br > params_.max_range) continue;
    if (centre.y() + br < c.y() - 1e-9) continue;  // wholly behind the camera
    const bool inside = horiz <= br;
    if (!inside) {  // outside the horizontal field of view
      const double azimuth = std::atan2(std::abs(centre.x() - c.x()), centre.y() - c.y());
      if (azimuth - std::asin(std::min(1.0, br / horiz)) > tables_->max_azimuth) continue;
    }
    // Bounding rectangle from points on the top and bottom outlines.
    int u0 = w, u1 = -1, v0 = h, v1 = -1;
    bool whole = inside;
    const double brp = br * 1.036;  // the 12-gon around the bounding circle
    static const std::array<Eigen::Vector2d, 12> corners = [] {
      std::array<Eigen::Vector2d, 12> u;
      for (int k = 0; k < 12; ++k) {
        const double a = 2.0 * kPi * k / 12;
        u[k] = {std::cos(a), std::sin(a)};
      }
      return u;
    }();
    for (int k = 0; k < 12 && !whole; ++k) {
      const Eigen::Vector2d off(brp * corners[k].x(), brp * corners[k].y());
      for (double z : {0.0, o.height}) {
        Eigen::Vector3d px;
        if (!camera_->project({centre.x() + off.x(), centre.y() + off.y(), z}, px)) {
          if (z == 0.0) whole = true;  // a base point cannot be seen: take the whole image
          if (z > 0.0) v0 = 0;         // above the camera: up to the top edge
          continue;
        }
        // (a point near the camera's plane projects far outside the image: clamped before the
        // conversion, which is undefined beyond an int's range; the rectangle is cut to the image)
        auto pixel_of = [](double v) { return static_cast<int>(std::clamp(v, -1e6, 1e6)); };
        u0 = std::min(u0, pixel_of(std::floor(px.x())) - 2);
        u1 = std::max(u1, pixel_of(std::ceil(px.x())) + 2);
        v0 = std::min(v0, pixel_of(std::floor(px.y())) - 2);
        v1 = std::max(v1, pixel_of(std::ceil(px.y())) + 2);
      }
    }
    if (whole) {
      u0 = 0;
      u1 = w - 1;
      v0 = 0;
      v1 = h - 1;
    }
    u0 = std::max(u0, 0);
    v0 = std::max(v0, 0);
    u1 = std::min(u1, w - 1);
    v1 = std::min(v1, h - 1);
    if (u0 > u1 || v0 > v1) continue;
    // Obstacle frame: the box's own axes (cylinders: the robot frame's), origin at its centre.
    const double yaw_r = o.yaw - (pose.phi - kPi / 2);  // box yaw seen in the robot frame
    const double cyw = std::cos(yaw_r), syw = std::sin(yaw_r);
    const double ox = c.x() - centre.x(), oy = c.y() - centre.y(), oz = c.z();
    const double lx = o.shape == Shape::box ? cyw * ox + syw * oy : ox;
    const double ly = o.shape == Shape::box ? -syw * ox + cyw * oy : oy;
    const double hx = 0.5 * o.size.x(), hy = 0.5 * o.size.y();
    if (o.shape == Shape::cylinder && ox * ox + oy * oy <= o.radius * o.radius && oz <= o.height) continue;
    const double beta = pose.phi - kPi / 2;  // the robot frame's x axis in the world, for the stripes
    const double c6b = std::cos(6.0 * beta), s6b = std::sin(6.0 * beta);
    const double cyl_margin = 1e-9 * (4.0 + std::abs(beta));
    // A box is missed by every ray whose floor point lies, with the camera, beyond one of the box's
    // faces (the segment from the camera to that point stays in the face's outer half-space): a hit,
    // if any, would lie behind the floor. 1 mm covers the float tables' rounding many times over.
    constexpr double kCull = 1e-3;
    const bool out_px = (lx > hx), out_nx = (lx < -hx), out_py = (ly > hy), out_ny = (ly < -hy);
    const bool box_cull = kFast && o.shape == Shape::box && (out_px || out_nx || out_py || out_ny);
    const float* floor_x = tables_->floor.data();
    const float* floor_y = floor_x + plane;
    const float* floor_s = floor_y + plane;
    const float* ray_x = tables_->ray.data();
    const float* ray_y = ray_x + plane;
    const float* ray_z = ray_y + plane;
    // Shading: Lambert with the light fixed in the world (lr: rotated into the robot frame), the stripes.
    auto shade = [&](const Eigen::Vector3d& normal, bool bright) {
      const double diffuse = std::max(0.0, normal.dot(lr));
      const double stripe = (bright ? 1.0 : 1.0 - o.stripes);
      const double k = light * (params_.ambient + (1.0 - params_.ambient) * diffuse) * stripe;
      return Colour{clamp8(o.colour[0] * k), clamp8(o.colour[1] * k), clamp8(o.colour[2] * k)};
    };
    // a box face's normal in the robot frame, from the axis and the sign of the face in the box's frame
    auto box_normal = [&](int axis, double sign) {
      Eigen::Vector3d nl = Eigen::Vector3d::Zero();
      nl[axis] = sign;
      return Eigen::Vector3d(cyw * nl.x() - syw * nl.y(), syw * nl.x() + cyw * nl.y(), nl.z());
    };
    // whether sin(6 * shade_coord) > 0 on a box face
    auto box_bright = [&](int axis, double hit, double dx, double dy) {
      const double px = lx + hit * dx, py = ly + hit * dy;
      const double shade_coord = (axis == 0 ? py : px) * 8.0;
      if constexpr (kFast) {
        bool known = false;
        const bool bright = sine_positive(6.0 * shade_coord, known);
        if (known) return bright;
      }
      return std::sin(6.0 * shade_coord) > 0.0;
    };
    // One pixel, every step written out (the reference's and the fast path's leftovers).
    auto pixel = [&](int u, int v, std::uint8_t* out) __attribute__((always_inline)) {
      const std::size_t idx = static_cast<std::size_t>(v) * w + u;
      if (box_cull && floor_s[idx] == floor_s[idx]) {
        const double qx = floor_x[idx] - centre.x(), qy = floor_y[idx] - centre.y();
        const double px = cyw * qx + syw * qy, py = -syw * qx + cyw * qy;
        if ((out_px && px > hx + kCull) || (out_nx && px < -hx - kCull) || (out_py && py > hy + kCull) ||
            (out_ny && py < -hy - kCull))
          return;
      }
      const double tx = ray_x[idx], ty = ray_y[idx], tz = ray_z[idx];
      double hit = std::numeric_limits<double>::infinity();
      Eigen::Vector3d normal = Eigen::Vector3d::Zero();
      double shade_coord = 0.0;
      bool side = false;  // a cylinder's side: its stripes follow the normal's angle
      int box_axis = -1;
      double box_dx = 0.0, box_dy = 0.0;
      if (o.shape == Shape::cylinder) {
        const double a = tx * tx + ty * ty;
        if (a < 1e-12) return;
        const double b = ox * tx + oy * ty;
        const double cc = ox * ox + oy * oy - o.radius * o.radius;
        const double disc = b * b - a * cc;
        if (disc < 0.0) return;
        const double s = (-b - std::sqrt(disc)) / a;
        if (s > 0.0) {
          const double z = oz + s * tz;
          if (z >= 0.0 && z <= o.height) {
            hit = s;
            normal = {(ox + s * tx) / o.radius, (oy + s * ty) / o.radius, 0.0};
            side = true;
            if constexpr (!kFast) shade_coord = std::atan2(normal.y(), normal.x()) + (pose.phi - kPi / 2);
          } else if (z > o.height && tz < 0.0) {
            const double st = (o.height - oz) / tz;
            const double px = ox + st * tx, py = oy + st * ty;
            if (st > 0.0 && px * px + py * py <= o.radius * o.radius) {
              hit = st;
              normal = {0.0, 0.0, 1.0};
            }
          }
        }
      } else {
        const double dx = cyw * tx + syw * ty, dy = -syw * tx + cyw * ty;
        double tmin = 0.0, tmax = std::numeric_limits<double>::infinity();
        int axis = -1;
        double sign = 0.0;
        const double o3[3] = {lx, ly, oz}, d3[3] = {dx, dy, tz}, lo3[3] = {-hx, -hy, 0.0}, hi3[3] = {hx, hy, o.height};
        bool miss = false;
        for (int k = 0; k < 3 && !miss; ++k) {
          if (std::abs(d3[k]) < 1e-12) {
            if (o3[k] < lo3[k] || o3[k] > hi3[k]) miss = true;
            continue;
          }
          double t0 = (lo3[k] - o3[k]) / d3[k], t1 = (hi3[k] - o3[k]) / d3[k];
          double sgn = -1.0;
          if (t0 > t1) {
            std::swap(t0, t1);
            sgn = 1.0;
          }
          if (t0 > tmin) {
            tmin = t0;
            axis = k;
            sign = sgn;
          }
          tmax = std::min(tmax, t1);
          if (tmin > tmax) miss = true;
        }
        if (miss || axis < 0) return;
        hit = tmin;
        normal = box_normal(axis, sign);
        box_axis = axis;
        box_dx = dx;
        box_dy = dy;
        if constexpr (!kFast) {
          const double px = lx + hit * dx, py = ly + hit * dy;
          shade_coord = (axis == 0 ? py : px) * 8.0;
        }
      }
      if (!(hit < depth_[idx])) return;
      depth_[idx] = static_cast<float>(hit);
      bool bright;  // sin(6 * shade_coord) > 0
      if constexpr (kFast) {
        if (side) {
          // the sign of sin(6 (phi_n + beta)), phi_n the normal's angle: Im(n^6 e^(6 i beta)), n = nx + i ny
          const double nx = normal.x(), ny = normal.y();
          const double x2 = nx * nx - ny * ny, y2 = 2.0 * nx * ny;
          const double x3 = x2 * nx - y2 * ny, y3 = x2 * ny + y2 * nx;
          const double x6 = x3 * x3 - y3 * y3, y6 = 2.0 * x3 * y3;
          const double im = x6 * s6b + y6 * c6b;
          const double r2 = nx * nx + ny * ny;
          bright = im > 0.0;
          if (!(std::abs(im) > cyl_margin * (r2 * r2 * r2)))
            bright = std::sin(6.0 * (std::atan2(ny, nx) + (pose.phi - kPi / 2))) > 0.0;
        } else if (box_axis >= 0) {
          bright = box_bright(box_axis, hit, box_dx, box_dy);
        } else {
          bright = false;  // the top: sin(0)
        }
      } else {
        bright = std::sin(6.0 * shade_coord) > 0.0;
      }
      put(out + 3 * u, shade(normal, bright));
    };
#if HARMONAV_RENDER_AVX2
    // Four pixels at a time: the rays' hits by the scalar code's operations (the same values), and
    // only the pixels drawn (a hit nearer than the depth so far) go on.
    if (kFast && cpu_has_avx2()) {
      Colour face[3][2][2];  // a box's faces (axis, sign > 0), dark and bright
      if (o.shape == Shape::box)
        for (int axis = 0; axis < 3; ++axis)
          for (int pos = 0; pos < 2; ++pos)
            for (int bright = 0; bright < 2; ++bright)
              face[axis][pos][bright] = shade(box_normal(axis, pos ? 1.0 : -1.0), bright != 0);
      const CylinderRays cyl{
          ox,
          oy,
          oz,
          ox * ox + oy * oy - o.radius * o.radius,
          o.height,
          o.radius * o.radius,
          o.radius,
          lr.x(),
          lr.y(),
          light,
          params_.ambient,
          1.0 - params_.ambient,
          1.0 - o.stripes,
          c6b,
          s6b,
          cyl_margin,
          {static_cast<double>(o.colour[0]), static_cast<double>(o.colour[1]), static_cast<double>(o.colour[2])},
          shade(Eigen::Vector3d(0.0, 0.0, 1.0), false)};
      const BoxRays box{cyw,
                        syw,
                        {-hx - lx, -hy - ly, 0.0 - oz},
                        {hx - lx, hy - ly, o.height - oz},
                        box_cull,
                        centre.x(),
                        centre.y(),
                        hx + kCull,
                        -hx - kCull,
                        hy + kCull,
                        -hy - kCull,
                        {out_px, out_nx, out_py, out_ny},
                        floor_x,
                        floor_y,
                        floor_s};
      const int spans = (w + kSpan - 1) / kSpan;
      // The nearest any point of the obstacle can be along a ray: a hit lies at least horiz - r from
      // the camera across the floor, and a ray's parameter is its length (unit rays, to a float's
      // rounding: 1e-6 to spare). A pixel whose depth is at most that keeps what it shows.
      const double nearest = (horiz - br) * (1.0 - 1e-6);
      float nearest_f = static_cast<float>(nearest);
      if (static_cast<double>(nearest_f) > nearest) nearest_f = std::nextafter(nearest_f, -1.0f);
      const __m128 nearest4 = _mm_set1_ps(nearest > 0.0 ? nearest_f : -1.0f);
      // whether every floor point of a run lies beyond one of the faces the camera is beyond (the
      // run's bounds turned into the box's frame, with a micrometre to spare for the rounding)
      auto span_culled = [&](int v, int k) {
        const float* b = tables_->span_bounds.data() + (static_cast<std::size_t>(v) * spans + k) * 4;
        if (!(b[0] == b[0])) return false;
        const double qx0 = b[0] - centre.x(), qx1 = b[1] - centre.x(), qy0 = b[2] - centre.y(), qy1 = b[3] - centre.y();
        const double px_min = std::min(cyw * qx0, cyw * qx1) + std::min(syw * qy0, syw * qy1) - 1e-6;
        const double px_max = std::max(cyw * qx0, cyw * qx1) + std::max(syw * qy0, syw * qy1) + 1e-6;
        const double py_min = std::min(-syw * qx0, -syw * qx1) + std::min(cyw * qy0, cyw * qy1) - 1e-6;
        const double py_max = std::max(-syw * qx0, -syw * qx1) + std::max(cyw * qy0, cyw * qy1) + 1e-6;
        return (out_px && px_min > hx + kCull) || (out_nx && px_max < -hx - kCull) || (out_py && py_min > hy + kCull) ||
               (out_ny && py_max < -hy - kCull);
      };
      for (int v = v0; v <= v1; ++v) {
        std::uint8_t* out = frame.ptr<std::uint8_t>(v);
        int u = u0;
        for (; u + 3 <= u1; u += 4) {
          if (box_cull && u % kSpan == 0 && u + kSpan - 1 <= u1 && span_culled(v, u / kSpan)) {
            u += kSpan - 4;  // the whole run
            continue;
          }
          const std::size_t idx = static_cast<std::size_t>(v) * w + u;
          // Four pixels with something nearer than any point of the obstacle can be: none drawn.
          if (_mm_movemask_ps(_mm_cmple_ps(_mm_loadu_ps(depth_.data() + idx), nearest4)) == 0xF) continue;
          if (o.shape == Shape::cylinder) {
            for (int m = cylinder_draw4(cyl, ray_x + idx, ray_y + idx, ray_z + idx, depth_.data() + idx, out + 3 * u);
                 m; m &= m - 1)
              pixel(u + __builtin_ctz(static_cast<unsigned>(m)), v, out);
          } else {
            BoxHits4 bh;
            box_drawn4(box, idx, ray_x + idx, ray_y + idx, ray_z + idx, depth_.data() + idx, bh);
            for (int j = 0; j < 4; ++j) {
              if (bh.scalar >> j & 1) {
                pixel(u + j, v, out);
              } else if (bh.drawn >> j & 1) {
                const int axis = static_cast<int>(bh.axis[j]);
                depth_[idx + j] = static_cast<float>(bh.hit[j]);
                put(out + 3 * (u + j),
                    face[axis][bh.sign[j] > 0.0][box_bright(axis, bh.hit[j], bh.dx[j], bh.dy[j]) ? 1 : 0]);
              }
            }
          }
        }
        for (; u <= u1; ++u) pixel(u, v, out);
      }
      continue;
    }
#endif
    for (int v = v0; v <= v1; ++v) {
      std::uint8_t* out = frame.ptr<std::uint8_t>(v);
      for (int u = u0; u <= u1; ++u) pixel(u, v, out);
    }
  }
  // Sensor noise (triangular distribution with the requested standard deviation).
  const double noise_std = std::hypot(params_.noise_std, world.light.noise);
  if (noise_std > 0.0) {
    Rng rng = Rng::stream(params_.seed, frame_count_);
    const double scale = noise_std * std::sqrt(6.0);
    for (int v = 0; v < h; ++v) {
      std::uint8_t* out = frame.ptr<std::uint8_t>(v);
      for (int k = 0; k < 3 * w; k += 2) {
        const std::uint64_t bits = rng();
        for (int q = 0; q < 2 && k + q < 3 * w; ++q) {
          const auto a = static_cast<double>((bits >> (32 * q)) & 0xFFFF) / 65535.0;
          const auto b = static_cast<double>((bits >> (32 * q + 16)) & 0xFFFF) / 65535.0;
          out[k + q] = clamp8(out[k + q] + (a + b - 1.0) * scale);
        }
      }
    }
  }
  ++frame_count_;
  return true;
}

}  // namespace harmonav::nav
