#include "ui/vessel3d/VesselAnalysisJob.h"

#include <algorithm>

#include "core/mesh/VesselCentreline.h"
#include "ui/common/CoreJob.h"

namespace wsi::ui {

std::vector<const void*> maskIdentity(const std::vector<RegisteredMasks>& masks) {
  std::vector<const void*> out;
  for (const RegisteredMasks& m : masks)
    for (const cv::Mat& s : m.sections) out.push_back(s.data);
  return out;
}

std::shared_ptr<const VesselAnalysisResults> analyseVessels(const std::vector<RegisteredMasks>& masks,
                                                            const VesselAnalysisParams& params, Progress& progress) {
  auto out = std::make_shared<VesselAnalysisResults>();
  out->params = params;
  out->maskData = maskIdentity(masks);
  const CaughtOutcome caught = runCaught([&] {
    const int total = static_cast<int>(masks.size());
    for (int i = 0; i < total; ++i) {
      const RegisteredMasks& m = masks[static_cast<size_t>(i)];
      progress.report(ProgressStage::Analysis, i, total, m.roiName);
      VesselAnalysis a = analyseVessel(m, params, progress);
      if (a.status == StageStatus::Ok) measureSurface(a, m, progress);
      out->centrelines.push_back(a.status == StageStatus::Ok ? centrelinePolyData(a)
                                                             : vtkSmartPointer<vtkPolyData>::New());
      out->rois.push_back(std::move(a));
    }
    progress.report(ProgressStage::Analysis, total, total, {});
  });
  out->cancelled = caught.cancelled;
  out->error = caught.message.toStdString();
  return out;
}

namespace {

const VesselBranch* branchById(const VesselAnalysis& a, int id) {
  for (const VesselBranch& b : a.branches)
    if (b.id == id) return &b;
  return nullptr;
}

}  // namespace

DiameterProfile trunkDiameterProfile(const VesselAnalysis& a) {
  // The trunk's branches run from the source outwards; walking a.trunk in order, a branch whose
  // first point is not where the previous one ended is walked backwards.
  DiameterProfile p;
  std::vector<CentrelinePoint> points;
  for (int id : a.trunk) {
    const VesselBranch* b = branchById(a, id);
    if (!b || b->points.empty()) continue;
    std::vector<CentrelinePoint> pts = b->points;
    if (!points.empty() &&
        (pts.back().position - points.back().position).norm() < (pts.front().position - points.back().position).norm())
      std::reverse(pts.begin(), pts.end());
    points.insert(points.end(), pts.begin(), pts.end());
  }
  double along = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    if (i > 0) along += (points[i].position - points[i - 1].position).norm();
    p.distance.push_back(along);
    p.diameter.push_back(2 * points[i].radius);
  }
  return p;
}

}  // namespace wsi::ui
