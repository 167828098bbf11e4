// Tests of harmonav::vision: Algorithm 2, the camera models and the planner.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <opencv2/imgproc.hpp>
#include <tuple>
#include <utility>
#include <vector>

#include "floor_appearance_rows.hpp"
#include "harmonav/error.hpp"
#include "harmonav/nav/render.hpp"
#include "harmonav/nav/world.hpp"
#include "harmonav/vision/camera.hpp"
#include "harmonav/vision/pipeline.hpp"
#include "harmonav/vision/planner.hpp"
#include "pipeline_rows.hpp"
#include "vision_support.hpp"

using namespace harmonav;
using namespace harmonav::vision;

namespace {
constexpr double kPi = 3.14159265358979323846;

std::shared_ptr<PinholeCamera> pinhole(double k1 = 0.0) {
  PinholeParams p = PinholeParams::from_fov(320, 240, 90.0 * kPi / 180, 0.5, 0.6);
  p.k1 = k1;
  p.k2 = -0.3 * k1;
  p.p1 = 0.001 * (k1 != 0.0);
  return std::make_shared<PinholeCamera>(p);
}
}  // namespace

TEST(Pipeline, UniformBrightFloorIsFreeAndUniformDarkIsNot) {
  Pipeline p;
  cv::Mat bright(120, 160, CV_8UC3, cv::Scalar(180, 185, 190)), dark(120, 160, CV_8UC3, cv::Scalar(40, 30, 120));
  cv::Mat b;
  ASSERT_EQ(p.run(bright, b), PipelineStatus::ok);
  EXPECT_EQ(cv::countNonZero(b), b.rows * b.cols);
  ASSERT_EQ(p.run(dark, b), PipelineStatus::ok);
  EXPECT_EQ(cv::countNonZero(b), 0);
}

TEST(Pipeline, SplitsTwoClassesWithOtsu) {
  cv::Mat img(100, 100, CV_8UC1, cv::Scalar(190));
  cv::rectangle(img, cv::Rect(40, 10, 20, 50), cv::Scalar(50), cv::FILLED);
  Pipeline p;
  PipelineStages s;
  ASSERT_EQ(p.run(img, s), PipelineStatus::ok);
  EXPECT_FALSE(s.single_class);
  EXPECT_GT(s.threshold, 60);
  EXPECT_LT(s.threshold, 180);
  EXPECT_EQ(s.binary.at<std::uint8_t>(30, 50), 0);
  EXPECT_EQ(s.binary.at<std::uint8_t>(80, 10), 255);
  EXPECT_EQ(s.binary.type(), CV_8UC1);
}

TEST(Pipeline, ReportsBadFrames) {
  Pipeline p;
  cv::Mat b;
  EXPECT_EQ(p.run(cv::Mat(), b), PipelineStatus::empty_image);
  EXPECT_EQ(p.run(cv::Mat(10, 10, CV_32FC1, cv::Scalar(0)), b), PipelineStatus::bad_type);
  EXPECT_EQ(p.run(cv::Mat(10, 10, CV_8UC4, cv::Scalar(0)), b), PipelineStatus::bad_channels);
  PipelineParams bad;
  bad.blur_kernel = 4;
  EXPECT_THROW(Pipeline{bad}, ConfigError);
  bad = {};
  bad.contrast_gain = std::nan("");
  EXPECT_THROW(Pipeline{bad}, ConfigError);
}

TEST(Pipeline, GeometricMeanOfAWindowByHand) {
  cv::Mat img(5, 5, CV_8UC1, cv::Scalar(100));
  img.at<std::uint8_t>(2, 2) = 0;
  cv::Mat out;
  geometric_mean_filter(img, out, 3);
  // (1 + 100)^(8/9) * (1 + 0)^(1/9) - 1 at the centre
  EXPECT_EQ(out.at<std::uint8_t>(2, 2), static_cast<int>(std::lround(std::pow(101.0, 8.0 / 9.0) - 1.0)));
  EXPECT_EQ(out.at<std::uint8_t>(0, 4), 100);
}

TEST(Pipeline, LinearContrastTable) {
  const cv::Mat lut = contrast_table(1.5, 128.0);
  EXPECT_EQ(lut.at<std::uint8_t>(128), 128);
  EXPECT_EQ(lut.at<std::uint8_t>(0), 0);
  EXPECT_EQ(lut.at<std::uint8_t>(255), 255);
  EXPECT_EQ(lut.at<std::uint8_t>(140), 146);
}

// ------------------------------------------------------------------ the stages against OpenCV, the one-pass path
// against the stages

namespace {

cv::Mat random_image(cv::RNG& rng, int rows, int cols, int type) {
  cv::Mat m(rows, cols, type);
  rng.fill(m, cv::RNG::UNIFORM, 0, 256);
  return m;
}

bool same(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::countNonZero(a != b) == 0;
}

using test::geometric_mean_by_hand;

}  // namespace

TEST(PipelineStages, GreyIsOpenCVsForEveryColour) {
  // every 8-bit BGR colour once, on rows of odd and even widths
  cv::Mat all(4096, 4096, CV_8UC3);
  for (int r = 0; r < 4096; ++r)
    for (int c = 0; c < 4096; ++c) {
      const int v = r * 4096 + c;
      all.at<cv::Vec3b>(r, c) = cv::Vec3b(v & 255, (v >> 8) & 255, (v >> 16) & 255);
    }
  cv::Mat ours, theirs;
  to_grey(all, ours);
  cv::cvtColor(all, theirs, cv::COLOR_BGR2GRAY);
  EXPECT_TRUE(same(ours, theirs));
  cv::RNG rng(3);
  for (int cols : {1, 2, 7, 9, 10, 17, 33, 641}) {
    const cv::Mat img = random_image(rng, 5, cols, CV_8UC3);
    to_grey(img, ours);
    cv::cvtColor(img, theirs, cv::COLOR_BGR2GRAY);
    EXPECT_TRUE(same(ours, theirs)) << cols;
  }
}

TEST(PipelineStages, BinomialBlurIsOpenCVsGaussianBlur) {
  // grey and BGR (the floor appearance model's blur), down to one row or column
  cv::RNG rng(4);
  for (int trial = 0; trial < 600; ++trial) {
    const int rows = 1 + rng.uniform(0, 40), cols = 1 + rng.uniform(0, 90);
    const int type = trial % 2 ? CV_8UC3 : CV_8UC1;
    const cv::Mat img = random_image(rng, rows, cols, type);
    for (int k : {3, 5}) {
      cv::Mat ours, theirs;
      gaussian_blur(img, ours, k, 0.0);
      cv::GaussianBlur(img, theirs, cv::Size(k, k), 0.0, 0.0, cv::BORDER_REFLECT_101);
      ASSERT_EQ(ours.type(), type);
      EXPECT_TRUE(same(ours.reshape(1), theirs.reshape(1)))
          << rows << " x " << cols << " x " << img.channels() << ", kernel " << k;
    }
  }
}

TEST(ImagePlanner, ACellIsFreeOnlyIfEveryOneOfItsPixelsIs) {
  // One pixel not free, anywhere in a cell (cells of 8, 4 and 5 pixels), and that cell alone is
  // not free; a pixel of another level than 255 counts as not free too.
  cv::RNG rng(31);
  for (const auto [w, h, columns] : {std::tuple{640, 480, 80}, std::tuple{320, 240, 80}, std::tuple{320, 240, 64}}) {
    const auto cam =
        std::make_shared<PinholeCamera>(PinholeParams::from_fov(w, h, 90.0 * kPi / 180, 0.5, 34.0 * kPi / 180));
    PlannerParams pp;
    pp.grid_columns = columns;
    ImagePlanner planner(cam, pp);
    const cv::Mat all_free(h, w, CV_8U, cv::Scalar(255));
    ImagePath path;
    planner.plan(all_free, {0.0, 3.0}, path);
    const cv::Mat reference = planner.free_cells().clone();
    // the footprint fits the image: on an all-free frame seen square on, the clear cells are as
    // symmetric as the camera
    cv::Mat mirrored;
    cv::flip(planner.clear_cells(), mirrored, 1);
    ASSERT_EQ(cv::countNonZero(planner.clear_cells() != mirrored), 0) << w << " x " << h;
    ASSERT_GT(cv::countNonZero(planner.clear_cells()), 0);
    const int cell = w / columns;
    for (int trial = 0; trial < 60; ++trial) {
      const int i = rng.uniform(0, reference.rows), j = rng.uniform(0, reference.cols);
      if (!reference.at<std::uint8_t>(i, j)) continue;  // a cell whose centre misses the floor
      const int v = h - reference.rows * cell + i * cell + rng.uniform(0, cell);
      const int u = (w - reference.cols * cell) / 2 + j * cell + rng.uniform(0, cell);
      cv::Mat binary = all_free.clone();
      binary.at<std::uint8_t>(v, u) = static_cast<std::uint8_t>(trial % 3 ? 0 : 254);
      planner.plan(binary, {0.0, 3.0}, path);
      cv::Mat expected = reference.clone();
      expected.at<std::uint8_t>(i, j) = 0;
      ASSERT_EQ(cv::countNonZero(planner.free_cells() != expected), 0)
          << w << " x " << h << ", pixel (" << u << ", " << v << "), cell (" << i << ", " << j << ")";
    }
  }
}

TEST(FloorAppearanceRows, EdgeRowIsOpenCVsMorphologicalGradientAboveTheThreshold) {
  cv::RNG rng(14);
  for (int trial = 0; trial < 400; ++trial) {
    const int rows = 1 + rng.uniform(0, 30), cols = 1 + rng.uniform(0, 80);
    cv::Mat grey = random_image(rng, rows, cols, CV_8UC1);
    if (trial % 3 == 0) cv::GaussianBlur(grey, grey, cv::Size(5, 5), 2.0);  // small spreads too
    const double threshold = trial % 4 == 0 ? rng.uniform(0, 60) : rng.uniform(0.0, 60.0);
    cv::Mat spread, theirs;
    cv::morphologyEx(grey, spread, cv::MORPH_GRADIENT, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)),
                     cv::Point(-1, -1), 1, cv::BORDER_REPLICATE);
    cv::compare(spread, threshold, theirs, cv::CMP_GT);
    cv::Mat ours(rows, cols, CV_8U);
    std::vector<std::uint8_t> work(2 * cols + 4);
    for (int y = 0; y < rows; ++y)
      appearance_rows::edge_row(grey.ptr<std::uint8_t>(std::max(y - 1, 0)), grey.ptr<std::uint8_t>(y),
                                grey.ptr<std::uint8_t>(std::min(y + 1, rows - 1)), cols,
                                static_cast<int>(std::floor(threshold)), work.data(), ours.ptr<std::uint8_t>(y));
    ASSERT_TRUE(same(ours, theirs)) << rows << " x " << cols << ", threshold " << threshold;
  }
}

TEST(PipelineStages, GeometricMeanIsTheSpecifiedArithmetic) {
  cv::RNG rng(5);
  for (int trial = 0; trial < 100; ++trial) {
    const int rows = 1 + rng.uniform(0, 30), cols = 1 + rng.uniform(0, 70);
    const cv::Mat img = random_image(rng, rows, cols, CV_8UC1);
    cv::Mat ours;
    geometric_mean_filter(img, ours, 3);
    EXPECT_TRUE(same(ours, geometric_mean_by_hand(img))) << rows << " x " << cols;
  }
}

TEST(PipelineStages, WindowSumLevelsAreExpsForEveryFloat) {
  // The rows find step 5's level from the window's sum of logs without exp: for every float
  // from below the first step to beyond the last (and a sample of the rest of [0, 64]), the
  // same level as cv::exp (over whole arrays, its vectorised path), minus one, rounded. The
  // sums go through the row functions (plain and vectorised) as logs 0, 0, a, 0, 0, 0, 0, 0, 0, 0, b,
  // ... in the row above: every window sums to one of them exactly, and each block of eight
  // outputs holds one of them only (the vectorised rows decide per block how to find them).
  const vision::rows::SumLevels& t = vision::rows::sum_levels();
  ASSERT_TRUE(t.valid);
  ASSERT_FALSE(t.buckets.empty());
  const std::vector<const vision::rows::Kernels*> kernels = vision::rows::supported();
  auto bits = [](float x) {
    std::int32_t b;
    std::memcpy(&b, &x, sizeof b);
    return b;
  };
  const std::int32_t top = bits(64.0f), margin = 1 << 21;
  ASSERT_GT(t.low, margin);
  ASSERT_LT(t.high + margin, top);
  constexpr int kChunk = 4096, kCols = 8 * kChunk;
  cv::Mat s(1, kChunk, CV_32F), m(1, kChunk, CV_32F);
  std::vector<float> above(kCols, 0.0f), zeros(kCols, 0.0f), work(2 * kCols + 2);
  std::vector<std::uint8_t> out(kCols);
  std::vector<int> expected(kChunk, 0);
  long long checked = 0;
  const auto check = [&](std::int32_t from, std::int32_t stride) {
    for (int i = 0; i < kChunk; ++i) {
      const std::int32_t b = from + i * stride;
      std::memcpy(&s.at<float>(i), &b, sizeof b);
      above[8 * i + 2] = s.at<float>(i);
    }
    cv::exp(s * (1.0f / 9.0f), m);
    for (int i = 0; i < kChunk; ++i) {
      const float x = std::nearbyint(m.at<float>(i) - 1.0f);
      expected[i] = x <= 0.0f ? 0 : (x >= 255.0f ? 255 : static_cast<int>(x));
      ASSERT_EQ(t.level(from + i * stride), expected[i])
          << "sum " << s.at<float>(i) << " (bits " << from + i * stride << ")";
    }
    for (std::size_t version = 0; version < kernels.size(); ++version) {
      const vision::rows::Kernels* k = kernels[version];
      if (version == 0 && checked % 16 != 0) continue;  // the plain rows are t.level(), checked above
      int hist[vision::rows::kHistograms][256] = {{0}};
      k->geometric_mean_row3(above.data(), zeros.data(), zeros.data(), kCols, work.data(), out.data(), hist);
      for (int i = 0; i < kChunk; ++i)
        for (int j = 0; j < 8; ++j)
          ASSERT_EQ(out[8 * i + j], j >= 1 && j <= 3 ? expected[i] : 0)
              << "sum " << s.at<float>(i) << ", version " << version << ", output " << j;
    }
    ++checked;
  };
  for (std::int32_t b = t.low - margin; b <= t.high + margin; b += kChunk) check(b, 1);
  for (std::int32_t b = 0; b + kChunk * 4099 <= top; b += kChunk * 4099) check(b, 4099);
  EXPECT_GT(checked * kChunk, (t.high - t.low) + 2LL * margin);
  // windows of nine equal pixels k have level k
  float table[256];
  for (int k = 0; k < 256; ++k) table[k] = static_cast<float>(std::log1p(static_cast<double>(k)));
  for (int k = 0; k < 256; ++k) {
    const float v = table[k] + table[k] + table[k];
    EXPECT_EQ(t.level(bits(v + v + v)), k);
  }
}

TEST(PipelineStages, GeometricMeanIsTheSpecifiedArithmeticOnEdgeValues) {
  // Windows of levels near 0 and 255, of two or three values, of nearly equal values (sums
  // near the steps), on widths across the vectorised blocks and their tails.
  cv::RNG rng(9);
  const std::vector<std::vector<int>> palettes = {
      {0, 1, 254, 255}, {0, 1, 2, 3}, {252, 253, 254, 255}, {0, 255}, {127, 128}, {40, 41, 42}, {0}, {255}};
  int trial = 0;
  for (int cols : {1, 2, 3, 5, 8, 31, 32, 33, 63, 64, 65, 97, 640}) {
    for (const auto& palette : palettes) {
      const int rows = 1 + rng.uniform(0, 9);
      cv::Mat img(rows, cols, CV_8UC1);
      for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c)
          img.at<std::uint8_t>(r, c) = static_cast<std::uint8_t>(palette[rng.uniform(0, (int)palette.size())]);
      cv::Mat ours;
      geometric_mean_filter(img, ours, 3);
      EXPECT_TRUE(same(ours, geometric_mean_by_hand(img))) << rows << " x " << cols << ", palette " << palette[0];
      ++trial;
    }
  }
  // smooth random images: every level, sums everywhere between the steps
  for (int k = 0; k < 40; ++k) {
    cv::Mat img = random_image(rng, 1 + rng.uniform(0, 80), 1 + rng.uniform(0, 200), CV_8UC1);
    if (k % 2) cv::GaussianBlur(img, img, cv::Size(9, 9), 4.0);
    cv::Mat ours;
    geometric_mean_filter(img, ours, 3);
    EXPECT_TRUE(same(ours, geometric_mean_by_hand(img))) << img.rows << " x " << img.cols;
  }
  EXPECT_EQ(trial, 13 * 8);
}

TEST(Pipeline, TheOnePassPathGivesTheStagesImages) {
  // run(image, binary) takes the one-pass path for these settings; run(image, stages) runs the
  // stage functions one after the other: the same binary image, pixel for pixel.
  std::vector<PipelineParams> settings = test::varied_pipeline_settings();
  settings.emplace_back();
  settings.back().min_class_separation = 200.0;  // Otsu finds one class: the fixed threshold decides
  cv::RNG rng(6);
  std::vector<cv::Mat> images;
  for (int k = 0; k < 12; ++k) {
    const int rows = 1 + rng.uniform(0, 60), cols = 1 + rng.uniform(0, 120);
    cv::Mat img = random_image(rng, rows, cols, k % 3 ? CV_8UC3 : CV_8UC1);
    if (k % 2) cv::GaussianBlur(img, img, cv::Size(7, 7), 3.0);  // smoother, like a camera frame
    images.push_back(img);
  }
  cv::Mat scene(480, 640, CV_8UC3, cv::Scalar(170, 180, 190));  // floor, obstacles, sky
  cv::rectangle(scene, cv::Rect(0, 0, 640, 150), cv::Scalar(60, 55, 50), cv::FILLED);
  cv::circle(scene, cv::Point(200, 300), 60, cv::Scalar(40, 40, 160), cv::FILLED);
  cv::rectangle(scene, cv::Rect(420, 200, 90, 200), cv::Scalar(30, 140, 60), cv::FILLED);
  cv::Mat noise(scene.size(), CV_8UC3);
  rng.fill(noise, cv::RNG::NORMAL, 0, 6);
  scene += noise;
  images.push_back(scene);
  for (std::size_t p = 0; p < settings.size(); ++p) {
    Pipeline fused(settings[p]), stages(settings[p]);
    for (std::size_t i = 0; i < images.size(); ++i) {
      cv::Mat binary;
      PipelineStages st;
      ASSERT_EQ(fused.run(images[i], binary), PipelineStatus::ok);
      ASSERT_EQ(stages.run(images[i], st), PipelineStatus::ok);
      EXPECT_TRUE(same(binary, st.binary))
          << "settings " << p << ", image " << i << " (" << images[i].rows << " x " << images[i].cols << ")";
      EXPECT_EQ(fused.last_free_side(), st.free_side);
    }
  }
}

TEST(Pipeline, RenderedViewsGiveTheWrittenOutArithmetic) {
  // Camera-like frames: BARN scenes and example worlds seen by the simulated camera from their
  // starts and turned, at two sizes. Step 5 of the stages against the arithmetic written out on
  // the stages' own contrast image, and the one-pass path against the stages.
  const std::string data = std::string(HARMONAV_SOURCE_DIR) + "/python/harmonav/data/";
  int frames = 0;
  for (const std::string world_file : {"barn/barn_007.json", "barn/barn_123.json", "barn/barn_271.json",
                                       "worlds/environment_1.json", "worlds/design_test_1.json"}) {
    const nav::World world = nav::load_world(data + world_file);
    for (const auto [w, h] : {std::pair{640, 480}, std::pair{320, 240}}) {
      auto cam =
          std::make_shared<PinholeCamera>(PinholeParams::from_fov(w, h, 90.0 * kPi / 180, 0.5, 34.0 * kPi / 180));
      nav::Renderer renderer(cam);
      for (const double turn : {0.0, 0.6}) {
        sim::Pose pose = world.start;
        pose.phi += turn;
        cv::Mat frame, binary;
        ASSERT_TRUE(renderer.render(world, pose, 0.0, frame)) << world_file;
        Pipeline fused, stages;
        PipelineStages st;
        ASSERT_EQ(fused.run(frame, binary), PipelineStatus::ok);
        ASSERT_EQ(stages.run(frame, st), PipelineStatus::ok);
        EXPECT_TRUE(same(st.geometric_mean, geometric_mean_by_hand(st.contrast))) << world_file << ", " << w;
        EXPECT_TRUE(same(binary, st.binary)) << world_file << ", " << w;
        EXPECT_GT(cv::countNonZero(binary), 0) << world_file << ", " << w;
        ++frames;
      }
    }
  }
  EXPECT_EQ(frames, 20);
}

TEST(PipelineStages, VectorisedRowsGiveThePlainRowsValues) {
  // Every vectorised version this CPU runs (none without AVX2: then this checks nothing new).
  const std::vector<const vision::rows::Kernels*> versions = vision::rows::supported();
  const vision::rows::Kernels& a = vision::rows::plain();
  cv::RNG rng(8);
  float values[256];
  std::uint8_t planes[1024];
  for (int k = 0; k < 256; ++k) values[k] = static_cast<float>(std::log1p(255 - k));
  vision::rows::table_planes(values, planes);
  const vision::rows::Table table{values, planes};
  for (std::size_t version = 1; version < versions.size(); ++version) {
    const vision::rows::Kernels& b = *versions[version];
    for (int cols : {1, 2, 3, 7, 8, 9, 10, 15, 16, 17, 31, 33, 64, 100, 641}) {
      std::vector<std::uint8_t> bgr(3 * cols + 16), g(5 * cols), o1(cols), o2(cols);
      std::vector<std::uint16_t> v1(cols + 4), v2(cols + 4);
      std::vector<float> l1(3 * cols), l2(3 * cols), w1(2 * cols + 2), w2(2 * cols + 2);
      for (int trial = 0; trial < 20; ++trial) {
        for (auto& x : bgr) x = static_cast<std::uint8_t>(rng.uniform(0, 256));
        for (auto& x : g) x = static_cast<std::uint8_t>(trial % 2 ? 255 - rng.uniform(0, 4) : rng.uniform(0, 256));
        a.grey(bgr.data(), o1.data(), cols);
        b.grey(bgr.data(), o2.data(), cols);
        EXPECT_EQ(o1, o2) << "grey, " << cols;
        {
          int c1[vision::rows::kHistograms][256] = {{0}}, c2[vision::rows::kHistograms][256] = {{0}};
          std::vector<std::uint8_t> o3(cols);
          std::vector<float> t1(cols), t2(cols);
          a.grey_and_count(bgr.data(), o3.data(), cols, &g[0], c1, &g[cols], &table, t1.data());
          b.grey_and_count(bgr.data(), o2.data(), cols, &g[0], c2, &g[cols], &table, t2.data());
          for (int k = 0; k < cols; ++k) ASSERT_EQ(t1[k], values[g[cols + k]]) << "grey and lookup, " << cols;
          EXPECT_EQ(t2, t1) << "grey and lookup, " << cols;
          EXPECT_EQ(o3, o1) << "grey and count, " << cols;
          EXPECT_EQ(o2, o1) << "grey and count, " << cols;
          for (int i = 0; i < 256; ++i) {
            int n1 = 0, n2 = 0, n = 0;
            for (int k = 0; k < vision::rows::kHistograms; ++k) n1 += c1[k][i], n2 += c2[k][i];
            for (int k = 0; k < cols; ++k) n += g[k] == i;
            ASSERT_EQ(n1, n) << "grey and count, level " << i << ", " << cols;
            ASSERT_EQ(n2, n) << "grey and count, level " << i << ", " << cols;
          }
        }
        for (int kernel : {3, 5}) {
          const std::uint8_t* rows[5] = {&g[0], &g[cols], &g[2 * cols], &g[3 * cols], &g[4 * cols]};
          a.blur_columns(rows, kernel, v1.data() + 2, cols);
          b.blur_columns(rows, kernel, v2.data() + 2, cols);
          EXPECT_EQ(v1, v2) << "blur columns, " << kernel << ", " << cols;
          a.blur_row(v1.data() + 2, kernel, o1.data(), cols);
          b.blur_row(v1.data() + 2, kernel, o2.data(), cols);
          EXPECT_EQ(o1, o2) << "blur row, " << kernel << ", " << cols;
          // an interleaved three-channel row of cols / 3 pixels, its taps 3 values apart
          std::vector<std::uint16_t> v3(cols + 12);
          for (int k = 0; k < cols + 12; ++k) v3[k] = static_cast<std::uint16_t>(rng.uniform(0, 16 * 255 + 1));
          if (kernel == 3)
            for (auto& x : v3) x = static_cast<std::uint16_t>(x / 4);
          a.blur_row3(v3.data() + 6, kernel, o1.data(), cols);
          b.blur_row3(v3.data() + 6, kernel, o2.data(), cols);
          EXPECT_EQ(o1, o2) << "blur row of three channels, " << kernel << ", " << cols;
          const int h = kernel / 2;
          for (int k = 0; k < cols; ++k) {
            int sum = 0;
            for (int i = -h; i <= h; ++i)
              sum += (kernel == 5 ? std::array{1, 4, 6, 4, 1}[i + 2] : std::array{1, 2, 1, 0, 0}[i + 1]) *
                     v3[6 + k + 3 * i];
            ASSERT_EQ(o1[k], (sum + (kernel == 5 ? 128 : 8)) >> (kernel == 5 ? 8 : 4))
                << "blur row of three channels, " << k;
          }
        }
        for (int r = 0; r < 3; ++r) {
          a.table_row(&g[r * cols], table, &l1[r * cols], cols);
          b.table_row(&g[r * cols], table, &l2[r * cols], cols);
        }
        EXPECT_EQ(l1, l2) << "table, " << cols;
        int h1[vision::rows::kHistograms][256] = {{0}}, h2[vision::rows::kHistograms][256] = {{0}};
        a.geometric_mean_row3(&l1[0], &l1[cols], &l1[2 * cols], cols, w1.data(), o1.data(), h1);
        b.geometric_mean_row3(&l1[0], &l1[cols], &l1[2 * cols], cols, w2.data(), o2.data(), h2);
        EXPECT_EQ(o1, o2) << "geometric mean, " << cols;
        for (int k = 0; k < vision::rows::kHistograms; ++k)
          for (int i = 0; i < 256; ++i) ASSERT_EQ(h1[k][i], h2[k][i]) << "histogram, " << cols;
      }
    }
  }
}

TEST(FloorAngleCamera, EndPointsOfEquations21And22) {
  FloorAngleParams p;
  FloorAngleCamera cam(p);
  Eigen::Vector2d f;
  ASSERT_TRUE(cam.image_to_floor({0.5 * (p.width - 1), p.height_px - 0.5}, f));  // bottom edge, centre
  EXPECT_NEAR(f.y(), p.blind_distance, 1e-12);
  EXPECT_NEAR(f.x(), 0.0, 1e-12);
  ASSERT_TRUE(cam.image_to_floor({0.5 * (p.width - 1), -0.5}, f));  // top edge
  EXPECT_NEAR(f.y(), p.blind_distance + p.view_depth, 1e-9);
  ASSERT_TRUE(cam.image_to_floor({p.width - 0.5, p.height_px - 0.5}, f));  // bottom right corner
  EXPECT_NEAR(f.x(), p.lateral_reach, 1e-12);
  EXPECT_NEAR(cam.alpha(), std::atan(p.height / p.blind_distance), 1e-15);
}

TEST(Cameras, RoundTripsToANanometre) {
  std::vector<std::shared_ptr<CameraModel>> cams = {std::make_shared<FloorAngleCamera>(FloorAngleParams{}), pinhole(),
                                                    pinhole(0.05)};
  for (const auto& cam : cams) {
    int checked = 0;
    for (double v = 0; v < cam->height(); v += 7.3)
      for (double u = 0; u < cam->width(); u += 9.1) {
        Eigen::Vector2d f, px, f2;
        if (!cam->image_to_floor({u, v}, f)) continue;
        ASSERT_TRUE(cam->floor_to_image(f, px)) << cam->describe();
        ASSERT_TRUE(cam->image_to_floor(px, f2));
        EXPECT_NEAR((f - f2).norm(), 0.0, 1e-9) << cam->describe() << " at " << u << ", " << v;
        EXPECT_NEAR((px - Eigen::Vector2d(u, v)).norm(), 0.0, 1e-6);
        ++checked;
      }
    EXPECT_GT(checked, 500) << cam->describe();
  }
}

TEST(Cameras, RayMeetsTheFloorWhereImageToFloorSays) {
  auto cam = pinhole(0.05);
  Eigen::Vector2d f;
  ASSERT_TRUE(cam->image_to_floor({100.0, 200.0}, f));
  const Eigen::Vector3d d = cam->ray({100.0, 200.0});
  const Eigen::Vector3d c = cam->centre();
  const double t = -c.z() / d.z();
  EXPECT_NEAR((c + t * d).head<2>().x(), f.x(), 1e-9);
  EXPECT_NEAR((c + t * d).head<2>().y(), f.y(), 1e-9);
  FloorAngleCamera fa(FloorAngleParams{});
  ASSERT_TRUE(fa.image_to_floor({30.0, 100.0}, f));
  const Eigen::Vector3d d2 = fa.ray({30.0, 100.0});
  const double t2 = -fa.centre().z() / d2.z();
  EXPECT_NEAR((fa.centre() + t2 * d2).x(), f.x(), 1e-9);
  EXPECT_NEAR((fa.centre() + t2 * d2).y(), f.y(), 1e-9);
}

TEST(Cameras, FilesRoundTripAndBadFilesNameTheField) {
  auto cam = pinhole(0.05);
  auto back = camera_from_json(cam->to_json());
  EXPECT_EQ(back->to_json(), cam->to_json());
  try {
    camera_from_json(R"({"format": "harmonav.camera", "version": 1, "model": "floor_angles", "height": -1,
                         "blind_distance": 0.4, "view_depth": 2, "lateral_reach": 0.4, "width": 10, "height_px": 10})");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "height");
  }
  EXPECT_THROW(camera_from_json("{not json"), ConfigError);
  EXPECT_THROW(camera_from_json(R"({"format": "harmonav.camera", "version": 1, "model": "fisheye"})"), ConfigError);
}

namespace {
// A binary view with free floor everywhere except the given floor discs (centre x, y, radius).
cv::Mat floor_view(const CameraModel& cam, const std::vector<Eigen::Vector3d>& discs) {
  cv::Mat b(cam.height(), cam.width(), CV_8UC1, cv::Scalar(255));
  for (int v = 0; v < cam.height(); ++v)
    for (int u = 0; u < cam.width(); ++u) {
      Eigen::Vector2d f;
      if (!cam.image_to_floor({static_cast<double>(u), static_cast<double>(v)}, f)) {
        b.at<std::uint8_t>(v, u) = 0;
        continue;
      }
      for (const auto& d : discs)
        if ((f - d.head<2>()).norm() < d.z()) b.at<std::uint8_t>(v, u) = 0;
    }
  return b;
}
}  // namespace

TEST(ImagePlanner, KeepsTheHalfWidthClearAndGoesAround) {
  auto cam = pinhole();
  ImagePlanner planner(cam);
  const cv::Mat b = floor_view(*cam, {{0.0, 1.2, 0.25}});
  ImagePath path;
  ASSERT_EQ(planner.plan(b, {0.0, 10.0}, path), PlanStatus::ok);
  ASSERT_GE(path.floor.size(), 3u);
  for (const auto& f : path.floor) {
    if (f.norm() < 1e-12) continue;
    EXPECT_GE((f - Eigen::Vector2d(0.0, 1.2)).norm() - 0.25, planner.params().half_width - 0.02);
  }
  for (std::size_t i = 1; i < path.pixels.size(); ++i) {
    EXPECT_LE(std::abs(path.pixels[i].x() - path.pixels[i - 1].x()), 1);
    EXPECT_LE(std::abs(path.pixels[i].y() - path.pixels[i - 1].y()), 1);
    EXPECT_EQ(b.at<std::uint8_t>(path.pixels[i].y(), path.pixels[i].x()), 255);
  }
  EXPECT_GT(path.floor.back().y(), 2.0);
}

TEST(ImagePlanner, NoPathOnAWallAndErrorsForBadInput) {
  auto cam = pinhole();
  ImagePlanner planner(cam);
  cv::Mat wall(cam->height(), cam->width(), CV_8UC1, cv::Scalar(0));
  ImagePath path;
  EXPECT_EQ(planner.plan(wall, {0.0, 5.0}, path), PlanStatus::no_path);
  EXPECT_TRUE(path.floor.empty());
  EXPECT_EQ(planner.plan(cv::Mat(10, 10, CV_8UC1), {0.0, 5.0}, path), PlanStatus::bad_image);
  EXPECT_EQ(planner.plan(floor_view(*cam, {}), {std::nan(""), 5.0}, path), PlanStatus::bad_goal);
}

TEST(ImagePlanner, MirroredImageGivesMirroredPath) {
  auto cam = pinhole();
  ImagePlanner planner(cam);
  const cv::Mat b = floor_view(*cam, {{0.3, 1.3, 0.2}, {-0.9, 2.0, 0.3}});
  cv::Mat m;
  cv::flip(b, m, 1);
  ImagePath p1, p2;
  ASSERT_EQ(planner.plan(b, {0.4, 6.0}, p1), PlanStatus::ok);
  ASSERT_EQ(planner.plan(m, {-0.4, 6.0}, p2), PlanStatus::ok);
  ASSERT_EQ(p1.waypoints.size(), p2.waypoints.size());
  for (std::size_t i = 0; i < p1.waypoints.size(); ++i) {
    EXPECT_NEAR(p1.waypoints[i].x(), cam->width() - 1 - p2.waypoints[i].x(), 1e-6);
    EXPECT_NEAR(p1.waypoints[i].y(), p2.waypoints[i].y(), 1e-9);
  }
}

TEST(FloorAppearanceRows, EveryColourInTheBinOfItsDivisionsPlainAndVectorised) {
  // All 2^24 colours, 4096 to a row, against random floor bits (a wrong bin reads the wrong bit
  // for about half the bins), for bin counts of the settings' range.
  std::vector<std::uint8_t> row(3 * 4096);
  std::vector<std::uint8_t> plain(4096), vec(4096);
  std::uint32_t state = 12345u;
  auto next = [&state] { return state = state * 1664525u + 1013904223u; };
  for (const auto [nb, nc] : {std::pair{24, 48}, std::pair{7, 32}, std::pair{256, 256}, std::pair{1, 1}}) {
    const std::size_t n = static_cast<std::size_t>(nb) * nc * nc;
    std::vector<std::uint32_t> bits((n + 31) / 32);
    for (auto& b : bits) b = next();
    const appearance_rows::Bins bins{nb, nc, bits.data()};
    long wrong = 0, checked = 0;
    for (int hi = 0; hi < 4096; ++hi) {
      for (int lo = 0; lo < 4096; ++lo) {
        const int c = hi * 4096 + lo;
        row[3 * lo] = static_cast<std::uint8_t>(c & 255);
        row[3 * lo + 1] = static_cast<std::uint8_t>(c >> 8 & 255);
        row[3 * lo + 2] = static_cast<std::uint8_t>(c >> 16);
      }
      const bool or_into = hi % 2 == 1;
      for (int x = 0; x < 4096; ++x) plain[x] = vec[x] = static_cast<std::uint8_t>(or_into && x % 3 == 0 ? 255 : 0);
      appearance_rows::floor_row_plain(row.data(), 4096, bins, plain.data(), or_into);
      const bool vectorised = appearance_rows::floor_row_vectorised(row.data(), 4096, bins, vec.data(), or_into);
      for (int x = 0; x < 4096; ++x) {
        const int k = appearance_rows::bin_of(row[3 * x], row[3 * x + 1], row[3 * x + 2], nb, nc);
        const std::uint8_t want =
            static_cast<std::uint8_t>((or_into && x % 3 == 0) || (bits[k >> 5] >> (k & 31) & 1u) ? 255 : 0);
        if ((plain[x] != want || (vectorised && vec[x] != want)) && wrong == 0)
          ADD_FAILURE() << "first wrong: B G R " << int(row[3 * x]) << " " << int(row[3 * x + 1]) << " "
                        << int(row[3 * x + 2]);
        wrong += plain[x] != want;
        if (vectorised) wrong += vec[x] != want;
        ++checked;
      }
    }
    EXPECT_EQ(wrong, 0) << nb << " x " << nc << " x " << nc << " bins, " << checked << " pixels";
  }
}
