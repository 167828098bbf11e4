// harmonav::vision: a floor appearance model, beyond the paper's Algorithm 2 (which
// reads a pixel's brightness against one threshold): the floor's colour and
// brightness are learned from a reference region just in front of the robot, where
// the floor is known to be clear, as a histogram over (brightness, chromaticity);
// a pixel is floor when its bin (and its neighbours) holds enough of the learned
// floor (appearance-based obstacle detection). Patterned floors are learned with all
// their tiles; obstacles as bright as the floor but of another hue are told apart.
// Edges (pixels whose brightness varies across their 3 x 3 window, such as the blurred
// border between a light and a dark tile) are not learned, since their mixed colours are
// no tile's: a grey wall must not read as floor because the border of black and white
// tiles passes through its grey. An edge pixel of no learned colour reads as floor only
// where floor lies on both sides of it across the edge within a short gap, as at the
// border between two tiles (an obstacle's outline has the obstacle on one side).
// Far floor: the blur mixes tiles that lie farther away than a few pixels into colours that
// are no tile's, so in the top `sharp_rows` share of the image (the far floor) a pixel is also
// floor when its unblurred colour is of the floor learned unblurred (a second histogram, from
// the same reference pixels).
// A bin learned with at least min_share of its own keeps that share through later looks: looks
// from one place with one tile in the reference region must not make the other tiles obstacles.
// Not thread-safe: one model per navigation.
#pragma once

#include <algorithm>
#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace harmonav::vision {

struct FloorAppearanceParams {
  int brightness_bins{24};  //!< bins of (R + G + B) / 3 over [0, 256)
  //! Bins of each of r = R / (R + G + B) and g = G / (R + G + B) over [0, 1]; 48 rather than 32:
  //! a grey wall in shade next to a near-grey dark tile lay one bin of 32 off it, within the
  //! neighbourhood read as floor (docs/navigation.md, "Floor appearance").
  int chroma_bins{48};
  int blur_kernel{5};  //!< odd Gaussian kernel applied first [px]; 0: none
  //! A pixel is floor when the learned floor's share in its bin and the bins next to it reaches
  //! this [-] (of all learned pixels).
  double min_share{0.002};
  double region_height{1.0 / 6.0};  //!< reference region: the bottom share of the image's rows [-]
  double region_width{0.6};         //!< ... its middle share of the columns [-]
  //! Weight of a new look's reference pixels against what was learned before (slow changes of light;
  //! a bin learned with min_share keeps it) [-].
  double update_rate{0.3};
  int median_kernel{5};  //!< odd median filter of the binary image [px] (speckle); 0 or 1: none
  //! A pixel whose brightness ((R + G + B) / 3, after the blur) spans more than this over its 3 x 3
  //! window is an edge: not learned, and of no learned colour floor only within an edge_gap [grey
  //! levels]; 0: off (every pixel learned and read by its own colour).
  double edge_threshold{24.0};
  //! An edge pixel of no learned colour is floor when the run of non-floor pixels through it, across
  //! the edge (along the brightness gradient), is at most this long with floor at both ends [px].
  int edge_gap{5};
  //! The top share of the image's rows (the far floor, where tiles span few pixels and the blur mixes
  //! them into colours that are no tile's) in which a pixel is also floor when its unblurred colour is
  //! of the floor learned unblurred [-]; 0: off (only the blurred colour is read).
  double sharp_rows{0.3};
  void validate() const;  //!< throws ConfigError naming the field
};

class FloorAppearance {
 public:
  explicit FloorAppearance(FloorAppearanceParams params = {});  //!< throws ConfigError
  const FloorAppearanceParams& params() const noexcept { return params_; }
  //! The reference region of an image of this size (the bottom rows, the middle columns).
  cv::Rect region(cv::Size size) const noexcept;
  //! Learns the floor from `mask`'s non-zero pixels of `image` (8-bit, 1 or 3 channels BGR); an
  //! empty mask: the reference region. `only_floor`: keep only pixels that already read as floor
  //! (after the first learning: an obstacle that comes into the region is not learned as floor).
  //! Returns the pixels learned. Throws ConfigError for a bad image.
  int learn(const cv::Mat& image, const cv::Mat& mask = cv::Mat(), bool only_floor = false);
  bool learned() const noexcept { return blurred_.total > 0.0; }
  //! The binary image: floor 255, everything else 0 (all 0 before anything is learned). Throws
  //! ConfigError for a bad image. Const, but it keeps its working images between calls: one model
  //! is not to be used by two threads at once (a copy has its own; the Python binding holds the GIL).
  void classify(const cv::Mat& image, cv::Mat& binary) const;
  //! learn(image, mask, only_floor) then classify(image, binary), preparing the image once (an
  //! empty mask: the reference region). Returns the pixels learned. Throws ConfigError for a bad image.
  int learn_and_classify(const cv::Mat& image, bool only_floor, cv::Mat& binary, const cv::Mat& mask = cv::Mat());
  //! The learned floor's share in `bin`'s neighbourhood, per bin (bins in brightness, r, g order).
  double share(int brightness_bin, int r_bin, int g_bin) const noexcept;
  void reset() noexcept;

 private:
  // `raw`: the image as 3 channels; returns it blurred (the same Mat without a blur)
  cv::Mat prepare(const cv::Mat& image, cv::Mat& raw) const;
  int sharp_end(int rows) const noexcept;  // rows [0, sharp_end) are also read unblurred
  // 255 on edges (all 0 with edge_threshold 0); `grey`: the brightness (R + G + B) / 3
  void find_edges(const cv::Mat& img, cv::Mat& edges, cv::Mat& grey) const;
  int learn_prepared(const cv::Mat& img, const cv::Mat& raw, const cv::Mat& edges, const cv::Mat& mask,
                     bool only_floor);
  void classify_prepared(const cv::Mat& img, const cv::Mat& raw, const cv::Mat& edges, const cv::Mat& grey,
                         cv::Mat& binary) const;
  // The bin of a pixel (brightness, r, g). r * nc / sum without a division: exact for numerators
  // below 2^16 and sums below 2^10 with the multiplier floor(2^32 / sum) + 1 (a test checks all).
  int bin_of(const cv::Vec3b& p) const noexcept {
    const int sum = p[0] + p[1] + p[2];
    const int nc = params_.chroma_bins;
    const int ib = brightness_bin_[static_cast<std::size_t>(sum)];
    int ir = nc / 3, ig = nc / 3;  // black: grey's chromaticity
    if (sum > 0) {
      const std::uint64_t m = reciprocal_[static_cast<std::size_t>(sum)];
      ir = std::min(nc - 1, static_cast<int>((static_cast<std::uint64_t>(p[2] * nc) * m) >> 32));
      ig = std::min(nc - 1, static_cast<int>((static_cast<std::uint64_t>(p[1] * nc) * m) >> 32));
    }
    return (ib * nc + ir) * nc + ig;
  }
  // The bins a histogram has held anything in, as index ranges [lo, hi] per axis (brightness, r,
  // g); empty while lo > hi. Only grows: outside it the counts, sums and floor flags are all 0.
  struct BinBox {
    int lo[3]{1 << 30, 1 << 30, 1 << 30}, hi[3]{-1, -1, -1};
    bool empty() const noexcept { return hi[0] < lo[0]; }
  };
  // A histogram over the bins, with what a look adds to it.
  struct Histogram {
    std::vector<double> counts, shares;  // learned counts; their neighbourhood sums, as shares
    std::vector<std::uint8_t> floor;     // per bin: 255 when its share reaches min_share
    std::vector<std::uint32_t> bits;     // the same flags as bits: bin k's is bit k % 32 of bits[k / 32]
    double total{0.0};
    BinBox box;                 // of counts
    std::vector<double> fresh;  // a look's counts, kept between calls (all 0 there): a model learns
                                // every look, and a buffer of this size would be faulted in afresh
    std::vector<int> touched;   // the bins of fresh this look counted in
    void clear(std::size_t n);
    void add(int k) {
      if (fresh[static_cast<std::size_t>(k)] == 0.0) touched.push_back(k);
      fresh[static_cast<std::size_t>(k)] += 1.0;
    }
  };
  void widen(BinBox& box, int k) const noexcept;
  // A look's `count` pixels in h.fresh weighed into h.counts, the shares and floor flags updated,
  // h.fresh cleared.
  void update(Histogram& h, double count);
  // h.counts' neighbourhood sums as shares of h.total into h.shares, floor or not per bin into
  // h.floor; computed within h.box widened by one bin (outside it every sum is 0).
  void smooth(Histogram& h);
  FloorAppearanceParams params_;
  Histogram blurred_;                         // of the reference pixels blurred
  Histogram sharp_;                           // of the same pixels unblurred
  std::vector<std::uint8_t> brightness_bin_;  // per R + G + B: the brightness bin
  std::vector<std::uint32_t> reciprocal_;     // per R + G + B: floor(2^32 / sum) + 1 (0 for 0)
  std::vector<double> pass_, pass2_;          // smooth's passes, kept between calls
  // The images of a call, kept between calls (a buffer of a frame's size would be faulted in
  // afresh). A copy of the model starts with its own (cv::Mat copies would share the pixels).
  struct Scratch {
    cv::Mat binned, edge_base, colour, blurred_image, edges, grey, spread;
    std::vector<std::uint8_t> median_work;
    Scratch() = default;
    Scratch(const Scratch&) {}
    Scratch& operator=(const Scratch&) { return *this; }
  };
  mutable Scratch scratch_;
};

}  // namespace harmonav::vision
