#include "core/export/TruthMasks.h"

#include <opencv2/imgcodecs.hpp>

#include "core/common/Error.h"
#include "core/metrics/Evaluation.h"
#include "core/register/WarpedRegion.h"

namespace wsi {

RegisteredMasks registeredTruthMasks(const GroundTruth& truth, const StackTransforms& t, int roi, double downsample) {
  if (truth.sections.size() != t.files.size())
    throw UsageError(truth.dir, "the ground truth has " + std::to_string(truth.sections.size()) +
                                    " sections, the registration " + std::to_string(t.files.size()));
  const RoiSpec& spec = t.rois.at(size_t(roi));
  const std::string vessel = matchVessel(truth, spec.name, spec.box0, t.reference);
  RegisteredMasks m;
  m.roiName = spec.name;
  m.box0 = spec.box0;
  m.downsample = downsample;
  m.mppX = m.mppY = truth.mpp;
  for (size_t k = 0; k < t.files.size(); ++k) {
    const TruthVesselSection* v = truth.sections[k].vessel(vessel);
    if (!v) {
      m.sections.emplace_back();
      continue;
    }
    const cv::Mat mask = cv::imread(v->maskPath, cv::IMREAD_GRAYSCALE);
    if (mask.empty()) throw IoError(v->maskPath, "cannot read the lumen mask");
    cv::Mat warped =
        renderWarpedMask(mask, v->maskOffset, t.finalToRef[size_t(roi)][k], downsample, cv::Rect2d(spec.box0));
    m.sections.push_back(warped > 0);
  }
  return m;
}

}  // namespace wsi
