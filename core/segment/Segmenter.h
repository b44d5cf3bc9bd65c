#pragma once
// Stage 2a: piecewise-constant segmentation of the cleaned analysis image.
//
// Input is a "darkness" image D = 255 - grey (CV_32F) and the tissue mask. Output is CV_32F with
// the mean darkness of each pixel's phase inside the tissue and exactly 0 outside, so that zero
// padding equals background in the whole-tissue SSD search.
//
// "mumford-shah": multiphase piecewise-constant Mumford-Shah energy
//     E = sum_p (D(p) - c_label(p))^2 + mu * sum_{p~q} [label(p) != label(q)]
// (Potts boundary length on 4- or 8-neighbours, diagonal pairs weighted 1/sqrt 2), minimised by a
// multi-resolution Monte Carlo method after Sashida et al.: a mask-aware mean pyramid of `levels`
// levels; at the coarsest level labels start from intensity quantiles; at every level a number of
// raster sweeps in which each pixel proposes its best other label, accepted when it lowers E and
// otherwise with probability exp(-dE / T) (Metropolis); the phase means are re-estimated after
// every sweep; labels are upsampled (nearest) to the next finer level. `sweeps` sweeps run at the
// coarsest level, half as many at each finer level but at least `minSweeps`. The temperature
// is multiplied by `cooling` after every sweep. Seeded: the same input and seed give the same output.
//
// "kmeans": cv::kmeans (k-means++ seeded from `seed`) on the darkness values of up to
// `kmeansSamples` tissue pixels, then every tissue pixel takes its nearest centre.
//
// Phases are ordered by increasing darkness in the result.
#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/common/Json.h"
#include "core/common/Progress.h"

namespace wsi {

// mumford-shah: the paper's multiphase Mumford-Shah by simulated annealing | kmeans: k-means on darkness
enum class SegmentMethod { MumfordShah, KMeans };
template <>
struct EnumNames<SegmentMethod> {
  static constexpr std::pair<SegmentMethod, std::string_view> names[] = {{SegmentMethod::MumfordShah, "mumford-shah"},
                                                                         {SegmentMethod::KMeans, "kmeans"}};
};

struct SegmentParams {
  SegmentMethod method = SegmentMethod::MumfordShah;
  int phases = 3;
  int levels = 4;             // pyramid levels (1 = no pyramid)
  double mu = 600.0;          // boundary weight, in darkness^2 units (darkness 0..255)
  double temperature = 50.0;  // Metropolis temperature at the first sweep (same units as mu)
  double cooling = 0.7;       // temperature factor per sweep
  int sweeps = 16;            // sweeps at the coarsest level; halved at each finer level
  int minSweeps = 2;          // at least this many at every level
  int neighbours = 4;         // 4 or 8
  std::uint64_t seed = 1;
  int kmeansSamples = 20000;  // k-means fit on at most this many tissue pixels
  std::vector<std::string> validate() const;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(SegmentParams, method, phases, levels, mu, temperature, cooling, sweeps,
                                                minSweeps, neighbours, seed, kmeansSamples)

struct SegmentResult {
  cv::Mat segmented;          // CV_32F: phase mean darkness in the tissue, 0 outside
  cv::Mat labels;             // CV_8U: phase index (0 = lightest), 255 outside the tissue
  std::vector<double> means;  // mean darkness per phase, increasing
};

// `darkness` CV_32F (any range, typically 0..255), `mask` CV_8U 0/255 of the same size.
// Throws UsageError on bad input or parameters.
SegmentResult segmentTissue(const cv::Mat& darkness, const cv::Mat& mask, const SegmentParams& params,
                            Progress& progress);

SegmentResult segmentMumfordShah(const cv::Mat& darkness, const cv::Mat& mask, const SegmentParams& params,
                                 Progress& progress);
SegmentResult segmentKMeans(const cv::Mat& darkness, const cv::Mat& mask, const SegmentParams& params);

// Shared by both methods: orders the phases by mean, fills `segmented` from labels and means.
void finishSegmentation(const cv::Mat& darkness, const cv::Mat& mask, SegmentResult& r, int phases);

}  // namespace wsi
