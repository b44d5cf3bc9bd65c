#include "ui/check/CheckFrame.h"

#include <algorithm>
#include <cmath>

#include "core/register/RegistrationIo.h"

namespace wsi::ui {

cv::Size CheckFrame::imageSize() const {
  return {std::max(1, int(std::lround(rect0.width / downsample))),
          std::max(1, int(std::lround(rect0.height / downsample)))};
}

double fitDownsample(cv::Size2d size0, int maxSide) {
  const double side = std::max(size0.width, size0.height);
  double ds = 1;
  while (side / ds > maxSide && ds < 65536) ds *= 2;
  return ds;
}

CheckFrame roiFrame(const StackRegistration& reg, int roi, double downsample) {
  CheckFrame f;
  f.roi = roi;
  const RoiSpec& spec = reg.rois.at(static_cast<size_t>(roi));
  f.roiName = spec.name;
  f.rect0 = cv::Rect2d(spec.box0);
  f.downsample = downsample > 0 ? downsample : fitDownsample(f.rect0.size(), 2048);
  f.files = reg.files;
  if (static_cast<size_t>(roi) < reg.finalToRef.size()) f.toRef = reg.finalToRef[static_cast<size_t>(roi)];
  f.toRef.resize(f.files.size(), Transform::Identity());
  return f;
}

CheckFrame wholeFrame(const StackRegistration& reg, int maxSide, bool merged) {
  CheckFrame f;
  const size_t ref = static_cast<size_t>(std::max(0, reg.reference));
  cv::Size size0 = ref < reg.sizes0.size() ? reg.sizes0[ref] : cv::Size();
  for (const cv::Size& s : reg.sizes0)  // the reference is normally readable; else the largest
    if (size0.area() == 0) size0 = s;
  f.rect0 = cv::Rect2d(0, 0, std::max(1, size0.width), std::max(1, size0.height));
  f.downsample = std::max(1.0, std::max(f.rect0.width, f.rect0.height) / maxSide);
  f.files = reg.files;
  f.toRef = reg.wholeToRef;
  f.toRef.resize(f.files.size(), Transform::Identity());
  if (merged && !reg.rois.empty() && size0.area() > 0) {
    const StackTransforms t = storedTransforms(reg);
    FieldParams p;
    p.gridStepPx = std::max(p.gridStepPx, 2 * f.downsample);
    for (size_t k = 0; k < f.files.size(); ++k)
      f.fields.push_back(std::make_shared<const SectionField>(mergedField(t, int(k), size0, p)));
  }
  return f;
}

}  // namespace wsi::ui
