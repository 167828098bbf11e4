// Tests of harmonav::vision::FloorAppearance's fast path (bins by multiplication, separable
// neighbourhood sums, the binary median by counting, the gradient where it is needed): the same
// binary images as a straightforward implementation of the model, written here, on rendered
// frames of random worlds and on synthetic images, over several looks of learning.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "harmonav/nav/render.hpp"
#include "harmonav/nav/world.hpp"
#include "harmonav/rng.hpp"
#include "harmonav/vision/camera.hpp"
#include "harmonav/vision/floor_appearance.hpp"

using namespace harmonav;
using harmonav::vision::FloorAppearance;
using harmonav::vision::FloorAppearanceParams;

namespace {

// The model as its documentation states it, with no shortcut: divisions, the 27 neighbours summed
// one by one, OpenCV's Sobel over the whole image and OpenCV's median filter.
class Reference {
 public:
  explicit Reference(FloorAppearanceParams p) : p_(p) {
    const std::size_t n = static_cast<std::size_t>(p.brightness_bins) * p.chroma_bins * p.chroma_bins;
    hist_.assign(n, 0.0);
    smooth_.assign(n, 0.0);
    sharp_hist_.assign(n, 0.0);
    sharp_smooth_.assign(n, 0.0);
  }
  int learn(const cv::Mat& image, bool only_floor) {
    cv::Mat img, edges, grey;
    prepare(image, img, edges, grey);
    cv::Mat raw;
    if (image.channels() == 1)
      cv::cvtColor(image, raw, cv::COLOR_GRAY2BGR);
    else
      raw = image;
    cv::Mat use = cv::Mat::zeros(img.size(), CV_8UC1);
    use(region(img.size())).setTo(255);
    std::vector<double> fresh(hist_.size(), 0.0), fresh_sharp(hist_.size(), 0.0);
    double count = 0.0;
    for (int y = 0; y < img.rows; ++y)
      for (int x = 0; x < img.cols; ++x) {
        if (!use.at<std::uint8_t>(y, x) || edges.at<std::uint8_t>(y, x)) continue;
        const int k = bin(img.at<cv::Vec3b>(y, x));
        if (only_floor && total_ > 0.0 && smooth_[static_cast<std::size_t>(k)] < p_.min_share) continue;
        fresh[static_cast<std::size_t>(k)] += 1.0;
        fresh_sharp[static_cast<std::size_t>(bin(raw.at<cv::Vec3b>(y, x)))] += 1.0;
        count += 1.0;
      }
    if (count <= 0.0) return 0;
    const double was = total_;
    update(hist_, smooth_, fresh, count, was);
    update(sharp_hist_, sharp_smooth_, fresh_sharp, count, was);
    total_ = was <= 0.0 ? count : 1.0;
    return static_cast<int>(count);
  }
  cv::Mat classify(const cv::Mat& image) const {
    cv::Mat img, edges, grey;
    prepare(image, img, edges, grey);
    cv::Mat out(img.size(), CV_8UC1, cv::Scalar(0));
    if (total_ <= 0.0) return out;
    for (int y = 0; y < img.rows; ++y)
      for (int x = 0; x < img.cols; ++x)
        out.at<std::uint8_t>(y, x) =
            smooth_[static_cast<std::size_t>(bin(img.at<cv::Vec3b>(y, x)))] >= p_.min_share ? 255 : 0;
    // The far floor (the top sharp_rows share of the rows): also floor by the unblurred colour.
    const int sharp_end = static_cast<int>(std::lround(img.rows * p_.sharp_rows));
    for (int y = 0; y < std::min(img.rows, sharp_end); ++y)
      for (int x = 0; x < img.cols; ++x)
        if (sharp_smooth_[static_cast<std::size_t>(bin(raw_pixel(image, x, y)))] >= p_.min_share)
          out.at<std::uint8_t>(y, x) = 255;
    if (p_.edge_threshold > 0.0 && p_.edge_gap > 0) {
      cv::Mat gx, gy;
      cv::Sobel(grey, gx, CV_16S, 1, 0, 3, 1.0, 0.0, cv::BORDER_REPLICATE);
      cv::Sobel(grey, gy, CV_16S, 0, 1, 3, 1.0, 0.0, cv::BORDER_REPLICATE);
      const cv::Mat base = out.clone();
      const int w = img.cols, h = img.rows, gap = p_.edge_gap;
      auto floor_at = [&](int x, int y) { return x >= 0 && y >= 0 && x < w && y < h && base.at<std::uint8_t>(y, x); };
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          if (!edges.at<std::uint8_t>(y, x) || out.at<std::uint8_t>(y, x)) continue;
          const int ax = gx.at<std::int16_t>(y, x), ay = gy.at<std::int16_t>(y, x);
          const int mx = std::abs(ax), my = std::abs(ay);
          int dx = 1, dy = 0;
          if (mx * 5 > my * 12) {
          } else if (my * 5 > mx * 12) {
            dx = 0;
            dy = 1;
          } else {
            dy = (ax > 0) == (ay > 0) ? 1 : -1;
          }
          int k1 = 1, k2 = 1;
          while (k1 <= gap && !floor_at(x + k1 * dx, y + k1 * dy)) ++k1;
          if (k1 > gap) continue;
          while (k1 + k2 - 1 <= gap && !floor_at(x - k2 * dx, y - k2 * dy)) ++k2;
          if (k1 + k2 - 1 <= gap) out.at<std::uint8_t>(y, x) = 255;
        }
    }
    if (p_.median_kernel > 1) cv::medianBlur(out, out, p_.median_kernel);
    return out;
  }

 private:
  cv::Rect region(cv::Size s) const {
    const int h = std::max(1, static_cast<int>(std::lround(s.height * p_.region_height)));
    const int w = std::max(1, static_cast<int>(std::lround(s.width * p_.region_width)));
    return {(s.width - w) / 2, s.height - h, w, h};
  }
  void prepare(const cv::Mat& image, cv::Mat& img, cv::Mat& edges, cv::Mat& grey) const {
    if (p_.blur_kernel > 1)
      cv::GaussianBlur(image, img, cv::Size(p_.blur_kernel, p_.blur_kernel), 0.0);
    else
      img = image;
    edges = cv::Mat::zeros(img.size(), CV_8UC1);
    grey.create(img.size(), CV_8UC1);
    for (int y = 0; y < img.rows; ++y)
      for (int x = 0; x < img.cols; ++x) {
        const cv::Vec3b q = img.at<cv::Vec3b>(y, x);
        grey.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>((q[0] + q[1] + q[2]) / 3);
      }
    if (p_.edge_threshold <= 0.0) return;
    cv::Mat spread;
    cv::morphologyEx(grey, spread, cv::MORPH_GRADIENT, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)),
                     cv::Point(-1, -1), 1, cv::BORDER_REPLICATE);
    cv::compare(spread, p_.edge_threshold, edges, cv::CMP_GT);
  }
  // The new look's counts into `hist` (update_rate of the whole after the first), the 27
  // neighbours' sums as shares into `smooth`.
  void update(std::vector<double>& hist, std::vector<double>& smooth, const std::vector<double>& fresh, double count,
              double was) const {
    if (was <= 0.0) {
      hist = fresh;
    } else {
      for (std::size_t k = 0; k < hist.size(); ++k) {  // a bin of min_share keeps it
        const double before = hist[k] / was;
        hist[k] = (1.0 - p_.update_rate) * before + p_.update_rate * fresh[k] / count;
        if (before >= p_.min_share) hist[k] = std::max(hist[k], p_.min_share);
      }
    }
    const double total = was <= 0.0 ? count : 1.0;
    const int nb = p_.brightness_bins, nc = p_.chroma_bins;
    for (int ib = 0; ib < nb; ++ib)
      for (int ir = 0; ir < nc; ++ir)
        for (int ig = 0; ig < nc; ++ig) {
          double s = 0.0;
          for (int db = -1; db <= 1; ++db)
            for (int dr = -1; dr <= 1; ++dr)
              for (int dg = -1; dg <= 1; ++dg) {
                const int b = ib + db, r = ir + dr, g = ig + dg;
                if (b < 0 || r < 0 || g < 0 || b >= nb || r >= nc || g >= nc) continue;
                s += hist[static_cast<std::size_t>((b * nc + r) * nc + g)];
              }
          smooth[static_cast<std::size_t>((ib * nc + ir) * nc + ig)] = s / total;
        }
  }
  static cv::Vec3b raw_pixel(const cv::Mat& image, int x, int y) {
    if (image.channels() == 1) {
      const std::uint8_t v = image.at<std::uint8_t>(y, x);
      return {v, v, v};
    }
    return image.at<cv::Vec3b>(y, x);
  }
  int bin(const cv::Vec3b& q) const {
    const int b = q[0], g = q[1], r = q[2], sum = b + g + r, nb = p_.brightness_bins, nc = p_.chroma_bins;
    const int ib = std::min(nb - 1, sum * nb / 768);
    const int ir = sum > 0 ? std::min(nc - 1, r * nc / sum) : nc / 3;
    const int ig = sum > 0 ? std::min(nc - 1, g * nc / sum) : nc / 3;
    return (ib * nc + ir) * nc + ig;
  }
  FloorAppearanceParams p_;
  std::vector<double> hist_, smooth_, sharp_hist_, sharp_smooth_;
  double total_{0.0};
};

cv::Mat rendered(Rng& rng, const std::shared_ptr<const vision::CameraModel>& cam, double tile) {
  nav::World w;
  w.floor.tile = tile;
  w.floor.noise = rng.uniform(0.0, 15.0);
  w.floor.colour = {200, 200, 200};
  w.floor.colour2 = {static_cast<std::uint8_t>(rng.uniform(0.0, 1.0) < 0.5 ? 40 : 150), 90, 60};
  for (int k = 0; k < 12; ++k) {
    nav::Obstacle o;
    o.shape = rng.uniform(0.0, 1.0) < 0.5 ? nav::Shape::box : nav::Shape::cylinder;
    const double a = rng.uniform(-1.0, 1.0), d = rng.uniform(0.6, 4.0);
    o.position = {d * std::cos(a), d * std::sin(a)};
    o.radius = rng.uniform(0.05, 0.4);
    o.size = {rng.uniform(0.1, 1.0), rng.uniform(0.1, 1.0)};
    o.height = rng.uniform(0.1, 1.0);
    o.colour = {static_cast<std::uint8_t>(rng.uniform(0.0, 255.0)), static_cast<std::uint8_t>(rng.uniform(0.0, 255.0)),
                static_cast<std::uint8_t>(rng.uniform(0.0, 255.0))};
    w.obstacles.push_back(o);
  }
  nav::Renderer r(cam);
  cv::Mat frame;
  EXPECT_TRUE(r.render(w, sim::Pose{0.0, 0.0, rng.uniform(-0.3, 0.3)}, 0.0, frame));
  return frame;
}

cv::Mat synthetic(Rng& rng, int width, int height) {
  cv::Mat img(height, width, CV_8UC3);
  cv::randu(img, cv::Scalar(0, 0, 0), cv::Scalar(256, 256, 256));
  if (rng.uniform(0.0, 1.0) < 0.7) {  // blocks of few colours over the noise (edges, flat areas)
    for (int k = 0; k < 40; ++k) {
      const cv::Point a(static_cast<int>(rng.uniform(0.0, width)), static_cast<int>(rng.uniform(0.0, height)));
      const cv::Point b =
          a + cv::Point(static_cast<int>(rng.uniform(2.0, 60.0)), static_cast<int>(rng.uniform(2.0, 60.0)));
      const double v = rng.uniform(0.0, 255.0);
      cv::rectangle(img, a, b, cv::Scalar(v, rng.uniform(0.0, 1.0) < 0.5 ? v : 255 - v, v), cv::FILLED);
    }
    // The floor in front: black, near white (the top brightness bins), or a colour; slightly noisy.
    const cv::Scalar floors[3] = {{0, 0, 0}, {246, 249, 252}, {200, 60, 120}};
    cv::Mat floor(height - height * 3 / 4, width, CV_8UC3, floors[static_cast<int>(rng.uniform(0.0, 2.999))]);
    cv::Mat noise(floor.size(), CV_8UC3);
    cv::randu(noise, cv::Scalar(0, 0, 0), cv::Scalar(6, 6, 6));
    floor += noise;
    floor.copyTo(img(cv::Rect(0, height * 3 / 4, width, floor.rows)));
  }
  return img;
}

void expect_same_binary(const cv::Mat& a, const cv::Mat& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  ASSERT_EQ(a.type(), b.type()) << what;
  EXPECT_EQ(cv::countNonZero(a != b), 0) << what;
}

}  // namespace

TEST(FloorAppearanceFast, BinsByMultiplicationAreTheDivisionsForEveryPixel) {
  // Every (sum, numerator) the bins meet: r, g <= sum <= 765, chroma_bins up to 256.
  for (int nc : {1, 7, 32, 255, 256})
    for (int sum = 1; sum <= 765; ++sum) {
      const std::uint64_t m = (std::uint64_t{1} << 32) / static_cast<std::uint64_t>(sum) + 1;
      for (int v = 0; v <= std::min(sum, 255); ++v)
        ASSERT_EQ(static_cast<int>((static_cast<std::uint64_t>(v * nc) * m) >> 32), v * nc / sum)
            << "v " << v << " nc " << nc << " sum " << sum;
    }
}

TEST(FloorAppearanceFast, TheReferenceImplementationsBinaryOnRenderedFrames) {
  Rng rng(20261221);
  auto cam = std::make_shared<vision::PinholeCamera>(vision::PinholeParams{});
  for (int world = 0; world < 6; ++world) {
    FloorAppearanceParams p;
    if (world % 3 == 1) p.median_kernel = 3;
    if (world % 3 == 2) p.edge_threshold = 0.0;
    p.sharp_rows = std::array<double, 3>{0.3, 0.0, 1.0}[static_cast<std::size_t>(world / 2)];
    FloorAppearance fast(p);
    Reference ref(p);
    for (int look = 0; look < 4; ++look) {
      const cv::Mat frame = rendered(rng, cam, world % 2 ? 0.1 : 0.5);
      cv::Mat binary;
      const int n = fast.learn_and_classify(frame, look > 0, binary);
      EXPECT_EQ(n, ref.learn(frame, look > 0)) << "world " << world << " look " << look;
      expect_same_binary(binary, ref.classify(frame),
                         "world " + std::to_string(world) + " look " + std::to_string(look));
      cv::Mat again;
      fast.classify(frame, again);
      expect_same_binary(again, binary, "classify after learn_and_classify");
    }
  }
}

TEST(FloorAppearanceFast, TheReferenceImplementationsBinaryOnSyntheticImages) {
  Rng rng(4711);
  for (int k = 0; k < 12; ++k) {
    FloorAppearanceParams p;
    p.median_kernel = std::array<int, 4>{0, 3, 5, 7}[static_cast<std::size_t>(k % 4)];
    p.brightness_bins = k % 3 == 0 ? 7 : 24;
    p.chroma_bins = k % 3 == 1 ? 64 : 32;
    p.blur_kernel = k % 2 ? 0 : 5;
    p.sharp_rows = std::array<double, 3>{0.3, 1.0, 0.0}[static_cast<std::size_t>(k % 3)];
    FloorAppearance fast(p);
    Reference ref(p);
    const int w = 40 + 37 * (k % 5), h = 30 + 23 * (k % 4);
    for (int look = 0; look < (k % 4 == 3 ? 14 : 3); ++look) {  // 14: colours fall to min_share
      const cv::Mat img = synthetic(rng, w, h);
      EXPECT_EQ(fast.learn(img, cv::Mat(), look > 0), ref.learn(img, look > 0)) << k;
      cv::Mat binary;
      fast.classify(img, binary);
      expect_same_binary(binary, ref.classify(img), "image " + std::to_string(k) + " look " + std::to_string(look));
    }
  }
}

TEST(FloorAppearanceFast, NothingLearnedReadsNoFloor) {
  FloorAppearance fast;
  Rng rng(7);
  cv::Mat binary;
  fast.classify(synthetic(rng, 64, 48), binary);
  EXPECT_EQ(cv::countNonZero(binary), 0);
}
