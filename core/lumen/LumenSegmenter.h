#pragma once
// Semi-automatic lumen segmentation in the registered ROI: the lumen is the bright, unstained
// region enclosed by the vessel wall nearest a seed (default: the ROI centre). Per section: a
// lumen score (luminance minus saturation) thresholded by Otsu, the connected component from the
// seed, holes filled, morphological smoothing. The reference section is segmented first; the
// others follow outwards along the stack, each seeded from its neighbour's lumen (the component
// overlapping the neighbour's lumen most, else the one nearest the neighbour's centroid).
#include <optional>
#include <string>
#include <vector>

#include "core/common/Json.h"
#include "core/common/Progress.h"
#include "core/lumen/RoiFrame.h"

namespace wsi {

struct LumenParams {
  double saturationWeight = 1.0;         // score = luminance/255 − weight · HSV saturation
  double thresholdOffset = 0.0;          // added to the Otsu threshold of the score (in [0,1] units)
  int smoothRadiusPx = 2;                // opening/closing radius in mask px (0 = none)
  double minAreaFraction = 0.001;        // components below this fraction of the ROI are noise
  double maxAreaFraction = 0.5;          // above: the lumen leaked into the background, rejected
  double maxSeedDistanceFraction = 0.2;  // the nearest component must lie this close (× ROI side)
  double minOverlap = 0.1;               // IoU with the neighbour's lumen to follow it (else: seed)
  std::vector<std::string> validate() const;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(LumenParams, saturationWeight, thresholdOffset, smoothRadiusPx,
                                                minAreaFraction, maxAreaFraction, maxSeedDistanceFraction, minOverlap)

struct SectionLumen {
  cv::Mat mask;          // CV_8UC1 255/0, empty when nothing was found
  double threshold = 0;  // the score threshold used
  std::string note;      // "seed", "overlap", "nearest", "none: …"
};

// One section: `rgb` is the registered ROI (RGB CV_8UC3), `seed` in its pixels, `previous` the
// neighbour's lumen (same size, may be empty).
SectionLumen segmentSection(const cv::Mat& rgb, cv::Point2d seed, const cv::Mat& previous, const LumenParams& params);

// The whole stack in `frame`. `seed0` in reference level-0 px (default: the ROI centre); UsageError
// when it lies outside the ROI. Unreadable slices get an empty Mat. `notes` receives one line per section.
RegisteredMasks segmentLumen(const RoiFrame& frame, const LumenParams& params, Progress& progress,
                             std::optional<cv::Point2d> seed0 = std::nullopt, std::vector<std::string>* notes = nullptr);

}  // namespace wsi
