#include "core/vessel/VesselMorphometry.h"

#include <algorithm>
#include <cstdio>

#include "core/common/Validate.h"
#include "core/vessel/BranchGeometry.h"
#include "core/vessel/CentrelineTree.h"
#include "core/vessel/DistanceField.h"
#include "core/vessel/SectionCrossings.h"

namespace wsi {

const char* toString(BranchEnd e) {
  switch (e) {
    case BranchEnd::Opening: return "opening";
    case BranchEnd::BlindEnd: return "blind";
    case BranchEnd::Junction: return "junction";
  }
  return "unknown";
}

std::vector<CentrelinePoint> VesselAnalysis::centreline() const {
  std::vector<CentrelinePoint> out;
  for (const auto& b : branches) out.insert(out.end(), b.points.begin(), b.points.end());
  return out;
}

AnalysisUnits analysisUnits(const RegisteredMasks& masks, const VesselAnalysisParams& params) {
  AnalysisUnits u;
  const double mx = params.mppOverride > 0 ? params.mppOverride : masks.mppX;
  const double my = params.mppOverride > 0 ? params.mppOverride : (masks.mppY > 0 ? masks.mppY : masks.mppX);
  u.micrometres = mx > 0 && my > 0;
  u.xPerPx = u.micrometres ? mx : 1.0;
  u.yPerPx = u.micrometres ? my : 1.0;
  u.zPerSection = params.sectionThicknessUm;  // µm, or px at 1 µm/px
  return u;
}

namespace {

// A branch steeper than this (|t_z|, about 70° from the section normal) is measured in the sections.
constexpr double kMinCrossingTz = 0.35;

BranchEnd endKind(const TreeNode& n, int degree) {
  if (degree > 1) return BranchEnd::Junction;
  return n.kind == TreeNodeKind::Opening ? BranchEnd::Opening : BranchEnd::BlindEnd;
}

// The trunk: from the source, at every junction on into the wider branch (the vessel that goes
// on, as opposed to a side branch), to an end. A source in the middle of the tree (two branches
// leave it) joins its two widest chains.
std::vector<int> trunkPath(const VoxelTree& t, const std::vector<VesselBranch>& br) {
  const auto chain = [&](int node, int skip) {
    std::vector<int> out;
    for (;;) {
      int best = -1;
      for (int k = 0; k < int(t.segments.size()); ++k)
        if (t.segments[size_t(k)].from == node && k != skip &&
            (best < 0 || br[size_t(k)].meanRadius > br[size_t(best)].meanRadius))
          best = k;
      if (best < 0) return out;
      out.push_back(best);
      node = t.segments[size_t(best)].to, skip = -1;
    }
  };
  std::vector<int> first = chain(t.source, -1);
  if (first.empty()) return first;
  std::vector<int> second = chain(t.source, first.front());
  if (second.empty()) return first;
  std::reverse(second.begin(), second.end());
  second.insert(second.end(), first.begin(), first.end());
  return second;
}

void trunkFigures(VesselAnalysis& a, const VoxelTree& t) {
  const std::vector<int> path = trunkPath(t, a.branches);
  if (path.empty()) return;
  double rSum = 0;
  long n = 0;
  a.minRadius = 1e300;
  for (int b : path) {
    const VesselBranch& br = a.branches[size_t(b)];
    a.trunk.push_back(br.id);
    a.trunkLength += br.length;
    for (const auto& p : br.points) rSum += p.radius, ++n, a.minRadius = std::min(a.minRadius, p.radius);
    a.maxRadius = std::max(a.maxRadius, br.maxRadius);
  }
  a.meanRadius = n ? rSum / double(n) : 0;
  // The trunk's ends: the end of its first and last branch that no other trunk branch shares.
  const auto endOf = [&](int b, int other) {
    const TreeSegment &s = t.segments[size_t(b)], &o = t.segments[size_t(other)];
    const bool fromShared = s.from == o.from || s.from == o.to;
    return fromShared ? a.branches[size_t(b)].points.back().position : a.branches[size_t(b)].points.front().position;
  };
  const VesselBranch &first = a.branches[size_t(path.front())], &last = a.branches[size_t(path.back())];
  const Eigen::Vector3d p0 = path.size() > 1 ? endOf(path.front(), path[1]) : first.points.front().position;
  const Eigen::Vector3d p1 = path.size() > 1 ? endOf(path.back(), path[path.size() - 2]) : last.points.back().position;
  a.chord = (p1 - p0).norm();
  a.tortuosity = a.chord > 0 ? a.trunkLength / a.chord : 1.0;
}

void addNotes(VesselAnalysis& a, const LumenVolume& vol) {
  char buf[200];
  if (!a.units.micrometres)
    a.notes.push_back("um/px unknown: x, y and radii in level-0 px, z in sections; lengths and volume assume " +
                      check::num(a.sectionThicknessUm) + " px between sections (1 um/px)");
  if (vol.components > 1) {
    std::snprintf(buf, sizeof buf, "%d lumen pieces; the largest kept, %.1f%% of the lumen voxels dropped",
                  vol.components, 100.0 * double(vol.droppedVoxels) / double(vol.droppedVoxels + vol.keptVoxels));
    a.notes.push_back(buf);
  }
  if (vol.interpolatedSections > 0)
    a.notes.push_back(std::to_string(vol.interpolatedSections) +
                      " section(s) without a mask filled from their neighbours");
  if (vol.reduction > 1)
    a.notes.push_back("masks reduced " + std::to_string(vol.reduction) + "x in x/y to fit the voxel budget");
}

}  // namespace

VesselAnalysis analyseVessel(const RegisteredMasks& masks, const VesselAnalysisParams& params, Progress& progress) {
  check::throwIfInvalid(params.validate(), "vessel analysis parameters");
  VesselAnalysis a;
  a.roiName = masks.roiName;
  a.units = analysisUnits(masks, params);
  a.sectionThicknessUm = params.sectionThicknessUm;
  a.mppX = a.units.micrometres ? a.units.xPerPx : 0, a.mppY = a.units.micrometres ? a.units.yPerPx : 0;
  progress.report(ProgressStage::VesselAnalysis, 0, 4, masks.roiName);
  const LumenVolume vol = buildLumenVolume(masks, a.units, params.maxVoxels, progress);
  a.firstSection = vol.firstSection, a.lastSection = vol.lastSection;
  a.components = vol.components, a.interpolatedSections = vol.interpolatedSections, a.reduction = vol.reduction;
  a.voxels = vol.keptVoxels, a.droppedVoxels = vol.droppedVoxels;
  if (vol.keptVoxels == 0) {
    a.message = "no lumen in any section";
    return a;
  }
  a.volume = double(vol.keptVoxels) * vol.grid.sx * vol.grid.sy * vol.grid.sz;
  progress.report(ProgressStage::VesselAnalysis, 1, 4, "distance to the wall");
  const std::vector<float> dist = lumenDistance(vol);
  progress.report(ProgressStage::VesselAnalysis, 2, 4, "centre line");
  const VoxelTree tree = centrelineTree(vol, dist, params, progress);
  progress.report(ProgressStage::VesselAnalysis, 3, 4, "branches");
  std::vector<Polyline3> lines;
  std::vector<double> typical;
  for (const auto& s : tree.segments) {
    typical.push_back(medianRadius(s, dist));
    lines.push_back(smoothLine(rawLine(tree, s, vol.grid), typical.back(), vol.grid, params));
  }
  const auto crossings = sectionCrossings(lines, vol, kMinCrossingTz);
  for (size_t k = 0; k < tree.segments.size(); ++k) {
    VesselBranch b = branchFrom(lines[k], crossings[k], typical[k], vol.grid, dist, params);
    b.id = int(k) + 1;
    b.startKind = endKind(tree.nodes[size_t(tree.segments[k].from)], tree.degree(tree.segments[k].from));
    b.endKind = endKind(tree.nodes[size_t(tree.segments[k].to)], tree.degree(tree.segments[k].to));
    a.length += b.length;
    a.branches.push_back(std::move(b));
  }
  for (size_t k = 0; k < tree.segments.size(); ++k)
    for (size_t p = 0; p < tree.segments.size(); ++p)
      if (tree.segments[p].to == tree.segments[k].from) a.branches[k].parent = int(p) + 1;
  for (int n = 0; n < int(tree.nodes.size()); ++n) {
    const int d = tree.degree(n);
    if (d >= 3) a.branchPoints.push_back(tree.nodes[size_t(n)].position);
    if (d == 1) ++(tree.nodes[size_t(n)].kind == TreeNodeKind::Opening ? a.openings : a.blindEnds);
  }
  a.prunedBranches = tree.pruned;
  trunkFigures(a, tree);
  addNotes(a, vol);
  if (a.branches.empty()) {
    a.message = "the lumen is too small for a centre line";
    a.status = StageStatus::Failed;
  } else {
    a.status = StageStatus::Ok;
  }
  progress.report(ProgressStage::VesselAnalysis, 4, 4, masks.roiName);
  return a;
}

}  // namespace wsi
