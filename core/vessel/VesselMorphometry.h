#pragma once
// Morphometry of one reconstructed vessel from its registered lumen masks: the centre line (a tree
// of branches, CentrelineTree.h) smoothed, the radius along it (the largest inscribed sphere, from
// the exact distance to the wall), its length, the trunk's tortuosity (length / chord), branch
// points and branch lengths, the lumen volume. Lengths are µm from the slides' µm/px and the
// section thickness; where µm/px is unknown, level-0 px (with the section distance taken as
// thickness-in-µm px, 1 µm/px, as the 3D mesh does) and the result says so. The surface area
// needs the mesh (VTK): core/mesh/VesselSurface.h fills it.
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/common/Progress.h"
#include "core/common/Status.h"
#include "core/lumen/RegisteredMasks.h"
#include "core/vessel/LumenVolume.h"
#include "core/vessel/VesselParams.h"

namespace wsi {

struct CentrelinePoint {
  Eigen::Vector3d position{0, 0, 0};  // analysis units, the reference slide's level-0 frame (y down), z from section 1
  double radius = 0;                  // largest inscribed sphere
};

enum class BranchEnd { Opening, BlindEnd, Junction };
const char* toString(BranchEnd e);

struct VesselBranch {
  int id = 0;      // 1-based
  int parent = 0;  // the branch it leaves at its start (0: starts at the source opening)
  BranchEnd startKind = BranchEnd::Opening, endKind = BranchEnd::Opening;
  std::vector<CentrelinePoint> points;  // from the source's side outwards
  double length = 0, meanRadius = 0, minRadius = 0, maxRadius = 0;
};

struct VesselAnalysis {
  std::string roiName;
  StageStatus status = StageStatus::Failed;
  std::string message;  // why it failed, or "" when ok
  AnalysisUnits units;
  double sectionThicknessUm = 4, mppX = 0, mppY = 0;
  double length = 0;       // all branches
  double trunkLength = 0;  // from the source opening on into the wider branch at every junction
  double chord = 0;        // straight distance between the trunk's ends
  double tortuosity = 1;   // trunkLength / chord
  double volume = 0;       // lumen (voxels of the kept component)
  double surface = NAN;    // lumen surface (mesh), NaN until filled
  double meanRadius = 0, minRadius = 0, maxRadius = 0;  // over the trunk
  std::vector<Eigen::Vector3d> branchPoints;
  std::vector<VesselBranch> branches;
  std::vector<int> trunk;                 // branch ids from one end of the trunk to the other
  int firstSection = 0, lastSection = 0;  // 0-based mask indices holding lumen
  int openings = 0, blindEnds = 0, prunedBranches = 0, components = 0, interpolatedSections = 0, reduction = 1;
  long voxels = 0, droppedVoxels = 0;
  std::vector<std::string> notes;  // what the user should know (unknown µm/px, dropped lumen, …)
  // Every branch's points in order (the JSON "centreline"); branch b starts at firstPoint(b).
  std::vector<CentrelinePoint> centreline() const;
};

// The unit used: µm from params.mppOverride or the masks' mpp, else level-0 px.
AnalysisUnits analysisUnits(const RegisteredMasks& masks, const VesselAnalysisParams& params);

// UsageError for invalid params or masks of the wrong size or type; Cancelled. A vessel without
// lumen is a result with status Failed and a message.
VesselAnalysis analyseVessel(const RegisteredMasks& masks, const VesselAnalysisParams& params, Progress& progress);

}  // namespace wsi
