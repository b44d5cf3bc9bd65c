#include "core/lumen/RoiFrame.h"

#include <cmath>

#include "core/common/Error.h"
#include "core/io/SlideFactory.h"

namespace wsi {
namespace {

double autoDownsample(const cv::Rect& box) {
  double ds = 1;
  while (std::max(box.width, box.height) / ds > kAutoMaskSide) ds *= 2;
  return ds;
}

void completeFrame(RoiFrame& f, double downsample) {
  if (f.roi.box0.width <= 0 || f.roi.box0.height <= 0) throw UsageError("ROI " + f.roi.name, "empty box");
  // Sizes not known (none given, or 0x0: a registration read back from its files does not hold them)
  // are read from the slides; an unreadable slide other than the reference stays 0x0.
  f.sizes0.resize(f.files.size());
  for (size_t i = 0; i < f.files.size(); ++i) {
    if (f.sizes0[i].area() > 0) continue;
    try {
      f.sizes0[i] = openSlide(f.files[i])->levelSize(0);
    } catch (const IoError&) {
      if (int(i) == f.reference) throw;
    }
  }
  const SlidePtr ref = openSlide(f.files.at(size_t(f.reference)));
  if (f.sizes0[size_t(f.reference)].area() == 0) f.sizes0[size_t(f.reference)] = ref->levelSize(0);
  f.mppX = ref->mppX().value_or(0);
  f.mppY = ref->mppY().value_or(f.mppX);
  const cv::Rect slide(cv::Point(0, 0), f.sizes0[size_t(f.reference)]);
  if ((f.roi.box0 & slide) != f.roi.box0)
    throw UsageError("ROI " + f.roi.name, "box " + std::to_string(f.roi.box0.x) + "," + std::to_string(f.roi.box0.y) +
                                              "," + std::to_string(f.roi.box0.width) + "," +
                                              std::to_string(f.roi.box0.height) +
                                              " is not inside the reference slide (" + std::to_string(slide.width) +
                                              "x" + std::to_string(slide.height) + ")");
  if (!std::isfinite(downsample)) throw UsageError("downsample", "must be a finite number");
  f.downsample = downsample > 0 ? downsample : autoDownsample(f.roi.box0);
}

RoiFrame frameOf(const StackTransforms& t, int roi, std::vector<cv::Size> sizes0, double downsample) {
  if (roi < 0 || roi >= int(t.rois.size())) throw UsageError("roi", "no ROI " + std::to_string(roi));
  RoiFrame f;
  f.roi = t.rois[size_t(roi)];
  f.reference = t.reference;
  f.files = t.files;
  f.toRef = t.finalToRef[size_t(roi)];
  f.sizes0 = std::move(sizes0);
  completeFrame(f, downsample);
  return f;
}

}  // namespace

RoiFrame roiFrame(const StackTransforms& t, int roi, double downsample) { return frameOf(t, roi, {}, downsample); }

RoiFrame roiFrame(const StackRegistration& reg, int roi, double downsample) {
  return frameOf(reg, roi, reg.sizes0, downsample);
}

int findRoi(const std::vector<RoiSpec>& rois, const std::string& nameOrIndex) {
  for (size_t r = 0; r < rois.size(); ++r)
    if (rois[r].name == nameOrIndex) return int(r);
  if (!nameOrIndex.empty() && nameOrIndex.find_first_not_of("0123456789") == std::string::npos) {
    const int k = std::stoi(nameOrIndex);
    if (k < int(rois.size())) return k;
  }
  std::string names;
  for (const auto& r : rois) names += (names.empty() ? "" : ", ") + r.name;
  throw UsageError("--roi", "no ROI \"" + nameOrIndex + "\" (known: " + names + ")");
}

cv::Size frameSize(const RoiFrame& frame) {
  // The rounding of RegisteredMasks::maskSize and renderWarped (std::lround, at least 1 px).
  return {std::max(1, int(std::lround(frame.roi.box0.width / frame.downsample))),
          std::max(1, int(std::lround(frame.roi.box0.height / frame.downsample)))};
}

cv::Rect2d frameRect(const RoiFrame& frame) {
  const cv::Size s = frameSize(frame);
  return {double(frame.roi.box0.x), double(frame.roi.box0.y), s.width * frame.downsample, s.height * frame.downsample};
}

RegisteredMasks emptyMasks(const RoiFrame& frame) {
  if (frame.toRef.size() != frame.files.size())
    throw UsageError("ROI " + frame.roi.name, std::to_string(frame.toRef.size()) + " transforms for " +
                                                  std::to_string(frame.files.size()) + " slices");
  if (frame.reference < 0 || frame.reference >= int(frame.files.size()))
    throw UsageError("ROI " + frame.roi.name, "reference slice out of range");
  if (!(frame.downsample > 0) || frame.roi.box0.width <= 0 || frame.roi.box0.height <= 0)
    throw UsageError("ROI " + frame.roi.name, "box and downsample must be positive");
  RegisteredMasks m;
  m.roiName = frame.roi.name;
  m.box0 = frame.roi.box0;
  m.downsample = frame.downsample;
  m.mppX = frame.mppX;
  m.mppY = frame.mppY;
  m.sections.assign(frame.files.size(), cv::Mat());
  return m;
}

}  // namespace wsi
