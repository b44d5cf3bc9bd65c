#include "ui/vessel3d/VesselMeshJob.h"

#include <chrono>

#include <opencv2/imgproc.hpp>

#include "core/common/Error.h"
#include "core/io/SlideFactory.h"
#include "core/register/WarpedRegion.h"
#include "ui/common/CoreJob.h"

namespace wsi::ui {

namespace {

// Mask pixel centre (col,row) -> reference level-0 point, as a 3x3 matrix.
Transform maskToRef(const RegisteredMasks& m) {
  Transform s = Transform::Identity();
  s(0, 0) = s(1, 1) = m.downsample;
  s(0, 2) = m.box0.x + 0.5 * m.downsample;
  s(1, 2) = m.box0.y + 0.5 * m.downsample;
  return s;
}

RoiMesh buildOne(const RegisteredMasks& masks, const MeshParams& params, Progress& progress) {
  RoiMesh out;
  out.roiName = masks.roiName;
  out.mesh = buildVesselSurface(masks, params, progress);
  out.stats = meshStats(out.mesh);
  return out;
}

}  // namespace

VesselMeshInput makeMeshInput(const std::vector<RegisteredMasks>& masks, const std::vector<std::string>& roiNames,
                              const std::vector<std::vector<Transform>>& finalToRef, const MeshParams& params) {
  VesselMeshInput in;
  in.params = params;
  for (size_t i = 0; i < masks.size(); ++i) {
    RegisteredMasks copy = masks[i];
    for (auto& s : copy.sections) s = s.clone();
    in.masks.push_back(std::move(copy));
    size_t roi = roiNames.size();
    for (size_t r = 0; r < roiNames.size(); ++r)
      if (roiNames[r] == masks[i].roiName) roi = r;
    if (roi == roiNames.size() && roiNames.size() == masks.size()) roi = i;  // unnamed: same order
    in.toRef.push_back(roi < finalToRef.size() ? finalToRef[roi] : std::vector<Transform>{});
  }
  return in;
}

RegisteredMasks unregisteredMasks(const RegisteredMasks& registered, const std::vector<Transform>& toRef) {
  RegisteredMasks out = registered;
  const Transform s = maskToRef(registered);
  const Transform sInv = s.inverse();
  for (size_t k = 0; k < out.sections.size(); ++k) {
    const cv::Mat& m = registered.sections[k];
    if (m.empty()) continue;
    if (k >= toRef.size() || !toRef[k].allFinite()) {
      out.sections[k] = cv::Mat();
      continue;
    }
    // dst(p) = src(A·p) with A = S⁻¹ · T_k · S (mask px -> ref -> registered ref -> mask px).
    const Transform a = sInv * toRef[k] * s;
    const cv::Mat a23 = (cv::Mat_<double>(2, 3) << a(0, 0), a(0, 1), a(0, 2), a(1, 0), a(1, 1), a(1, 2));
    cv::Mat u;
    cv::warpAffine(m, u, a23, m.size(), cv::INTER_NEAREST | cv::WARP_INVERSE_MAP, cv::BORDER_CONSTANT, 0);
    out.sections[k] = u;
  }
  return out;
}

std::vector<PlaneImage> sectionPlanes(const RegisteredMasks& masks, const std::vector<Transform>& toRef,
                                      const std::vector<std::string>& files, const MeshParams& params, int maxSide,
                                      Progress& progress) {
  const double mppX = masks.mppX > 0 ? masks.mppX : 1.0, mppY = masks.mppY > 0 ? masks.mppY : 1.0;
  const cv::Rect2d box(masks.box0);
  const double ds = std::max(1.0, std::max(box.width, box.height) / std::max(16, maxSide));
  std::vector<PlaneImage> out;
  const size_t n = std::min(files.size(), toRef.size());
  for (size_t k = 0; k < n; ++k) {
    progress.report(ProgressStage::Sections, static_cast<int>(k), static_cast<int>(n), masks.roiName);
    PlaneImage plane;
    plane.rectUm = {box.x * mppX, box.y * mppY, box.width * mppX, box.height * mppY};
    plane.zUm = static_cast<double>(k) * params.sectionThicknessUm * params.zScale;  // voxel centre of section k
    try {
      plane.rgb = renderWarped(*openSlide(files[k]), toRef[k], ds, box);
    } catch (const Error&) {
      // an unreadable slice has no plane; the mesh is still shown
    }
    out.push_back(std::move(plane));
  }
  return out;
}

std::shared_ptr<const VesselMeshes> buildVesselMeshes(const VesselMeshInput& input, Progress& progress) {
  auto out = std::make_shared<VesselMeshes>();
  const auto start = std::chrono::steady_clock::now();
  const CaughtOutcome caught = runCaught([&] {
    const int total = static_cast<int>(input.masks.size());
    for (int i = 0; i < total; ++i) {
      const RegisteredMasks& m = input.masks[static_cast<size_t>(i)];
      progress.report(ProgressStage::Vessel, i, total, m.roiName);
      out->registered.push_back(buildOne(m, input.params, progress));
      const auto& t = input.toRef[static_cast<size_t>(i)];
      if (input.planes && !t.empty())
        out->registered.back().planes = sectionPlanes(m, t, input.files, input.params, input.planeMaxSide, progress);
      if (!t.empty()) out->unregistered.push_back(buildOne(unregisteredMasks(m, t), input.params, progress));
    }
    progress.report(ProgressStage::Vessel, total, total, {});
  });
  out->cancelled = caught.cancelled;
  out->error = caught.message.toStdString();
  out->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace wsi::ui
