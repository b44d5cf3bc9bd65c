#include "core/vessel/VesselTruth.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/common/Error.h"
#include "core/metrics/GroundTruth.h"
#include "core/synth/SynthParams.h"
#include "core/synth/TissueBlock.h"

namespace wsi {
namespace {

bool insideBox(const cv::Rect& box, const Eigen::Vector2d& p) {
  return p.x() >= box.x && p.y() >= box.y && p.x() <= box.br().x && p.y() <= box.br().y;
}

Eigen::Vector3d toAnalysis(const Transform& blockToRef, const Eigen::Vector2d& block, double zUm, double synthThickness,
                           const AnalysisUnits& u) {
  const Eigen::Vector2d p = apply(blockToRef, block);
  return {p.x() * u.xPerPx, p.y() * u.yPerPx, zUm / synthThickness * u.zPerSection};
}

}  // namespace

TruthVesselModel vesselTruth(const std::string& stackDir, const RegisteredMasks& masks, const AnalysisUnits& units,
                             int reference) {
  const GroundTruth gt = readGroundTruth(stackDir);
  const std::string paramsPath = (std::filesystem::path(stackDir) / "synth_params.json").string();
  const SynthParams params = paramsFromJson<SynthParams>(readJsonFile(paramsPath), paramsPath);
  if (reference < 0 || reference >= int(gt.sections.size()))
    throw UsageError("--reference", "section " + std::to_string(reference + 1) + " is not in the stack");
  if (gt.sections.size() < masks.sections.size())
    throw UsageError(stackDir, "the stack has fewer sections than the masks");
  const synth::TissueBlock block(params);
  const Transform& b2r = gt.sections[size_t(reference)].blockToSection;
  const double t = params.sectionThicknessUm, zEnd = double(masks.sections.size() - 1) * t;
  TruthVesselModel out;
  for (const auto& tube : block.tubes()) {
    TruthTube tt;
    tt.id = tube.id;
    const double z0 = tube.parent >= 0 ? std::max(0.0, tube.z0) : 0.0;
    for (double z = z0; z <= zEnd + 1e-9; z += 0.25) {  // µm of the block: points < 0.5 µm apart
      const Eigen::Vector2d c = tube.centre(z);
      if (!insideBox(masks.box0, apply(b2r, c))) continue;
      tt.points.push_back({toAnalysis(b2r, c, z, t, units), tube.radius(z) * units.xPerPx});
    }
    if (tt.points.empty()) continue;
    if (tube.parent >= 0) {
      const Eigen::Vector3d j = toAnalysis(b2r, tube.centre(tube.z0), tube.z0, t, units);
      if (tube.z0 >= 0 && tube.z0 <= zEnd && insideBox(masks.box0, apply(b2r, tube.centre(tube.z0)))) {
        out.branchPoints.push_back(j);
      } else {
        char buf[200];
        std::snprintf(buf, sizeof buf, "%s leaves %s at z = %.1f um, outside the sectioned depth 0 .. %.1f um",
                      tube.id.c_str(), block.tubes()[size_t(tube.parent)].id.c_str(), tube.z0, zEnd);
        out.notes.push_back(buf);
      }
    }
    out.tubes.push_back(std::move(tt));
  }
  return out;
}

}  // namespace wsi
